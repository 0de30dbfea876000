#!/usr/bin/env python3
"""Who may drive the robot (issue 19): ROS 1 and LCM have no authentication, so the simulation
binds every node to loopback (ROS_IP and ROS_HOSTNAME = 127.0.0.1 in sim.launch, read with
roslaunch's own loader, so an <env> that does not reach a node fails here), robot.launch leaves
them to the robot's network setup, and every LCM URL the project builds has ttl=0 (its
multicast stays on the host)."""
import os
import re
import unittest

import roslaunch.config
import roslaunch.xmlloader

ROOT = os.path.realpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', '..'))
LAUNCH = os.path.join(ROOT, 'launch')
CODE = ('.cpp', '.h', '.py', '.sh', '.launch', '.test', '.yaml', '.in')
LCM_URL = re.compile('udpm' + r'://[^\s"\'<>]*')  # split: this file holds no URL itself


def nodes(name, *args):
    os.environ.setdefault('BINLOC_ALSA_CONFIG_PATH', '/dev/null')  # sim.launch reads it
    config = roslaunch.config.ROSLaunchConfig()
    roslaunch.xmlloader.XmlLoader().load(os.path.join(LAUNCH, name), config, argv=list(args), verbose=False)
    return {n.namespace + n.name: dict(n.env_args) for n in config.nodes}


class LaunchLoopback(unittest.TestCase):
    def test_every_node_of_the_simulation_is_bound_to_loopback(self):
        found = nodes('sim.launch', 'record:=/tmp/x.bag', 'headless:=false', 'iso_itd:=true')
        self.assertIn('/binloc/neck', found)
        self.assertIn('/record', found)  # every optional node is in this reading
        for name, env in found.items():
            self.assertEqual(env.get('ROS_IP'), '127.0.0.1', name)
            self.assertEqual(env.get('ROS_HOSTNAME'), '127.0.0.1', name)

    def test_the_robot_launch_leaves_the_network_to_the_robot(self):
        found = nodes('robot.launch')
        self.assertIn('/binloc/neck', found)
        for name, env in found.items():
            self.assertNotIn('ROS_IP', env, name)
            self.assertNotIn('ROS_HOSTNAME', env, name)


class LcmTtl(unittest.TestCase):
    def test_every_lcm_url_the_project_builds_keeps_multicast_on_the_host(self):
        urls = []
        for top in ('scripts', 'launch', 'catkin_ws/src', 'bench', 'test'):
            for d, _, files in os.walk(os.path.join(ROOT, top)):
                for f in files:
                    if f.endswith(CODE):
                        with open(os.path.join(d, f), errors='replace') as text:
                            urls += [(os.path.join(d, f), u) for u in LCM_URL.findall(text.read())]
        self.assertTrue(urls, 'no LCM URL found: the search is broken')
        for path, url in urls:
            self.assertRegex(url, r'[?&]ttl=0(&|$)', '%s: %s (LCM multicast beyond this host)' % (path, url))


if __name__ == '__main__':
    unittest.main()
