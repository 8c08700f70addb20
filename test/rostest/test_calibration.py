#!/usr/bin/python3
"""rostest (calibration.test): the weights are honest on the real robot bag. The Olin bag
(recordings/macfirst_floor_take_2.bag) is converted to a CARMEN log, tracked for its truth, and
`calibrate` draws global localizations and DA updates from its scans as a SICK-like laser sees them
(180 degrees, 8 m): with the configured tempering no heaviest hypothesis weighs more than 0.9 while
wrong, and the ECE is within a loose bound; with every return independent (effective_beams 0, the
model before the tempering) confident-wrong outcomes appear, so the check can fail."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import rospkg
import rostest

PKG = "da_bsp_planner"
TRIALS = 30
# The pooled ECE of 30 of Olin's updates (both kinds of claim, one diagram) read 0.065-0.124 at seeds
# 1-5, where exactly calibrated claims read up to 0.142-0.154 (their 95th percentile): a small sample
# reads high. The untempered control reads 0.42.
ECE_BOUND = 0.16


def binary(name):
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project=PKG, path=name, first_match_only=True)
    if not found:
        raise RuntimeError("cannot find %s in the workspace" % name)
    return found[0]


class TestCalibration(unittest.TestCase):
    def test_olin_bag_weights_are_honest(self):
        root = rospkg.RosPack().get_path(PKG)
        shared = os.environ.get("DA_BSP_SHARED_DATA", "")
        bag = os.path.join(shared, "recordings", "macfirst_floor_take_2.bag")
        if not shared or not os.path.exists(bag):
            if os.environ.get("CI") == "true":
                self.fail("CI=true and no shared data (DA_BSP_SHARED_DATA=%r): the real bag is not there" % shared)
            self.skipTest("no shared data (DA_BSP_SHARED_DATA=%r): the real bag is not there" % shared)
        tmp = tempfile.mkdtemp()
        log = os.path.join(tmp, "olin.log")
        subprocess.check_call(["/usr/bin/python3", os.path.join(root, "scripts", "bag_to_carmen"), bag, log])
        out = {}
        for name, beams in (("configured", []), ("independent", ["--effective-beams", "0"])):
            result = os.path.join(tmp, name + ".json")
            subprocess.check_call([binary("calibrate"), "--data", "olin", "--olin-log", log, "--trials", str(TRIALS),
                                   "--crop", "180,8", "--root", root, "--json", result] + beams)
            with open(result) as f:
                out[name] = json.load(f)
            print("[calibration] olin, %s: %s" % (name, out[name]))
        configured, independent = out["configured"], out["independent"]
        self.assertEqual(configured["confident_wrong_gl_olin"], 0)
        self.assertLessEqual(configured["calibration_ece_olin"], ECE_BOUND)
        # The check has teeth: the untempered model is confidently wrong on the same scans.
        self.assertGreater(independent["confident_wrong_gl_olin"] + independent["confident_wrong_update_olin"], 0)
        self.assertGreater(independent["calibration_ece_olin"], ECE_BOUND)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_calibration", TestCalibration, sys.argv)
