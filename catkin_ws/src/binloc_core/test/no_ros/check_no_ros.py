#!/usr/bin/env python3
"""Fails when a build read a ROS header or links a ROS library (the core's build without ROS).

    check_no_ros.py --source-dir PACKAGE_DIR PATH...

PATH: build folders (searched for the compiler's dependency files, *.o.d, and for programs and
shared libraries) or single files of either kind.

"It compiled without catkin" proves nothing on Debian: the ROS headers are in /usr/include, so an
#include <ros/time.h> compiles with no ROS include directory at all. So every header the compiler
read (the dependency files CMake has GCC write with -MD) and every library a built program needs
(its DT_NEEDED entries, resolved by ldd) is traced to the Debian package that ships it
(dpkg's file lists) and to that package's source. Each must be the toolchain's or one of the core's
dependencies (ALLOWED_SOURCES); a file of the package's own tree must be outside its ROS parts.
Anything else fails with its package named: ros-*, ros2-* (ROS), and any file no package ships
(a catkin devel space's generated headers, a hand-installed library).
"""
import argparse
import os
import re
import subprocess
import sys

# Debian source packages the ROS-free core may read headers from or link: the toolchain, then
# the libraries of README "Without ROS" (eigen3 ... googletest, benchmark for the benchmarks).
ALLOWED_SOURCES = [r"glibc", r"gcc-\d+", r"linux", r"eigen3", r"fftw3", r"libsndfile", r"libsamplerate",
                   r"yaml-cpp", r"libmysofa", r"boost\d+\.\d+", r"googletest", r"benchmark", r"cli11",
                   r"nlohmann-json3"]
# The package's own ROS code: the nodelet shell and its rostests, and binloc_replay's bag reader.
ROS_PARTS = ["ros/", "test/ros/", "tools/binloc_replay/bag_recording.cpp"]


def dependency_files(paths):
    for path in paths:
        if os.path.isfile(path):
            if path.endswith(".o.d"):
                yield path
            continue
        for root, _, names in os.walk(path):
            yield from (os.path.join(root, n) for n in names if n.endswith(".o.d"))


def headers_read(depfile):
    """The files a dependency file lists, absolute. GCC writes them relative to the compiler's
    working directory (ccache's base_dir makes them relative), CMake's target folder's parent."""
    with open(depfile) as f:
        text = f.read().replace("\\\n", " ")
    cwd = depfile[: depfile.index(os.sep + "CMakeFiles" + os.sep)]
    words = text.split()
    return [os.path.abspath(os.path.join(cwd, w)) for w in words if not w.endswith(":")]


def is_elf(path):
    with open(path, "rb") as f:
        return f.read(4) == b"\x7fELF"


def binaries(paths):
    for path in paths:
        candidates = [path] if os.path.isfile(path) else \
            [os.path.join(r, n) for r, _, names in os.walk(path) for n in names]
        for c in candidates:
            if not c.endswith((".o", ".a")) and os.path.isfile(c) and not os.path.islink(c) and \
                    (os.access(c, os.X_OK) or ".so" in os.path.basename(c)) and is_elf(c):
                yield c


def libraries_needed(binary):
    """The shared libraries the binary names itself (DT_NEEDED), as the paths ldd resolves."""
    dynamic = subprocess.run(["readelf", "-d", binary], capture_output=True, text=True, check=True).stdout
    needed = set(re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", dynamic))
    resolved = {}
    for line in subprocess.run(["ldd", binary], capture_output=True, text=True).stdout.splitlines():
        m = re.match(r"\s*(\S+) => (\S+)", line)
        if m and m.group(1) in needed:
            resolved[m.group(1)] = os.path.abspath(m.group(2)) if m.group(2) != "not" else None
    return [resolved.get(n) or n + " (not found by ldd)" for n in sorted(needed)]


def owning_packages(files):
    """file -> Debian binary package, for the files a package ships, from dpkg's file lists
    (dpkg-query -S is one database scan per file: minutes for a build's headers). usr-merged
    /lib and /usr/lib are the same folders; a package's list may name either."""
    wanted = {}
    for f in files:
        wanted[f] = f
        for a, b in (("/usr/lib/", "/lib/"), ("/lib/", "/usr/lib/")):
            if f.startswith(a):
                wanted[b + f[len(a):]] = f
    owner = {}
    info = "/var/lib/dpkg/info"
    for name in sorted(os.listdir(info)):
        if name.endswith(".list"):
            with open(os.path.join(info, name), errors="replace") as lst:
                for line in lst:
                    f = wanted.get(line.rstrip("\n"))
                    if f is not None:
                        owner.setdefault(f, name[: -len(".list")].split(":")[0])
    return owner


def source_packages(packages):
    out = subprocess.run(["dpkg-query", "-W", "-f", "${Package}\t${source:Package}\n"] + sorted(packages),
                         capture_output=True, text=True, check=True).stdout
    return dict(line.split("\t") for line in out.splitlines())


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--source-dir", required=True, help="the package's folder (binloc_core)")
    parser.add_argument("paths", nargs="+")
    args = parser.parse_args()
    source_dir = os.path.abspath(args.source_dir) + os.sep

    read_by = {}  # file -> the first dependency file that lists it
    depfiles = list(dependency_files(args.paths))
    for d in depfiles:
        for h in headers_read(d):
            read_by.setdefault(h, d)
    linked_by = {}
    programs = list(binaries(args.paths))
    for b in programs:
        for lib in libraries_needed(b):
            linked_by.setdefault(lib, b)
    if not depfiles:
        sys.exit("check_no_ros: no dependency file (*.o.d) under %s: build first (CMake >= 3.20 with GCC "
                 "writes them)" % " ".join(args.paths))

    # This build's own files (its libraries when shared) are checked themselves.
    built_here = tuple(os.path.abspath(p) + os.sep for p in args.paths if os.path.isdir(p))
    problems, own, outside = [], 0, []
    for f in sorted(set(read_by) | set(linked_by)):
        if f.startswith(source_dir):
            own += 1
            if any(f[len(source_dir):].startswith(p) for p in ROS_PARTS):
                problems.append((f, "the package's ROS code"))
        elif not f.startswith(built_here):
            outside.append(f)
    owner = owning_packages(outside)
    source = source_packages(set(owner.values())) if owner else {}
    allowed = re.compile("(%s)$" % "|".join(ALLOWED_SOURCES))
    used = set()
    for f in outside:
        if f not in owner:
            problems.append((f, "no Debian package ships it"))
            continue
        src = source.get(owner[f], owner[f])
        used.add(src)
        if not allowed.match(src):
            problems.append((f, "from %s (source %s)%s" % (owner[f], src, ": ROS" if src.startswith(("ros-", "ros2-")) else "")))

    for f, why in problems:
        user = read_by.get(f) or linked_by.get(f)
        kind = "read by" if f in read_by else "linked by"
        print("check_no_ros: %s: %s, %s %s" % (f, why, kind, user))
    if problems:
        sys.exit("check_no_ros: %d file(s) outside the ROS-free core's dependencies; keep ROS code in ros/ "
                 "or under if(BINLOC_ROS), or add a new non-ROS dependency to ALLOWED_SOURCES" % len(problems))
    print("check_no_ros: %d compiled files read %d files of this package and %d headers of the Debian sources "
          "%s; %d programs link %d libraries of them: no ROS" % (
              len(depfiles), own, len(set(outside) - set(linked_by)), " ".join(sorted(used)), len(programs),
              len(set(outside) & set(linked_by))))


if __name__ == "__main__":
    main()
