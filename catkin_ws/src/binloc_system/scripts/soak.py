#!/usr/bin/env python3
"""make soak: launch/sim.launch headless with info_gradient for --duration seconds, the source
re-placed every slot (a filter reset and a new Localize goal), one fault injected per slot in
turn, bags recorded in segments; then the report (out/soak/report.md, report.json) and a non-zero
exit status when a goal is missed. Run inside scripts/in_netns.sh (scripts/soak.sh does)."""
import argparse
import json
import math
import os
import random
import signal
import subprocess
import sys
import time

import rosgraph
import rospy
from geometry_msgs.msg import PointStamped

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from localize import NeckState, enable_neck  # noqa: E402
from soak_faults import all_faults  # noqa: E402
from soak_monitor import MemorySampler, Monitor  # noqa: E402
from soak_operator import Operator  # noqa: E402

from binloc_system import soak_analysis, soak_report  # noqa: E402
from binloc_system.score import score  # noqa: E402

MANAGERS = ['/binloc/manager', '/sim/manager']
# Each nodelet, and how the end of the run tells it is still loaded and working: a service it
# advertises through its manager, or the flow it produces (Monitor attribute of its last arrival).
NODELETS = {'/binloc/audio': ('/binloc/manager', None, 'audio_t'),
            '/binloc/neck': ('/binloc/manager', '/binloc/neck/recover', 'joint_last'),
            '/binloc/binloc': ('/binloc/manager', '/binloc/reset', 'state_t'),
            '/sim/fake_audio': ('/sim/manager', '/sim/fake_audio/unplug', 'audio_t'),
            '/sim/can_bus': ('/sim/manager', '/sim/can_bus/inject', 'joint_last'),
            '/sim/drive': ('/sim/manager', '/sim/drive/stop_heartbeat', 'joint_last'),
            '/sim/world': ('/sim/manager', '/sim/world/pause_tf', 'head_t')}
BAG_TOPICS = ['/binloc/audio', '/tf', '/tf_static', '/binloc/joint_states', '/binloc/posterior', '/binloc/state',
              '/diagnostics', '/sim/source', '/sim/source_in_head', '/sim/head_truth', '/sim/neck_truth']


class Events:
    """Timestamped lines: printed (progress: time into the run, of its duration) and kept for the report."""

    def __init__(self, t0, duration):
        self.t0, self.duration, self.items = t0, duration, []

    def log(self, text):
        t = time.time() - self.t0
        self.items.append((round(t, 2), text))
        print('soak %6.0f/%.0f s (%3.0f %%)  %s' % (t, self.duration, 100.0 * t / self.duration, text), flush=True)


class Soak:
    def __init__(self, args):
        self.args = args
        self.out = os.path.abspath(args.out)
        self.bag_dir = os.path.join(self.out, 'bags')
        os.makedirs(self.bag_dir, exist_ok=True)
        for f in os.listdir(self.bag_dir):
            os.remove(os.path.join(self.bag_dir, f))
        self.events = Events(time.time(), args.duration)
        self.rng = random.Random(args.seed)
        self.slot = args.slot or min(300.0, max(60.0, args.duration / 12.0))
        self.localize_s = min(40.0, 0.5 * self.slot)
        self.faults = all_faults(drop_s=min(60.0, 0.25 * self.slot))
        self.outcomes, self.localisations, self.loads = [], [], []
        self.crashes = []

    # ---- processes
    def launch(self):
        self.launch_log = open(os.path.join(self.out, 'launch.log'), 'w')
        self.roslaunch = subprocess.Popen(
            ['roslaunch', 'binloc_system', 'sim.launch', 'headless:=true', 'localize:=false',
             'strategy:=info_gradient', 'seed:=%d' % self.args.seed],
            stdout=self.launch_log, stderr=subprocess.STDOUT, start_new_session=True)
        deadline = time.time() + 60.0
        while not rosgraph.is_master_online():
            if time.time() > deadline or self.roslaunch.poll() is not None:
                raise RuntimeError('no ROS master from roslaunch within 60 s; see %s/launch.log' % self.out)
            time.sleep(0.2)
        rospy.init_node('soak', disable_signals=True)

    def record(self):
        segment = max(60, int(self.slot))
        self.rosbag = subprocess.Popen(
            ['rosbag', 'record', '--lz4', '--split', '--duration=%d' % segment, '-o',
             os.path.join(self.bag_dir, 'soak')] + BAG_TOPICS,
            stdout=open(os.path.join(self.out, 'rosbag.log'), 'w'), stderr=subprocess.STDOUT, start_new_session=True)

    def stop_processes(self):
        for p in (getattr(self, 'rosbag', None), getattr(self, 'roslaunch', None)):
            if p is not None and p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
                try:
                    p.wait(30.0)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()

    # ---- the schedule
    def bring_up(self):
        self.monitor = Monitor()
        self.operator = Operator(self.monitor, self.events)
        self.place_pub = rospy.Publisher('/sim/place_source', PointStamped, queue_size=1, latch=True)
        neck_state = NeckState()
        if not enable_neck('/binloc/neck', neck_state, within=90.0):
            raise RuntimeError('the neck drive was not enabled within 90 s: %s'
                               % (neck_state.status.message if neck_state.status else 'no diagnostics'))
        self.operator.wait_ready()
        self.memory = MemorySampler(MANAGERS, period=self.args.rss_period)
        self.memory.start()
        self.events.log('bring-up done: neck enabled, component ready; slots of %.0f s, %d faults in turn'
                        % (self.slot, len(self.faults)))

    def wait(self, seconds, until=None):
        """Sleeps in small steps, keeping the operator and the checks going; stops early when
        until() holds. Returns until()'s last value (True without one)."""
        end = rospy.get_time() + seconds
        while rospy.get_time() < end:
            self.tick()
            if until is not None and until():
                return True
            time.sleep(0.1)
        return until is None or until()

    def tick(self):
        self.operator.step()
        if self.roslaunch.poll() is not None and not self.crashes:
            self.crashes.append('roslaunch exited (status %s): a required node died' % self.roslaunch.returncode)
            self.events.log('CRASH: ' + self.crashes[-1])
        now = time.time()
        if now - getattr(self, 'last_progress', 0.0) >= 60.0:
            self.last_progress = now
            self.progress()

    def progress(self):
        load = os.getloadavg()[0]
        self.loads.append(load)
        rss = ', '.join('%s %.1f MB' % (n.split('/')[1], s[-1][1] / 1024.0)
                        for n, s in self.memory.samples.items() if s)
        s = self.monitor.state_last
        xruns = sum(added for _, (_, added) in self.monitor.audio_breaks.copy() if added > 0)
        self.events.log('progress: %d localisations, %d faults, deadline misses %s, xruns %d, RSS %s, load %.2f'
                        % (len(self.localisations), len(self.outcomes), s[1]['misses'] if s else '?', xruns,
                           rss or '?', load))

    def place_source(self, k):
        head = self.monitor.head_last or (0.0, 0.0, 0.0)
        bearing = self.rng.uniform(-math.pi, math.pi)
        r = self.rng.uniform(1.3, 2.2)
        x, y = head[0] + r * math.cos(head[2] + bearing), head[1] + r * math.sin(head[2] + bearing)
        self.place_pub.publish(self.point(x, y))
        self.events.log('placement %d: source at (%.2f, %.2f) m in map, %.0f deg and %.2f m from the head'
                        % (k, x, y, math.degrees(bearing), r))
        self.operator.new_goal(reset_filter=True)
        return rospy.get_time()

    @staticmethod
    def point(x, y):
        p = PointStamped()
        p.header.frame_id, p.header.stamp = 'map', rospy.Time.now()
        p.point.x, p.point.y = x, y
        return p

    def score(self, k, placed_at):
        post = self.monitor.posterior_last
        ended = [r for r in self.operator.results if r[0] >= placed_at]
        loc = {'placement': k, 'completed': False, 'ended': ended[0][1] if ended else None}
        track = post[1].tracks[0] if post is not None and post[1].tracks else None  # one source, one track
        if track is not None and track.initialised and post[0] > placed_at:
            truth, skew = self.monitor.truth_at(post[1].header.stamp.to_sec())
            if truth is not None and skew < 0.1:
                loc.update(score(track.mean, truth))
                loc.update({'entropy': track.entropy, 'front_back_resolved': track.front_back_resolved,
                            'completed': not ended})
        self.localisations.append(loc)
        if 'azimuth_error_deg' in loc:
            self.events.log('placement %d localised%s: azimuth error %.1f deg, range error %.0f%%, front/back %s, '
                            'entropy %.2f nats' % (k, '' if loc['completed'] else ' (NOT completed: %s)' % loc['ended'],
                                                   loc['azimuth_error_deg'], 100 * loc['range_error_rel'],
                                                   'correct' if loc['front_back_correct'] else 'WRONG', loc['entropy']))
        else:
            self.events.log('placement %d: no initialised posterior to score (%s)' % (k, loc['ended']))

    def run_fault(self, fault, budget):
        m = self.monitor
        t0 = rospy.get_time()
        first_event = len(self.events.items)
        ok, message = fault.inject()
        self.events.log('fault %s injected: %s (%s)' % (fault.name, fault.what, message))
        outcome = {'name': fault.name, 'what': fault.what, 'injected_t': t0, 'injected': ok, 'lasts_s': fault.lasts_s,
                   'detected_by': fault.detected_by, 'detected_s': None, 'recovered_s': None}
        if not ok:
            self.outcomes.append(outcome)
            return
        cleared = fault.clear is None
        end = t0 + budget
        nominal_since = None
        while rospy.get_time() < end:
            self.tick()
            now = rospy.get_time()
            if outcome['detected_s'] is None:
                t = fault.detected(m, t0)
                if t is not None:
                    outcome['detected_s'] = t - t0
                    self.events.log('fault %s detected after %.2f s (%s)' % (fault.name, t - t0, fault.detected_by))
            if not cleared and now >= t0 + fault.lasts_s:
                fault.clear()
                cleared = True
                self.events.log('fault %s cleared' % fault.name)
            if self.back_to_nominal(t0, outcome, cleared, now):
                nominal_since = nominal_since or now
                if now - nominal_since >= self.args.hold:
                    outcome['recovered_s'] = nominal_since - t0
                    self.events.log('fault %s recovered after %.2f s: neck operational, audio contiguous, Localize '
                                    'running (and so for %.0f s)' % (fault.name, nominal_since - t0, self.args.hold))
                    break
            else:
                nominal_since = None
            time.sleep(0.05)
        if not cleared:
            fault.clear()
        said = [text for _, text in self.events.items[first_event:]]
        actions = (('~recover', 'calling ~recover'), ('~enable', 'calling ~enable'), ('goal re-sent', 'goal sent again'))
        outcome['operator'] = [action for action, words in actions if any(words in text for text in said)]
        if outcome['recovered_s'] is None:
            self.events.log('fault %s NOT %s within %.0f s' % (
                fault.name, 'recovered' if outcome['detected_s'] is not None else 'detected', budget))
        self.outcomes.append(outcome)

    def back_to_nominal(self, t0, outcome, cleared, now):
        """Nominal on evidence newer than the fault's detection: neck diagnostics received since, a
        Localize goal running that was sent after any goal the fault ended."""
        if not cleared or now < t0 + outcome['lasts_s'] or outcome['detected_s'] is None:
            return False
        detected = t0 + outcome['detected_s']
        neck = self.monitor.neck.last()
        ended = [t for t, _ in self.operator.results if t >= t0]
        return (neck is not None and neck[0] > detected and (not ended or self.operator.goal_sent_at > ended[-1])
                and self.monitor.nominal(now))

    def schedule(self):
        start = rospy.get_time()
        self.first_goal_t = start
        k = 0
        while rospy.get_time() - start < self.args.duration - 1.0 and not self.crashes:
            slot_start = start + k * self.slot
            placed = self.place_source(k)
            self.wait(self.localize_s)
            self.score(k, placed)
            fault = self.faults[k % len(self.faults)]
            remaining = min(slot_start + self.slot, start + self.args.duration) - rospy.get_time()
            if remaining > 20.0:
                self.wait(2.0)
                self.run_fault(fault, budget=remaining - 5.0)
            self.wait(max(0.0, min(slot_start + self.slot, start + self.args.duration) - rospy.get_time()))
            k += 1

    # ---- the end
    def check_managers(self):
        """Every nodelet still in its manager (its service provided by the manager's node) and its
        output still flowing; the managers the same processes as at the start."""
        _, _, services = rosgraph.Master('/soak').getSystemState()
        providers = {name: nodes for name, nodes in services}
        now = rospy.get_time()
        for nodelet, (manager, service, flow) in NODELETS.items():
            if service is not None and manager not in providers.get(service, []):
                self.crashes.append('%s: %s is not provided by %s any more' % (nodelet, service, manager))
            last = getattr(self.monitor, flow)
            if last is None or now - last > 2.0:
                self.crashes.append('%s: its output (%s) stopped' % (nodelet, flow))
        self.crashes.extend(self.memory.crashes)
        if not self.memory.alive() and not self.memory.crashes:
            self.crashes.append('a nodelet manager process is gone')

    def check_bags(self):
        import rosbag
        files, active = [], []
        for name in sorted(os.listdir(self.bag_dir)):
            path = os.path.join(self.bag_dir, name)
            if name.endswith('.active'):
                active.append(name)
                continue
            if not name.endswith('.bag'):
                continue
            entry = {'file': name, 'bytes': os.path.getsize(path), 'readable': False, 'messages': 0}
            try:
                with rosbag.Bag(path) as bag:
                    indexed = bag.get_message_count()
                    read = sum(1 for _ in bag.read_messages(raw=True))
                    entry.update({'messages': read, 'indexed': indexed, 'readable': read == indexed and read > 0,
                                  'duration_s': bag.get_end_time() - bag.get_start_time() if read else 0.0})
            except Exception as e:  # any failure to open or read is a corrupt bag, reported by name
                entry['error'] = str(e)
            files.append(entry)
        return {'files': files, 'active_left': active}

    def report(self, crashed_early):
        m = self.monitor
        windows = [soak_analysis.fault_window(o['injected_t'], o['injected_t'] + o['recovered_s']
                                              if o['recovered_s'] is not None else None) for o in self.outcomes]
        misses = soak_analysis.counter_increments([(t, s['misses']) for t, s in m.state.copy()])
        before = sum(n for t, n in misses if t < self.first_goal_t)
        misses = [(t, n) for t, n in misses if t >= self.first_goal_t]
        inside, outside, outside_list = soak_analysis.split_by_windows(misses, windows)
        # A discontinuity the capture counted (xrun_count rose) is an xrun; an index jump it did not
        # count is chunks this (Python) subscriber missed: ROS transport to the soak, not capture.
        breaks = m.audio_breaks.copy()
        xruns = [(t, added) for t, (_, added) in breaks if added > 0]
        missed = [(t, 1) for t, (_, added) in breaks if added <= 0]
        x_in, x_out, _ = soak_analysis.split_by_windows(xruns, windows)
        goal_ends = [{'t': round(t - self.first_goal_t, 1), 'why': why, 'in_fault': soak_analysis.inside(t, windows)}
                     for t, why in self.operator.results]
        neck = m.neck.last()[1][2] if m.neck.last() else {}
        capture = m.capture.last()[1][2] if m.capture.last() else {}
        t_first = self.first_goal_t
        report = {
            'duration_s': self.args.duration, 'slot_s': self.slot, 'seed': self.args.seed,
            'started_utc': time.strftime('%Y-%m-%d %H:%M:%S', time.gmtime(self.events.t0)),
            'ended_early': crashed_early,
            'localisations': self.localisations,
            'localisation_summary': soak_analysis.summarise_localisations(self.localisations),
            'faults': [dict(o, injected_t=round(o['injected_t'] - t_first, 1)) for o in self.outcomes],
            'deadline_misses': {'outside_faults': outside, 'inside_faults': inside, 'during_start_up': before,
                                'outside_at_s': [(round(t - t_first, 1), n) for t, n in outside_list]},
            'goal_ends': goal_ends,
            'audio': {'chunks': m.audio_chunks, 'xruns': x_in + x_out, 'inside_faults': x_in, 'outside_faults': x_out,
                      'missed_by_the_soak': len(missed),
                      'capture': {k: capture.get(k) for k in ('overruns', 'suspends', 'reopens', 'chunks published')}},
            'can': {k: neck.get(k) for k in ('bus error frames', 'bus-off count', 'bus restarts', 'bus tx failed',
                                              'frames tx', 'frames rx', 'SYNC sent', 'TPDOs missed', 'SDO retries',
                                              'SDO timeouts', 'SDO aborts', 'bring-up attempts', 'EMCY count')},
            'memory': {n: soak_analysis.rss_trend(s, self.args.warmup) for n, s in self.memory.samples.items()},
            'memory_warmup_s': self.args.warmup,
            'crashes': self.crashes,
            'bags': self.check_bags(),
            'load_average': {'mean': sum(self.loads) / len(self.loads) if self.loads else os.getloadavg()[0],
                             'max': max(self.loads) if self.loads else os.getloadavg()[0]},
            'events': self.events.items,
        }
        report['goals'] = [{'goal': g, 'met': met, 'detail': d} for g, met, d in soak_analysis.goals(report)]
        with open(os.path.join(self.out, 'report.json'), 'w') as f:
            json.dump(report, f, indent=1, default=str)
        with open(os.path.join(self.out, 'report.md'), 'w') as f:
            f.write(soak_report.markdown(report))
        with open(os.path.join(self.out, 'rss.csv'), 'w') as f:
            f.write('manager,t_s,vmrss_kb\n')
            for n, s in self.memory.samples.items():
                f.writelines('%s,%.1f,%d\n' % (n, t - t_first, kb) for t, kb in s)
        return report


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument('--duration', type=float, default=3600.0, help='s of schedule after the bring-up')
    p.add_argument('--slot', type=float, default=0.0, help='s per placement (default: duration/12 in [60, 300])')
    p.add_argument('--out', default='out/soak')
    p.add_argument('--seed', type=int, default=1)
    p.add_argument('--hold', type=float, default=2.0, help='s a recovered state must last to count')
    p.add_argument('--rss-period', type=float, default=5.0)
    p.add_argument('--warmup', type=float, default=None, help='s of RSS ignored (default: 10%% of the run, >= 60)')
    args = p.parse_args()
    if args.warmup is None:
        args.warmup = max(60.0, 0.1 * args.duration)
    soak = Soak(args)
    crashed_early = None
    try:
        soak.launch()
        soak.record()
        soak.bring_up()
        soak.schedule()
        soak.operator.stop()
        soak.check_managers()
    except Exception as e:  # the report is still written, naming what stopped the run
        crashed_early = '%s: %s' % (type(e).__name__, e)
        soak.crashes.append('the soak stopped early: ' + crashed_early)
        soak.events.log('ERROR: ' + crashed_early)
    finally:
        soak.stop_processes()
    if not hasattr(soak, 'monitor') or not hasattr(soak, 'memory'):
        print('soak: no report: the system never came up (%s); see %s/launch.log' % (crashed_early, soak.out))
        return 1
    report = soak.report(crashed_early)
    print(soak_report.summary(report))
    print('soak: report in %s/report.md' % soak.out)
    return 0 if all(g['met'] for g in report['goals']) else 1


if __name__ == '__main__':
    sys.exit(main())
