#include "da_bsp_planner/ros/markers.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace da_bsp_ros {
namespace {

visualization_msgs::Marker base(const std::string& ns, int id, int type, const da_bsp::World& world, const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = world.frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  return m;
}

double elevation(const da_bsp::World& world, int floor) {
  return floor >= 0 && floor < static_cast<int>(world.floors.size()) ? world.floors[floor].elevation : 0.0;
}

bool finite(const da_bsp::Component& c) {
  return c.mean.allFinite() && c.cov.allFinite() && std::isfinite(c.weight);
}

}  // namespace

visualization_msgs::MarkerArray beliefMarkers(const da_bsp::Gmm& belief, const da_bsp::World& world, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  const double top = belief.empty() ? 1.0 : da_bsp::heaviest(belief).weight;
  int id = 0;
  for (const da_bsp::Component& c : belief.components) {
    if (!finite(c)) continue;
    const double z = elevation(world, c.floor) + 0.05;
    const double alpha = 0.25 + 0.75 * c.weight / std::max(top, 1e-12);
    // The 2-sigma ellipse of the position: a flat cylinder along the covariance's eigenvectors.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(c.cov.topLeftCorner<2, 2>());
    const Eigen::Vector2d sd = eig.eigenvalues().cwiseMax(1e-8).cwiseSqrt();
    const double angle = std::atan2(eig.eigenvectors()(1, 1), eig.eigenvectors()(0, 1));
    auto ellipse = base("components", id, visualization_msgs::Marker::CYLINDER, world, stamp);
    ellipse.pose.position.x = c.mean[0];
    ellipse.pose.position.y = c.mean[1];
    ellipse.pose.position.z = z;
    ellipse.pose.orientation.z = std::sin(0.5 * angle);
    ellipse.pose.orientation.w = std::cos(0.5 * angle);
    ellipse.scale.x = std::max(0.05, 4.0 * sd[1]);
    ellipse.scale.y = std::max(0.05, 4.0 * sd[0]);
    ellipse.scale.z = 0.02;
    ellipse.color.r = 0.1f;
    ellipse.color.g = 0.4f + 0.6f * static_cast<float>(c.weight / std::max(top, 1e-12));
    ellipse.color.b = 1.0f;
    ellipse.color.a = static_cast<float>(alpha);
    out.markers.push_back(ellipse);

    auto arrow = base("headings", id, visualization_msgs::Marker::ARROW, world, stamp);
    arrow.pose = ellipse.pose;
    arrow.pose.orientation.z = std::sin(0.5 * c.mean[2]);
    arrow.pose.orientation.w = std::cos(0.5 * c.mean[2]);
    arrow.scale.x = 0.6;
    arrow.scale.y = arrow.scale.z = 0.08;
    arrow.color.r = 1.0f;
    arrow.color.g = 0.5f;
    arrow.color.a = static_cast<float>(alpha);
    out.markers.push_back(arrow);

    auto label = base("weights", id, visualization_msgs::Marker::TEXT_VIEW_FACING, world, stamp);
    label.pose.position.x = c.mean[0];
    label.pose.position.y = c.mean[1];
    label.pose.position.z = z + 0.5;
    char text[64];
    std::snprintf(text, sizeof(text), "%.2f %s", c.weight,
                  c.floor >= 0 && c.floor < static_cast<int>(world.floors.size()) ? world.floors[c.floor].name.c_str() : "");
    label.text = text;
    label.scale.z = 0.35;
    label.color.r = label.color.g = label.color.b = 1.0f;
    label.color.a = 1.0f;
    out.markers.push_back(label);
    ++id;
  }
  return out;
}

visualization_msgs::MarkerArray planMarkers(const std::vector<da_bsp_planner::PrimitiveScore>& scores, const std::string& best,
                                            const da_bsp::Gmm& belief, const da_bsp::World& world, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  if (belief.empty() || scores.empty()) return out;
  const da_bsp::Component& h = da_bsp::heaviest(belief);
  double lo = scores[0].J, hi = scores[0].J;
  for (const auto& e : scores) {
    lo = std::min(lo, e.J);
    hi = std::max(hi, e.J);
  }
  int id = 0;
  for (const auto& e : scores) {
    if (!std::isfinite(e.J)) continue;
    const bool chosen = e.name == best;
    auto path = base("primitives", id++, visualization_msgs::Marker::LINE_STRIP, world, stamp);
    path.scale.x = chosen ? 0.12 : 0.05;
    const float t = hi > lo ? static_cast<float>((e.J - lo) / (hi - lo)) : 0.0f;  // 0 best, 1 worst
    path.color.r = chosen ? 0.1f : t;
    path.color.g = chosen ? 1.0f : 1.0f - t;
    path.color.b = 0.1f;
    path.color.a = chosen ? 1.0f : 0.6f;
    geometry_msgs::Point p;
    p.x = h.mean[0];
    p.y = h.mean[1];
    p.z = elevation(world, h.floor) + 0.1;
    path.points.push_back(p);
    for (const auto& q : e.predicted_path) {
      p.x = q.x;
      p.y = q.y;
      path.points.push_back(p);
    }
    out.markers.push_back(path);
    auto label = base("primitive_labels", id++, visualization_msgs::Marker::TEXT_VIEW_FACING, world, stamp);
    label.pose.position = path.points.back();
    label.pose.position.z += 0.3;
    char text[64];
    std::snprintf(text, sizeof(text), "%s J%s%.2f", e.name.c_str(), e.bounded ? ">=" : "=", e.J);
    label.text = text;
    label.scale.z = 0.3;
    label.color = path.color;
    label.color.a = 1.0f;
    out.markers.push_back(label);
  }
  return out;
}

}  // namespace da_bsp_ros
