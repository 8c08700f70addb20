# da_bsp_planner parameters (private namespace); the values are the code's defaults except where
# marked (test_config_defaults.cpp checks the core's). world and primitives are set by the launch file.
odom_frame: odom
base_frame: base_link
update_min_d: 0.2          # [m] translation that triggers an update (as AMCL's update_min_d)
update_min_a: 0.2          # [rad] rotation that triggers an update
transform_tolerance: 0.1   # [s] map->odom is stamped this far ahead
max_samples: 500           # plan_action refuses more simulated observations per primitive
max_plan_primitives: 64    # plan_action refuses requests naming more primitives
max_plan_updates: 20000  # plan_action refuses more simulated updates (samples x (C + ... + C^horizon))
plan_timeout: 5.0          # [s] a plan running longer fails with the reason
max_stamp_offset: 10.0     # [s] scans and odometry stamped farther from now are dropped (play bags with --clock)
odom_tolerance: 0.5        # [s] a scan stamped this far past the newest odometry takes its pose (farther: dropped); earlier ones are interpolated
particlecloud_size: 200    # poses drawn from the mixture (by weight) on particlecloud, for AMCL's RViz configs; 0: none
save_pose_rate: 0.0        # [Hz] write the pose to ~initial_pose_* / ~initial_cov_* for a restart, as AMCL (amcl_drop_in.launch: 0.5); 0: never
odom_timeout: 1.0          # [s] scans with no usable odometry for this long: the covariance grows with the gap (>= odom_tolerance) ...
unseen_speed: 1.0          # [m/s] ... as if the robot drove this fast unseen ...
unseen_yaw_rate: 1.0       # [rad/s] ... and turned this fast
max_odom_jump: 0.5         # [m] odometry moving more than this + max_odom_speed * dt between two messages
max_odom_speed: 3.0        # [m/s]  jumped: it is treated as a kidnap
fit_distance: 0.2          # [m] scan_fit counts the returns this close to the map's obstacles
# lost detection and recovery (BeliefTracker)
explained_smoothing: 0.3   # weight of the newest scan in the fast average of `explained` (0 noise .. 1 right pose)
explained_slow_smoothing: 0.05  # in the slow average (what this laser here usually gives)
lost_explained: 0.45       # the belief is lost below this fast average ...
explained_drop: 0.15       # ... or this far below the slow one
recover: true              # when lost, the scan's global hypotheses join the mixture
recovery_share: 0.5        # the weight they get
confirm_weight: 0.0         # a belief found by a search: the first time a place of it passes this, that scan is searched again (0: never; docs/realdata.md)
max_unrepresented: 0.1     # the weight of places a global search's cap left out above which the scan is searched again
recovery_cooldown: 5       # updates between two recoveries
mount_alarm_recoveries: 4  # this many recoveries within ...
mount_alarm_window: 50     # ... this many updates: the laser or its tf is likely wrong (diagnostics ERROR), recoveries back off (0 recoveries: never)
view_cell: 0.5             # [m] a return counts in the weights only where its cell of the odometry frame was not seen ...
view_memory: 100           # ... by the last this many updates (0 view_cell: every return of every scan counts)
look_alike_window: 10       # updates whose returns score each place (0: off) ...
look_alike_margin: 0.1      # ... a place within this of the best score (explained scale, 0 noise .. 1 right pose) ...
look_alike_floor: 0.15      # ... keeps this share of the heaviest place's weight: look-alikes an old map cannot tell apart stay ambiguous
# what pose, map->odom and localization_state report
mode_switch_margin: 0.1    # another mode must outweigh the reported one by this to take over (hysteresis)
localized_weight: 0.9      # localization_state is `localized` above this mode weight ...
localized_sigma_xy: 0.5    # [m] ... and below this position sigma of pose's covariance
initialpose_floor: 0       # floor of components given on initialpose
initial_sigma_xy: 0.3      # [m] std. dev. of initial components without one
initial_sigma_yaw: 0.1     # [rad]
policy: da                 # association policy, inference and planning alike: da, ml or point
# laser model
sigma_hit: 0.1             # [m] std. dev. of a return's distance to the nearest obstacle
z_hit: 0.9                 # mixture weights of the beam model (hit, random, max); sum to 1
z_rand: 0.05
z_max: 0.05
laser_range_max: 8.0       # [m] range of the random part
max_beams: 60              # returns used per scan
see_through_margin: 0.3    # [m] a return whose ray meets an obstacle this far before its end is random
see_through_tolerance: 0.0  # [m] ... when the parallel rays this far to either side (at least half a cell) meet one too
effective_beams: 4.0       # independent returns a scan is worth to the DA update (tempers the evidence; 0: every return)
global_effective_beams: 8.0  # the same for global localization's weights (measured: docs/calibration.md)
unmapped_hit_share: 0.01   # a return ending where the map never saw (unknown, off it) scores at least this share of a hit
unknown_prior: 0.1         # presence prior of an unknown (grey) map cell, relative to a free one
occupied_prior: 0.01       # presence prior of an occupied map cell
match_basin: 0.3           # [m] components tighter than this start their scan match at their mean
search_step: 0.25          # [m] step of the per-scene correlative search
robust_scale: 2.0          # Cauchy loss scale of the scan matcher, in sigma_hit
max_iterations: 15         # of one scan match
degenerate_sigma: 0.5      # [m] a scan leaving a direction looser than this is degenerate
min_clearance: 0.15        # [m] planning simulates the robot only this far from the map's obstacles
# data association
candidate_sigma: 3.0       # scenes meeting this many sigma of a component are hypotheses
prune_relative: 0.001      # components below this fraction of the heaviest are dropped
merge_gate_squared: 1.0           # squared Mahalanobis distance under which components merge
max_components: 32
# planning (Algorithm 1)
samples: 30                # simulated observations per primitive (code default: 50)
seed: 1                    # same seed, same plan
threads: 2                 # primitives evaluated in parallel, and the first-scored one's samples (code default: 1)
horizon: 1                 # primitives per scored sequence: 1 myopic, 2+ non-myopic (open-loop sequences)
hypothesis_budget: 0       # components kept per simulated posterior (0: max_components)
branch_and_bound: true     # stop scoring candidates and sequences that cannot beat the best (same choice, fewer updates)
max_collision_risk: 0.1    # a primitive leaving the free space in the heaviest mode, or in more weight, is never chosen
viewpoints: 3              # candidate paths from the map per plan (view_1 ...), besides the primitives; 0: none
viewpoint_max_length: 6.0  # [m] a path's length at most
viewpoint_min_length: 1.5  # [m] a viewpoint is at least this far along its path
viewpoint_lattice: 0.25    # [m] spacing of the paths' search lattice
viewpoint_clearance: 0.3   # [m] a path keeps the base this far from obstacles (in the heaviest mode)
control_weight: 0.1        # M_u, per metre (and radian) of the primitive
goal_weight: 1.0           # M_G, per metre of expected distance to the goal
uncertainty_weight: 1.0    # M_Sigma, per unit of covariance trace
ambiguity_weight: 10.0     # M_w (code default: 1): makes a 4-way aliasing cost more than 4 m of travel
ambiguity_epsilon: 0.1     # eps of c_w = 1 / (KL_A + eps), KL_A over the association space
covariance_cost: worst     # worst, max_weight or collapsed
ambiguity_cost: kl_inverse # kl_inverse (the paper: 1 / (KL_A + eps)) or mode_entropy (of the modes' weights; docs/ros_api.md)
# motion model (odometry increments)
odom_alpha_rot_rot: 0.05        # [rad/rad]
odom_alpha_rot_trans: 0.02      # [rad/m]
odom_alpha_trans_trans: 0.05    # [m/m]
odom_alpha_trans_rot: 0.01      # [m/rad]
global_hypotheses: 32      # cap on global_localization's hypotheses (the mass beyond it is reported)
global_evidence_ratio: 10000.0  # global_localization keeps every place within this evidence ratio of the best
