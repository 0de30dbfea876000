#!/usr/bin/env python3
"""Rostest (edges.test): bad input at the component's edges is refused with a clear message and
stops nothing that should go on. While one goal runs: set_param values out of range, NaN, of the
wrong kind or unknown, and goals with a NaN or negative time-out or a NaN threshold are refused
by name (a negative threshold is a valid differential entropy: accepted); audio claiming the wrong
rate, then the wrong channel count, for 1 s each is refused with one ERROR each and accepted again
with one INFO each, the goal pausing meanwhile; a second component in the same namespace (its own
manager) refuses to start naming the first; a component given a parameter of the wrong type
refuses to start naming it; a second publisher of /cmd_vel while the goal runs is reported
(ERROR, diagnostics) and the report clears when it stops. The first goal stays active throughout and the filter goes on."""
import signal
import subprocess
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import ComponentState, LocalizeAction, LocalizeGoal
from binloc_msgs.srv import SetParam
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rosgraph_msgs.msg import Log

from recorder import Recorder

NODELET = '/usr/lib/nodelet/nodelet'


def stop(process):
    """Ends a ROS process we started as Ctrl-C would (rostopic pub ignores SIGTERM for long)."""
    process.send_signal(signal.SIGINT)
    try:
        process.wait(10)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait(10)


class EdgesTest(unittest.TestCase):
    def setUp(self):
        self.recorder = Recorder()
        self.lock, self.keep, self.wait_for = self.recorder.lock, self.recorder.keep, self.recorder.wait_for
        self.logs, self.states = [], []
        self.rosout = rospy.Subscriber('/rosout', Log, self.keep(self.logs))
        rospy.Subscriber('/binloc/state', ComponentState, self.keep(self.states))
        self.diagnostics = []
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.keep(self.diagnostics))
        rospy.wait_for_service('/binloc/set_param', 30)
        self.set_param = rospy.ServiceProxy('/binloc/set_param', SetParam)

    def writers(self):
        with self.lock:
            return [s for d in self.diagnostics for s in d.status if s.name.endswith('binloc: command writers')]

    def messages(self, level, words):
        with self.lock:
            return [m.msg for m in self.logs if m.level == level and all(w in m.msg for w in words)]

    def refused_goal(self, **goal):
        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(10)))
        client.send_goal(LocalizeGoal(strategy='rotation', **goal))
        self.assertTrue(client.wait_for_result(rospy.Duration(5)))
        return client

    def load(self, *args):
        """A nodelet loader process, as a launch file runs it (Debian's nodelet has no Python module)."""
        return subprocess.Popen([NODELET] + list(args))

    def test_bad_input_is_refused_and_stops_nothing(self):
        running = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(running.wait_for_server(rospy.Duration(30)))
        running.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=-1000.0))
        self.wait_for(lambda: self.states and self.states[-1].activities, 10, 'the goal to run')

        # set_param: out of range, NaN, a non-boolean for a flag, an unknown name.
        for name, value, words in [('outage_grace', -1.0, 'outage_grace must be in [0, 60] s (got -1)'),
                                   ('tf_tolerance', float('nan'), 'tf_tolerance must be in [0, 5] s (got nan)'),
                                   ('phase_lock', 0.5, 'phase_lock'),
                                   ('gain', 1.0, "unknown attribute 'gain'")]:
            r = self.set_param(name, value)
            self.assertFalse(r.ok, name)
            self.assertIn('e_bad_param', r.message)
            self.assertIn(words, r.message)
        # Goals: NaN and negative time-outs, a NaN threshold.
        for goal, words in [(dict(entropy_threshold=1.0, timeout=float('nan')), 'timeout must be >= 0 s'),
                            (dict(entropy_threshold=1.0, timeout=-3.0), 'timeout must be >= 0 s, 0 for none (got -3'),
                            (dict(entropy_threshold=float('nan')), 'entropy_threshold must be a finite number')]:
            c = self.refused_goal(**goal)
            self.assertEqual(c.get_state(), GoalStatus.REJECTED, goal)
            self.assertEqual(c.get_result().exception, 'e_bad_param')
            self.assertIn(words, c.get_result().detail)
        self.assertEqual(running.get_state(), GoalStatus.ACTIVE, 'a refused goal ended the running one')

        # Audio of the wrong format for 1 s each: one ERROR each, one INFO when right again.
        self.wait_for(lambda: len(self.messages(Log.INFO, ['audio accepted again'])) >= 2, 30,
                      'the audio to be accepted again twice')
        rate = self.messages(Log.ERROR, ['audio at 48000.0 Hz', 'set its sample_rate'])
        channels = self.messages(Log.ERROR, ['audio has 1 channels', 'needs 2 channels'])
        self.assertEqual(len(rate), 1, rate)
        self.assertEqual(len(channels), 1, channels)
        accepted = self.messages(Log.INFO, ['audio accepted again'])
        self.assertEqual(len(accepted), 2, accepted)
        for a in accepted:  # 1 s of 10 ms chunks each time (fewer if the subscriber's queue dropped some)
            self.assertIn('(2 channels at 44100.0 Hz) after ', a)
            self.assertIn(int(a.split(' after ')[1].split()[0]), range(90, 101), a)
        self.assertEqual(running.get_state(), GoalStatus.ACTIVE, running.get_result())
        with self.lock:
            self.assertGreaterEqual(self.states[-1].activity_pauses, 2, 'the goal paused on each')
            steps = self.states[-1].filter_steps
        self.wait_for(lambda: self.states[-1].filter_steps >= steps + 20, 5, 'the filter to go on')

        # A second writer of /cmd_vel while the goal runs: reported (ERROR, diagnostics), cleared when it stops.
        intruder = subprocess.Popen(['rostopic', 'pub', '-r', '5', '/cmd_vel', 'geometry_msgs/Twist', '{}',
                                     '__name:=intruder'])
        try:
            self.wait_for(lambda: self.writers() and self.writers()[-1].level == DiagnosticStatus.ERROR, 15,
                          'the second /cmd_vel writer reported')
        finally:
            stop(intruder)
        report = [w.message for w in self.writers() if w.level == DiagnosticStatus.ERROR][0]
        self.assertIn('/intruder also publish(es) /cmd_vel while goal', report)
        self.assertIn('configuration error', report)
        self.assertEqual(len(self.messages(Log.ERROR, ['/intruder also publish(es) /cmd_vel'])), 1)
        self.assertEqual(running.get_state(), GoalStatus.ACTIVE, 'reported, not stopped')
        self.wait_for(lambda: self.writers()[-1].level == DiagnosticStatus.OK, 15, 'the report to clear')

        # A second component in the same namespace, in a manager of its own. Its refusal comes
        # within milliseconds of the load: wait until the new manager's /rosout publisher has
        # reached this test, or /rosout (not latched) drops the FATAL line before we listen.
        reached = self.rosout.get_num_connections()
        manager = self.load('manager', '__name:=manager2', '__ns:=/binloc')
        self.wait_for(lambda: self.rosout.get_num_connections() > reached, 30, 'the second manager on /rosout')
        second = self.load('load', 'binloc_core/BinlocNodelet', '/binloc/manager2', '__name:=binloc2',
                           '__ns:=/binloc')
        # A component given a parameter of the wrong type.
        typed = self.load('load', 'binloc_core/BinlocNodelet', '/binloc/manager', '__name:=binloc', '__ns:=/typed',
                          '_no_audio_timeout:=fast')
        try:
            self.wait_for(lambda: len(self.messages(Log.FATAL, ['not started'])) >= 2, 30, 'two FATAL refusals')
        finally:
            for p in (second, typed, manager):
                stop(p)
        owner = self.messages(Log.FATAL, ['namespace /binloc already has /binloc/binloc'])
        self.assertEqual(len(owner), 1, self.messages(Log.FATAL, []))
        self.assertIn('node /binloc/manager publishes /binloc/state', owner[0])
        self.assertIn('another namespace', owner[0])
        typed_fatal = self.messages(Log.FATAL, ['~no_audio_timeout must be a number (got fast)'])
        self.assertEqual(len(typed_fatal), 1, self.messages(Log.FATAL, []))
        publishers = rospy.get_published_topics('/typed')
        self.assertEqual(publishers, [], 'the refused component advertised ' + str(publishers))
        with self.lock:
            steps = self.states[-1].filter_steps
        self.wait_for(lambda: self.states[-1].filter_steps >= steps + 20, 5, 'the first component to go on')
        self.assertEqual(running.get_state(), GoalStatus.ACTIVE, running.get_result())
        # A negative threshold is a differential entropy like any other: accepted (and it preempts).
        c = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(c.wait_for_server(rospy.Duration(5)))
        c.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=-6.0, timeout=0.0))
        rospy.sleep(1.0)
        self.assertEqual(c.get_state(), GoalStatus.ACTIVE, c.get_result())
        c.cancel_goal()


if __name__ == '__main__':
    rospy.init_node('test_edges')
    rostest.rosrun('binloc_core', 'test_edges', EdgesTest)
