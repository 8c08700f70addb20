# aliased_world_sim parameters (private namespace). Values are the defaults of AliasedWorldSimOptions and
# DiffDriveSimOptions (test_config_defaults.cpp checks the robot's). `world` has no default.
start_x: 2.0              # [m] start pose of the base in the world frame
start_y: 0.0              # [m]
start_yaw: 0.0            # [rad]
start_floor: 0            # index into the world's floors
odom_rate: 50.0           # [Hz] odometry, tf odom->base_link and ground_truth
scan_rate: 10.0           # [Hz] laser scans
sim_step: 0.005           # [s] physics step; at most half the shortest publication period
publish_clock: false      # publish /clock (set /use_sim_time for the other nodes)
real_time_factor: 1.0     # with publish_clock: simulated seconds per wall second; 0 = as fast as possible
odom_frame: odom
base_frame: base_link
laser_frame: laser
laser_x: 0.1              # [m] base_link -> laser
laser_y: 0.0              # [m]
laser_yaw: 0.0            # [rad]
laser_beams: 181          # SICK LMS200: 181 beams over 180 degrees, 8 m
laser_angle_min: -1.5707963267948966  # [rad]
laser_angle_max: 1.5707963267948966   # [rad]
laser_range_min: 0.05     # [m]
laser_range_max: 8.0      # [m]
max_linear_speed: 0.75    # [m/s] Pioneer 3-DX (ARIA's default limit)
max_angular_speed: 1.75   # [rad/s]
max_linear_accel: 0.5     # [m/s^2]
max_angular_accel: 1.75   # [rad/s^2]
robot_radius: 0.25        # [m] body radius, for collisions
command_timeout: 0.5      # [s] the robot stops without cmd_vel for this long
odom_alpha_rot_rot: 0.02      # [rad/rad] odometry noise std. dev. per unit of rotation
odom_alpha_rot_trans: 0.01    # [rad/m]   ... of rotation per unit of translation
odom_alpha_trans_trans: 0.02  # [m/m]
odom_alpha_trans_rot: 0.005   # [m/rad]
odom_scale_error: 0.01    # relative wheel-scale error (systematic drift)
odom_yaw_bias: 0.005      # [rad/m] systematic yaw drift
range_noise: 0.01         # [m] laser range noise std. dev.
seed: 1                   # same seed, same run
# a world that is not its map (core/sim/map_mismatch.h): 0 rates, the world is the map
mismatch_added_per_100m2: 0.0    # unmapped objects added in the free space, per 100 m2 of it
mismatch_removed_per_100m2: 0.0  # mapped obstacles removed (a patch of mismatch_object_size made free), per 100 m2
mismatch_object_size: 0.5        # [m]
mismatch_seed: 1
