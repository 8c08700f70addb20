#include "da_bsp_planner/core/sim/diff_drive_sim.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "da_bsp_planner/core/common/validation.h"

namespace da_bsp {

void DiffDriveSimOptions::validate() const {
  requirePositive("max_linear_speed", max_linear_speed);
  requirePositive("max_angular_speed", max_angular_speed);
  requirePositive("max_linear_accel", max_linear_accel);
  requirePositive("max_angular_accel", max_angular_accel);
  requirePositive("robot_radius", robot_radius);
  requirePositive("command_timeout", command_timeout);
  requireNonNegative("odom_alpha_rot_rot", odom_alpha_rot_rot);
  requireNonNegative("odom_alpha_rot_trans", odom_alpha_rot_trans);
  requireNonNegative("odom_alpha_trans_trans", odom_alpha_trans_trans);
  requireNonNegative("odom_alpha_trans_rot", odom_alpha_trans_rot);
  requireFinite("odom_scale_error", odom_scale_error);
  requireFinite("odom_yaw_bias", odom_yaw_bias);
  requireNonNegative("range_noise", range_noise);
}

DiffDriveSim::DiffDriveSim(const World& world, LaserScan layout, Pose2 base_to_laser, DiffDriveSimOptions options,
                           const Pose2& start, int floor)
    : world_(world), layout_(std::move(layout)), base_to_laser_(base_to_laser), options_(options), rng_(options.seed) {
  options_.validate();
  const std::string why_layout = checkScan(layout_);
  if (!why_layout.empty()) throw std::invalid_argument("laser layout: " + why_layout);
  std::string why;
  if (!teleport(start, floor, &why)) throw std::invalid_argument("start pose: " + why);
}

bool DiffDriveSim::clear(const Eigen::Vector2d& p) const {
  const Floor& f = world_.floors[floor_];
  // The field holds distances to occupied cell centres: the body clears a cell by radius + half a cell.
  return f.map->isFree(p) && f.field->at(p) >= options_.robot_radius + 0.5 * f.map->resolution();
}

bool DiffDriveSim::teleport(const Pose2& pose, int floor, std::string* why) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
    if (why) *why = "pose is not finite";
    return false;
  }
  if (floor < 0 || floor >= static_cast<int>(world_.floors.size())) {
    if (why) *why = "unknown floor " + std::to_string(floor);
    return false;
  }
  const int previous = floor_;
  floor_ = floor;
  if (!clear({pose.x, pose.y})) {
    floor_ = previous;
    if (why) *why = "pose is not free with the robot's clearance on floor " + world_.floors[floor].name;
    return false;
  }
  truth_ = Pose2{pose.x, pose.y, wrapAngle(pose.yaw)};
  v_ = w_ = cmd_v_ = cmd_w_ = 0.0;
  bumped_ = false;
  return true;
}

bool DiffDriveSim::command(double linear, double angular, double now, bool* clamped, std::string* why) {
  if (!std::isfinite(linear) || !std::isfinite(angular)) {
    if (why) *why = "cmd_vel is not finite";
    return false;
  }
  const double v = std::clamp(linear, -options_.max_linear_speed, options_.max_linear_speed);
  const double w = std::clamp(angular, -options_.max_angular_speed, options_.max_angular_speed);
  if (clamped) *clamped = v != linear || w != angular;
  cmd_v_ = v;
  cmd_w_ = w;
  last_command_ = now;
  return true;
}

void DiffDriveSim::step(double dt, double now) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  const bool stale = now - last_command_ > options_.command_timeout;
  const double target_v = stale ? 0.0 : cmd_v_, target_w = stale ? 0.0 : cmd_w_;
  v_ += std::clamp(target_v - v_, -options_.max_linear_accel * dt, options_.max_linear_accel * dt);
  w_ += std::clamp(target_w - w_, -options_.max_angular_accel * dt, options_.max_angular_accel * dt);

  // Exact arc of the unicycle, in sub-steps of at most half a cell, each checked for clearance.
  const double res = world_.floors[floor_].map->resolution();
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(v_) * dt / (0.5 * res))));
  const double h = dt / n;
  const Pose2 before = truth_;
  bumped_ = false;
  for (int k = 0; k < n; ++k) {
    const double dtheta = w_ * h;
    const double chord = std::abs(dtheta) > 1e-9 ? 2.0 * v_ / w_ * std::sin(0.5 * dtheta) : v_ * h;
    const Pose2 next = compose(truth_, Pose2{chord * std::cos(0.5 * dtheta), chord * std::sin(0.5 * dtheta), dtheta});
    if (!clear({next.x, next.y})) {
      bumped_ = true;
      v_ = 0.0;
      truth_.yaw = next.yaw;  // turning in place is always possible
      break;
    }
    truth_ = next;
  }

  // Odometry: the true increment, drifted and noisy, composed onto the odometry pose.
  const Pose2 delta = between(before, truth_);
  const double trans = std::hypot(delta.x, delta.y);
  const double rot = std::abs(delta.yaw);
  std::normal_distribution<double> n01;
  const double sigma_rot = options_.odom_alpha_rot_rot * rot + options_.odom_alpha_rot_trans * trans;
  const double sigma_trans = options_.odom_alpha_trans_trans * trans + options_.odom_alpha_trans_rot * rot;
  const double scale = (1.0 + options_.odom_scale_error) * (1.0 + (trans > 0 ? sigma_trans / trans : 0.0) * n01(rng_));
  const Pose2 measured{delta.x * scale, delta.y * scale, delta.yaw + options_.odom_yaw_bias * trans + sigma_rot * n01(rng_)};
  odom_ = compose(odom_, measured);
}

LaserScan DiffDriveSim::scan() {
  LaserScan s = layout_;
  s.ranges = world_.floors[floor_].raycaster->castScan(truth_, base_to_laser_, layout_);
  std::normal_distribution<double> noise(0.0, options_.range_noise);
  for (float& r : s.ranges) {
    if (!std::isfinite(r)) continue;
    const double noisy = r + noise(rng_);
    r = (noisy >= s.range_min && noisy <= s.range_max) ? static_cast<float>(noisy) : std::numeric_limits<float>::infinity();
  }
  return s;
}

}  // namespace da_bsp
