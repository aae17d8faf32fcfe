"""The mission controller on ROS 2's DDS (what `ltl2cbf run` runs), hosted in
your own Python process:

    import ltl2cbf
    from ltl2cbf import dds
    plan = ltl2cbf.compile("specs/paper.ltl", robotarium=True)
    ctl = dds.Controller(plan, domain=7)        # /{agent}/pose in, /{agent}/cmd_vel out
    ctl.run(duration=60)                       # blocks; Ctrl-C stops it (KeyboardInterrupt)
    print(ctl.summary(), ctl.state["problem"], ctl.stats["missed_deadlines"])

or drive the loop yourself with ctl.step(), one control step each call (at
the node's time: the system clock, or /clock with use_sim_time=True).

The options are `ltl2cbf run`'s, with the same defaults (docs/ros2.md): topic
patterns where {agent} is each agent's name, the poses' and commands' QoS
profiles ("sensor_data" or "default"), stale_after (s; 0: 5 control periods),
stop_within, pose_error, resume (recover the mission's state from the first
poses), sim_wait and step_on_poses. domain=None takes ROS_DOMAIN_ID (else 0);
loopback=True keeps all traffic on 127.0.0.1 (otherwise CYCLONEDDS_URI or
Cyclone's defaults). Bad options raise ValueError; a domain that DDS cannot
create raises ValueError with Cyclone's reason.
"""
from . import _ltl2cbf

__all__ = ["Controller"]


class Controller:
    """Per agent: reads its newest pose, writes its velocity command each
    period, and publishes the mission's state on state_topic (JSON)."""

    def __init__(self, plan, domain=None, loopback=False, use_sim_time=False, pose_topic="/{agent}/pose",
                 cmd_topic="/{agent}/cmd_vel", state_topic="/ltl2cbf/state", odometry=False, twist_stamped=False,
                 pose_qos="sensor_data", cmd_qos="default", stale_after=0.0, stop_within=0.1, pose_error=0.0,
                 resume=True, sim_wait=0.2, step_on_poses=False):
        self.plan = plan
        self._ctl = _ltl2cbf.RosController(plan, domain, loopback, use_sim_time, pose_topic, cmd_topic, state_topic,
                                           odometry, twist_stamped, pose_qos, cmd_qos, float(stale_after),
                                           float(stop_within), float(pose_error), resume, float(sim_wait),
                                           step_on_poses)

    def run(self, duration=0.0):
        """Steps at the plan's dt (or on each /clock tick) until `duration`
        seconds of node time pass (0: until interrupted); returns stats."""
        return self._ctl.run(float(duration))

    def step(self):
        """One control step now: commands to every robot, then the state."""
        self._ctl.step()

    @property
    def state(self):
        """The state last published, as a dict: t, problem (1-based), status,
        cycles, propositions, stale, unseen, missed_deadlines, resumed_at, stall."""
        return self._ctl.state

    @property
    def stats(self):
        """steps, missed_deadlines, stale_steps, waiting_steps, and CPU per
        step (cpu_p50, cpu_p99, cpu_max) and jitter_p99 in seconds."""
        return self._ctl.stats

    def summary(self):
        """What `ltl2cbf run` prints when it ends."""
        return self._ctl.summary()

    @property
    def problem(self):
        """The active problem's index into plan.problems."""
        return self._ctl.problem

    @property
    def cycles_completed(self):
        return self._ctl.cycles

    @property
    def resumed_at(self):
        """The problem (index) recovered from observation at start, or None."""
        return self._ctl.resumed_at
