#include "da_bsp_planner/ros/params.h"

#include <stdexcept>

namespace da_bsp_ros {
namespace {

template <typename U>
void loadUnsigned(const ros::NodeHandle& nh, const std::string& name, U& value) {
  int v = static_cast<int>(value);
  if (!nh.getParam(name, v)) return;
  if (v < 0) throw std::invalid_argument(name + " must be non-negative (got " + std::to_string(v) + ")");
  value = static_cast<U>(v);
}

}  // namespace

void load(const ros::NodeHandle& nh, const std::string& name, std::uint64_t& value) { loadUnsigned(nh, name, value); }

std::string paramName(const ros::NodeHandle& nh, const std::string& name) { return nh.resolveName(name); }

}  // namespace da_bsp_ros
