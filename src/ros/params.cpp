#include "da_bsp_planner/ros/params.h"

#include <stdexcept>

namespace da_bsp_ros {
namespace {

const char* typeName(const XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return "a boolean";
    case XmlRpc::XmlRpcValue::TypeInt:
      return "an integer";
    case XmlRpc::XmlRpcValue::TypeDouble:
      return "a number with a fraction";
    case XmlRpc::XmlRpcValue::TypeString:
      return "a string";
    case XmlRpc::XmlRpcValue::TypeArray:
      return "a list";
    case XmlRpc::XmlRpcValue::TypeStruct:
      return "a map";
    default:
      return "of another type";
  }
}

[[noreturn]] void wrongType(XmlRpc::XmlRpcValue& v, const std::string& name, const std::string& expected) {
  std::string got = typeName(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeString) got += " '" + static_cast<std::string>(v) + "'";
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) got += " (" + std::to_string(static_cast<double>(v)) + ")";
  throw std::invalid_argument(name + " must be " + expected + ", got " + got);
}

}  // namespace

bool MapParams::get(const std::string& name, XmlRpc::XmlRpcValue& value) const {
  if (map_.getType() != XmlRpc::XmlRpcValue::TypeStruct || !map_.hasMember(name)) return false;
  value = map_[name];
  return true;
}

double toNumber(XmlRpc::XmlRpcValue& v, const std::string& name) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(v);
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  wrongType(v, name, "a number");
}

int toInteger(XmlRpc::XmlRpcValue& v, const std::string& name) {
  if (v.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(v);
  wrongType(v, name, "an integer");
}

void load(const ParamSource& params, const std::string& name, double& value) {
  XmlRpc::XmlRpcValue v;
  if (params.get(name, v)) value = toNumber(v, name);
}

void load(const ParamSource& params, const std::string& name, int& value) {
  XmlRpc::XmlRpcValue v;
  if (params.get(name, v)) value = toInteger(v, name);
}

void load(const ParamSource& params, const std::string& name, long& value) {
  XmlRpc::XmlRpcValue v;
  if (params.get(name, v)) value = toInteger(v, name);
}

void load(const ParamSource& params, const std::string& name, bool& value) {
  XmlRpc::XmlRpcValue v;
  if (!params.get(name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeBoolean) wrongType(v, name, "true or false");
  value = static_cast<bool>(v);
}

void load(const ParamSource& params, const std::string& name, std::string& value) {
  XmlRpc::XmlRpcValue v;
  if (!params.get(name, v)) return;
  if (v.getType() != XmlRpc::XmlRpcValue::TypeString) wrongType(v, name, "a string");
  value = static_cast<std::string>(v);
}

void load(const ParamSource& params, const std::string& name, std::uint64_t& value) {
  XmlRpc::XmlRpcValue v;
  if (!params.get(name, v)) return;
  const int n = toInteger(v, name);
  if (n < 0) throw std::invalid_argument(name + " must be non-negative (got " + std::to_string(n) + ")");
  value = static_cast<std::uint64_t>(n);
}

YAML::Node toYaml(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(static_cast<double>(v));
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) n.push_back(toYaml(v[i]));
      return n;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node n(YAML::NodeType::Map);
      for (auto& kv : v) n[kv.first] = toYaml(kv.second);
      return n;
    }
    default:
      return YAML::Node();
  }
}

std::string paramName(const ros::NodeHandle& nh, const std::string& name) {
  return nh.resolveName(name);
}

}  // namespace da_bsp_ros
