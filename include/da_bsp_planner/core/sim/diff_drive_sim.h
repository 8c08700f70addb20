// The simulated robot of aliased_world_sim, ROS-free: a diff-drive base (Pioneer 3-DX limits) on a
// world's floor, wheel odometry with drift and noise, a 2D laser ray-cast on the true geometry. It
// never moves through a wall: a step that would bring the body within its radius of an obstacle
// stops at the last clear point. Deterministic for a seed.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

struct DiffDriveSimOptions {
  double max_linear_speed = 0.75;   // [m/s]   (P3-DX: 1.2 peak; 0.75 as ARIA's default limit)
  double max_angular_speed = 1.75;  // [rad/s] (100 deg/s)
  double max_linear_accel = 0.5;    // [m/s^2]
  double max_angular_accel = 1.75;  // [rad/s^2]
  double robot_radius = 0.25;       // [m] the body, for collisions
  double command_timeout = 0.5;     // [s] without cmd_vel the robot stops
  // Odometry: each increment's noise std. dev. grows with the motion (as AMCL's alphas), and a
  // systematic drift: a wheel-scale error and a yaw bias per metre.
  double odom_alpha_rot_rot = 0.02;      // [rad/rad]
  double odom_alpha_rot_trans = 0.01;    // [rad/m]
  double odom_alpha_trans_trans = 0.02;  // [m/m]
  double odom_alpha_trans_rot = 0.005;   // [m/rad]
  double odom_scale_error = 0.01;        // relative
  double odom_yaw_bias = 0.005;          // [rad/m]
  double range_noise = 0.01;             // [m] laser range noise std. dev.
  std::uint64_t seed = 1;

  void validate() const;
};

class DiffDriveSim {
 public:
  // The world is borrowed. `layout` gives the laser's beams and limits; base_to_laser its mount.
  // Throws std::invalid_argument for bad options, a bad layout or an invalid start (see teleport).
  DiffDriveSim(const World& world, LaserScan layout, Pose2 base_to_laser, DiffDriveSimOptions options, const Pose2& start,
               int floor);

  // Sets the commanded velocity [m/s, rad/s]. Non-finite commands are dropped (false, with why);
  // finite ones are clamped to the speed limits (true; `clamped` says whether they were).
  bool command(double linear, double angular, double now, bool* clamped = nullptr, std::string* why = nullptr);
  // Advances the simulation by dt [s] at time `now` [s] (for the command timeout).
  void step(double dt, double now);
  // Moves the robot (and resets its velocity); false with a reason for a non-finite pose, an unknown
  // floor, or a pose without robot_radius of clearance.
  bool teleport(const Pose2& pose, int floor, std::string* why);

  const Pose2& truth() const { return truth_; }
  int floor() const { return floor_; }
  const Pose2& odometry() const { return odom_; }  // in the odom frame (the start pose at the origin)
  double linearVelocity() const { return v_; }
  double angularVelocity() const { return w_; }
  bool bumped() const { return bumped_; }  // the last step was stopped by an obstacle
  LaserScan scan();                        // a noisy scan from the current true pose
  const Pose2& baseToLaser() const { return base_to_laser_; }
  const DiffDriveSimOptions& options() const { return options_; }

 private:
  bool clear(const Eigen::Vector2d& p) const;

  const World& world_;
  LaserScan layout_;
  Pose2 base_to_laser_;
  DiffDriveSimOptions options_;
  std::mt19937_64 rng_;
  Pose2 truth_;
  int floor_ = 0;
  Pose2 odom_;
  double v_ = 0.0, w_ = 0.0;
  double cmd_v_ = 0.0, cmd_w_ = 0.0;
  double last_command_ = -1e300;
  bool bumped_ = false;
};

}  // namespace da_bsp
