#!/usr/bin/env python3
"""Rostest: the services of the component. A second Localize goal preempts the first, cancel
and Stop interrupt the running goal and zero the motion command, bad attribute values and bad
goals are refused with an e_bad_param reason, good ones are accepted."""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import ComponentState, LocalizeAction, LocalizeGoal, NeckCommand
from binloc_msgs.srv import SetParam, SetStrategy, Stop
from geometry_msgs.msg import Twist

NEVER = -1000.0  # an entropy threshold no posterior reaches: the goal runs until interrupted


class GoalsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.twists = []
        cls.necks = []
        cls.states = []
        rospy.Subscriber('/cmd_vel', Twist, cls.twists.append)
        rospy.Subscriber('/binloc/neck/command', NeckCommand, cls.necks.append)
        rospy.Subscriber('/binloc/state', ComponentState, cls.states.append)
        for name in ('/binloc/set_param', '/binloc/set_strategy', '/binloc/stop'):
            rospy.wait_for_service(name, timeout=30)
        cls.set_param = rospy.ServiceProxy('/binloc/set_param', SetParam)
        cls.set_strategy = rospy.ServiceProxy('/binloc/set_strategy', SetStrategy)
        cls.stop = rospy.ServiceProxy('/binloc/stop', Stop)

    def client(self):
        c = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(c.wait_for_server(rospy.Duration(30)))
        return c

    def wait_state(self, client, state, seconds=5.0):
        deadline = rospy.Time.now() + rospy.Duration(seconds)
        while client.get_state() != state and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        return client.get_state()

    def wait_running(self, seconds=5.0):
        deadline = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < deadline:
            if self.states and self.states[-1].activities and self.states[-1].activities[0].codel == 'exec':
                return self.states[-1].activities[0].instance
            rospy.sleep(0.05)
        self.fail('Localize never reached its exec codel')

    def assert_motion_stopped(self):
        rospy.sleep(0.5)
        self.assertTrue(self.twists and self.necks)
        last = self.twists[-1]
        self.assertEqual((last.linear.x, last.linear.y, last.angular.z), (0.0, 0.0, 0.0))
        self.assertEqual(self.necks[-1].name, ['neck_joint'])
        self.assertEqual(list(self.necks[-1].velocity), [0.0])

    def test_1_second_goal_preempts_the_first_and_cancel_stops(self):
        first, second = self.client(), self.client()
        first.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=NEVER))
        running = self.wait_running()
        rospy.sleep(0.5)
        # `rotation` turns the head: the neck takes the yaw rate.
        self.assertTrue(any(v != 0.0 for n in self.necks[-5:] for v in n.velocity), 'rotation should move the neck')
        second.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=NEVER))
        self.assertEqual(self.wait_state(first, GoalStatus.PREEMPTED), GoalStatus.PREEMPTED)
        self.assertFalse(first.get_result().success)
        self.assertTrue(first.get_result().detail.startswith('interrupted by goal'), first.get_result().detail)
        self.assertEqual(self.wait_state(second, GoalStatus.ACTIVE), GoalStatus.ACTIVE)
        self.assertNotEqual(self.wait_running(), running)  # the new instance runs
        second.cancel_goal()
        self.assertEqual(self.wait_state(second, GoalStatus.PREEMPTED), GoalStatus.PREEMPTED)
        self.assertEqual(second.get_result().detail, 'cancelled')
        self.assert_motion_stopped()

    def test_2_stop_interrupts_the_running_goal(self):
        c = self.client()
        c.send_goal(LocalizeGoal(strategy='rotation', entropy_threshold=NEVER))
        self.wait_running()
        self.assertTrue(self.stop().ok)
        self.assertEqual(self.wait_state(c, GoalStatus.PREEMPTED), GoalStatus.PREEMPTED)
        self.assertEqual(c.get_result().detail, 'interrupted by Stop')
        self.assert_motion_stopped()

    def test_3_bad_parameters_are_refused(self):
        r = self.set_param('no_audio_timeout', -1.0)
        self.assertFalse(r.ok)
        self.assertIn('e_bad_param', r.message)
        self.assertIn('no_audio_timeout must be in (0, 10] s', r.message)
        r = self.set_param('gain', 1.0)
        self.assertFalse(r.ok)
        self.assertIn("unknown attribute 'gain'", r.message)
        r = self.set_strategy('spiral')
        self.assertFalse(r.ok)
        self.assertIn("strategy 'spiral' is unknown", r.message)
        c = self.client()
        c.send_goal(LocalizeGoal(strategy='info_gradient', entropy_threshold=float('nan')))
        self.assertEqual(self.wait_state(c, GoalStatus.REJECTED), GoalStatus.REJECTED)
        self.assertEqual(c.get_result().exception, 'e_bad_param')
        self.assertIn('entropy_threshold must be a finite number', c.get_result().detail)
        # Good values are accepted and reach the component.
        self.assertTrue(self.set_param('no_audio_timeout', 0.8).ok)
        self.assertTrue(self.set_strategy('circular').ok)
        rospy.sleep(0.3)
        self.assertEqual(self.states[-1].strategy, 'circular')


if __name__ == '__main__':
    rospy.init_node('test_goals')
    rostest.rosrun('binloc_core', 'test_goals', GoalsTest)
