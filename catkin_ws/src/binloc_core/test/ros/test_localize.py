#!/usr/bin/env python3
"""Rostest: in a closed loop with the rendering world, a Localize goal ends in success with an
estimate close to the true source (odom), and the goal's feedback carried the entropy."""
import math
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from binloc_msgs.msg import LocalizeAction, LocalizeGoal
from estimate_in_odom import estimate_in_odom


class LocalizeTest(unittest.TestCase):
    def test_localize_reaches_the_ground_truth(self):
        strategy = rospy.get_param('~strategy')
        threshold = rospy.get_param('~entropy_threshold')
        timeout = rospy.get_param('~timeout')
        truth = (rospy.get_param('~source_x'), rospy.get_param('~source_y'))
        tf_buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf_buffer)
        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)), 'no Localize action server')
        rospy.sleep(1.0)  # let audio and tf flow
        feedback = []
        client.send_goal(LocalizeGoal(strategy=strategy, entropy_threshold=threshold, timeout=timeout),
                         feedback_cb=feedback.append)
        self.assertTrue(client.wait_for_result(rospy.Duration(timeout + 10)), 'no result')
        result = client.get_result()
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED,
                         'ended %d: %s %s' % (client.get_state(), result.exception, result.detail))
        self.assertTrue(result.success)
        self.assertEqual(result.exception, '')
        self.assertEqual([t.id for t in result.estimate.tracks], [1], 'the filter makes one track, id 1')
        track = result.estimate.tracks[0]
        self.assertLess(track.entropy, threshold)
        self.assertTrue(feedback, 'no feedback')
        # The feedback's entropy is the goal's measure: the largest of the tracks', +inf while
        # a track is not initialised.
        for f in feedback:
            expected = max(t.entropy if t.initialised else math.inf for t in f.estimate.tracks)
            self.assertEqual(f.entropy, expected)
        self.assertGreater(feedback[0].entropy, track.entropy)
        # The estimate is in the head frame at its window's time: into odom with tf.
        x, y = estimate_in_odom(tf_buffer, result.estimate, track)
        error = math.hypot(x - truth[0], y - truth[1])
        rospy.loginfo('Localize: %s, entropy %.2f after %d feedbacks, estimate (%.3f, %.3f), truth (%.3f, %.3f), '
                      'error %.3f m', strategy, track.entropy, len(feedback), x, y, truth[0], truth[1], error)
        self.assertLess(error, rospy.get_param('~max_error'))
        self.assertTrue(track.front_back_resolved)


if __name__ == '__main__':
    rospy.init_node('test_localize')
    rostest.rosrun('binloc_core', 'test_localize', LocalizeTest)
