// Reading parameters into the core's Options structs: the struct's member initialisers are the
// defaults (one source of truth), the parameter names are the field names, and validate() names the
// field of a bad value, so a bad parameter stops start-up with a message naming it.
#pragma once

#include <ros/node_handle.h>

#include <cstdint>
#include <string>

namespace da_bsp_ros {

// value = the parameter `name` if set, else value unchanged.
template <typename T>
void load(const ros::NodeHandle& nh, const std::string& name, T& value) {
  nh.param(name, value, value);
}
void load(const ros::NodeHandle& nh, const std::string& name, std::uint64_t& value);  // seeds, counts (size_t)

// The full name of a private parameter, for messages.
std::string paramName(const ros::NodeHandle& nh, const std::string& name);

}  // namespace da_bsp_ros
