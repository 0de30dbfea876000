#!/usr/bin/env python3
"""The world's ground truth follows the commanded twist; odometry drifts; the source is reported
in the true head frame; the source can be re-placed; tf can be paused (fault injection)."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Point, PointStamped, PoseStamped, Twist
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage


def yaw_of(q):
    return 2.0 * math.atan2(q.z, q.w)


class SimWorld(unittest.TestCase):
    def setUp(self):
        self.buffer = tf2_ros.Buffer()
        self.listener = tf2_ros.TransformListener(self.buffer)
        self.cmd = rospy.Publisher('/cmd_vel', Twist, queue_size=10)
        self.neck = rospy.Publisher('/sim/neck_truth', JointState, queue_size=1, latch=True)

    def lookup(self, parent, child):
        return self.buffer.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(5.0)).transform

    def drive(self, vx, wz, seconds):
        # Commands sent before the world has connected would be lost and the motion come short.
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while self.cmd.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        twist = Twist()
        twist.linear.x, twist.angular.z = vx, wz
        rate = rospy.Rate(50)
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end:
            self.cmd.publish(twist)
            rate.sleep()
        self.cmd.publish(Twist())

    def test_truth_odometry_and_source(self):
        start = self.lookup('map', 'base_link')
        self.assertAlmostEqual(start.translation.x, 0.5, places=6)
        self.assertAlmostEqual(start.translation.y, -0.5, places=6)
        self.drive(0.0, 0.5, 2.0)   # turn 1 rad on the spot
        self.drive(0.25, 0.0, 2.0)  # then 0.5 m straight ahead
        rospy.sleep(0.8)            # past cmd_timeout: the base must stand still
        t = self.lookup('map', 'base_link')
        yaw = yaw_of(t.rotation)
        self.assertAlmostEqual(yaw, 1.0, delta=0.05)
        self.assertAlmostEqual(t.translation.x, 0.5 + 0.5 * math.cos(1.0), delta=0.03)
        self.assertAlmostEqual(t.translation.y, -0.5 + 0.5 * math.sin(1.0), delta=0.03)
        rospy.sleep(0.5)
        still = self.lookup('map', 'base_link')
        self.assertAlmostEqual(still.translation.x, t.translation.x, places=6)

        # Odometry drifted (a 0.2 per sqrt(m) and per sqrt(rad) random walk): odom -> base_link is not the truth, and
        # map -> odom carries exactly the difference.
        odom = self.lookup('odom', 'base_link')
        drift = math.hypot(odom.translation.x - t.translation.x, odom.translation.y - t.translation.y)
        self.assertGreater(drift + abs(yaw_of(odom.rotation) - yaw), 1e-3)

        # The source in the true head frame, with the neck turned by 0.3 rad.
        self.neck.publish(JointState(name=['neck_joint'], position=[0.3]))
        rospy.sleep(0.3)
        msg = rospy.wait_for_message('/sim/source_in_head', PointStamped, timeout=5.0)
        head_yaw = yaw + 0.3
        dx, dy = 2.0 - t.translation.x, 1.0 - t.translation.y
        ex = math.cos(head_yaw) * dx + math.sin(head_yaw) * dy
        ey = -math.sin(head_yaw) * dx + math.cos(head_yaw) * dy
        self.assertAlmostEqual(msg.point.x, ex, delta=1e-6)
        self.assertAlmostEqual(msg.point.y, ey, delta=1e-6)

    def test_pause_tf_withholds_the_transforms_only(self):
        # Stamps, not arrival times: how late this process hears of a message must not matter.
        lock = threading.Lock()
        tf_stamps, truth_stamps = [], []

        def on_tf(msg):
            with lock:
                tf_stamps.extend(t.header.stamp.to_sec() for t in msg.transforms if t.child_frame_id == 'odom')

        def on_truth(msg):
            with lock:
                truth_stamps.append(msg.header.stamp.to_sec())
        subs = [rospy.Subscriber('/tf', TFMessage, on_tf), rospy.Subscriber('/sim/head_truth', PoseStamped, on_truth)]
        rospy.sleep(1.0)
        rospy.wait_for_service('/world/pause_tf', 5.0)
        called = rospy.get_time()
        res = rospy.ServiceProxy('/world/pause_tf', Trigger)()
        self.assertTrue(res.success, res.message)
        rospy.sleep(2.0)
        for sub in subs:
            sub.unregister()
        with lock:
            longest, began = max((b - a, a) for a, b in zip(tf_stamps, tf_stamps[1:]))
            during = [t for t in truth_stamps if began + 0.1 < t < began + 0.9]
        # tf_pause_s is 1 s: one gap of that (a 100 Hz timer: to a period or two), from the call.
        self.assertGreaterEqual(longest, 0.98)
        self.assertLess(longest, 1.2)
        self.assertLess(abs(began - called), 0.2)
        self.assertGreater(len(during), 40)  # the ground truth went on at 100 Hz meanwhile
        self.assertGreater(tf_stamps[-1], began + 1.5)  # and tf is back

    def test_place_source_moves_the_source_in_map(self):
        place = rospy.Publisher('/sim/place_source', PointStamped, queue_size=1, latch=True)
        place.publish(PointStamped(header=rospy.Header(frame_id='odom'), point=Point(x=9.0, y=9.0)))
        rospy.sleep(0.5)  # refused: not in map
        self.assertAlmostEqual(rospy.wait_for_message('/sim/source', PointStamped, 5.0).point.x, 2.0)
        place.publish(PointStamped(header=rospy.Header(frame_id='map'), point=Point(x=-1.0, y=3.0)))
        deadline = rospy.get_time() + 5.0
        while rospy.get_time() < deadline:
            src = rospy.wait_for_message('/sim/source', PointStamped, 5.0)
            if src.point.x == -1.0:
                break
            rospy.sleep(0.1)
        self.assertEqual((src.point.x, src.point.y), (-1.0, 3.0))
        # The source in the head frame follows: its distance from the head is the new one.
        head = rospy.wait_for_message('/sim/head_truth', PoseStamped, 5.0).pose.position
        in_head = rospy.wait_for_message('/sim/source_in_head', PointStamped, 5.0).point
        self.assertAlmostEqual(math.hypot(in_head.x, in_head.y), math.hypot(-1.0 - head.x, 3.0 - head.y), delta=1e-3)
        place.publish(PointStamped(header=rospy.Header(frame_id='map'), point=Point(x=2.0, y=1.0)))  # as launched
        rospy.sleep(0.5)


if __name__ == '__main__':
    rospy.init_node('test_sim_world')
    rostest.rosrun('binloc_drivers', 'sim_world', SimWorld)
