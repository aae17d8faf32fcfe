#!/usr/bin/env python3
"""Missions over DDS in separate processes, as ctest runs them: the
controller (ltl2cbf run), one fleet process per robot, a process that keeps
ROS 2's simulated /clock, and the monitor, on a DDS domain of the scenario's
own with CYCLONEDDS_URI keeping everything on 127.0.0.1 (loopback interface,
no multicast, 127.0.0.1 the only peer). Every process is bounded in time.

  fleet_test.py LTL2CBF SPECS WORKDIR DOMAIN SCENARIO
"""
import csv
import os
import re
import signal
import subprocess
import sys
import time

LOOPBACK = ('<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface address="127.0.0.1"/>'
            '</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>'
            '<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>'
            '<Peers><Peer address="127.0.0.1"/></Peers></Discovery></Domain></CycloneDDS>')
BOUND = 240  # s of wall time for any one process
TOLERANCE = 1e-4  # m: DDS run against the in-process run, fault-free


class Team:
    def __init__(self, tool, spec, work, domain):
        self.tool, self.spec, self.work = tool, spec, work
        self.common = ['--robotarium', '--domain', str(domain), '--use-sim-time']
        self.env = dict(os.environ, CYCLONEDDS_URI=LOOPBACK)
        self.procs = {}

    def start(self, name, command, *args):
        out = open(os.path.join(self.work, name + '.txt'), 'w')
        # A session of its own, so that a signal reaches ltl2cbf and not only timeout.
        p = subprocess.Popen(['timeout', '-s', 'KILL', str(BOUND), self.tool, command, self.spec] + self.common +
                             list(args), stdout=out, stderr=subprocess.STDOUT, env=self.env, start_new_session=True)
        self.procs[name] = p
        return p

    def output(self, name):
        with open(os.path.join(self.work, name + '.txt')) as f:
            return f.read()

    def signal(self, name, sig):
        p = self.procs[name]
        if p.poll() is None:
            os.killpg(p.pid, sig)

    def stop_all(self):
        for name in self.procs:
            self.signal(name, signal.SIGINT)
        for p in self.procs.values():
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)


def agents_of(tool, spec, work):
    import json
    plan = os.path.join(work, 'plan.json')
    subprocess.run([tool, 'compile', spec, '--robotarium', '-o', plan], check=True, stdout=subprocess.DEVNULL)
    with open(plan) as f:
        return [a['name'] for a in json.load(f)['mission']['agents']]


def launch(team, agents, cycles, run_args=(), fleet_args=(), per_robot=None):
    team.start('monitor', 'monitor', '--cycles', str(cycles))
    team.start('run', 'run', '--csv', os.path.join(team.work, 'run.csv'), *run_args)
    for a in agents:
        team.start('fleet_' + a, 'fleet', '--agents', a, *fleet_args, *((per_robot or {}).get(a, ())))
    team.start('clock', 'fleet', '--clock-only', '--publish-clock')


def wait_for(team, name):
    return team.procs[name].wait(timeout=BOUND + 10)


def check_monitor(team, cycles, expect_clean=True):
    text = team.output('monitor')
    print(text)
    m = re.search(r'(\d+) observations, (\d+) cycles', text)
    assert m, 'no monitor report'
    assert int(m.group(2)) >= cycles, 'only %s of %d cycles' % (m.group(2), cycles)
    assert int(m.group(1)) > 0
    if expect_clean:
        assert 'violations: 0' in text, 'the monitor found violations'
        assert 'every prefix extends to a model' in text
    return text


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) if re.match(r'^-?[0-9.e+-]+$', v) else v for v in r] for r in rows[1:]]


def matches_simulate(tool, spec, work, team, agents, cycles):
    sim_csv = os.path.join(work, 'simulate.csv')
    out = subprocess.run([tool, 'simulate', spec, '--robotarium', '--cycles', str(cycles), '--csv', sim_csv],
                         capture_output=True, text=True, timeout=BOUND)
    m = re.search(r'simulated ([0-9.]+) s \((\d+) steps', out.stdout)
    assert m, out.stdout + out.stderr
    steps = int(m.group(2))
    head_s, sim = read_csv(sim_csv)
    head_r, dds = read_csv(os.path.join(work, 'run.csv'))
    assert head_s == head_r, 'the CSVs name different columns'
    assert len(dds) >= steps, 'the DDS run made %d steps, simulate %d' % (len(dds), steps)
    # The same steps at the same times: poses within the tolerance.
    columns = [k for k, h in enumerate(head_s) if h.endswith('.x') or h.endswith('.y')]
    worst = 0.0
    for a, b in zip(sim, dds[:steps]):
        assert abs(a[0] - b[0]) < 1e-9, 'steps at different times: %s and %s' % (a[0], b[0])
        worst = max(worst, max(abs(a[k] - b[k]) for k in columns))
    print('%d steps, %d cycles as simulate: largest position difference %.3g m (tolerance %g m)' %
          (steps, cycles, worst, TOLERANCE))
    assert worst <= TOLERANCE


def one_cycle_watched(team, agents, work, clock_args):
    """One cycle of a one-robot-per-process team, the monitor checking it:
    the controller's output, its CSV rows, and r1's x and y columns."""
    team.start('monitor', 'monitor', '--cycles', '1')
    team.start('run', 'run', '--csv', os.path.join(work, 'run.csv'))
    for a in agents:
        team.start('fleet_' + a, 'fleet', '--agents', a)
    team.start('clock', 'fleet', '--clock-only', '--publish-clock', *clock_args)
    assert wait_for(team, 'monitor') == 0, team.output('monitor')
    report = check_monitor(team, 1)
    # The monitor checked the steps after the replan against the new plan's
    # own problems (published on /ltl2cbf/plan), not only the formula.
    assert 'plans made while running: 1 received, each step checked with its own plan' in report, report
    assert 'unreadable' not in report and 'not received' not in report, report
    team.stop_all()
    text = team.output('run')
    print(text)
    head, rows = read_csv(os.path.join(work, 'run.csv'))
    col = {name: k for k, name in enumerate(head)}
    return text, rows, col['r1.x'], col['r1.y']


def main():
    tool, specs, work, domain, scenario = sys.argv[1:6]
    os.makedirs(work, exist_ok=True)
    spec_name = {'paper': 'paper', 'five_robots': 'five_robots', 'patrol8': 'patrol8', 'faults': 'paper',
                 'robot_killed': 'five_robots', 'monitor_sees_violation': 'five_robots', 'controller_restarted': 'paper', 'team20': 'team20',
                 'replan_event': 'two_doors', 'stall_replan': 'pinned'}[scenario]
    # team20 (tests/bench/) starts in the goal regions of its plan's last problem: a fresh start must still
    # begin at the first problem.
    here = os.path.dirname(os.path.abspath(__file__))
    spec = {'team20': os.path.join(here, '..', 'bench', 'team20.ltl'),
            'replan_event': os.path.join(here, '..', 'replan', 'two_doors.ltl'),
            'stall_replan': os.path.join(here, '..', 'replan', 'pinned.ltl')}.get(
                scenario, os.path.join(specs, spec_name + '.ltl'))
    agents = agents_of(tool, spec, work)
    team = Team(tool, spec, work, domain)
    try:
        if scenario in ('paper', 'five_robots', 'patrol8', 'team20'):
            launch(team, agents, 1)
            assert wait_for(team, 'monitor') == 0, team.output('monitor')
            check_monitor(team, 1)
            team.stop_all()
            print(team.output('run'))
            matches_simulate(tool, spec, work, team, agents, 1)
        elif scenario == 'faults':
            # 10 % of poses dropped, 100 ms of delay, on every robot.
            launch(team, agents, 1, run_args=('--stale-after', '0.3', '--sim-wait', '0.01'),
                   fleet_args=('--drop', '0.1', '--delay', '0.1', '--seed', '7'))
            assert wait_for(team, 'monitor') == 0, team.output('monitor')
            check_monitor(team, 1)
            team.stop_all()
            print(team.output('run'))
            fleet = team.output('fleet_' + agents[0])
            dropped = int(re.search(r'(\d+) dropped', fleet).group(1))
            assert dropped > 0, fleet
        elif scenario == 'robot_killed':
            # f3's process is killed (SIGKILL) mid-run; the others go on for
            # a while, keeping clear of where it stopped.
            launch(team, agents, 1000, run_args=('--stale-after', '0.2'))
            time.sleep(1.0)
            assert team.procs['fleet_f3'].poll() is None, 'f3 ended by itself'
            team.signal('fleet_f3', signal.SIGKILL)
            time.sleep(4.0)
            assert team.procs['monitor'].poll() is None, team.output('monitor')
            team.signal('monitor', signal.SIGINT)
            team.procs['monitor'].wait(timeout=30)
            # The others keep every literal and body gap (near1/near2, their
            # range to the leader, included) while they go around the dead
            # robot, and the state names f3.
            text = check_monitor(team, 0)
            assert re.search(r'stale robots:.* f3', text), 'the state does not name f3'
        elif scenario == 'monitor_sees_violation':
            # The controller keeps the followers within 5 m of the leader, the
            # monitor checks the file's 1.2 m; f3 goes silent at 3 s. The
            # monitor must report near2 failing at the step where it first
            # fails, although one robot's poses no longer come.
            team.start('monitor', 'monitor', '--duration', '12')
            team.start('run', 'run', '--csv', os.path.join(work, 'run.csv'), '--stale-after', '0.2',
                       '--param', 'range=5')
            for a in agents:
                team.start('fleet_' + a, 'fleet', '--agents', a, *(('--outage', 'f3:3') if a == 'f3' else ()))
            team.start('clock', 'fleet', '--clock-only', '--publish-clock')
            assert wait_for(team, 'monitor') == 1, team.output('monitor')
            text = team.output('monitor')
            print(text)
            m = re.search(r't = ([0-9.]+) s: near2 was required during problem R\d+ but failed', text)
            assert m, 'the monitor did not report near2'
            team.stop_all()  # (the controller writes its CSV as it stops)
            head, rows = read_csv(os.path.join(work, 'run.csv'))
            col = {name: k for k, name in enumerate(head)}
            # (h is range² − d² at the controlled points: 5² there, 1.2² here)
            first = next(r[0] for r in rows if r[col['h_near2']] - 5**2 + 1.2**2 < 0)
            print('near2 fails first at %.3f s in the controller\'s CSV, at %s s in the monitor' % (first, m.group(1)))
            assert first > 3.5, 'near2 failed before f3 was stale: the scenario does not test what it says'
            assert abs(first - float(m.group(1))) <= 0.07, 'the monitor saw near2 fail late (or early)'
        elif scenario == 'replan_event':
            # tests/replan/two_doors.ltl on a GRITSbot: the clock keeper
            # announces DoorLow closed at 3 s on /ltl2cbf/events; the
            # controller replans from where the robot is, and it goes
            # through DoorHigh. The monitor checks the whole trace.
            events = os.path.join(os.path.dirname(spec), 'two_doors.events')
            text, rows, x, y = one_cycle_watched(team, agents, work, ('--events', events))
            assert re.search(r'replanned at 3\.0\d* s \(block DoorLow\)', text), 'no replan for the event'
            crossings = [r[y] for a, r in zip(rows, rows[1:]) if r[0] > 3.1 and (a[x] < 0) != (r[x] < 0)]
            assert crossings and all(0.4 <= v <= 0.8 for v in crossings), crossings
            assert not any(r[0] > 3.1 and -0.1 <= r[x] <= 0.1 and -0.5 <= r[y] <= -0.1 for r in rows), 'in DoorLow'
        elif scenario == 'stall_replan':
            # tests/replan/pinned.ltl on GRITSbots: r2, kept to the doorway,
            # pins r1 on its way to A. The controller sees the stall, sets
            # r1.A aside and replans; r1 goes to B. The monitor checks the
            # whole trace across the swap.
            text, rows, x, y = one_cycle_watched(team, agents, work, ())
            assert re.search(r'replanned at [0-9.]+ s \(stall in R1 \(r1\.A set aside\)\)', text), 'no stall replan'
            assert not any((r[x] - 1.2) ** 2 + r[y] ** 2 < 0.15 ** 2 for r in rows), 'r1 in A'
            assert (rows[-1][x] + 1.4) ** 2 + (rows[-1][y] + 0.8) ** 2 < 0.2 ** 2, 'r1 did not reach B'
        elif scenario == 'controller_restarted':
            # The controller stops 149 s (simulated) in, just after the switch
            # to R2 (at 148.8 s), and a new one starts: it must resume at R2.
            team.start('monitor', 'monitor', '--cycles', '1')
            first = team.start('run', 'run', '--duration', '149')
            for a in agents:
                team.start('fleet_' + a, 'fleet', '--agents', a)
            team.start('clock', 'fleet', '--clock-only', '--publish-clock')
            assert first.wait(timeout=BOUND) == 0, team.output('run')
            print(team.output('run'))
            team.start('run2', 'run')
            # The second is killed (SIGKILL) soon after, wherever it is, and a
            # third takes over from what it observes.
            time.sleep(0.5)
            team.signal('run2', signal.SIGKILL)
            team.start('run3', 'run')
            assert wait_for(team, 'monitor') == 0, team.output('monitor')
            text = check_monitor(team, 1)
            assert re.search(r'[23] controller starts \(resumed at R1, R2', text), 'the restart did not resume at R2'
        else:
            raise SystemExit('unknown scenario ' + scenario)
    finally:
        team.stop_all()
    print('ok:', scenario)


if __name__ == '__main__':
    main()
