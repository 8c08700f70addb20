#!/usr/bin/python3
"""Collects the figures the unit tests record (gtest properties figure_<name>, test_helpers.h's
recordFigure) from the JUnit XML files under RESULTS into one flat JSON object.

usage: test_figures.py RESULTS_DIR OUT.json"""
import glob
import json
import os
import sys
import xml.etree.ElementTree as ET


def main(results, out):
    figures = {}
    for path in sorted(glob.glob(os.path.join(results, "**", "*.xml"), recursive=True)):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            continue  # not this script's to judge: catkin_test_results reports it
        for prop in root.iter("property"):
            name = prop.get("name", "")
            if name.startswith("figure_"):
                figures[name[len("figure_"):]] = float(prop.get("value"))
    with open(out, "w") as f:
        json.dump(figures, f, indent=2, sort_keys=True)
    print("test_figures: %d figures in %s" % (len(figures), out))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
