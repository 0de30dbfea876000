#!/usr/bin/env python3
"""rostest: the simulated CiA 402 drive (its own nodelet manager, with the bus) stops by itself
when the CanNeckNodelet's manager goes away while the neck moves. Argument `kill`: SIGKILL of
the neck's manager -> the drive's heartbeat consumer times out within its consumer time
(EMCY 0x8130 on the bus) and the joint stops. Argument `unload`: the neck's nodelet unloaded
cleanly (its loader stopped with SIGINT) -> RPDO1 with disable voltage, a SYNC, NMT enter
pre-operational on the bus, the drive's heartbeat says pre-operational and the joint stops."""
import os
import signal
import sys
import time
import unittest
from xmlrpc.client import ServerProxy

import rosgraph
import rospy
import rostest

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from can_bus_sniffer import BusSniffer  # noqa: E402
from can_rostest_utils import NeckRig  # noqa: E402

CONSUMER_TIME = 0.150  # s, master_heartbeat_timeout_ms (default)
HEARTBEAT = 0.020      # s, master_heartbeat_ms (default): the last one left up to this before
SCHEDULING = 0.100     # s, margin for a loaded machine (the drives' thread is SCHED_FIFO)
RATE = 0.3             # rad/s, as in the runs


def pid_of(node):
    code, _, pid = ServerProxy(rosgraph.Master('/test_can_neck_master_loss').lookupNode(node)).getPid('/test')
    assert code == 1, 'no pid for %s' % node
    return pid


class MasterLoss(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_can_neck_master_loss')
        cls.rig = NeckRig()
        cls.sniffer = BusSniffer(rospy.get_param('~socket'))
        cls.how = rospy.myargv()[1]

    def move(self):
        r = self.rig
        self.assertTrue(r.wait_for(lambda: r.value('phase') == 'running', 10.0), 'no bring-up: %s' % r.diag)
        self.assertIn('consumes the master', r.value('master loss') or '')
        res = r.call('/neck/enable')
        self.assertTrue(res.success, res.message)
        self.assertTrue(r.wait_for(lambda: r.true_rate() is not None and abs(r.true_rate() - RATE) < 0.03, 5.0,
                                   r.velocity_command(RATE)), 'rate %s' % r.true_rate())

    def stopped_within(self, seconds):
        r = self.rig
        return r.wait_for(lambda: abs(r.true_rate()) < 1e-3, seconds)

    def test_drive_stops_without_its_master(self):
        self.move()
        r = self.rig
        if self.how == 'kill':
            t0 = time.time()
            os.kill(pid_of('/neck_manager'), signal.SIGKILL)
            self.assertTrue(r.wait_for(lambda: self.sniffer.since(t0, 0x81), 2.0), 'no EMCY from the drive')
            emcy = self.sniffer.since(t0, 0x81)[0]
            self.assertEqual(emcy[2][:2], b'\x30\x81')  # 0x8130 heartbeat error
            print('EMCY 0x8130 %.3f s after the SIGKILL' % (emcy[0] - t0))
            self.assertLessEqual(emcy[0] - t0, CONSUMER_TIME + SCHEDULING)
            self.assertGreaterEqual(emcy[0] - t0, CONSUMER_TIME - HEARTBEAT - 0.01)
        else:
            t0 = time.time()
            os.kill(pid_of('/neck'), signal.SIGINT)  # the loader unloads the nodelet on its way out
            self.assertTrue(r.wait_for(lambda: self.sniffer.since(t0, 0x000), 5.0), 'no NMT command')
            frames = [f for f in self.sniffer.since(t0) if f[1] in (0x000, 0x080, 0x201)]
            nmt = [i for i, f in enumerate(frames) if f[1] == 0x000][0]
            self.assertEqual(frames[nmt][2], b'\x80\x01')  # enter pre-operational, node 1
            self.assertEqual(frames[nmt - 1][1], 0x080)    # after the SYNC that applies
            self.assertEqual(frames[nmt - 2][1], 0x201)    # RPDO1 ...
            self.assertEqual(frames[nmt - 2][2][:2], b'\x00\x00')  # ... disable voltage
            self.assertTrue(r.wait_for(lambda: any(f[2] == b'\x7f' for f in self.sniffer.since(frames[nmt][0], 0x701)),
                                       1.0), 'the drive did not report pre-operational')
        self.assertTrue(self.stopped_within(0.5), 'still turning at %s rad/s' % r.true_rate())
        r.wait_for(lambda: False, 1.0)
        self.assertLess(abs(r.true_rate()), 1e-3)  # and it stays stopped


if __name__ == '__main__':
    rostest.rosrun('binloc_drivers', 'test_can_neck_master_loss', MasterLoss, sys.argv)
