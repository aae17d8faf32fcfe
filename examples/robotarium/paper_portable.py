"""The same for the real Robotarium, which runs only its listed packages (numpy, ...): a submission of
this script, portable.py (copied from python/ltl2cbf/) and plan.json, made with
  build/ltl2cbf compile specs/paper.ltl --robotarium --param formulation=distance -o plan.json
(or in Python: open("plan.json", "w").write(ltl2cbf.compile(...).to_json()))."""
import rps.robotarium as robotarium
from portable import PortableExecutor

ctl = PortableExecutor.load("plan.json")
n = len(ctl.agents)
r = robotarium.Robotarium(number_of_robots=n, show_figure=False, sim_in_real_time=False, initial_conditions=ctl.initial_poses())
for k in range(6000):
    dxu, status = ctl.step_unicycle(r.get_poses())
    r.set_velocities(range(n), dxu); r.step()
r.debug(); print(ctl.cycles_completed, "cycles")
