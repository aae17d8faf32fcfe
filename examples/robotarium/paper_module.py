"""The paper's mission in the Robotarium's simulator (rps) with the ltl2cbf module.
Run from the project root: PYTHONPATH=build/python:path/to/rps python3 examples/robotarium/paper_module.py"""
import ltl2cbf, rps.robotarium as robotarium

plan = ltl2cbf.compile("specs/paper.ltl", robotarium=True, formulation="distance")  # GRITSbots at 0.033 s
ctl = ltl2cbf.Executor(plan)
n = len(plan.agents)
r = robotarium.Robotarium(number_of_robots=n, show_figure=False, sim_in_real_time=False, initial_conditions=plan.initial_poses())
for k in range(6000):
    dxu, status = ctl.step_unicycle(r.get_poses())
    r.set_velocities(range(n), dxu); r.step()
r.debug(); print(ctl.cycles_completed, "cycles")
