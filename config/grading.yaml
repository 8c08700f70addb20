# How a run ends against the truth, in every evaluation: the C++ one (GradingBounds in
# include/da_bsp_planner/paper/evaluation.h; test_config checks this file against it) and the
# scripts' (src/da_bsp_planner/grading.py, scripts/evaluate_live, scripts/plot_active_localization).
# Localised is the node's localization_state: localized_weight and localized_sigma_xy in
# da_bsp_planner.yaml.
found_distance: 0.5  # [m] localised within this of the truth, on its floor: found
wrong_distance: 1.0  # [m] localised farther than this, or on another floor: confidently wrong
