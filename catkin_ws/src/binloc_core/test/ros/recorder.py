"""Messages kept from topic callbacks under one lock, and a wait for a condition on them."""
import threading

import rospy


class Recorder:
    def __init__(self):
        self.lock = threading.RLock()  # wait_for holds it around conditions that may take it too

    def keep(self, into):
        """A callback appending each message to the list `into`."""
        def callback(msg):
            with self.lock:
                into.append(msg)
        return callback

    def wait_for(self, condition, timeout, what):
        """Until condition() (called under the lock) holds; an AssertionError naming `what` after `timeout` s."""
        end = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            with self.lock:
                if condition():
                    return
            rospy.sleep(0.1)
        raise AssertionError('timed out waiting for ' + what)
