// Reading parameters into the core's Options structs: the struct's member initialisers are the
// defaults (one source of truth), the parameter names are the field names, and a parameter of the
// wrong type (sigma_hit: 'abc', max_beams: 2.5) stops start-up naming it, as validate() does for a bad
// value, instead of silently keeping the default or truncating.
#pragma once

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

namespace da_bsp_ros {

// value = the parameter `name` if set, else value unchanged; throws std::invalid_argument naming the
// parameter when it is set with the wrong type. An integer is a number; a number is not an integer.
void load(const ros::NodeHandle& nh, const std::string& name, double& value);
void load(const ros::NodeHandle& nh, const std::string& name, int& value);
void load(const ros::NodeHandle& nh, const std::string& name, long& value);
void load(const ros::NodeHandle& nh, const std::string& name, bool& value);
void load(const ros::NodeHandle& nh, const std::string& name, std::string& value);
void load(const ros::NodeHandle& nh, const std::string& name, std::uint64_t& value);  // seeds, counts (size_t)

// An XmlRpc value as a number / an integer; throws std::invalid_argument naming `name` otherwise.
double toNumber(XmlRpc::XmlRpcValue& v, const std::string& name);
int toInteger(XmlRpc::XmlRpcValue& v, const std::string& name);

// An XmlRpc value (a parameter's list or map) as YAML, for the core's YAML parsers.
YAML::Node toYaml(XmlRpc::XmlRpcValue& v);

// The full name of a private parameter, for messages.
std::string paramName(const ros::NodeHandle& nh, const std::string& name);

}  // namespace da_bsp_ros
