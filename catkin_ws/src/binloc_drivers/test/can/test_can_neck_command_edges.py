#!/usr/bin/env python3
"""rostest: the edges of neck/command on CanNeckNodelet with the simulated bus and drive.
A second publisher while this test commands the neck is refused and reported at ERROR on
/diagnostics naming both caller ids (the connection header's callerid), the neck keeps following
the first; once it stops, the report clears. A NaN command is refused with an error and moves
nothing; huge commands are clamped: the joint never exceeds velocity_max nor its position limits."""
import os
import subprocess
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

INTRUDER = '/intruder'
VELOCITY_MAX = 2.0                  # rad/s, the driver's default
POSITION_MIN, POSITION_MAX = -2.6, 2.6  # rad, the driver's defaults
OVERSHOOT = 0.02                    # the simulated drive's PI loop around the setpoint


class CommandEdges(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_can_neck_command_edges')
        cls.me = rospy.get_name()  # rostest names the node after the test
        cls.errors = []
        rospy.Subscriber('/rosout', Log, lambda m: cls.errors.append(m.msg) if m.level >= Log.ERROR else None)
        cls.rig = NeckRig()
        r = cls.rig
        assert r.wait_for(lambda: r.value('phase') == 'running', 10.0), 'no bring-up: %s' % r.diag
        res = r.call('/neck/enable')
        assert res.success, res.message

    def test_1_a_second_publisher_is_refused_and_reported_naming_both(self):
        r = self.rig
        mine = r.velocity_command(0.3)
        self.assertTrue(r.wait_for(lambda: r.true_rate() is not None and abs(r.true_rate() - 0.3) < 0.03, 3.0, mine))
        intruder = subprocess.Popen(
            ['rostopic', 'pub', '-r', '20', '/neck/command', 'binloc_msgs/NeckCommand',
             '{name: [neck_joint], mode: [0], velocity: [-0.3], position: [0.0]}', '__name:=intruder'],
            stdout=subprocess.DEVNULL)
        try:
            reported = lambda: (r.diag is not None and r.diag.level == 2 and self.me in r.diag.message and
                                INTRUDER in r.diag.message)
            self.assertTrue(r.wait_for(reported, 10.0, mine), r.diag.message if r.diag else None)
            self.assertEqual(r.value('commanded by'), self.me)
            self.assertEqual(r.value('refused publisher'), INTRUDER)
            # The neck keeps following this test, not the intruder's -0.3 rad/s.
            end = time.time() + 1.0
            while time.time() < end:
                r.wait_for(lambda: False, 0.1, mine)
                self.assertGreater(r.true_rate(), 0.25)
        finally:
            intruder.terminate()
            intruder.wait()
        cleared = lambda: r.diag is not None and INTRUDER not in r.diag.message and r.value('refused publisher') == ''
        self.assertTrue(r.wait_for(cleared, 5.0, mine), r.diag.message)
        self.assertEqual(r.diag.level, 0, r.diag.message)

    def test_2_nan_is_refused_and_huge_values_are_clamped(self):
        r = self.rig
        errors = self.errors
        self.assertTrue(r.wait_for(lambda: abs(r.true_rate()) < 0.01, 2.0))
        a = r.true_angle()
        nan = lambda: NeckCommand(name=['neck_joint'], mode=[NeckCommand.VELOCITY], velocity=[float('nan')],
                                  position=[0.0])
        r.wait_for(lambda: False, 1.5, nan)  # longer than the errors' 1 s throttle
        self.assertAlmostEqual(r.true_angle(), a, delta=0.005)  # nothing moved
        self.assertTrue(r.wait_for(lambda: any("joint 'neck_joint': velocity is not finite" in e for e in errors), 3.0),
                        errors)
        self.assertTrue(r.enabled())
        lowest, highest = a, a
        fastest = []
        for command, seconds in ((r.velocity_command(1e308), 3.0), (r.position_command(-1e308), 4.0)):
            fastest.append(0.0)
            end = time.time() + seconds
            while time.time() < end:
                r.wait_for(lambda: False, 0.02, command)
                fastest[-1] = max(fastest[-1], abs(r.true_rate()))
                lowest, highest = min(lowest, r.true_angle()), max(highest, r.true_angle())
        print('fastest %s rad/s, angles %.3f .. %.3f rad' % (fastest, lowest, highest))
        # Profile velocity: the drive follows the clamped velocity itself.
        self.assertLessEqual(fastest[0], VELOCITY_MAX * (1 + OVERSHOOT))
        self.assertGreater(fastest[0], 0.9 * VELOCITY_MAX)  # the clamp, not a refusal
        # Cyclic synchronous position: the drive moves each target step (<= velocity_max x SYNC
        # period) in the time between two SYNCs, so a SYNC early on a loaded machine shows as
        # speed (2.27 rad/s measured); the exact bound is test_neck_command_edges' (simulated time).
        self.assertLessEqual(fastest[1], 1.5 * VELOCITY_MAX)
        self.assertLessEqual(highest, POSITION_MAX + OVERSHOOT)
        self.assertGreaterEqual(lowest, POSITION_MIN - OVERSHOOT)
        self.assertAlmostEqual(r.true_angle(), POSITION_MIN, delta=0.02)  # -1e308 is the lower limit
        self.assertAlmostEqual(highest, POSITION_MAX, delta=0.05)         # +1e308 rad/s stopped at the upper


if __name__ == '__main__':
    rostest.rosrun('binloc_drivers', 'can_neck_command_edges', CommandEdges)
