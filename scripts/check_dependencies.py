#!/usr/bin/env python3
"""Checks that binloc's dependencies are declared once and installed once (README "Installing"):
every dependency a package uses (a CMake find_package or component, a C++ include, a Python
import, a launch file's pkg= or $(find), a program it runs) is declared in its package.xml by its
rosdep key; every declared key is used; and debian-packages.txt installs exactly the Debian
packages of the declared keys (rosdep/bookworm.yaml and rosdep/binloc.yaml resolve them), besides
its section of workspace tools. Exit 1 with one line per problem and its remedy.

  check_dependencies.py [--root DIR]       DIR: the clone (default: this script's ..)"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

import yaml

DEPEND_TAGS = ('buildtool_depend', 'build_depend', 'build_export_depend', 'exec_depend', 'depend', 'test_depend',
               'run_depend', 'buildtool_export_depend', 'doc_depend')
# The header of debian-packages.txt's section of tools that scripts/, bench/ and fuzz/ use outside
# the catkin packages: no package.xml declares them.
TOOLS_SECTION = '# workspace tools'
# Keys that a package uses without naming them in a file: catkin's own machinery.
IMPLICIT = {'catkin', 'message_runtime', 'python3-nose', 'rosunit', 'gtest'}

# How a use is spelled -> the rosdep key.
CMAKE_PACKAGES = {'Eigen3': 'eigen', 'yaml-cpp': 'yaml-cpp', 'ALSA': 'libasound2-dev', 'Boost': 'libboost-dev',
                  'benchmark': 'benchmark', 'PkgConfig': 'pkg-config', 'rostest': 'rostest', 'catkin': 'catkin',
                  'pluginlib': 'pluginlib', 'CLI11': 'cli11', 'nlohmann_json': 'nlohmann-json-dev'}
PKG_CONFIG_MODULES = {'libmysofa': 'libmysofa', 'fftw3': 'libfftw3', 'sndfile': 'libsndfile1-dev',
                      'samplerate': 'libsamplerate'}
CMAKE_PROGRAMS = {'lcm-gen': 'liblcm-bin'}
LINKS_LCM = re.compile(r'target_link_libraries\([^)]*\blcm\b')
# Uses that package.xml cannot declare, with the reason: a test_depend on a package that depends
# on this one would be a cycle in catkin build's order.
UNDECLARABLE = {('binloc_core', 'binloc_drivers'):
                'test/ros/audio_gap.test loads binloc_drivers/TestSignalNodelet (a reverse dependency)'}
HEADERS = {'Eigen': 'eigen', 'unsupported': 'eigen', 'yaml-cpp': 'yaml-cpp', 'alsa': 'libasound2-dev',
           'boost': 'libboost-dev', 'fftw3.h': 'libfftw3', 'sndfile.h': 'libsndfile1-dev',
           'samplerate.h': 'libsamplerate', 'mysofa.h': 'libmysofa', 'gtest': 'gtest', 'benchmark': 'benchmark',
           'lcm': 'liblcm-dev', 'ros': 'roscpp', 'binloc_lcm': 'binloc_msgs', 'CLI': 'cli11',
           'nlohmann': 'nlohmann-json-dev'}
PYTHON_MODULES = {'numpy': 'python3-numpy', 'scipy': 'python3-scipy', 'matplotlib': 'python3-matplotlib',
                  'h5py': 'python3-h5py', 'yaml': 'python3-yaml', 'can': 'python3-can',
                  'catkin_pkg': 'python3-catkin-pkg', 'rospkg': 'python3-rospkg', 'nose': 'python3-nose',
                  'tqdm': 'python3-tqdm'}
PROGRAMS = {r'\bXvfb\b': 'xvfb', r"\bimport -window\b|'import', '-display'": 'imagemagick', r'\barecord\b': 'alsa-utils',
            r'\bstress-ng\b': 'stress-ng', r'\bespeak-ng\b': 'espeak-ng', r"\brostopic (list|pub|echo)\b|'rostopic'": 'rostopic'}

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"/]+)(/)?', re.M)
PY_IMPORT = re.compile(r'(?:^|[;"\'])\s*(?:from\s+([A-Za-z_][\w]*)[\w.]*\s+import|import\s+([\w., ]+))', re.M)
LAUNCH_PKG = re.compile(r'\bpkg="([^"$]+)"|\$\(find ([^)\s]+)\)|\bload ([a-z_]+)/[A-Z]')
CMAKE_SET = re.compile(r'\bset\(\s*(\w+)\s+([^)]*)\)', re.S)
FIND_PACKAGE = re.compile(r'find_package\(\s*([\w-]+)([^)]*)\)', re.S)
PKG_CHECK = re.compile(r'pkg_check_modules\(\s*\w+([^)]*)\)', re.S)
FIND_PROGRAM = re.compile(r'find_program\(\s*\w+\s+([\w-]+)')
SOURCE_EXT = ('.cpp', '.h', '.hpp', '.cc', '.py', '.sh', '.launch', '.test', '.in', '.xml', '.txt', '.cmake')


def load_yaml(path):
    with open(path) as f:
        return yaml.safe_load(f) or {}


def declared_keys(package_xml):
    root = ET.parse(package_xml).getroot()
    return root.findtext('name').strip(), {e.text.strip() for tag in DEPEND_TAGS for e in root.iter(tag)}


def package_files(pkg_dir, extra_dirs):
    for top in [pkg_dir] + extra_dirs:
        for d, dirs, files in os.walk(top, followlinks=True):
            dirs[:] = [x for x in dirs if not x.startswith('.') and x not in ('build', 'devel', '__pycache__')]
            for f in files:
                if f.endswith(SOURCE_EXT):
                    yield os.path.join(d, f)


def uses(path, text, ros_keys):
    """(key, where) for every dependency the file uses."""
    found = []
    name = os.path.basename(path)
    if name == 'CMakeLists.txt' or name.endswith('.cmake'):
        for m in FIND_PACKAGE.finditer(text):
            if m.group(1) in CMAKE_PACKAGES:
                found.append(CMAKE_PACKAGES[m.group(1)])
            if m.group(1) == 'catkin' and 'COMPONENTS' in m.group(2):
                lists = {v.group(1): v.group(2).split() for v in CMAKE_SET.finditer(text)}
                for word in m.group(2).split('COMPONENTS', 1)[1].split():
                    found += lists.get(word[2:-1], []) if word.startswith('${') else [word]
        for m in PKG_CHECK.finditer(text):
            found += [PKG_CONFIG_MODULES[w] for w in m.group(1).split() if w in PKG_CONFIG_MODULES]
        found += [CMAKE_PROGRAMS[m.group(1)] for m in FIND_PROGRAM.finditer(text) if m.group(1) in CMAKE_PROGRAMS]
        found += ['liblcm-dev'] if LINKS_LCM.search(text) else []
        found = [k for k in found if not k.startswith('$')]
    if name.endswith(('.cpp', '.h', '.hpp', '.cc')):
        for m in INCLUDE.finditer(text):
            head = m.group(1)
            if head in HEADERS and (m.group(2) or head.endswith('.h')):
                found.append(HEADERS[head])
            elif m.group(2) and head in ros_keys:
                found.append(head)
    if name.endswith(('.py', '.cpp', '.h', '.sh')):
        for m in PY_IMPORT.finditer(text):
            modules = [m.group(1)] if m.group(1) else [w.split('.')[0].split(' as ')[0].strip()
                                                       for w in m.group(2).split(',')]
            for mod in modules:
                if mod in PYTHON_MODULES:
                    found.append(PYTHON_MODULES[mod])
                elif mod in ros_keys:
                    found.append(mod)
    if name.endswith(('.launch', '.test', '.xml', '.in', '.sh', '.py')):
        for m in LAUNCH_PKG.finditer(text):
            found.append(m.group(1) or m.group(2) or m.group(3))
    if name == 'package.xml':  # the exports that another package reads (nodelet plugins, rosbag rules)
        export = ET.fromstring(text).find('export')
        found += [e.tag for e in (export if export is not None else [])]
    if name.endswith(('.sh', '.py', '.in', '.test', '.launch')):
        found += [key for pattern, key in PROGRAMS.items() if re.search(pattern, text)]
    return [(k, path) for k in found]


def debian_list(path):
    """(packages of the catkin packages, workspace tools), from debian-packages.txt: the tools are
    the lines after the TOOLS_SECTION comment, to the end."""
    packages, tools = [], []
    current = packages
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.lower().startswith(TOOLS_SECTION):
                current = tools
            elif line and not line.startswith('#'):
                current.append(line)
    return packages, tools


def check(root):
    problems = []
    src = os.path.join(root, 'catkin_ws', 'src')
    table = load_yaml(os.path.join(root, 'rosdep', 'bookworm.yaml'))
    ours = {k: v['debian'] for k, v in load_yaml(os.path.join(root, 'rosdep', 'binloc.yaml')).items()}
    packages = {}
    for d in sorted(os.listdir(src)):
        if os.path.isfile(os.path.join(src, d, 'package.xml')):
            name, keys = declared_keys(os.path.join(src, d, 'package.xml'))
            packages[name] = (os.path.join(src, d), keys)
    resolve = dict(table, **ours)
    ros_keys = set(resolve) | set(packages)
    # The system tests of the top-level test/ are binloc_system's (its CMakeLists registers them).
    extra = {'binloc_system': [os.path.join(root, 'test')]}
    wanted = {}
    for name, (pkg_dir, keys) in packages.items():
        used = {}
        for path in package_files(pkg_dir, extra.get(name, [])):
            with open(path, errors='replace') as f:
                for key, where in uses(path, f.read(), ros_keys):
                    used.setdefault(key, os.path.relpath(where, root))
        for key in sorted(set(used) - keys - {name} - {k for p, k in UNDECLARABLE if p == name}):
            problems.append('%s uses %s (%s) but its package.xml does not declare it: add a <depend>, '
                            '<exec_depend> or <test_depend> on %s' % (name, key, used[key], key))
        for key in sorted(keys - set(used) - IMPLICIT):
            problems.append('%s declares %s in package.xml but nothing in the package uses it: remove it' %
                            (name, key))
        for key in sorted(keys - set(packages)):
            if key not in resolve:
                problems.append('%s: rosdep key %s resolves to no Debian package: add it to rosdep/bookworm.yaml '
                                '(or to rosdep/binloc.yaml when upstream rosdep lacks it)' % (name, key))
            else:
                for deb in resolve[key]:
                    wanted.setdefault(deb, '%s (%s)' % (key, name))
    listed, tools = debian_list(os.path.join(root, 'debian-packages.txt'))
    for deb in sorted(set(wanted) - set(listed)):
        problems.append('debian-packages.txt lacks %s, which %s needs: add it' % (deb, wanted[deb]))
    for deb in sorted(set(listed) - set(wanted)):
        problems.append('debian-packages.txt installs %s, which no package.xml declares: declare its rosdep key '
                        'where it is used, move it under "%s" if only scripts/ use it, or remove it' %
                        (deb, TOOLS_SECTION))
    return problems, len(packages), len(listed) + len(tools)


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('--root', default=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
    args = p.parse_args()
    problems, n_packages, n_debian = check(os.path.abspath(args.root))
    for line in problems:
        print('dependencies: ' + line)
    print('dependencies: %d packages, %d Debian packages: %s' %
          (n_packages, n_debian, 'consistent' if not problems else '%d problems' % len(problems)))
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
