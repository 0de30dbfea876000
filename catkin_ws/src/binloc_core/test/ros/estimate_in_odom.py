"""The component's estimate (a Posterior in the head frame at its window's time) in odom, by tf."""
import math

import rospy


def estimate_in_odom(tf_buffer, estimate):
    """(x, y) in odom of estimate.mean, with the odom -> head transform at estimate's stamp."""
    t = tf_buffer.lookup_transform('odom', 'head', estimate.header.stamp, rospy.Duration(2.0))
    q = t.transform.rotation
    yaw = 2.0 * math.atan2(q.z, q.w)
    hx, hy = estimate.mean
    return (t.transform.translation.x + math.cos(yaw) * hx - math.sin(yaw) * hy,
            t.transform.translation.y + math.sin(yaw) * hx + math.cos(yaw) * hy)
