#include "da_bsp_planner/ros/msg_conversion.h"

#include <ros/time.h>

#include <cmath>
#include <string>

namespace da_bsp_ros {

da_bsp::LaserScan fromMsg(const sensor_msgs::LaserScan& msg) {
  da_bsp::LaserScan s;
  s.angle_min = msg.angle_min;
  s.angle_max = msg.angle_max;
  s.angle_increment = msg.angle_increment;
  s.range_min = msg.range_min;
  s.range_max = msg.range_max;
  s.ranges = msg.ranges;
  return s;
}

da_bsp::PlanRequest fromMsg(const da_bsp_planner::PlanAction::Request& req) {
  da_bsp::PlanRequest r;
  r.primitives = req.primitives;
  r.samples = req.samples;
  r.horizon = req.horizon;
  r.has_goal = req.has_goal;
  r.goal = Eigen::Vector2d(req.goal.x, req.goal.y);
  r.goal_frame = req.goal_frame;
  return r;
}

sensor_msgs::LaserScan toMsg(const da_bsp::LaserScan& scan) {
  sensor_msgs::LaserScan msg;
  msg.angle_min = static_cast<float>(scan.angle_min);
  msg.angle_max = static_cast<float>(scan.angle_max);
  msg.angle_increment = static_cast<float>(scan.angle_increment);
  msg.range_min = static_cast<float>(scan.range_min);
  msg.range_max = static_cast<float>(scan.range_max);
  msg.ranges = scan.ranges;
  return msg;
}

geometry_msgs::Pose toPoseMsg(const da_bsp::Pose2& pose, double z) {
  geometry_msgs::Pose p;
  p.position.x = pose.x;
  p.position.y = pose.y;
  p.position.z = z;
  p.orientation.z = std::sin(0.5 * pose.yaw);
  p.orientation.w = std::cos(0.5 * pose.yaw);
  return p;
}

geometry_msgs::Transform toTransformMsg(const da_bsp::Pose2& pose, double z) {
  const geometry_msgs::Pose p = toPoseMsg(pose, z);
  geometry_msgs::Transform t;
  t.translation.x = p.position.x;
  t.translation.y = p.position.y;
  t.translation.z = p.position.z;
  t.rotation = p.orientation;
  return t;
}

bool yawFromQuaternion(double x, double y, double z, double w, double* yaw) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w)) return false;
  if (std::abs(x * x + y * y + z * z + w * w - 1.0) > 1e-3) return false;
  *yaw = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return true;
}

Eigen::Matrix3d planarCovariance(const boost::array<double, 36>& m) {
  Eigen::Matrix3d c;
  c << m[0], m[1], m[5], m[6], m[7], m[11], m[30], m[31], m[35];
  return c;
}

void setPlanarCovariance(const Eigen::Matrix3d& planar, boost::array<double, 36>& cov) {
  const int index[3] = {0, 1, 5};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cov[index[i] * 6 + index[j]] = planar(i, j);
}

bool planarMount(double x, double y, double z, double w, double* yaw, bool* upside_down) {
  if (!yawFromQuaternion(x, y, z, w, yaw)) return false;  // the heading of the laser's x axis
  const double zz = 1.0 - 2.0 * (x * x + y * y);          // the z component of the laser's z axis
  if (std::abs(zz) < 0.99) return false;
  *upside_down = zz < 0.0;
  return true;
}

da_bsp::LaserScan mirrored(da_bsp::LaserScan scan) {
  scan.angle_min = -scan.angle_min;
  scan.angle_max = -scan.angle_max;
  scan.angle_increment = -scan.angle_increment;
  return scan;
}

da_bsp_planner::GmmBelief toBeliefMsg(const da_bsp::Gmm& belief, const da_bsp::World& world) {
  da_bsp_planner::GmmBelief msg;
  msg.header.frame_id = world.frame;
  for (const da_bsp::Component& c : belief.components) {
    da_bsp_planner::GaussianComponent m;
    m.weight = c.weight;
    m.mean.x = c.mean[0];
    m.mean.y = c.mean[1];
    m.mean.theta = c.mean[2];
    for (int i = 0; i < 9; ++i) m.covariance[i] = c.cov(i / 3, i % 3);
    m.floor = c.floor;
    m.floor_name = c.floor >= 0 && c.floor < static_cast<int>(world.floors.size()) ? world.floors[c.floor].name : "";
    m.scene = c.scene;
    m.scene_name = c.scene >= 0 && c.scene < static_cast<int>(world.scenes.size()) ? world.scenes[c.scene].name : "";
    msg.components.push_back(m);
  }
  msg.kl_u = belief.empty() ? 0.0 : da_bsp::klFromUniform(belief);
  msg.modes = static_cast<int>(belief.size());
  return msg;
}

da_bsp_planner::PrimitiveScore toScoreMsg(const da_bsp::PrimitiveScore& e, const da_bsp::Gmm& belief) {
  da_bsp_planner::PrimitiveScore m;
  m.name = e.primitive.name;
  m.J = e.J;
  m.control_cost = e.mean_terms.control;
  m.goal_cost = e.mean_terms.goal;
  m.uncertainty_cost = e.mean_terms.uncertainty;
  m.ambiguity_cost = e.mean_terms.ambiguity;
  m.expected_kl_u = e.kl_u;
  m.expected_modes = e.modes;
  m.eta_da = e.eta_da;
  m.truth_lost = e.truth_lost;
  for (const da_bsp::Primitive& p : e.continuation) m.continuation.push_back(p.name);
  m.pruned_mass = e.pruned_mass;
  m.pruning_bound = e.pruning_bound;
  m.collision_risk = e.collision_risk;
  m.blocked = e.blocked;
  m.bounded = e.bounded;
  for (const Eigen::VectorXd& step : e.primitive.steps) {
    geometry_msgs::Pose2D q;
    q.x = step[0];
    q.y = step[1];
    q.theta = step.size() > 2 ? step[2] : 0.0;
    m.steps.push_back(q);
  }
  if (!belief.empty()) {
    da_bsp::Pose2 p = da_bsp::Pose2::fromVector(da_bsp::heaviest(belief).mean);
    for (const Eigen::VectorXd& step : e.primitive.steps) {
      p = da_bsp::compose(p, da_bsp::Pose2::fromVector(step));
      geometry_msgs::Pose2D q;
      q.x = p.x;
      q.y = p.y;
      q.theta = p.yaw;
      m.predicted_path.push_back(q);
    }
  }
  return m;
}

nav_msgs::OccupancyGrid toOccupancyGridMsg(const da_bsp::Floor& f, const std::string& frame) {
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = frame;
  grid.info.resolution = static_cast<float>(f.map->resolution());
  grid.info.width = f.map->width();
  grid.info.height = f.map->height();
  grid.info.origin.position.x = f.map->origin().x();
  grid.info.origin.position.y = f.map->origin().y();
  grid.info.origin.position.z = f.elevation;
  grid.info.origin.orientation.w = 1.0;
  grid.data.resize(static_cast<std::size_t>(f.map->width()) * f.map->height());
  for (int cy = 0; cy < f.map->height(); ++cy)
    for (int cx = 0; cx < f.map->width(); ++cx) {
      const da_bsp::Cell c = f.map->at(cx, cy);
      grid.data[static_cast<std::size_t>(cy) * f.map->width() + cx] =
          c == da_bsp::Cell::kOccupied ? 100 : (c == da_bsp::Cell::kFree ? 0 : -1);
    }
  return grid;
}

da_bsp::World toWorld(const nav_msgs::OccupancyGrid& grid) {
  const std::size_t n = static_cast<std::size_t>(grid.info.width) * grid.info.height;
  if (grid.info.width == 0 || grid.info.height == 0 || grid.data.size() != n)
    throw std::invalid_argument("map grid: " + std::to_string(grid.data.size()) + " cells for " +
                                std::to_string(grid.info.width) + " x " + std::to_string(grid.info.height));
  const geometry_msgs::Quaternion& q = grid.info.origin.orientation;
  double yaw = 0.0;
  if (!yawFromQuaternion(q.x, q.y, q.z, q.w, &yaw) || !(std::abs(yaw) < 1e-6))
    throw std::invalid_argument("map grid: the origin must not be rotated");
  std::vector<da_bsp::Cell> cells(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int v = grid.data[k];
    cells[k] = v > 65 ? da_bsp::Cell::kOccupied : (v >= 0 && v < 20 ? da_bsp::Cell::kFree : da_bsp::Cell::kUnknown);
  }
  da_bsp::World world;
  world.frame = grid.header.frame_id.empty() ? "map" : grid.header.frame_id;
  const da_bsp::WorldOptions defaults;
  da_bsp::addFloor(
      world, "map", grid.info.origin.position.z,
      da_bsp::OccupancyMap(static_cast<int>(grid.info.width), static_cast<int>(grid.info.height), grid.info.resolution,
                           Eigen::Vector2d(grid.info.origin.position.x, grid.info.origin.position.y), std::move(cells)),
      defaults.max_distance);
  da_bsp::partitionScenes(world, defaults.scene_size);
  return world;
}

nav_msgs::OccupancyGrid toOccupancyGridMsg(const da_bsp::AliasingLayer& layer, const std::string& frame, double elevation) {
  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = frame;
  grid.info.resolution = static_cast<float>(layer.cell);
  grid.info.width = layer.width;
  grid.info.height = layer.height;
  grid.info.origin.position.x = layer.origin.x();
  grid.info.origin.position.y = layer.origin.y();
  grid.info.origin.position.z = elevation;
  grid.info.origin.orientation.w = 1.0;
  grid.data.resize(layer.places.size());
  for (std::size_t k = 0; k < layer.places.size(); ++k) {
    const int n = layer.places[k];
    grid.data[k] = static_cast<std::int8_t>(n <= 0 ? -1 : std::min(100, 100 * (n - 1) / 7));
  }
  return grid;
}

void toPlanResponse(const da_bsp::PlanAnswer& answer, const da_bsp::Gmm& belief, const da_bsp::World& world,
                    da_bsp_planner::PlanAction::Response& res) {
  for (const auto& e : answer.result.scores) res.scores.push_back(toScoreMsg(e, belief));
  res.best = answer.result.scores[answer.result.best].primitive.name;
  res.success = true;
  res.message = "planned over " + std::to_string(answer.candidates.size()) + " primitives";
  res.belief = toBeliefMsg(belief, world);
  res.belief.header.stamp = ros::Time::now();
}

da_bsp_planner::PlanResult toPlanResultMsg(const da_bsp_planner::PlanAction::Response& res) {
  da_bsp_planner::PlanResult result;
  result.header = res.belief.header;
  result.best = res.best;
  result.scores = res.scores;
  result.planning_time = res.planning_time;
  return result;
}

}  // namespace da_bsp_ros
