"""The rosbag migration rule of binloc_msgs/Posterior (migration_rules/Posterior_tracks.bmr) and
the fixtures migrated with it: every fixture's /binloc/posterior is of today's type, and its
single source, byte for byte and in the values decoded, is what the old bag held (recorded in
rosbag_fixtures/migration/old_posteriors.json before migrating); the rule turns an old posterior
into the filter's one track (id 1) with every field kept; and binloc_msgs exports the rule where
rosbag check and fix look for it."""
import json
import os
import subprocess
import unittest

import genpy.dynamic
import rosbag
import rospkg
from binloc_msgs.msg import Posterior
from rosbag.migration import MessageMigrator, MessageUpdateRule

from binloc_system.posterior_migration import TOPIC, summary

HERE = os.path.dirname(os.path.abspath(__file__))
FIXTURES = os.path.join(HERE, '..', '..', '..', '..', 'rosbag_fixtures')
# Where binloc_msgs is (its source in a devel space, its share/ folder when installed).
RULE = os.path.join(rospkg.RosPack().get_path('binloc_msgs'), 'migration_rules', 'Posterior_tracks.bmr')
BAGS = ('static.bag', 'rotation.bag', 'info_gradient.bag')


def old_classes():
    """binloc_msgs/Posterior as it was, and its sub-messages, from the definition the rule
    migrates from."""
    scope = {'MessageUpdateRule': MessageUpdateRule}
    with open(RULE) as f:
        exec(f.read(), scope)
    (rule,) = [c for c in scope.values() if isinstance(c, type) and c is not MessageUpdateRule
               and issubclass(c, MessageUpdateRule)]
    return genpy.dynamic.generate_dynamic(rule.old_type, rule.old_full_text)


class BagMigration(unittest.TestCase):
    def test_the_fixtures_hold_todays_posterior(self):
        for name in BAGS:
            with rosbag.Bag(os.path.join(FIXTURES, name)) as bag:
                info = bag.get_type_and_topic_info()
            md5 = info.msg_types[info.topics[TOPIC].msg_type]
            self.assertEqual(md5, Posterior._md5sum, name + ': migrate it (rosbag_fixtures/README.md)')

    def test_the_migrated_posteriors_carry_the_old_numbers(self):
        with open(os.path.join(FIXTURES, 'migration', 'old_posteriors.json')) as f:
            recorded = json.load(f)
        for name in BAGS:
            now = summary(os.path.join(FIXTURES, name))
            old = recorded[name]
            self.assertEqual(now['posteriors'], old['posteriors'], name)
            self.assertEqual(now['source_sha256'], old['source_sha256'], name + ': the sources differ in some byte')
            self.assertEqual(now['samples'], old['samples'], name)

    def test_the_rule_makes_the_old_source_track_1(self):
        classes = old_classes()
        old = classes['binloc_msgs/Posterior']()
        old.header.seq, old.header.frame_id = 7, 'head'
        old.initialised = True
        old.hypotheses = [classes['binloc_msgs/Hypothesis'](weight=w, mean=[x, 1.0], covariance=[0.1, 0.01, 0.01, 0.2])
                          for w, x in ((0.75, -1.0), (0.25, 2.0))]
        old.mean, old.covariance = [-0.25, 1.0], [2.0, 0.1, 0.1, 0.3]
        old.entropy, old.azimuth, old.range = -1.5, 1.8, 1.03
        old.most_probable, old.front_back_resolved = 0, False
        migrator = MessageMigrator([RULE], plugins=False)
        new = Posterior()
        migrator.migrate(old, new)
        self.assertEqual((new.header.seq, new.header.frame_id), (7, 'head'))
        self.assertEqual(len(new.tracks), 1)
        t = new.tracks[0]
        self.assertEqual(t.id, 1)
        self.assertTrue(t.initialised)
        self.assertEqual([(h.weight, list(h.mean), list(h.covariance)) for h in t.hypotheses],
                         [(h.weight, list(h.mean), list(h.covariance)) for h in old.hypotheses])
        self.assertEqual((list(t.mean), list(t.covariance)), (old.mean, old.covariance))
        self.assertEqual((t.entropy, t.azimuth, t.range, t.most_probable, t.front_back_resolved),
                         (-1.5, 1.8, 1.03, 0, False))

    def test_binloc_msgs_exports_the_rule_to_rosbag(self):
        plugins = subprocess.run(['rospack', 'plugins', '--attrib=migration_rule_file', 'rosbag'],
                                 capture_output=True, text=True, check=True).stdout.split('\n')
        self.assertIn('binloc_msgs migration_rules/Posterior_tracks.bmr', plugins)


if __name__ == '__main__':
    unittest.main()
