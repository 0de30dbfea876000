#!/usr/bin/env python3
"""Bring-up client of sim.launch and robot.launch: brings the neck drive to operation enabled (its
~enable service; when its diagnostics report a fault, ~recover first, as an operator would), then
sends one Localize goal to the component and logs how it ended.

Parameters (private): neck (the CAN neck nodelet, /binloc/neck; "" to skip), strategy
(info_gradient), entropy_threshold (nats; -100: run until the timeout), timeout (s; 0: none),
delay (s to let audio and tf flow before the goal, 1.0)."""
import sys

import actionlib
import rospy
from binloc_msgs.msg import LocalizeAction, LocalizeGoal
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from std_srvs.srv import Trigger


class NeckState:
    """The CAN neck driver's latest status on /diagnostics ("CAN neck drive")."""

    def __init__(self):
        self.status = None
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.on_diagnostics)

    def on_diagnostics(self, msg):
        for s in msg.status:
            if 'CAN neck drive' in s.name:
                self.status = s


def call(name):
    try:
        rospy.wait_for_service(name, timeout=5.0)
        res = rospy.ServiceProxy(name, Trigger)()
        if not res.success:
            rospy.logwarn('localize: %s: %s', name, res.message)
        return res.success
    except (rospy.ROSException, rospy.ServiceException) as e:
        rospy.logwarn('localize: %s: %s', name, e)
        return False


def enable_neck(neck, state, within=60.0):
    """Enables the drive and waits for its diagnostics to say OK for a second; a drive in fault
    is recovered first. False when it is not enabled within `within` seconds."""
    deadline = rospy.get_time() + within
    ok_since = None
    while not rospy.is_shutdown() and rospy.get_time() < deadline:
        s = state.status
        if s is not None and s.level == DiagnosticStatus.OK:
            ok_since = ok_since or rospy.get_time()
            if rospy.get_time() - ok_since >= 1.0:
                return True
        else:
            ok_since = None
            if s is not None and s.level == DiagnosticStatus.ERROR:
                rospy.logwarn('localize: neck drive: %s; recovering', s.message)
                call(neck + '/recover')
            call(neck + '/enable')
        rospy.sleep(0.3)
    return False


def main():
    rospy.init_node('localize')
    neck = rospy.get_param('~neck', '/binloc/neck')
    state = NeckState()
    goal = LocalizeGoal(strategy=rospy.get_param('~strategy', 'info_gradient'),
                        entropy_threshold=rospy.get_param('~entropy_threshold', -100.0),
                        timeout=rospy.get_param('~timeout', 0.0))
    if neck and not enable_neck(neck, state):
        rospy.logerr('localize: the neck drive %s was not enabled and healthy within 60 s (%s); no goal sent', neck,
                     state.status.message if state.status else 'no diagnostics from it')
        sys.exit(1)
    client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
    if not client.wait_for_server(rospy.Duration(60.0)):
        rospy.logerr('localize: no Localize action server at /binloc/localize within 60 s; is the component running?')
        sys.exit(1)
    rospy.sleep(rospy.get_param('~delay', 1.0))
    rospy.loginfo('localize: goal strategy %s, entropy threshold %.2f nats, timeout %.1f s',
                  goal.strategy, goal.entropy_threshold, goal.timeout)
    client.send_goal(goal)
    client.wait_for_result()
    result = client.get_result()
    if result is None:
        return
    rospy.loginfo('localize: ended (%s%s)', 'success' if result.success else result.exception,
                  (': ' + result.detail) if result.detail else '')
    for e in result.estimate.tracks:
        rospy.loginfo('localize: track %d: azimuth %.1f deg, range %.2f m, entropy %.2f nats, front/back %s', e.id,
                      e.azimuth * 57.29577951308232, e.range, e.entropy,
                      'resolved' if e.front_back_resolved else 'ambiguous')
    rospy.spin()  # stay up so that roslaunch's required/respawn logic does not mistake the end


if __name__ == '__main__':
    main()
