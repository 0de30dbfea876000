#!/usr/bin/env python3
"""rostest (fake_audio_faults.test): the fake card's ~stall and ~unplug, as the capture sees them."""
import threading
import unittest

import rospy
import rostest
from binloc_msgs.msg import BinauralAudio
from diagnostic_msgs.msg import DiagnosticArray
from std_srvs.srv import Trigger


class FakeAudioFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('test_fake_audio_faults')
        cls.lock = threading.Lock()
        cls.chunks = []  # (arrival s, first_sample_index, frames, xrun_count)
        cls.capture_diag = None
        rospy.Subscriber('/audio', BinauralAudio, cls.on_audio, queue_size=200)
        rospy.Subscriber('/diagnostics', DiagnosticArray, cls.on_diag)

    @classmethod
    def on_audio(cls, msg):
        with cls.lock:
            cls.chunks.append((rospy.get_time(), msg.first_sample_index, len(msg.samples) // 2, msg.xrun_count))

    @classmethod
    def on_diag(cls, msg):
        for s in msg.status:
            if 'capture' in s.name:
                cls.capture_diag = {v.key: v.value for v in s.values}

    def wait_chunks(self, n, within):
        deadline = rospy.get_time() + within
        while rospy.get_time() < deadline:
            with self.lock:
                if len(self.chunks) >= n:
                    return True
            rospy.sleep(0.05)
        return False

    def fault_then_clean(self, service):
        """Injects, waits 3 s; returns (chunks before, the chunks from the call on)."""
        with self.lock:
            before = len(self.chunks)
        rospy.wait_for_service(service, 5.0)
        res = rospy.ServiceProxy(service, Trigger)()
        self.assertTrue(res.success, res.message)
        self.assertTrue(self.wait_chunks(before + 200, 10.0), 'capture did not go on after ' + service)
        with self.lock:
            return self.chunks[before - 1:]

    def assert_one_discontinuity(self, chunks):
        jumps = [i for i in range(1, len(chunks)) if chunks[i][3] != chunks[i - 1][3]]
        self.assertEqual(len(jumps), 1, 'xrun_count rose %d times' % len(jumps))
        i = jumps[0]
        self.assertEqual(chunks[i][3], chunks[i - 1][3] + 1)
        # Contiguous before and after the one discontinuity.
        for a, b in list(zip(chunks[:i], chunks[1:i])) + list(zip(chunks[i:], chunks[i + 1:])):
            self.assertEqual(b[1], a[1] + a[2])
        return i

    def test_1_stall_is_one_overrun(self):
        self.assertTrue(self.wait_chunks(50, 20.0), 'no audio')
        chunks = self.fault_then_clean('/fake_audio/stall')
        i = self.assert_one_discontinuity(chunks)
        lost_s = (chunks[i][1] - chunks[i - 1][1] - chunks[i - 1][2]) / 44100.0
        self.assertGreater(lost_s, 0.05)  # a buffer's worth at least, of a 0.3 s stall

    def test_2_unplug_is_one_reopen(self):
        self.assertTrue(self.wait_chunks(50, 20.0), 'no audio')
        reopens = int(self.capture_diag['reopens'])
        chunks = self.fault_then_clean('/fake_audio/unplug')
        i = self.assert_one_discontinuity(chunks)
        # The samples the card did not deliver while it was out (0.5 s), as the capture accounts them.
        self.assertGreater((chunks[i][1] - chunks[i - 1][1] - chunks[i - 1][2]) / 44100.0, 0.4)
        deadline = rospy.get_time() + 3.0
        while int(self.capture_diag['reopens']) == reopens and rospy.get_time() < deadline:
            rospy.sleep(0.1)
        self.assertEqual(int(self.capture_diag['reopens']), reopens + 1)
        # A second unplug while the first is in progress is refused, not stacked.
        srv = rospy.ServiceProxy('/fake_audio/unplug', Trigger)
        self.assertTrue(srv().success)
        self.assertFalse(srv().success)
        self.assertTrue(self.wait_chunks(len(self.chunks) + 100, 10.0), 'capture did not come back')


if __name__ == '__main__':
    rostest.rosrun('binloc_drivers', 'fake_audio_faults', FakeAudioFaults)
