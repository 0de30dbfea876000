#!/usr/bin/env python3
"""Rostest (respawn.test): the /binloc nodelet manager killed with SIGKILL while a goal turns the
neck. The simulated drive (standard: it stops on the master's missing heartbeat, not on SYNC)
stops within a second; the launch file respawns the manager and its nodelets; the component comes
back with its launch parameters (strategy circular), publishes its state from idle, and the next
goal succeeds."""
import os
import signal
import threading
import unittest
import xmlrpc.client

import actionlib
import rosgraph
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import ComponentState, LocalizeAction, LocalizeGoal
from sensor_msgs.msg import JointState


class RespawnTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth, self.states = [], []
        rospy.Subscriber('/sim/neck_truth', JointState, self.keep(self.truth, lambda m: (rospy.get_time(), m)))
        rospy.Subscriber('/binloc/state', ComponentState, self.keep(self.states, lambda m: (rospy.get_time(), m)))

    def keep(self, into, wrap):
        def callback(msg):
            with self.lock:
                into.append(wrap(msg))
        return callback

    def manager_pid(self):
        uri = rosgraph.Master('/test_respawn').lookupNode('/binloc/manager')
        return xmlrpc.client.ServerProxy(uri).getPid('/test_respawn')[2]

    def speed_after(self, t):
        with self.lock:
            return [abs(m.velocity[0]) for s, m in self.truth if s > t]

    def test_killed_manager_is_respawned_and_the_next_goal_succeeds(self):
        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60)))
        client.send_goal(LocalizeGoal(entropy_threshold=-1000.0))
        rospy.sleep(4.0)
        self.assertGreater(max(self.speed_after(rospy.get_time() - 1.0)), 0.05, 'the neck turns before the kill')
        pid = self.manager_pid()
        os.kill(pid, signal.SIGKILL)
        killed = rospy.get_time()

        # The drive stops by itself: its heartbeat consumer (and the command watchdog) with no master.
        rospy.sleep(1.5)
        late = self.speed_after(killed + 1.0)
        self.assertTrue(late, 'no drive truth after the kill')
        self.assertLess(max(late), 1e-3, 'the drive still turns 1 s after the master died')
        with self.lock:
            moving = [t for t, m in self.truth if t > killed and abs(m.velocity[0]) >= 1e-3]
        rospy.loginfo('respawn: the drive stopped %.3f s after the kill', (moving[-1] if moving else killed) - killed)

        # Respawned: a new manager process, the component idle with its launch parameters.
        deadline = rospy.get_time() + 60.0
        while rospy.get_time() < deadline:
            with self.lock:
                fresh = [m for t, m in self.states if t > killed + 1.0]
            if fresh:
                break
            rospy.sleep(0.2)
        self.assertTrue(fresh, 'no state from a respawned component')
        rospy.loginfo('respawn: state again %.1f s after the kill', rospy.get_time() - killed)
        self.assertNotEqual(self.manager_pid(), pid)
        self.assertEqual(fresh[0].activities, [], 'it comes back idle')
        self.assertEqual(fresh[0].strategy, 'circular', 'it comes back with its parameters')

        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        client.send_goal(LocalizeGoal(entropy_threshold=-3.0, timeout=40.0))
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_result())
        rospy.loginfo('respawn: the next goal succeeded %.1f s after the kill', rospy.get_time() - killed)


if __name__ == '__main__':
    rospy.init_node('test_respawn')
    rostest.rosrun('binloc_system', 'test_respawn', RespawnTest)
