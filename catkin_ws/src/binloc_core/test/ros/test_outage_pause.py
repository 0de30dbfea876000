#!/usr/bin/env python3
"""Rostest: a running Localize goal outlives short outages of its inputs (outage_pause.test: the
audio stopped for 1 s, then tf for 1 s, outage_grace 2.5 s). It pauses on each - the feedback and
the state name the outage (e_no_audio, then e_no_tf), the commands are zero meanwhile - and
resumes: the goal stays active, its feedback says running again, the filter steps again and the
controller commands motion again."""
import threading
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import ComponentState, LocalizeAction, LocalizeGoal, NeckCommand


class OutagePauseTest(unittest.TestCase):
    def test_the_goal_pauses_on_short_outages_and_resumes(self):
        grace = rospy.get_param('~grace')
        lock = threading.Lock()
        feedback, states, commands = [], [], []

        def on_state(s):
            with lock:
                states.append(s)

        def on_command(c):
            with lock:
                commands.append((rospy.get_time(), c))

        rospy.Subscriber('/binloc/state', ComponentState, on_state)
        rospy.Subscriber('/binloc/neck/command', NeckCommand, on_command)
        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        client.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=-1000.0),
                         feedback_cb=lambda f: feedback.append((rospy.get_time(), f.paused_on, f.paused_for)))

        # Wait until both outages have paused the goal and it has run on for a while after the second.
        deadline = rospy.get_time() + rospy.get_param('~within')
        seen = []
        while rospy.get_time() < deadline:
            seen = [p for _, p, _ in feedback]
            if 'e_no_tf' in seen and seen[-30:] == [''] * 30:  # 1.5 s of running after the tf pause
                break
            self.assertEqual(client.get_state(), GoalStatus.ACTIVE, client.get_result())
            rospy.sleep(0.1)
        self.assertEqual(client.get_state(), GoalStatus.ACTIVE, client.get_result())
        pauses = [p for p in dict.fromkeys(seen) if p]
        self.assertEqual(pauses[0], 'e_no_audio', seen)
        self.assertIn('e_no_tf', pauses, seen)
        self.assertEqual(seen[-1], '', 'the goal runs again')
        longest = max(d for _, p, d in feedback if p)
        self.assertGreater(longest, 0.2)
        self.assertLess(longest, grace)

        with lock:
            paused_states = [s for s in states if s.activities and s.activities[0].paused_on]
            last = states[-1]
            cmds = list(commands)
        self.assertTrue(paused_states, 'the state shows the pause')
        self.assertIn(paused_states[0].activities[0].paused_on, ('e_no_audio', 'e_audio_gap'))
        self.assertGreaterEqual(last.activity_pauses, 2)
        self.assertEqual(last.activities[0].paused_on, '')
        # Commands during the pauses are zero (those published a control period after one began);
        # after the last, the controller commands motion again.
        spans = []
        start = None
        for t, p, _ in feedback:
            if p and start is None:
                start = t
            elif not p and start is not None:
                spans.append((start, t))
                start = None
        inside = [c for t, c in cmds if any(a + 0.25 < t < b - 0.25 for a, b in spans)]
        self.assertTrue(inside, 'commands kept coming during the pauses')
        for c in inside:
            self.assertTrue(all(v == 0.0 for v in c.velocity), c)
        after = [c for t, c in cmds if t > spans[-1][1] + 0.5]
        self.assertTrue(any(any(v != 0.0 for v in c.velocity) for c in after), 'motion resumed')
        client.cancel_goal()


if __name__ == '__main__':
    rospy.init_node('test_outage_pause')
    rostest.rosrun('binloc_core', 'test_outage_pause', OutagePauseTest)
