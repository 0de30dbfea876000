#!/usr/bin/env python3
"""check_dependencies.py on small made-up clones: it finds each kind of disagreement between what
a package uses, what its package.xml declares and what debian-packages.txt installs, and it
passes a clone where they agree."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_dependencies  # noqa: E402

PACKAGE_XML = '''<?xml version="1.0"?>
<package format="2">
  <name>demo</name>
  <version>0.1.0</version>
  <description>demo</description>
  <maintainer email="a@b.org">a</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
%s
</package>
'''
CMAKE = 'find_package(catkin REQUIRED COMPONENTS roscpp)\nfind_package(Eigen3 REQUIRED)\n'
BOOKWORM = 'catkin: [catkin]\nroscpp: [libroscpp-dev]\neigen: [libeigen3-dev]\npython3-numpy: [python3-numpy]\n' \
           'python3-can: [python3-can]\n'
OURS = 'libmysofa:\n  debian: [libmysofa-dev]\n'
DEBIAN = 'catkin\nlibroscpp-dev\nlibeigen3-dev\npython3-numpy\n# workspace tools: scripts\nccache\n'
DEPENDS = '  <depend>roscpp</depend>\n  <depend>eigen</depend>\n  <exec_depend>python3-numpy</exec_depend>'


def clone(root, depends=DEPENDS, debian=DEBIAN, script='import numpy\n', cpp='#include <ros/ros.h>\n'):
    pkg = os.path.join(root, 'catkin_ws', 'src', 'demo')
    for d in (pkg, os.path.join(root, 'rosdep'), os.path.join(root, 'test')):
        os.makedirs(d, exist_ok=True)
    files = {os.path.join(pkg, 'package.xml'): PACKAGE_XML % depends, os.path.join(pkg, 'CMakeLists.txt'): CMAKE,
             os.path.join(pkg, 'tool.py'): script, os.path.join(pkg, 'node.cpp'): cpp,
             os.path.join(root, 'rosdep', 'bookworm.yaml'): BOOKWORM,
             os.path.join(root, 'rosdep', 'binloc.yaml'): OURS, os.path.join(root, 'debian-packages.txt'): debian}
    for path, text in files.items():
        with open(path, 'w') as f:
            f.write(text)
    return check_dependencies.check(root)[0]


class CheckDependencies(unittest.TestCase):
    def run_on(self, **kwargs):
        with tempfile.TemporaryDirectory() as root:
            return clone(root, **kwargs)

    def test_a_clone_whose_lists_agree_passes(self):
        self.assertEqual(self.run_on(), [])

    def test_an_import_that_package_xml_does_not_declare_is_named_with_its_file(self):
        problems = self.run_on(script='import numpy\nimport scipy.signal\n',
                               depends=DEPENDS.replace('python3-numpy', 'python3-scipy'))
        self.assertTrue(any('uses python3-numpy' in p and 'tool.py' in p for p in problems), problems)

    def test_a_declared_key_that_nothing_uses_is_named(self):
        problems = self.run_on(depends=DEPENDS + '\n  <exec_depend>python3-can</exec_depend>',
                               debian=DEBIAN.replace('catkin\n', 'catkin\npython3-can\n'))
        self.assertEqual(problems, ['demo declares python3-can in package.xml but nothing in the package uses it: '
                                    'remove it'])

    def test_an_include_of_an_undeclared_ros_package_is_named(self):
        problems = self.run_on(depends=DEPENDS.replace('roscpp', 'rospy'))
        self.assertTrue(any('uses roscpp' in p for p in problems), problems)

    def test_a_declared_package_that_the_debian_list_lacks_is_named(self):
        problems = self.run_on(debian=DEBIAN.replace('libeigen3-dev\n', ''))
        self.assertEqual(problems, ['debian-packages.txt lacks libeigen3-dev, which eigen (demo) needs: add it'])

    def test_a_listed_package_that_no_package_declares_is_named_unless_it_is_a_workspace_tool(self):
        problems = self.run_on(debian=DEBIAN.replace('catkin\n', 'catkin\nlibtopic-tools-dev\n'))
        self.assertEqual(len(problems), 1)
        self.assertIn('installs libtopic-tools-dev', problems[0])
        self.assertEqual(self.run_on(debian=DEBIAN + 'libtopic-tools-dev\n'), [])

    def test_a_key_without_a_debian_package_is_named(self):
        problems = self.run_on(depends=DEPENDS + '\n  <exec_depend>no_such_key</exec_depend>',
                               script='import numpy\nimport no_such_key\n')
        self.assertTrue(any('no_such_key resolves to no Debian package' in p for p in problems), problems)


if __name__ == '__main__':
    unittest.main()
