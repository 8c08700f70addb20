#!/usr/bin/python3
"""rostest (calibration.test): the weights are honest on the real robot bag. The Olin bag
(recordings/macfirst_floor_take_2.bag) is converted to a CARMEN log, tracked for its truth, and
`calibrate` draws global localizations and DA updates from its scans as a SICK-like laser sees them
(180 degrees, 8 m): with the configured tempering no heaviest hypothesis weighs more than 0.9 while
wrong, and the ECE is within a loose bound; with every return independent (effective_beams 0, the
model before the tempering) confident-wrong outcomes appear, so the check can fail. The Intel Research
Lab's later half in a map of its first half (calibrate's intel-split, every held scan) keeps its
pooled ECE within the per-building target: a map that never saw every room, where the truth's returns
reach into its unknown cells (unmapped_hit_share; at 0 it reads 0.066, its global claims 0.100)."""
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
# intel-split, 376 held scans, the default seed: pooled 0.039 (0.033-0.039 at seeds 1-3; exactly
# calibrated claims read up to 0.029), global claims 0.065 (seed-free). With unmapped_hit_share 0:
# 0.066 and 0.100 (docs/calibration.md).
SPLIT_TRIALS = 400
SPLIT_POOLED_BOUND = 0.05
SPLIT_GLOBAL_BOUND = 0.08


def binary(name):
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project=PKG, path=name, first_match_only=True)
    if not found:
        raise RuntimeError("cannot find %s in the workspace" % name)
    return found[0]


class TestCalibration(unittest.TestCase):
    def recording(self, name):
        """The shared data's recordings/<name>: under CI=true its absence fails, else it skips."""
        shared = os.environ.get("DA_BSP_SHARED_DATA", "")
        path = os.path.join(shared, "recordings", name)
        if not shared or not os.path.exists(path):
            if os.environ.get("CI") == "true":
                self.fail("CI=true and no shared data (DA_BSP_SHARED_DATA=%r): %s is not there" % (shared, name))
            self.skipTest("no shared data (DA_BSP_SHARED_DATA=%r): %s is not there" % (shared, name))
        return shared, path

    def test_olin_bag_weights_are_honest(self):
        root = rospkg.RosPack().get_path(PKG)
        _, bag = self.recording("macfirst_floor_take_2.bag")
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

    def test_intel_split_weights_are_honest_where_the_map_never_saw(self):
        root = rospkg.RosPack().get_path(PKG)
        shared, _ = self.recording("intel-corrected.log.gz")
        result = os.path.join(tempfile.mkdtemp(), "intel-split.json")
        subprocess.check_call([binary("calibrate"), "--data", "intel-split", "--trials", str(SPLIT_TRIALS), "--crop", "180,8",
                               "--root", root, "--shared", shared, "--json", result])
        with open(result) as f:
            out = json.load(f)
        print("[calibration] intel-split: %s" % out)
        self.assertLessEqual(out["calibration_ece_intel-split"], SPLIT_POOLED_BOUND)
        self.assertLessEqual(out["calibration_ece_gl_intel-split"], SPLIT_GLOBAL_BOUND)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_calibration", TestCalibration, sys.argv)
