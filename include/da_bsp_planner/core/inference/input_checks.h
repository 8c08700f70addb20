// Checks of what comes from outside at run time: stamps, odometry and initial poses (plan requests:
// planning/plan_request.h).
// Each returns an empty string when the input is usable, otherwise why not, in words for a log line
// and a service response; the node drops the input (or refuses the request) with that reason. They
// are ROS-free so that unit tests and the fuzz targets run them without a node. (Scans: checkScan in
// laser_scan.h; files: their loaders; parameters: the Options' validate().)
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/models/motion_model.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp {

// No robot is farther than this from its odometry origin or its map's origin [m]: past it a
// coordinate is a fault, and doubles no longer hold centimetres.
constexpr double kMaxCoordinate = 1e6;
// The least variance of an initial pose [m^2, rad^2].
constexpr double kMinVariance = 1e-12;

// ROS time is unsigned 32-bit seconds; a ros::Duration signed 32-bit. Every stamp difference is taken
// in double seconds (a difference of two valid stamps can exceed a Duration: ros::Duration throws),
// and a stamp must leave kStampHeadroom below the end of ROS time for what is added to it.
constexpr double kRosTimeEnd = 4294967295.0;   // [s]
constexpr double kStampHeadroom = 1e5;         // [s] above every tolerance a parameter may add (kMaxTimeParameter)
constexpr double kMaxTimeParameter = 86400.0;  // [s] the largest time tolerance or offset a parameter may set: a day

// A stamp [s] is usable when it is not zero, leaves kStampHeadroom to the end of ROS time and, with
// a clock (now > 0), is within max_offset of now. `last` > 0: also not older than the last one.
std::string checkStamp(double stamp, double now, double max_offset, double last = 0.0);

// How the clock moved between two readings [s] (0: no reading yet): back by more than 1 s (a bag
// looped with --clock, a simulator restarted) or forward by more than max_forward (a clock set
// decades ahead): either way every stamp before it belongs to another run.
enum class ClockJump { kNone, kBack, kForward };
ClockJump clockJump(double last_now, double now, double max_forward);

// An odometry pose and its x, y, yaw covariance (all zeros: not given, as many drivers send).
std::string checkOdometry(const Pose2& pose, const Eigen::Matrix3d& cov);

// Consecutive odometry poses a and b, `dt` [s] apart: a jump no robot makes (more than
// max_jump + max_speed * dt, in metres) is a fault. Empty when the step is physical.
std::string checkOdometryStep(const Pose2& a, const Pose2& b, double dt, double max_jump, double max_speed);

struct InitialPoseCheck {
  std::string error;           // non-empty: refuse the pose
  bool no_covariance = false;  // all zeros: use the configured default sigmas
};
// An initial pose on `floor` of `world` with its x, y, yaw covariance: in the map, not in an
// occupied cell, its covariance one that setBelief accepts (or all zeros).
InitialPoseCheck checkInitialPose(const World& world, int floor, const Pose2& pose, const Eigen::Matrix3d& cov);

// The floor an initial pose at height `z` [m] is on: `configured` (initialpose_floor) when z is 0 (as
// RViz's "2D Pose Estimate" sends) or that floor's elevation; otherwise the floor whose elevation is
// within 0.5 m of z. -1 and `why` when none is.
int initialPoseFloor(const World& world, int configured, double z, std::string* why);

}  // namespace da_bsp
