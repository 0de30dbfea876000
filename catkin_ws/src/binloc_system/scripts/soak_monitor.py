"""What the soak (soak.py) watches while it runs: our code's own reports (the CAN neck's and the
audio capture's diagnostics, the component's state port, the log), the data flows (audio chunks,
joint states, posteriors), the ground truth, and the resident memory of the nodelet managers.
Everything is kept as time series [(t, value)] in ROS time for soak_analysis."""
import collections
import math
import os
import threading
import xmlrpc.client

import rosgraph
import rospy
from binloc_msgs.msg import BinauralAudio, ComponentState, Posterior
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PointStamped, PoseStamped
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import JointState

from binloc_system.soak_analysis import audio_clean


class Series:
    """A time series appended from callbacks, read by the schedule and the analysis."""

    def __init__(self):
        self.lock = threading.Lock()
        self.items = []

    def add(self, t, v):
        with self.lock:
            self.items.append((t, v))

    def copy(self):
        with self.lock:
            return list(self.items)

    def last(self):
        with self.lock:
            return self.items[-1] if self.items else None


class Monitor:
    """Subscribes at construction. Low-rate reports are kept whole; the 100 Hz flows are kept as a
    recent window plus their events (a soak of hours must not grow the soak's own memory)."""

    def __init__(self):
        self.neck = Series()       # (level, message, {key: value}) of "CAN neck drive"
        self.capture = Series()    # the same of "audio capture"
        self.state = Series()      # condensed ComponentState, on every change (see on_state)
        self.state_last = None     # (t, condensed state) of the latest one
        self.log = Series()        # (level, node, text) of /rosout_agg at WARN and above
        self.audio_recent = collections.deque(maxlen=500)  # (t, (first_sample_index, frames, xrun_count))
        self.audio_breaks = Series()  # (t, (samples lost, xruns added)) at each discontinuity
        self.audio_chunks = 0
        self.audio_t = self.state_t = self.head_t = None  # arrival of the latest of each
        self.joint_last = None     # t of the latest joint state
        self.posterior_last = None  # (t, Posterior)
        self.truth = collections.deque(maxlen=3000)  # (stamp, (x, y)) source in the true head frame
        self.head_last = None      # (x, y, yaw) true head in map
        self.lock = threading.Lock()
        subs = [('/diagnostics', DiagnosticArray, self.on_diagnostics),
                ('/binloc/state', ComponentState, self.on_state), ('/rosout_agg', Log, self.on_log),
                ('/binloc/audio', BinauralAudio, self.on_audio), ('/binloc/joint_states', JointState, self.on_joint),
                ('/binloc/posterior', Posterior, self.on_posterior),
                ('/sim/source_in_head', PointStamped, self.on_truth), ('/sim/head_truth', PoseStamped, self.on_head)]
        # 20 s of audio chunks: the soak's Python callbacks fall behind on a loaded machine
        self.subscribers = [rospy.Subscriber(topic, cls, cb, queue_size=2000) for topic, cls, cb in subs]

    @staticmethod
    def now():
        return rospy.get_time()

    def on_diagnostics(self, msg):
        for s in msg.status:
            values = {kv.key: kv.value for kv in s.values}
            if 'CAN neck drive' in s.name:
                self.neck.add(self.now(), (s.level, s.message, values))
            elif 'audio capture' in s.name:
                self.capture.add(self.now(), (s.level, s.message, values))

    def on_state(self, msg):
        condensed = {
            'misses': sum(t.deadline_misses for t in msg.tasks),
            'localizing': any(a.name == 'Localize' and a.codel == 'exec' for a in msg.activities),
            'exception': msg.last_exception, 'detail': msg.last_exception_detail,
            'head_pose_known': msg.head_pose_known, 'neck_fault': msg.neck_fault, 'audio_gaps': msg.audio_gaps,
        }
        t = self.state_t = self.now()
        with self.lock:
            changed = self.state_last is None or self.state_last[1] != condensed
            self.state_last = (t, condensed)
        if changed:
            self.state.add(t, condensed)

    def on_log(self, msg):
        if msg.level >= Log.WARN:
            self.log.add(self.now(), (msg.level, msg.name, msg.msg))

    def on_audio(self, msg):
        chunk = (msg.first_sample_index, len(msg.samples) // max(msg.channel_count, 1), msg.xrun_count)
        t = self.audio_t = self.now()
        with self.lock:
            prev = self.audio_recent[-1][1] if self.audio_recent else None
            self.audio_recent.append((t, chunk))
            self.audio_chunks += 1
        if prev is not None and (chunk[2] != prev[2] or chunk[0] != prev[0] + prev[1]):
            self.audio_breaks.add(t, (chunk[0] - prev[0] - prev[1], chunk[2] - prev[2]))

    def on_joint(self, msg):
        self.joint_last = self.now()

    def on_posterior(self, msg):
        self.posterior_last = (self.now(), msg)

    def on_truth(self, msg):
        with self.lock:
            self.truth.append((msg.header.stamp.to_sec(), (msg.point.x, msg.point.y)))

    def on_head(self, msg):
        self.head_t = self.now()
        q = msg.pose.orientation
        self.head_last = (msg.pose.position.x, msg.pose.position.y, 2.0 * math.atan2(q.z, q.w))

    def truth_at(self, stamp):
        """The source in the true head frame nearest to `stamp`, and how far in time it is."""
        with self.lock:
            if not self.truth:
                return None, float('inf')
            best = min(self.truth, key=lambda item: abs(item[0] - stamp))
        return best[1], abs(best[0] - stamp)

    # ---- the nominal state, as the schedule judges it
    def neck_value(self, key, default=None):
        last = self.neck.last()
        return default if last is None else last[1][2].get(key, default)

    def neck_nominal(self, at):
        """The drive enabled and healthy on its last diagnostics, joint states flowing."""
        d, j = self.neck.last(), self.joint_last
        return d is not None and d[1][0] == 0 and d[1][1].startswith('enabled') and j is not None and at - j < 0.3

    def audio_clean(self, at, hold_s=1.0):
        with self.lock:
            recent = list(self.audio_recent)
        return audio_clean(recent, at, hold_s)

    def localizing(self, at):
        s = self.state_last
        return s is not None and at - s[0] < 0.5 and s[1]['localizing'] and s[1]['head_pose_known']

    def nominal(self, at):
        return self.neck_nominal(at) and self.audio_clean(at) and self.localizing(at)


class MemorySampler(threading.Thread):
    """VmRSS of named ROS nodes (the nodelet managers) every `period` s, and whether each is the
    same process all along (a restarted or dead one is a crash)."""

    def __init__(self, nodes, period=5.0):
        super().__init__(daemon=True)
        self.nodes, self.period = nodes, period
        self.pids, self.samples, self.crashes = {}, {n: [] for n in nodes}, []
        self.stop = threading.Event()

    @staticmethod
    def pid_of(node):
        master = rosgraph.Master('/soak')
        uri = master.lookupNode(node)
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid('/soak')
        if code != 1:
            raise RuntimeError('%s did not give its pid' % node)
        return pid

    @staticmethod
    def rss_kb(pid):
        with open('/proc/%d/status' % pid) as f:
            for line in f:
                if line.startswith('VmRSS:'):
                    return int(line.split()[1])
        raise RuntimeError('no VmRSS for pid %d' % pid)

    def run(self):
        for n in self.nodes:
            self.pids[n] = self.pid_of(n)
        while not self.stop.wait(self.period):
            self.sample()

    def sample(self):
        t = rospy.get_time()
        for n, pid in self.pids.items():
            if pid is None:
                continue
            try:
                self.samples[n].append((t, self.rss_kb(pid)))
            except (OSError, RuntimeError):
                self.crashes.append('%s (pid %d) gone at t=%.0f s' % (n, pid, t))
                self.pids[n] = None

    def alive(self):
        return all(pid is not None and os.path.exists('/proc/%d' % pid) for pid in self.pids.values())
