#!/usr/bin/env python3
"""rostest: CanNeckNodelet + simulated bus + simulated drive in one nodelet manager.
Enable and move to a target (joint_states tracks it), the command watchdog stops the motor,
killing the drive's heartbeat is detected within its 6.5-period time-out, stops the motion and is reported,
and recover brings the drive back to operation enabled; a command naming an unknown joint, or
with arrays of unequal length, moves nothing and is refused with an error that says why."""
import os
import sys
import time
import unittest

import rospy
import rostest
from binloc_msgs.msg import NeckCommand
from rosgraph_msgs.msg import Log

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from can_rostest_utils import NeckRig  # noqa: E402

TOLERANCE = 0.02  # rad


class NeckMotion(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_can_neck_motion')
        cls.rig = NeckRig()

    def test_1_enable_then_move_to_target(self):
        r = self.rig
        self.assertTrue(r.wait_for(lambda: r.value('phase') == 'running', 10.0), 'no bring-up: %s' % r.diag)
        self.assertNotEqual(r.value('drive state'), 'operation enabled', 'must start disabled')
        res = r.call('/neck/enable')
        self.assertTrue(res.success, res.message)
        goal = 1.0
        self.assertTrue(r.wait_for(lambda: r.angle() is not None and abs(r.angle() - goal) < TOLERANCE, 5.0,
                                   r.position_command(goal)), 'joint at %s' % r.angle())
        r.wait_for(lambda: False, 0.3, r.position_command(goal))
        self.assertAlmostEqual(r.angle(), goal, delta=TOLERANCE)
        self.assertAlmostEqual(r.true_angle(), goal, delta=TOLERANCE)
        self.assertEqual(r.joint.name, ['neck_joint'])

    def test_2_watchdog_stops_the_motor(self):
        r = self.rig
        # Moving under commands (waited for, so that a stall of this test process on a loaded
        # machine cannot pass for the watchdog); the last command goes out just before the check.
        self.assertTrue(r.wait_for(lambda: r.true_rate() is not None and abs(r.true_rate() - 0.5) < 0.05, 3.0,
                                   r.velocity_command(0.5)), 'rate %s' % r.true_rate())
        stopped_at = time.time()
        self.assertTrue(r.wait_for(lambda: abs(r.true_rate()) < 0.01, 2.0), 'still turning at %s' % r.true_rate())
        self.assertGreater(time.time() - stopped_at, 0.25)  # it obeyed the last command until the time-out
        a = r.true_angle()
        time.sleep(0.5)
        self.assertAlmostEqual(r.true_angle(), a, delta=0.005)
        self.assertTrue(r.enabled(), 'the watchdog stops, it does not disable')

    def test_3_heartbeat_loss_is_detected_and_stops(self):
        r = self.rig
        r.wait_for(lambda: False, 0.5, r.velocity_command(0.5))
        self.assertTrue(r.call('/drive/stop_heartbeat').success)
        self.assertTrue(r.wait_for(lambda: r.heartbeat_detection_ms() is not None, 3.0, r.velocity_command(0.5)),
                        'not reported: %s' % (r.diag.message if r.diag else None))
        # The time-out of 6.5 periods of 100 ms (README, Heartbeat time-out), checked every
        # SYNC.
        self.assertLessEqual(r.heartbeat_detection_ms(), 650 + 50)  # 10 ms SYNC + a loaded machine
        self.assertGreaterEqual(r.heartbeat_detection_ms(), 650)
        self.assertEqual(r.diag.level, 2)
        self.assertTrue(r.wait_for(lambda: abs(r.true_rate()) < 0.01, 2.0, r.velocity_command(0.5)))
        res = r.call('/neck/recover')
        self.assertTrue(res.success, res.message)
        goal = 0.2
        self.assertTrue(r.wait_for(lambda: abs(r.angle() - goal) < TOLERANCE, 5.0, r.position_command(goal)))

    def test_4_bad_commands_are_refused_whole(self):
        r = self.rig
        errors = []
        rospy.Subscriber('/rosout', Log, lambda m: errors.append(m.msg) if m.level >= Log.ERROR else None)
        self.assertTrue(r.wait_for(r.enabled, 3.0))
        self.assertTrue(r.wait_for(lambda: r.true_rate() is not None and abs(r.true_rate()) < 0.01, 2.0))
        a = r.true_angle()
        unequal = lambda: NeckCommand(name=['neck_joint'], mode=[NeckCommand.VELOCITY], velocity=[0.5, 0.5],
                                      position=[0.0])
        for command in (r.velocity_command(0.5, joint='tilt'), unequal):
            r.wait_for(lambda: False, 1.5, command)  # longer than the errors' 1 s throttle
            self.assertAlmostEqual(r.true_angle(), a, delta=0.005)  # nothing moved
        self.assertTrue(r.wait_for(lambda: any("unknown joint 'tilt' (this driver has: neck_joint)" in e for e in errors)
                                   and any('must have one entry per joint, got 1, 1, 2 and 1' in e for e in errors),
                                   3.0), errors)


if __name__ == '__main__':
    rostest.rosrun('binloc_drivers', 'can_neck_motion', NeckMotion)
