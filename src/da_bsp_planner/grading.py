"""How a closed-loop run ended against the ground truth: the one definition the tests, the demo's
grader (scripts/grade_run) and evaluate_live use. The executive only drives and says where the
belief ended; `localized` there is the node's localization_state (core/belief/pose_report.h), the one
localised rule. src/paper/evaluation.cpp grades the offline runs with the same bounds (kFoundDistance,
kWrongDistance) and the same localised rule."""
import math

FOUND_DISTANCE = 0.5  # [m] localised within this of the truth, on its floor: found
WRONG_DISTANCE = 1.0  # [m] localised farther than this, or on another floor: confident and wrong


def grade(outcome, truth_floor, truth_x, truth_y):
    """outcome: the executive's (floor, x, y, localized); returns found and confident_wrong."""
    off = math.hypot(outcome["x"] - truth_x, outcome["y"] - truth_y)
    localized = bool(outcome.get("localized"))
    found = localized and outcome["floor"] == truth_floor and off < FOUND_DISTANCE
    wrong = localized and (outcome["floor"] != truth_floor or off > WRONG_DISTANCE)
    return {"found": found, "confident_wrong": wrong, "true_floor": truth_floor, "true_x": truth_x, "true_y": truth_y}


def describe(g):
    return "found" if g["found"] else "CONFIDENT AND WRONG" if g["confident_wrong"] else "NOT found"
