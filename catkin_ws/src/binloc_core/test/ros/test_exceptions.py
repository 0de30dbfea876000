#!/usr/bin/env python3
"""Rostest: a running Localize goal ends with the named exception the test's scenario provokes
(~exception: e_no_audio when the world stops the audio, e_audio_gap when the source drops
chunks, e_neck_fault when ~provoke is neck_fault and this test publishes the neck drive's
diagnostics at ERROR, as the CAN neck nodelet does; e_no_tf when the world stops tf for a while),
with a detail line, and the motion command goes back to zero. With ~recover: once the cause is
gone the component runs filter steps again (state: head pose known) and a new goal runs without
the exception."""
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import ComponentState, LocalizeAction, LocalizeGoal
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist


class ExceptionTest(unittest.TestCase):
    def test_goal_ends_with_the_exception(self):
        expected = rospy.get_param('~exception')
        detail = rospy.get_param('~detail')
        twists, states = [], []
        rospy.Subscriber('/cmd_vel', Twist, twists.append)
        rospy.Subscriber('/binloc/state', ComponentState, states.append)
        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        diagnostics = rospy.Publisher('/diagnostics', DiagnosticArray, queue_size=1, latch=True)
        client.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=-1000.0))
        if rospy.get_param('~provoke', '') == 'neck_fault':
            rospy.sleep(1.0)
            self.assertEqual(client.get_state(), GoalStatus.ACTIVE)
            fault = DiagnosticStatus(level=DiagnosticStatus.ERROR, name='/binloc/neck: CAN neck drive',
                                     message='EMCY 0x8611 following error')
            diagnostics.publish(DiagnosticArray(status=[fault]))
        self.assertTrue(client.wait_for_result(rospy.Duration(rospy.get_param('~within'))), 'goal did not end')
        self.assertEqual(client.get_state(), GoalStatus.ABORTED)
        result = client.get_result()
        self.assertFalse(result.success)
        self.assertEqual(result.exception, expected)
        self.assertIn(detail, result.detail)
        rospy.sleep(0.3)
        self.assertEqual(twists[-1].angular.z, 0.0)
        self.assertEqual(states[-1].last_exception, expected)
        self.assertEqual(states[-1].activities, [])
        if rospy.get_param('~recover', False):
            self.recovers(client, states)

    def recovers(self, client, states):
        deadline = rospy.Time.now() + rospy.Duration(rospy.get_param('~within'))
        while rospy.Time.now() < deadline and not (states[-1].head_pose_known and len(states) > 1):
            rospy.sleep(0.1)
        self.assertTrue(states[-1].head_pose_known, 'the head pose did not come back')
        steps = states[-1].filter_steps
        client.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=-1000.0))
        rospy.sleep(1.5)
        self.assertEqual(client.get_state(), GoalStatus.ACTIVE, client.get_result())
        self.assertGreaterEqual(states[-1].filter_steps - steps, 20)  # 20 Hz: the filter runs again
        client.cancel_goal()


if __name__ == '__main__':
    rospy.init_node('test_exceptions')
    rostest.rosrun('binloc_core', 'test_exceptions', ExceptionTest)
