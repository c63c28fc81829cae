/// \file param_reader.h
/// \brief Reads private ROS parameters with defaults and ranges, collecting every problem
/// (name, value, allowed range, unit) so that a node can report them all and exit non-zero.
#pragma once

#include <ros/node_handle.h>

#include <cmath>
#include <string>
#include <vector>

#include "catamaran_sim/model/problems.h"

namespace catamaran_sim {
namespace ros_glue {

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& private_nh);

  /// \brief A number in [lo, hi] (lo excluded if lo_strict) [unit]. Every getter returns
  /// `fallback` for a value it refuses, so that no refused value is used in a later check.
  double number(const std::string& name, double fallback, double lo, double hi,
                const std::string& unit, bool lo_strict = false);
  /// \brief A number of any value, NaN included [unit]: for values whose range the caller
  /// checks itself (e.g. with a core validate()).
  double value(const std::string& name, double fallback, const std::string& unit);
  int integer(const std::string& name, int fallback, int lo, int hi);
  bool boolean(const std::string& name, bool fallback);
  /// \brief A string; if `allowed` is non-empty it must be one of them.
  std::string text(const std::string& name, const std::string& fallback,
                   const std::vector<std::string>& allowed = {});
  /// \brief A list of `fallback.size()` finite numbers, each within [-limit, limit] [unit].
  std::vector<double> numbers(const std::string& name, const std::vector<double>& fallback,
                              const std::string& unit, double limit = INFINITY);
  /// \brief A list of any length that is a multiple of `group` (pairs: 2), of finite numbers
  /// within [-limit, limit] [unit]; empty if not set.
  std::vector<double> numberList(const std::string& name, int group, double limit,
                                 const std::string& unit);
  /// \brief A frame prefix (frame_prefix): possibly empty, without spaces.
  std::string framePrefix(const std::string& name);
  /// \brief A frame name, `prefix` + the parameter: non-empty, without spaces.
  std::string frame(const std::string& name, const std::string& fallback, const std::string& prefix = "");
  /// \brief A list of strings, each one of `allowed` (any, if `allowed` is empty).
  std::vector<std::string> texts(const std::string& name,
                                 const std::vector<std::string>& fallback,
                                 const std::vector<std::string>& allowed);

  model::Problems& problems() { return problems_; }
  /// \brief Logs every problem with ROS_FATAL and returns false if there were any; logs the
  /// resolved parameters with ROS_INFO otherwise.
  bool report(const std::string& node_name);

 private:
  std::string key(const std::string& name) const;
  /// \brief numbers() and numberList(): `size` numbers (0: any multiple of `group`).
  std::vector<double> readNumbers(const std::string& name, const std::vector<double>& fallback,
                                  int size, int group, double limit, const std::string& unit);
  ros::NodeHandle nh_;
  model::Problems problems_;
  std::vector<std::string> resolved_;
};

/// \brief Path of a config file: absolute as given, else under the package's config/ folder.
std::string configPath(const std::string& name);

}  // namespace ros_glue
}  // namespace catamaran_sim
