#include "catamaran_sim/ros/param_reader.h"

#include <ros/package.h>
#include <ros/console.h>

#include <cmath>

namespace catamaran_sim {
namespace ros_glue {

using model::formatNumber;

ParamReader::ParamReader(const ros::NodeHandle& private_nh) : nh_(private_nh) {}

std::string ParamReader::key(const std::string& name) const {
  return nh_.resolveName(name);
}

namespace {
/// A parameter value as text for a problem line; values whose XML form is long are not shown.
std::string xmlText(const XmlRpc::XmlRpcValue& v) {
  XmlRpc::XmlRpcValue copy = v;  // XmlRpcValue's accessors are not const
  if (copy.toXml().size() > 60) return "(value)";
  switch (copy.getType()) {
    case XmlRpc::XmlRpcValue::TypeString: return static_cast<std::string>(copy);
    case XmlRpc::XmlRpcValue::TypeBoolean: return static_cast<bool>(copy) ? "true" : "false";
    case XmlRpc::XmlRpcValue::TypeInt: return std::to_string(static_cast<int>(copy));
    case XmlRpc::XmlRpcValue::TypeDouble: return formatNumber(static_cast<double>(copy));
    case XmlRpc::XmlRpcValue::TypeArray: return "(a list)";
    case XmlRpc::XmlRpcValue::TypeStruct: return "(a mapping)";
    default: return "(invalid)";
  }
}

bool asDouble(const XmlRpc::XmlRpcValue& v, double* out) {
  XmlRpc::XmlRpcValue c = v;
  if (c.getType() == XmlRpc::XmlRpcValue::TypeDouble) *out = static_cast<double>(c);
  else if (c.getType() == XmlRpc::XmlRpcValue::TypeInt) *out = static_cast<int>(c);
  else return false;
  return true;
}
}  // namespace

double ParamReader::number(const std::string& name, double fallback, double lo, double hi,
                           const std::string& unit, bool lo_strict) {
  double value = fallback;
  XmlRpc::XmlRpcValue raw;
  if (nh_.getParam(name, raw) && !asDouble(raw, &value)) {
    problems_.add(key(name), xmlText(raw), "must be a number [" + unit + "]");
    return fallback;
  }
  problems_.requireRange(key(name), value, lo, hi, unit, lo_strict);
  resolved_.push_back(name + " = " + formatNumber(value) + " [" + unit + "]");
  return value;
}

double ParamReader::value(const std::string& name, double fallback, const std::string& unit) {
  double value = fallback;
  XmlRpc::XmlRpcValue raw;
  if (nh_.getParam(name, raw) && !asDouble(raw, &value)) {
    problems_.add(key(name), xmlText(raw), "must be a number [" + unit + "]");
    return fallback;
  }
  resolved_.push_back(name + " = " + formatNumber(value) + " [" + unit + "]");
  return value;
}

int ParamReader::integer(const std::string& name, int fallback, int lo, int hi) {
  int value = fallback;
  XmlRpc::XmlRpcValue raw;
  if (nh_.getParam(name, raw)) {
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeInt) {
      problems_.add(key(name), xmlText(raw), "must be a whole number");
      return fallback;
    }
    value = static_cast<int>(raw);
  }
  problems_.requireRange(key(name), value, lo, hi, "-");
  resolved_.push_back(name + " = " + std::to_string(value));
  return value;
}

bool ParamReader::boolean(const std::string& name, bool fallback) {
  XmlRpc::XmlRpcValue raw;
  bool value = fallback;
  if (nh_.getParam(name, raw)) {
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeBoolean) {
      problems_.add(key(name), xmlText(raw), "must be true or false");
      return fallback;
    }
    value = static_cast<bool>(raw);
  }
  resolved_.push_back(name + " = " + (value ? "true" : "false"));
  return value;
}

std::string ParamReader::text(const std::string& name, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
  XmlRpc::XmlRpcValue raw;
  std::string value = fallback;
  if (nh_.getParam(name, raw)) {
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeString) {
      problems_.add(key(name), xmlText(raw), "must be a string");
      return fallback;
    }
    value = static_cast<std::string>(raw);
  }
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok = ok || a == value;
      list += (list.empty() ? "" : " | ") + a;
    }
    if (!ok) problems_.add(key(name), value, "must be one of " + list);
  }
  resolved_.push_back(name + " = '" + value + "'");
  return value;
}

std::vector<double> ParamReader::numbers(const std::string& name,
                                         const std::vector<double>& fallback,
                                         const std::string& unit) {
  XmlRpc::XmlRpcValue raw;
  std::vector<double> value = fallback;
  if (nh_.getParam(name, raw)) {
    const std::string want = "must be a list of " + std::to_string(fallback.size()) +
                             " numbers [" + unit + "]";
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeArray ||
        raw.size() != static_cast<int>(fallback.size())) {
      problems_.add(key(name), xmlText(raw), want);
      return fallback;
    }
    for (int i = 0; i < raw.size(); ++i) {
      if (!asDouble(raw[i], &value[i])) {
        problems_.add(key(name) + "[" + std::to_string(i) + "]", xmlText(raw[i]), want);
        return fallback;
      }
    }
  }
  std::string shown;
  for (size_t i = 0; i < value.size(); ++i) {
    problems_.requireFinite(key(name) + "[" + std::to_string(i) + "]", value[i], unit);
    shown += (i ? ", " : "") + formatNumber(value[i]);
  }
  resolved_.push_back(name + " = [" + shown + "] [" + unit + "]");
  return value;
}

std::vector<std::string> ParamReader::texts(const std::string& name,
                                            const std::vector<std::string>& fallback,
                                            const std::vector<std::string>& allowed) {
  XmlRpc::XmlRpcValue raw;
  std::vector<std::string> value = fallback;
  if (nh_.getParam(name, raw)) {
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeArray) {
      problems_.add(key(name), xmlText(raw), "must be a list of strings");
      return fallback;
    }
    value.clear();
    for (int i = 0; i < raw.size(); ++i) {
      if (raw[i].getType() != XmlRpc::XmlRpcValue::TypeString) {
        problems_.add(key(name) + "[" + std::to_string(i) + "]", xmlText(raw[i]), "must be a string");
        continue;
      }
      value.push_back(static_cast<std::string>(raw[i]));
    }
  }
  std::string shown;
  for (const auto& v : value) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == v;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
      problems_.add(key(name), v, "each entry must be one of " + list);
    }
    shown += (shown.empty() ? "" : ", ") + v;
  }
  resolved_.push_back(name + " = [" + shown + "]");
  return value;
}

bool ParamReader::report(const std::string& node_name) {
  if (!problems_.empty()) {
    for (const auto& p : problems_.list()) ROS_FATAL("%s: %s", node_name.c_str(), p.str().c_str());
    return false;
  }
  for (const auto& r : resolved_) ROS_INFO("%s: %s", node_name.c_str(), r.c_str());
  return true;
}

std::string configPath(const std::string& name) {
  if (!name.empty() && name[0] == '/') return name;
  return ros::package::getPath("catamaran_sim") + "/config/" + name;
}

}  // namespace ros_glue
}  // namespace catamaran_sim
