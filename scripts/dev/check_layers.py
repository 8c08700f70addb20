#!/usr/bin/python3
"""The core's stages are layered: common < belief < models < world < laser < inference < planning
(sim beside). No file of the core includes a later stage, the paper library or the ROS layer, so that
the folder names tell where a scan goes. Exits 1 naming each include that runs backwards.
Usage: python3 check_layers.py [REPO]"""
import argparse
import glob
import os
import re
import sys

ORDER = ["common", "belief", "models", "world", "laser", "inference", "planning", "sim"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("repo", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    root = parser.parse_args().repo
    rank = {s: i for i, s in enumerate(ORDER)}
    files = glob.glob(os.path.join(root, "include/da_bsp_planner/core/*/*.h")) + glob.glob(os.path.join(root, "src/core/*/*.cpp"))
    bad = []
    for f in sorted(files):
        stage = os.path.basename(os.path.dirname(f))
        if stage not in rank:
            bad.append("%s: %s is not a stage of %s" % (f, stage, ORDER))
            continue
        for line in open(f):
            m = re.match(r'#include "da_bsp_planner/([a-z_]+)/(?:([a-z_]+)/)?', line)
            if not m:
                continue
            if m.group(1) != "core":
                bad.append("%s includes %s (the core includes only the core)" % (f, line.strip()))
            elif rank.get(m.group(2), -1) > rank[stage]:
                bad.append("%s (%s) includes the later stage %s" % (f, stage, m.group(2)))
    for b in bad:
        print(b)
    print("check_layers: %d files, %d includes running backwards" % (len(files), len(bad)))
    return 1 if bad or not files else 0


if __name__ == "__main__":
    sys.exit(main())
