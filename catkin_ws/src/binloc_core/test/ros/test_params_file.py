#!/usr/bin/env python3
"""Rostest: the component's ~params file takes effect (every posterior holds at most the file's
filter.max_hypotheses after the first update, and a static head reaches that many: the
default keeps 64), and a file with a misspelt key refuses to start a second component loaded into the same
manager, with one FATAL line naming the file and the key, while the first goes on publishing."""
import subprocess
import unittest

import actionlib
import rospy
import rostest
from binloc_msgs.msg import LocalizeAction, LocalizeGoal, Posterior
from rosgraph_msgs.msg import Log

from recorder import Recorder


class ParamsFileTest(unittest.TestCase):
    def setUp(self):
        self.recorder = Recorder()
        self.lock, self.keep, self.wait_for = self.recorder.lock, self.recorder.keep, self.recorder.wait_for
        self.posteriors, self.logs = [], []
        rospy.Subscriber('/binloc/posterior', Posterior, self.keep(self.posteriors))
        rospy.Subscriber('/rosout', Log, self.keep(self.logs))  # from the manager itself

    def test_file_applies_and_bad_key_is_refused(self):
        limit = rospy.get_param('~max_hypotheses')
        client = actionlib.SimpleActionClient('/binloc/localize', LocalizeAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        client.send_goal(LocalizeGoal(strategy='static', entropy_threshold=-1000.0))
        def tracks():  # the filter's one track of each posterior
            return [p.tracks[0] for p in self.posteriors]

        self.wait_for(lambda: sum(t.initialised for t in tracks()) >= 40, 20, '40 initialised posteriors')
        with self.lock:
            counts = [len(t.hypotheses) for t in tracks() if t.initialised]
        # The self-initialisation spawns its ranges (20) unpruned; every update after keeps the
        # heaviest max_hypotheses.
        self.assertLessEqual(max(counts[1:]), limit, counts)
        self.assertEqual(max(counts[1:]), limit, counts)  # the static head keeps its front/back ambiguity and more

        # Debian's nodelet has no Python service module: the loader process, as a launch file runs it.
        bad = rospy.get_param('~bad_file')
        loader = subprocess.Popen(['/usr/lib/nodelet/nodelet', 'load', 'binloc_core/BinlocNodelet', '/binloc/manager',
                                   '__name:=binloc', '__ns:=/bad', '_params:=' + bad])
        try:
            self.wait_for(lambda: any('not started' in m.msg for m in self.logs if m.level == Log.FATAL), 20,
                          'the FATAL refusal on /rosout')
        finally:
            loader.terminate()
            loader.wait(10)
        with self.lock:
            fatal = [m.msg for m in self.logs if m.level == Log.FATAL]
        self.assertEqual(len(fatal), 1, fatal)
        self.assertIn(bad, fatal[0])
        self.assertIn("'max_hypothesis'", fatal[0])
        self.assertNotIn('\n', fatal[0].strip())
        topics = [t for t, _ in rospy.get_published_topics('/bad')]
        self.assertEqual(topics, [], 'the refused component advertised ' + str(topics))
        with self.lock:
            before = len(self.posteriors)
        self.wait_for(lambda: len(self.posteriors) >= before + 20, 5, 'the first component to go on publishing')


if __name__ == '__main__':
    rospy.init_node('test_params_file')
    rostest.rosrun('binloc_core', 'test_params_file', ParamsFileTest)
