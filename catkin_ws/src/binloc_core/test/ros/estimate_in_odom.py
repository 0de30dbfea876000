"""A track of the component's estimate (a Posterior in the head frame at its window's time) in
odom, by tf."""
import math

import rospy


def estimate_in_odom(tf_buffer, posterior, track):
    """(x, y) in odom of track.mean (a track of posterior), with the odom -> head transform at the
    posterior's stamp."""
    t = tf_buffer.lookup_transform('odom', 'head', posterior.header.stamp, rospy.Duration(2.0))
    q = t.transform.rotation
    yaw = 2.0 * math.atan2(q.z, q.w)
    hx, hy = track.mean
    return (t.transform.translation.x + math.cos(yaw) * hx - math.sin(yaw) * hy,
            t.transform.translation.y + math.sin(yaw) * hx + math.cos(yaw) * hy)
