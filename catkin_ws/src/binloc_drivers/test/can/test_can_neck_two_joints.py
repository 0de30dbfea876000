#!/usr/bin/env python3
"""rostest: two joints (pan at node 1, tilt at node 2) on one bus, one driver and one simulated
drive nodelet: ~enable enables both, one NeckCommand moves each joint to its own target (within
its own limits), joint_states and tf carry both, and each joint has its own diagnostics."""
import os
import sys
import unittest

import rospy
import rostest
import tf2_ros
from binloc_msgs.msg import NeckCommand
from diagnostic_msgs.msg import DiagnosticArray

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from can_rostest_utils import NeckRig  # noqa: E402

TOLERANCE = 0.02  # rad


class TwoJoints(unittest.TestCase):
    def test_each_joint_reaches_its_own_target(self):
        rospy.init_node('test_can_neck_two_joints')
        r = NeckRig()
        diagnostics = {}
        rospy.Subscriber('/diagnostics', DiagnosticArray,
                         lambda m: diagnostics.update({s.name: s for s in m.status}))
        self.assertTrue(r.wait_for(lambda: len([n for n in diagnostics if n.endswith('CAN neck drive')]) == 2, 10.0),
                        list(diagnostics))
        self.assertTrue(any(n.endswith('pan: CAN neck drive') for n in diagnostics), list(diagnostics))
        self.assertTrue(any(n.endswith('tilt: CAN neck drive') for n in diagnostics), list(diagnostics))
        phases = lambda: [kv.value for s in diagnostics.values() if s.name.endswith('CAN neck drive')
                          for kv in s.values if kv.key == 'phase']
        self.assertTrue(r.wait_for(lambda: phases() == ['running', 'running'], 10.0), phases())
        res = r.call('/neck/enable')
        self.assertTrue(res.success, res.message)
        self.assertIn('pan: drive operation enabled', res.message)
        self.assertIn('tilt: drive operation enabled', res.message)

        # The tilt's goal lies beyond its own limit: it stops at 0.5 rad, the pan does not.
        command = lambda: NeckCommand(name=['tilt', 'pan'], mode=[NeckCommand.POSITION] * 2, velocity=[0.0, 0.0],
                                      position=[0.9, -0.8])
        angles = lambda: dict(zip(r.joint.name, r.joint.position)) if r.joint else {}
        truth = lambda: dict(zip(r.truth.name, r.truth.position)) if r.truth else {}
        reached = lambda: (abs(angles().get('pan', 9) + 0.8) < TOLERANCE and abs(angles().get('tilt', 9) - 0.5) < TOLERANCE)
        self.assertTrue(r.wait_for(reached, 6.0, command), angles())
        self.assertEqual(sorted(r.joint.name), ['pan', 'tilt'])
        self.assertAlmostEqual(truth()['pan'], -0.8, delta=TOLERANCE)
        self.assertAlmostEqual(truth()['tilt'], 0.5, delta=TOLERANCE)

        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        q = buffer.lookup_transform('neck_tilt_link', 'head', rospy.Time(0), rospy.Duration(3.0)).transform.rotation
        self.assertAlmostEqual(q.y, 0.247404, delta=0.01)  # sin(0.5 / 2): a rotation about y
        self.assertAlmostEqual(q.z, 0.0, delta=1e-9)


if __name__ == '__main__':
    rostest.rosrun('binloc_drivers', 'can_neck_two_joints', TwoJoints)
