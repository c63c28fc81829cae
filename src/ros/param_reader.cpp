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
/// A parameter value as text for a problem line; a long string is cut, a list shown by its length.
std::string xmlText(const XmlRpc::XmlRpcValue& v) {
  XmlRpc::XmlRpcValue copy = v;  // XmlRpcValue's accessors are not const
  switch (copy.getType()) {
    case XmlRpc::XmlRpcValue::TypeString: {
      const std::string s = static_cast<std::string>(copy);
      return s.size() > 60 ? s.substr(0, 57) + "..." : s;
    }
    case XmlRpc::XmlRpcValue::TypeBoolean: return static_cast<bool>(copy) ? "true" : "false";
    case XmlRpc::XmlRpcValue::TypeInt: return std::to_string(static_cast<int>(copy));
    case XmlRpc::XmlRpcValue::TypeDouble: return formatNumber(static_cast<double>(copy));
    case XmlRpc::XmlRpcValue::TypeArray: return "(a list of " + std::to_string(copy.size()) + ")";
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
  const size_t before = problems_.list().size();
  problems_.requireRange(key(name), value, lo, hi, unit, lo_strict);
  resolved_.push_back(name + " = " + formatNumber(value) + " [" + unit + "]");
  return problems_.list().size() == before ? value : fallback;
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
  const size_t before = problems_.list().size();
  problems_.requireRange(key(name), value, lo, hi, "-");
  resolved_.push_back(name + " = " + std::to_string(value));
  return problems_.list().size() == before ? value : fallback;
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
                                         const std::string& unit, double limit) {
  return readNumbers(name, fallback, static_cast<int>(fallback.size()), 1, limit, unit);
}

std::vector<double> ParamReader::numberList(const std::string& name, int group, double limit,
                                            const std::string& unit) {
  return readNumbers(name, {}, 0, group, limit, unit);
}

std::vector<double> ParamReader::readNumbers(const std::string& name,
                                             const std::vector<double>& fallback, int size,
                                             int group, double limit, const std::string& unit) {
  XmlRpc::XmlRpcValue raw;
  std::vector<double> value = fallback;
  if (nh_.getParam(name, raw)) {
    const std::string count = size > 0 ? std::to_string(size) : "a multiple of " + std::to_string(group);
    const std::string want = "must be a list of " + count + " numbers [" + unit + "]";
    if (raw.getType() != XmlRpc::XmlRpcValue::TypeArray ||
        (size > 0 ? raw.size() != size : raw.size() % group != 0)) {
      problems_.add(key(name), xmlText(raw), want);
      return fallback;
    }
    value.assign(raw.size(), 0.0);
    for (int i = 0; i < raw.size(); ++i) {
      if (!asDouble(raw[i], &value[i])) {
        problems_.add(key(name) + "[" + std::to_string(i) + "]", xmlText(raw[i]), want);
        return fallback;
      }
    }
  }
  std::string shown;
  const size_t before = problems_.list().size();
  for (size_t i = 0; i < value.size(); ++i) {
    const std::string k = key(name) + "[" + std::to_string(i) + "]";
    if (std::isinf(limit)) problems_.requireFinite(k, value[i], unit);
    else problems_.requireRange(k, value[i], -limit, limit, unit);
    shown += (i ? ", " : "") + formatNumber(value[i]);
  }
  resolved_.push_back(name + " = [" + shown + "] [" + unit + "]");
  return problems_.list().size() == before ? value : fallback;
}

std::string ParamReader::framePrefix(const std::string& name) {
  const std::string prefix = text(name, "");
  if (prefix.find(' ') != std::string::npos)
    problems_.add(key(name), "'" + prefix + "'", "must be without spaces");
  return prefix;
}

std::string ParamReader::frame(const std::string& name, const std::string& fallback, const std::string& prefix) {
  const std::string frame = prefix + text(name, fallback);
  if (frame.empty() || frame.find(' ') != std::string::npos)
    problems_.add(key(name), "'" + frame + "'", "must be non-empty, without spaces");
  return frame;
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
    bool ok = allowed.empty();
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
