#!/usr/bin/env python3
"""rostest on sim.launch (test/closed_loop.test): the real component, audio capture on the fake
card, the CAN neck on the simulated bus and drive, the simulated world. Once the bring-up client's
Localize goal is active, after `duration` seconds the posterior must have the source right: front/
back correct and resolved, azimuth within `azimuth_tol_deg`, range within `range_tol` (relative),
against the world's ground truth in the true head frame (/sim/source_in_head)."""
import bisect
import threading
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from binloc_msgs.msg import LocalizeActionResult, Posterior
from geometry_msgs.msg import PointStamped

from binloc_system.score import describe, score


class ClosedLoop(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.posteriors, self.truth_t, self.truth = [], [], []
        self.goal_active_at = None
        self.ended = None
        rospy.Subscriber('/binloc/posterior', Posterior, self.on_posterior)
        rospy.Subscriber('/sim/source_in_head', PointStamped, self.on_truth)
        rospy.Subscriber('/binloc/localize/status', GoalStatusArray, self.on_status)
        rospy.Subscriber('/binloc/localize/result', LocalizeActionResult, self.on_result)

    def on_posterior(self, msg):
        with self.lock:
            self.posteriors.append(msg)

    def on_truth(self, msg):
        with self.lock:
            self.truth_t.append(msg.header.stamp.to_sec())
            self.truth.append((msg.point.x, msg.point.y))

    def on_status(self, msg):
        if self.goal_active_at is None and any(s.status == GoalStatus.ACTIVE for s in msg.status_list):
            self.goal_active_at = rospy.get_time()

    def on_result(self, msg):
        if self.ended is None:
            self.ended = (rospy.get_time(), msg.result)

    def truth_at(self, t):
        with self.lock:
            i = min(bisect.bisect_left(self.truth_t, t), len(self.truth_t) - 1)
            return self.truth[i], abs(self.truth_t[i] - t)

    def test_localises_the_source_behind(self):
        duration = rospy.get_param('~duration', 20.0)
        deadline = rospy.get_time() + 90.0  # start-up of the whole graph on a loaded machine
        while self.goal_active_at is None and rospy.get_time() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        self.assertIsNotNone(self.goal_active_at, 'the bring-up client\'s Localize goal never became active')
        rospy.sleep(self.goal_active_at + duration - rospy.get_time())
        if self.ended is not None:  # the goal runs until cancelled: any end is a failure
            t, r = self.ended
            self.fail('Localize ended %.1f s after it started: %s %s' % (t - self.goal_active_at, r.exception, r.detail))
        with self.lock:
            self.assertTrue(self.posteriors, 'no posterior on /binloc/posterior')
            posterior = self.posteriors[-1]
        self.assertEqual([t.id for t in posterior.tracks], [1], 'the filter makes one track, id 1')
        post = posterior.tracks[0]
        self.assertTrue(post.initialised, 'the filter never initialised')
        truth, skew = self.truth_at(posterior.header.stamp.to_sec())
        self.assertLess(skew, 0.05, 'no ground truth near the posterior\'s time')
        self.assertLess(truth[0], 0.0, 'the scenario must put the source behind the head')
        s = score(post.mean, truth)
        rospy.loginfo('closed loop after %.0f s: %s', duration, describe(s, post.entropy, post.front_back_resolved))
        print('closed loop after %.0f s: %s' % (duration, describe(s, post.entropy, post.front_back_resolved)))
        self.assertTrue(s['front_back_correct'], describe(s))
        self.assertTrue(post.front_back_resolved, describe(s))
        self.assertLess(s['azimuth_error_deg'], rospy.get_param('~azimuth_tol_deg', 5.0), describe(s))
        self.assertLess(s['range_error_rel'], rospy.get_param('~range_tol', 0.2), describe(s))


if __name__ == '__main__':
    rospy.init_node('test_closed_loop')
    rostest.rosrun('binloc_system', 'test_closed_loop', ClosedLoop)
