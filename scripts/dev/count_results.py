#!/usr/bin/python3
"""Counts the test cases of every JUnit XML under a folder and prints "N passed, N failed".

Exits 1 when any case failed or errored, or when no test ran at all."""
import argparse
import os
import sys
import xml.etree.ElementTree as ET


def main(root):
    passed = failed = skipped = 0
    for folder, _, files in os.walk(root):
        for name in sorted(files):
            if not name.endswith(".xml"):
                continue
            path = os.path.join(folder, name)
            try:
                tree = ET.parse(path)
            except ET.ParseError:
                print("unreadable test result %s" % path)
                failed += 1
                continue
            cases = list(tree.getroot().iter("testcase"))
            if not cases:  # a test binary that crashed before writing any case
                failed += 1
                print("no test cases in %s" % path)
            for case in cases:
                if case.find("failure") is not None or case.find("error") is not None:
                    failed += 1
                elif case.find("skipped") is not None or case.get("status") == "notrun":
                    skipped += 1
                else:
                    passed += 1
    if passed + failed == 0:
        failed = 1
        print("no test ran")
    print("%d passed, %d failed" % (passed, failed) + (", %d skipped" % skipped if skipped else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("root", nargs="?", default="build/ws/build/test_results", help="the folder of JUnit XML files")
    sys.exit(main(parser.parse_args().root))
