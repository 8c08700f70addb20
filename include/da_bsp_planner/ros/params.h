// Reading parameters into the core's Options structs: the struct's member initialisers are the
// defaults (one source of truth), the parameter names are the field names, and a parameter of the
// wrong type (sigma_hit: 'abc', max_beams: 2.5) stops start-up naming it, as validate() does for a bad
// value, instead of silently keeping the default or truncating.
#pragma once

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <utility>

namespace da_bsp_ros {

// Where the loaders read parameters: a node's namespace on the parameter server, or a map of them
// (the parameter fuzz target, tests): the same loaders and checks for both.
class ParamSource {
 public:
  virtual ~ParamSource() = default;
  // The parameter `name`, or false when it is not set.
  virtual bool get(const std::string& name, XmlRpc::XmlRpcValue& value) const = 0;
  // Its full name, for messages.
  virtual std::string fullName(const std::string& name) const = 0;
  bool has(const std::string& name) const {
    XmlRpc::XmlRpcValue v;
    return get(name, v);
  }
};

class NodeHandleParams final : public ParamSource {
 public:
  explicit NodeHandleParams(ros::NodeHandle nh) : nh_(std::move(nh)) {}
  bool get(const std::string& name, XmlRpc::XmlRpcValue& value) const override { return nh_.getParam(name, value); }
  std::string fullName(const std::string& name) const override { return nh_.resolveName(name); }

 private:
  ros::NodeHandle nh_;
};

// The members of an XmlRpc map (a struct) as parameters of the namespace `ns`.
class MapParams final : public ParamSource {
 public:
  explicit MapParams(XmlRpc::XmlRpcValue map, std::string ns = "~") : map_(std::move(map)), ns_(std::move(ns)) {}
  bool get(const std::string& name, XmlRpc::XmlRpcValue& value) const override;
  std::string fullName(const std::string& name) const override { return ns_ + name; }

 private:
  mutable XmlRpc::XmlRpcValue map_;  // XmlRpcValue has no const lookup
  std::string ns_;
};

// value = the parameter `name` if set, else value unchanged; throws std::invalid_argument naming the
// parameter when it is set with the wrong type. An integer is a number; a number is not an integer.
void load(const ParamSource& params, const std::string& name, double& value);
void load(const ParamSource& params, const std::string& name, int& value);
void load(const ParamSource& params, const std::string& name, long& value);
void load(const ParamSource& params, const std::string& name, bool& value);
void load(const ParamSource& params, const std::string& name, std::string& value);
void load(const ParamSource& params, const std::string& name, std::uint64_t& value);  // seeds, counts (size_t)
// The same from a node's namespace.
template <typename T>
void load(const ros::NodeHandle& nh, const std::string& name, T& value) {
  load(NodeHandleParams(nh), name, value);
}

// Loads the parameter named as the field (one name, so that validate()'s message names what the user
// set); DA_BSP_LOAD_AS prefixes it ("mismatch_" + seed).
#define DA_BSP_LOAD(params, object, field) ::da_bsp_ros::load(params, #field, (object).field)
#define DA_BSP_LOAD_AS(params, prefix, object, field) ::da_bsp_ros::load(params, prefix #field, (object).field)

// An XmlRpc value as a number / an integer; throws std::invalid_argument naming `name` otherwise.
double toNumber(XmlRpc::XmlRpcValue& v, const std::string& name);
int toInteger(XmlRpc::XmlRpcValue& v, const std::string& name);

// An XmlRpc value (a parameter's list or map) as YAML, for the core's YAML parsers.
YAML::Node toYaml(XmlRpc::XmlRpcValue& v);

// The full name of a private parameter, for messages.
std::string paramName(const ros::NodeHandle& nh, const std::string& name);

}  // namespace da_bsp_ros
