"""Runs a mission in the Robotarium's own Python simulator (rps), the way a
Robotarium user's script does, with the ltl2cbf module: get_poses(),
Executor.step_unicycle, set_velocities() and step(), at rps's 0.033 s. Fails
unless the cycles are completed within the step budget and rps records no
error: no robots too close (its collision check), none outside the
boundaries, no actuator limit exceeded.

usage: rps_run.py MISSION.ltl CYCLES MAX_STEPS [--robotarium]
"""
import sys

import numpy as np
import rps.robotarium as robotarium

import ltl2cbf


def main():
    mission, cycles_wanted, max_steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    plan = ltl2cbf.compile(mission, robotarium="--robotarium" in sys.argv[4:])
    ctl = ltl2cbf.Executor(plan)
    n = len(plan.agents)
    # rps drives the robots onto their start poses from random places, in a
    # loop without a bound that can deadlock (once in many runs of
    # five_robots, whose robots start 0.42 m apart): a fixed seed makes every
    # run the same.
    np.random.seed(1)
    r = robotarium.Robotarium(number_of_robots=n, show_figure=False, initial_conditions=plan.initial_poses(),
                              sim_in_real_time=False)
    statuses, steps = {}, 0
    while steps < max_steps and ctl.cycles_completed < cycles_wanted:
        dxu, status = ctl.step_unicycle(r.get_poses())
        statuses[status.name] = statuses.get(status.name, 0) + 1
        r.set_velocities(np.arange(n), dxu)
        r.step()
        steps += 1
    errors = dict(r._errors)
    print("%s: %d robots, %d steps (%.1f s), %d cycles, statuses %s, rps errors %s"
          % (mission, n, steps, steps * 0.033, ctl.cycles_completed, statuses, errors or "none"))
    r.debug()
    if ctl.cycles_completed < cycles_wanted:
        sys.exit("only %d of %d cycles in %d steps" % (ctl.cycles_completed, cycles_wanted, max_steps))
    if errors:
        sys.exit("rps reported %s" % errors)


if __name__ == "__main__":
    main()
