"""How a closed-loop run ended against the ground truth: the one definition the tests, the demo's
grader (scripts/grade_run) and evaluate_live use. The executive only drives and says where the
belief ended; `localized` there is the node's localization_state (core/belief/pose_report.h), the one
localised rule. The bounds are config/grading.yaml's, which src/paper/evaluation.cpp's offline runs
use too (GradingBounds, checked against the file by test_config)."""
import math
import os
import subprocess

import yaml


def config_dir():
    """The package's config folder: the source tree's, or the installed share folder's."""
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config")
    if os.path.isfile(os.path.join(here, "grading.yaml")):
        return here
    return subprocess.check_output(["rospack", "find", "da_bsp_planner"], text=True).strip() + "/config"


def load_bounds(folder=None):
    with open(os.path.join(folder or config_dir(), "grading.yaml")) as f:
        g = yaml.safe_load(f)
    with open(os.path.join(folder or config_dir(), "da_bsp_planner.yaml")) as f:
        node = yaml.safe_load(f)
    return g["found_distance"], g["wrong_distance"], node["localized_weight"], node["localized_sigma_xy"]


FOUND_DISTANCE, WRONG_DISTANCE, LOCALIZED_WEIGHT, LOCALIZED_SIGMA_XY = load_bounds()


def grade(outcome, truth_floor, truth_x, truth_y):
    """outcome: the executive's (floor, x, y, localized); returns found and confident_wrong."""
    off = math.hypot(outcome["x"] - truth_x, outcome["y"] - truth_y)
    localized = bool(outcome.get("localized"))
    found = localized and outcome["floor"] == truth_floor and off < FOUND_DISTANCE
    wrong = localized and (outcome["floor"] != truth_floor or off > WRONG_DISTANCE)
    return {"found": found, "confident_wrong": wrong, "true_floor": truth_floor, "true_x": truth_x, "true_y": truth_y}


def describe(g):
    return "found" if g["found"] else "CONFIDENT AND WRONG" if g["confident_wrong"] else "NOT found"
