#!/usr/bin/env python3
"""Rostest: bad numbers never poison the filter (issue 11). The world puts NaN and +-Inf samples
and bursts of digital silence into the audio for its first ~faults_until seconds; this test
reads the same audio and counts them itself. The component counts them exactly (state and
diagnostics), every posterior it publishes is finite, the 'bad numbers' diagnostics go WARN
while they arrive and OK after, and a Localize goal sent during the faults still ends in
success near the true source."""
import math
import threading
import unittest

import actionlib
import numpy
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import BinauralAudio, ComponentState, LocalizeAction, LocalizeGoal, Posterior
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from estimate_in_odom import estimate_in_odom

BAD_NUMBERS = 'binloc: bad numbers'


class BadNumbersTest(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.bad_chunks = self.bad_samples = self.silent_chunks = self.chunks = 0
        self.first_stamp = self.last_stamp = None
        self.posteriors = 0
        self.nonfinite_posteriors = []
        self.states = []
        self.levels = []  # (audio stamp seen, level) of each 'bad numbers' report
        self.report = None
        rospy.Subscriber('/binloc/audio', BinauralAudio, self.audio, queue_size=1000)
        rospy.Subscriber('/binloc/posterior', Posterior, self.posterior, queue_size=100)
        rospy.Subscriber('/binloc/state', ComponentState, self.state, queue_size=100)
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.diagnostics, queue_size=100)

    def audio(self, msg):
        x = numpy.asarray(msg.samples, dtype=numpy.float32)
        bad = int(numpy.count_nonzero(~numpy.isfinite(x)))
        with self.lock:
            self.chunks += 1
            self.bad_chunks += bad > 0
            self.bad_samples += bad
            self.silent_chunks += bool(x.size) and not numpy.any(x)
            if self.first_stamp is None:
                self.first_stamp = msg.header.stamp.to_sec()
            self.last_stamp = msg.header.stamp.to_sec()

    def posterior(self, msg):
        numbers = []
        for t in msg.tracks:
            numbers += list(t.mean) + list(t.covariance) + [t.entropy, t.azimuth, t.range]
            for h in t.hypotheses:
                numbers += [h.weight] + list(h.mean) + list(h.covariance)
        with self.lock:
            self.posteriors += 1
            if not all(math.isfinite(v) for v in numbers):
                self.nonfinite_posteriors.append(msg.header.seq)

    def state(self, msg):
        with self.lock:
            self.states.append(msg)

    def diagnostics(self, msg):
        for s in msg.status:
            if s.name.endswith(BAD_NUMBERS):
                with self.lock:
                    self.levels.append((self.last_stamp, s.level))
                    self.report = {kv.key: kv.value for kv in s.values}

    def audio_time(self):
        with self.lock:
            return None if self.first_stamp is None else self.last_stamp - self.first_stamp

    def test_bad_numbers_are_counted_and_localize_still_succeeds(self):
        faults_until = rospy.get_param('~faults_until')
        truth = (rospy.get_param('~source_x'), rospy.get_param('~source_y'))
        threshold, timeout = rospy.get_param('~entropy_threshold'), rospy.get_param('~timeout')
        tf_buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf_buffer)
        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)), 'no Localize action server')
        rospy.sleep(0.5)
        client.send_goal(LocalizeGoal(strategy='info_gradient', entropy_threshold=threshold, timeout=timeout))
        self.assertTrue(client.wait_for_result(rospy.Duration(timeout + 10)), 'no result')
        result = client.get_result()
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED,
                         'ended %d: %s %s' % (client.get_state(), result.exception, result.detail))
        ended_at = self.audio_time()
        track = result.estimate.tracks[0]  # the filter's one track
        x, y = estimate_in_odom(tf_buffer, result.estimate, track)
        error = math.hypot(x - truth[0], y - truth[1])

        # Past the faults, and past one more diagnostics report: every count is final.
        deadline = rospy.Time.now() + rospy.Duration(faults_until + 10.0)
        while (self.audio_time() or 0.0) < faults_until + 2.5 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        rospy.sleep(0.3)
        with self.lock:
            state = self.states[-1]
            seen = (self.chunks, self.bad_chunks, self.bad_samples, self.silent_chunks)
            report, levels = dict(self.report or {}), list(self.levels)
            posteriors, nonfinite = self.posteriors, list(self.nonfinite_posteriors)
        rospy.loginfo('bad numbers: goal ended at %.1f s (faults until %.1f s), error %.3f m, entropy %.2f; '
                      'audio seen %d chunks, %d with NaN/Inf (%d samples), %d silent; component: %d NaN/Inf '
                      'chunks (%d samples), %d NaN/Inf windows, %d silent windows, %d windows, %d chunks dropped, '
                      '%d filter faults, %d posteriors rejected; %d posteriors received, all finite: %s',
                      ended_at, faults_until, error, track.entropy, seen[0], seen[1], seen[2], seen[3],
                      state.nonfinite_chunks, state.nonfinite_samples, state.nonfinite_windows, state.silent_windows,
                      state.windows, state.audio_dropped_chunks,
                      state.filter_rejected_components + state.filter_dropped_hypotheses + state.filter_resets,
                      state.posterior_rejections, posteriors, not nonfinite)

        self.assertLess(error, rospy.get_param('~max_error'))
        self.assertTrue(seen[1] >= 10 and seen[3] >= 10, 'the world injected too little: %s' % (seen,))
        # Exact, unless the component refused chunks (every slot in flight), which it counts.
        dropped = state.audio_dropped_chunks
        self.assertTrue(seen[1] - dropped <= state.nonfinite_chunks <= seen[1], (seen, state.nonfinite_chunks))
        if dropped == 0:
            self.assertEqual(state.nonfinite_chunks, seen[1])
            self.assertEqual(state.nonfinite_samples, seen[2])
        self.assertGreaterEqual(state.nonfinite_windows, 1)
        self.assertGreaterEqual(state.silent_windows, 1)
        self.assertEqual(state.posterior_rejections, 0)
        self.assertEqual(state.nonfinite_inputs, 0)
        self.assertEqual(state.last_exception, '')
        self.assertEqual(nonfinite, [], 'non-finite posteriors were published')
        self.assertGreater(posteriors, 40)
        # The diagnostics carry the same counts; WARN while faults arrived, OK once they stopped.
        self.assertEqual(int(report['non-finite audio chunks']), state.nonfinite_chunks)
        self.assertEqual(int(report['non-finite audio samples']), state.nonfinite_samples)
        self.assertEqual(int(report['silent windows']), state.silent_windows)
        self.assertEqual(int(report['windows with non-finite samples']), state.nonfinite_windows)
        self.assertEqual(int(report['posteriors rejected']), 0)
        t0 = levels and self.first_stamp
        during = [lvl for stamp, lvl in levels if stamp is not None and stamp - t0 < faults_until - 1.0]
        after = [lvl for stamp, lvl in levels if stamp is not None and stamp - t0 > faults_until + 1.5]
        self.assertIn(DiagnosticStatus.WARN, during, levels)
        self.assertTrue(after and after[-1] == DiagnosticStatus.OK, levels)


if __name__ == '__main__':
    rospy.init_node('test_bad_numbers')
    rostest.rosrun('binloc_core', 'test_bad_numbers', BadNumbersTest)
