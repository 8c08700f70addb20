// Conversions between ROS messages and the core's types. Checks that a message is usable belong
// to the core (checkScan, input_checks.h); these only translate.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>
#include <Eigen/Core>
#include <boost/array.hpp>

#include "da_bsp_planner/GmmBelief.h"
#include "da_bsp_planner/PlanAction.h"
#include "da_bsp_planner/PlanResult.h"
#include "da_bsp_planner/PrimitiveScore.h"
#include "da_bsp_planner/core/belief/gmm.h"
#include "da_bsp_planner/core/common/laser_scan.h"
#include "da_bsp_planner/core/common/se2.h"
#include "da_bsp_planner/core/laser/aliasing_map.h"
#include "da_bsp_planner/core/planning/plan_request.h"
#include "da_bsp_planner/core/planning/planner.h"
#include "da_bsp_planner/core/world/world.h"

namespace da_bsp_ros {

da_bsp::LaserScan fromMsg(const sensor_msgs::LaserScan& msg);
da_bsp::PlanRequest fromMsg(const da_bsp_planner::PlanAction::Request& req);
sensor_msgs::LaserScan toMsg(const da_bsp::LaserScan& scan);

geometry_msgs::Pose toPoseMsg(const da_bsp::Pose2& pose, double z = 0.0);
geometry_msgs::Transform toTransformMsg(const da_bsp::Pose2& pose, double z = 0.0);
// Yaw of a quaternion; false when it is not a finite unit quaternion (within 1e-3).
bool yawFromQuaternion(double x, double y, double z, double w, double* yaw);
// The x, y, yaw block of a ROS 6x6 pose covariance (x, y, z, roll, pitch, yaw), and back (the rest 0).
Eigen::Matrix3d planarCovariance(const boost::array<double, 36>& cov);
void setPlanarCovariance(const Eigen::Matrix3d& planar, boost::array<double, 36>& cov);

// A laser's mount in the base frame as the 2D model needs it: its yaw, and whether it is upside
// down (its z axis points down: the scan is then a mirror image, angle -> -angle). False when the
// quaternion is not a unit quaternion or the laser is tilted more than ~8 degrees from level.
bool planarMount(double x, double y, double z, double w, double* yaw, bool* upside_down);
// The scan as a laser mounted upright would have taken it (angles negated).
da_bsp::LaserScan mirrored(da_bsp::LaserScan scan);

da_bsp_planner::GmmBelief toBeliefMsg(const da_bsp::Gmm& belief, const da_bsp::World& world);
// The evaluation, with the predicted path of the belief's heaviest component through the steps.
da_bsp_planner::PrimitiveScore toScoreMsg(const da_bsp::PrimitiveScore& e, const da_bsp::Gmm& belief);

// A planned answer as plan_action's response (scores, best, the belief planned from, stamped now),
// success = true; planning_time is the caller's.
void toPlanResponse(const da_bsp::PlanAnswer& answer, const da_bsp::Gmm& belief, const da_bsp::World& world,
                    da_bsp_planner::PlanAction::Response& res);
// A successful response as plan_result, for viewers.
da_bsp_planner::PlanResult toPlanResultMsg(const da_bsp_planner::PlanAction::Response& res);

// A floor's map as an OccupancyGrid in `frame` at the floor's elevation (100 occupied, 0 free, -1 unknown).
nav_msgs::OccupancyGrid toOccupancyGridMsg(const da_bsp::Floor& floor, const std::string& frame);
// A building of one floor from a map_server grid (AMCL's use_map_topic): cells above 65 occupied (map_server's
// occupied_thresh), 0..19 free (its free_thresh), -1 and the rest unknown; places partitioned automatically,
// the frame the grid's. Throws std::invalid_argument for a malformed grid (sizes, resolution, origin).
da_bsp::World toWorld(const nav_msgs::OccupancyGrid& grid);
// An aliasing layer as an OccupancyGrid: 0 one place, 100 (8 or more places) darker per look-alike,
// -1 not sampled.
nav_msgs::OccupancyGrid toOccupancyGridMsg(const da_bsp::AliasingLayer& layer, const std::string& frame, double elevation);

}  // namespace da_bsp_ros
