"""Runs a compiled mission in the Robotarium's own Python simulator (rps), the
way a Robotarium user's script does: get_poses(), the controller, then
set_velocities() and step(), at rps's 0.033 s. Fails unless the cycles are
completed within the step budget and rps records no error: no robots too close
(its collision check), none outside the boundaries, no actuator limit exceeded.

usage: rps_run.py SERVER MISSION.ltl CYCLES MAX_STEPS [--robotarium]
"""
import subprocess
import sys

import numpy as np
import rps.robotarium as robotarium


def main():
    server, mission, cycles_wanted, max_steps = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    extra = sys.argv[5:]
    with open(mission) as f:  # the server prints one start pose per agent
        n = sum(1 for line in f if line.lstrip().startswith("agent "))
    proc = subprocess.Popen([server, mission] + extra, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    starts = [[float(v) for v in proc.stdout.readline().split()] for _ in range(n)]
    if any(len(p) != 3 for p in starts):
        sys.exit("the step server did not start")
    r = robotarium.Robotarium(number_of_robots=n, show_figure=False, initial_conditions=np.array(starts).T,
                              sim_in_real_time=False)
    cycles, statuses, steps = 0, {}, 0
    while steps < max_steps and cycles < cycles_wanted:
        x = r.get_poses()
        proc.stdin.write(" ".join("%.17g" % v for v in x.T.flatten()) + "\n")
        proc.stdin.flush()
        out = proc.stdout.readline().split()
        dxu = np.array([float(v) for v in out[:2 * n]]).reshape(n, 2).T
        status = int(out[2 * n])
        statuses[status] = statuses.get(status, 0) + 1
        cycles = int(out[2 * n + 1])
        r.set_velocities(np.arange(n), dxu)
        r.step()
        steps += 1
    proc.stdin.close()
    proc.wait()
    errors = dict(r._errors)
    print("%s: %d robots, %d steps (%.1f s), %d cycles, statuses %s, rps errors %s"
          % (mission, n, steps, steps * 0.033, cycles, statuses, errors or "none"))
    r.debug()
    if cycles < cycles_wanted:
        sys.exit("only %d of %d cycles in %d steps" % (cycles, cycles_wanted, max_steps))
    if errors:
        sys.exit("rps reported %s" % errors)


if __name__ == "__main__":
    main()
