#!/usr/bin/python3
# pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
# SPDX-License-Identifier: BSD-3-Clause
"""Check package.xml (ROS package format 3) with catkin_pkg.

Usage: /usr/bin/python3 test/test_package_xml.py [path/to/package.xml]

Without an argument the package.xml next to this script's parent directory
(the repository root) is checked. The project's CMakeLists.txt is looked up
in the directory that holds package.xml.

Needs catkin_pkg (Debian: python3-catkin-pkg, installed for /usr/bin/python3).
Prints 'package.xml OK' and exits 0 on success; prints every problem found and
exits 1 on failure; exits 2 when it cannot run at all.
"""

import os
import re
import sys

EXPECTED_NAME = "pcl_gamma"
EXPECTED_FORMAT = 3
EXPECTED_BUILD_TYPE = "cmake"
EXPECTED_LICENSES = ["BSD-3-Clause"]
SCHEMA_LINE = 'href="http://download.ros.org/schema/package_format3.xsd"'

# rosdep keys: dependency kind (catkin_pkg attribute) -> keys that must be there.
# A <depend> fills build_depends, build_export_depends and exec_depends.
EXPECTED_DEPENDS = {
    "buildtool_depends": ["cmake"],
    "build_depends": ["libpcl-all-dev", "eigen", "boost"],
    "exec_depends": ["libpcl-all-dev", "eigen", "boost"],
    "test_depends": ["gtest"],
}

PROJECT_VERSION_RE = re.compile(
    r"^\s*project\s*\(\s*" + EXPECTED_NAME + r"\b[^)]*?\bVERSION\s+([0-9]+(?:\.[0-9]+)*)",
    re.IGNORECASE | re.MULTILINE | re.DOTALL,
)


def die(message):
    print("test_package_xml: " + message, file=sys.stderr)
    sys.exit(2)


def cmake_project_version(cmakelists):
    """Return the VERSION of project(pcl_gamma ...) in CMakeLists.txt, or None."""
    with open(cmakelists, encoding="utf-8") as f:
        text = f.read()
    # Drop comments so that a commented-out project() line cannot match.
    text = re.sub(r"#[^\n]*", "", text)
    m = PROJECT_VERSION_RE.search(text)
    return m.group(1) if m else None


def main(argv):
    try:
        from catkin_pkg.package import InvalidPackage, parse_package
    except ImportError as e:
        die(
            "cannot import catkin_pkg (%s) with %s. Run this script with /usr/bin/python3 "
            "and install Debian's python3-catkin-pkg." % (e, sys.executable)
        )

    if len(argv) > 2:
        die("usage: %s [path/to/package.xml]" % argv[0])
    if len(argv) == 2:
        path = argv[1]
    else:
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "package.xml")
    path = os.path.abspath(path)
    if not os.path.isfile(path):
        die("no such file: %s" % path)
    root = os.path.dirname(path)

    errors = []

    with open(path, encoding="utf-8") as f:
        raw = f.read()
    if SCHEMA_LINE not in raw:
        errors.append("missing the <?xml-model %s ...?> line for format 3" % SCHEMA_LINE)

    warnings = []
    try:
        package = parse_package(path, warnings=warnings)
        package.validate(warnings=warnings)
    except InvalidPackage as e:
        print("FAIL: %s does not validate:\n  %s" % (path, e), file=sys.stderr)
        return 1
    except Exception as e:  # malformed XML and the like
        print("FAIL: cannot parse %s: %s: %s" % (path, type(e).__name__, e), file=sys.stderr)
        return 1
    for w in warnings:
        errors.append("catkin_pkg warning: %s" % w)

    if package.name != EXPECTED_NAME:
        errors.append("name is %r, expected %r" % (package.name, EXPECTED_NAME))
    if package.package_format != EXPECTED_FORMAT:
        errors.append("format is %r, expected %r" % (package.package_format, EXPECTED_FORMAT))
    try:
        build_type = package.get_build_type()
    except InvalidPackage as e:
        build_type = "<%s>" % e
    if build_type != EXPECTED_BUILD_TYPE:
        errors.append("build_type is %r, expected %r" % (build_type, EXPECTED_BUILD_TYPE))
    licenses = [str(lic) for lic in package.licenses]
    if licenses != EXPECTED_LICENSES:
        errors.append("license is %r, expected %r" % (licenses, EXPECTED_LICENSES))

    cmakelists = os.path.join(root, "CMakeLists.txt")
    if not os.path.isfile(cmakelists):
        errors.append("no CMakeLists.txt next to package.xml (%s)" % cmakelists)
    else:
        cmake_version = cmake_project_version(cmakelists)
        if cmake_version is None:
            errors.append("no project(%s VERSION x.y.z) in %s" % (EXPECTED_NAME, cmakelists))
        elif package.version != cmake_version:
            errors.append(
                "version is %r but CMakeLists.txt says project(%s VERSION %s)"
                % (package.version, EXPECTED_NAME, cmake_version)
            )

    for kind, keys in EXPECTED_DEPENDS.items():
        present = {d.name for d in getattr(package, kind)}
        missing = [k for k in keys if k not in present]
        if missing:
            errors.append("%s lacks %s" % (kind, ", ".join(missing)))

    if errors:
        print("FAIL: %s:" % path, file=sys.stderr)
        for e in errors:
            print("  - " + e, file=sys.stderr)
        return 1
    print("package.xml OK")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
