"""Helpers shared by the CAN neck rostests: latest messages, service calls, waiting."""
import re
import time

import rospy
from binloc_msgs.msg import NeckCommand
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import JointState
from std_srvs.srv import Trigger


class NeckRig(object):
    def __init__(self):
        self.joint = None
        self.truth = None
        self.diag = None
        rospy.Subscriber('/joint_states', JointState, self._on_joint)
        rospy.Subscriber('/sim/neck_truth', JointState, self._on_truth)
        rospy.Subscriber('/diagnostics', DiagnosticArray, self._on_diag)
        self.command_pub = rospy.Publisher('/neck/command', NeckCommand, queue_size=10)

    def _on_joint(self, m):
        self.joint = m

    def _on_truth(self, m):
        self.truth = m

    def _on_diag(self, m):
        for s in m.status:
            if s.name.endswith('CAN neck drive'):
                self.diag = s

    def value(self, key):
        for kv in (self.diag.values if self.diag else []):
            if kv.key == key:
                return kv.value
        return None

    def call(self, name, timeout=10.0):
        rospy.wait_for_service(name, timeout)
        return rospy.ServiceProxy(name, Trigger)()

    def wait_for(self, predicate, timeout, command=None):
        """Polls predicate at 50 Hz (publishing `command()` each time if given); True if it held."""
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            if command:
                self.command_pub.publish(command())
            if predicate():
                return True
            time.sleep(0.02)
        return predicate()

    @staticmethod
    def position_command(angle, joint='neck_joint'):
        return lambda: NeckCommand(name=[joint], mode=[NeckCommand.POSITION], velocity=[0.0], position=[angle])

    @staticmethod
    def velocity_command(rate, joint='neck_joint'):
        return lambda: NeckCommand(name=[joint], mode=[NeckCommand.VELOCITY], velocity=[rate], position=[0.0])

    def angle(self):
        return self.joint.position[0] if self.joint else None

    def true_angle(self):
        return self.truth.position[0] if self.truth else None

    def true_rate(self):
        return self.truth.velocity[0] if self.truth else None

    def enabled(self):
        return self.value('drive state') == 'operation enabled' and self.value('phase') == 'running'

    def heartbeat_detection_ms(self):
        m = re.search(r'heartbeat lost: none for (\d+) ms', self.diag.message if self.diag else '')
        return int(m.group(1)) if m else None
