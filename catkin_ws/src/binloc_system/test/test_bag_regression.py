#!/usr/bin/env python3
"""rostest on replay.launch: a fixture bag is played (simulated time) into a fresh component; at
the end of the bag its last posterior is checked against the ground truth recorded in the bag
(/sim/source_in_head, the source in the true head frame).

Parameters (private): bag (path), expect:
- "ambiguous" (a static head): hypotheses kept on both sides of the interaural axis, each side
  weighing at least min_side_weight, and the heaviest hypothesis or its front/back mirror within
  azimuth_tol_deg of the truth;
- "resolved": front/back correct and resolved, azimuth within azimuth_tol_deg, and the range
  either within range_tol (relative; range: "observed") or, where the motion shows no parallax
  (a rotation about the head's centre; range: "unobservable"), the posterior honest about it:
  its radial standard deviation at least range_tol of the range and the true range within two of
  them."""
import math
import threading
import time
import unittest

import rospy
import rostest
from binloc_msgs.msg import Posterior

from binloc_system.bag import Run
from binloc_system.score import describe, hypotheses_sides, score


def radial_sd(track):
    """Standard deviation of a track's moment-matched posterior along its own bearing (m)."""
    x, y = track.mean
    r = math.hypot(x, y)
    ux, uy = x / r, y / r
    c = track.covariance
    return math.sqrt(ux * ux * c[0] + 2.0 * ux * uy * c[1] + uy * uy * c[3])


class BagRegression(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.last = None
        rospy.Subscriber('/binloc/posterior', Posterior, self.on_posterior)

    def on_posterior(self, msg):
        with self.lock:
            self.last = msg

    def test_final_estimate_against_the_bag_truth(self):
        path = rospy.get_param('~bag')
        expect = rospy.get_param('~expect')
        tol_deg = rospy.get_param('~azimuth_tol_deg')
        run = Run(path)
        self.assertTrue(run.truth_in_head[0], '%s has no /sim/source_in_head ground truth' % path)
        # Simulated time follows the bag's clock: wait until it has played to its last 0.2 s.
        give_up = time.time() + (run.end - run.start) + 60.0
        while not rospy.is_shutdown() and rospy.get_time() < run.end - 0.2 and time.time() < give_up:
            time.sleep(0.05)
        self.assertGreaterEqual(rospy.get_time(), run.end - 0.2, 'the bag did not play to its end')
        with self.lock:
            posterior = self.last
        self.assertIsNotNone(posterior, 'the replayed component published no posterior')
        self.assertEqual([t.id for t in posterior.tracks], [1], 'the filter makes one track, id 1')
        post = posterior.tracks[0]
        self.assertTrue(post.initialised, 'the filter never initialised on the bag')
        truth = run.truth_at(posterior.header.stamp.to_sec())
        self.assertIsNotNone(truth, 'no ground truth near the last posterior')
        front, back = hypotheses_sides(post)
        s = score(post.mean, truth)
        line = '%s: %s; weight in front %.3f, behind %.3f' % (
            path.split('/')[-1], describe(s, post.entropy, post.front_back_resolved), front, back)
        rospy.loginfo(line)
        print(line)
        if expect == 'ambiguous':
            self.assertGreater(min(front, back), rospy.get_param('~min_side_weight'), line)
            self.assertFalse(post.front_back_resolved, line)
            best = max(post.hypotheses, key=lambda h: h.weight)
            mirror = (-best.mean[0], best.mean[1])
            error = min(score(best.mean, truth)['azimuth_error_deg'], score(mirror, truth)['azimuth_error_deg'])
            self.assertLess(error, tol_deg, line + '; heaviest hypothesis or its mirror off by %.1f deg' % error)
        else:
            self.assertTrue(s['front_back_correct'], line)
            self.assertTrue(post.front_back_resolved, line)
            self.assertLess(s['azimuth_error_deg'], tol_deg, line)
            tol = rospy.get_param('~range_tol')
            if rospy.get_param('~range', 'observed') == 'observed':
                self.assertLess(s['range_error_rel'], tol, line)
            else:
                sd = radial_sd(post)
                line += '; radial sd %.2f m' % sd
                self.assertGreater(sd, tol * s['range_m'], line + ': certain of a range it cannot observe')
                self.assertLess(abs(s['range_m'] - s['true_range_m']), 2.0 * sd, line)


if __name__ == '__main__':
    rospy.init_node('test_bag_regression')
    rostest.rosrun('binloc_system', 'test_bag_regression', BagRegression)
