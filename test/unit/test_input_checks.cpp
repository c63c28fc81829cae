// The checks of received messages (msg_conversions.h), field by field: NaN, +-Inf and values
// beyond the limit in every float field a node uses are refused with "field = value: allowed
// range [unit]"; the limits themselves, an empty frame_id and the expected one are accepted; a
// wrong frame_id is refused naming it. Every node calls these checks on each message it
// receives (bad_input.test proves the plumbing and that nothing non-finite is published).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <geometry_msgs/AccelStamped.h>
#include <geometry_msgs/PointStamped.h>

#include "catamaran_sim/ros/msg_conversions.h"

namespace cr = catamaran_sim::ros_glue;
using catamaran_sim::model::formatNumber;

namespace {

int cases = 0;  // bad-input cases tried in this file
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// One float field of a message: its name in the problem text, how to set it, its limit and unit.
template <class Msg>
struct Field {
  std::string name;
  std::function<void(Msg&, double)> set;
  double limit;
  std::string unit;
};

std::string rangeText(const std::string& field, double v, double limit, const std::string& unit) {
  return field + " = " + formatNumber(v) + ": must be in [" + formatNumber(-limit) + ", " + formatNumber(limit) +
         "] [" + unit + "]";
}

/// For every field: NaN, +-Inf and +-1.5 limit are refused with the field, the value and the
/// range; +-limit are accepted. `check` returns the problem text of a message ("" if none).
template <class Msg>
void expectEveryFieldChecked(const Msg& good, const std::vector<Field<Msg>>& fields,
                             const std::function<std::string(const Msg&)>& check) {
  ASSERT_EQ(check(good), "");
  for (const auto& f : fields) {
    for (double bad : {kNan, kInf, -kInf, 1.5 * f.limit, -1.5 * f.limit, 1e300}) {
      Msg m = good;
      f.set(m, bad);
      EXPECT_EQ(check(m), rangeText(f.name, bad, f.limit, f.unit));
      ++cases;
    }
    for (double edge : {f.limit, -f.limit}) {
      Msg m = good;
      f.set(m, edge);
      EXPECT_EQ(check(m), "") << f.name << " = " << edge;
    }
  }
}

/// Three fields x, y, z of a vector reached by `get`.
template <class Msg, class Get>
std::vector<Field<Msg>> xyz(const std::string& name, Get get, double limit, const std::string& unit) {
  return {{name + ".x", [get](Msg& m, double v) { get(m).x = v; }, limit, unit},
          {name + ".y", [get](Msg& m, double v) { get(m).y = v; }, limit, unit},
          {name + ".z", [get](Msg& m, double v) { get(m).z = v; }, limit, unit}};
}

template <class T>
void append(std::vector<T>& a, const std::vector<T>& b) {
  a.insert(a.end(), b.begin(), b.end());
}

/// A bad frame_id is refused naming it and the expected frame; "" and the expected one pass.
template <class Msg>
void expectFrameChecked(Msg good, const std::string& expected, std::function<std::string&(Msg&)> frame,
                        const std::function<std::string(const Msg&)>& check, const std::string& field) {
  for (const std::string& ok : {std::string(), expected}) {
    frame(good) = ok;
    EXPECT_EQ(check(good), "") << "'" << ok << "'";
  }
  for (const std::string& bad : {std::string("wrong"), std::string(" "), expected + "_x", std::string("/") + expected}) {
    Msg m = good;
    frame(m) = bad;
    EXPECT_EQ(check(m), field + " = '" + bad + "': must be '" + expected + "' (or empty)");
    ++cases;
  }
}

/// A unit quaternion field: NaN or Inf in any component, or a norm off 1, is refused.
template <class Msg>
void expectUnitQuaternionChecked(const Msg& good, const std::string& name,
                                 std::function<geometry_msgs::Quaternion&(Msg&)> q,
                                 const std::function<std::string(const Msg&)>& check) {
  const std::vector<std::pair<const char*, double geometry_msgs::Quaternion::*>> parts = {
      {".w", &geometry_msgs::Quaternion::w}, {".x", &geometry_msgs::Quaternion::x},
      {".y", &geometry_msgs::Quaternion::y}, {".z", &geometry_msgs::Quaternion::z}};
  for (const auto& part : parts) {
    for (double bad : {kNan, kInf, -kInf}) {
      Msg m = good;
      q(m).*part.second = bad;
      EXPECT_EQ(check(m), name + part.first + " = " + formatNumber(bad) + ": must be finite [-]");
      ++cases;
    }
    for (double bad : {2.0, 0.5, 1e300}) {
      Msg m = good;
      q(m) = geometry_msgs::Quaternion();
      q(m).*part.second = bad;
      EXPECT_NE(check(m).find(name + " = (norm " + formatNumber(bad) + "): must be a unit quaternion"),
                std::string::npos) << check(m);
      ++cases;
    }
  }
  Msg m = good;
  q(m) = geometry_msgs::Quaternion();  // all zero: no rotation at all
  EXPECT_NE(check(m).find("(norm 0)"), std::string::npos) << check(m);
  ++cases;
}

nav_msgs::Odometry goodOdometry() {
  nav_msgs::Odometry m;
  m.header.frame_id = "world";
  m.child_frame_id = "boat/base_link";
  m.pose.pose.orientation.w = 1.0;
  return m;
}

}  // namespace

TEST(InputChecks, EveryOdometryFieldAndFrame) {
  using M = nav_msgs::Odometry;
  const std::function<std::string(const M&)> check = [](const M& m) {
    return cr::odometryProblem(m, "world", "boat/base_link");
  };
  std::vector<Field<M>> f = xyz<M>("pose.pose.position", [](M& m) -> auto& { return m.pose.pose.position; },
                                   cr::kMaxPosition, "m");
  append(f, xyz<M>("twist.twist.linear", [](M& m) -> auto& { return m.twist.twist.linear; }, cr::kMaxSpeed, "m/s"));
  append(f, xyz<M>("twist.twist.angular", [](M& m) -> auto& { return m.twist.twist.angular; }, cr::kMaxRate, "rad/s"));
  expectEveryFieldChecked(goodOdometry(), f, check);
  expectUnitQuaternionChecked<M>(goodOdometry(), "pose.pose.orientation",
                                 [](M& m) -> auto& { return m.pose.pose.orientation; }, check);
  expectFrameChecked<M>(goodOdometry(), "world", [](M& m) -> auto& { return m.header.frame_id; }, check,
                        "header.frame_id");
  expectFrameChecked<M>(goodOdometry(), "boat/base_link", [](M& m) -> auto& { return m.child_frame_id; }, check,
                        "child_frame_id");
  // The covariances are not used: a NaN there is no reason to refuse the state.
  M m = goodOdometry();
  m.pose.covariance[0] = m.twist.covariance[35] = kNan;
  EXPECT_EQ(check(m), "");
  // Several problems at once are all named.
  m.pose.pose.position.x = kNan;
  m.header.frame_id = "map";
  EXPECT_EQ(check(m), "pose.pose.position.x = nan: must be in [-1e+07, 1e+07] [m]; "
                      "header.frame_id = 'map': must be 'world' (or empty)");
}

TEST(InputChecks, EveryWrenchAndVectorFieldAndFrame) {
  using W = geometry_msgs::WrenchStamped;
  const std::function<std::string(const W&)> wrench = [](const W& m) { return cr::wrenchProblem(m, "b/base_link"); };
  std::vector<Field<W>> fw = xyz<W>("wrench.force", [](W& m) -> auto& { return m.wrench.force; }, cr::kMaxForce, "N");
  append(fw, xyz<W>("wrench.torque", [](W& m) -> auto& { return m.wrench.torque; }, cr::kMaxTorque, "N m"));
  expectEveryFieldChecked(W(), fw, wrench);
  expectFrameChecked<W>(W(), "b/base_link", [](W& m) -> auto& { return m.header.frame_id; }, wrench, "header.frame_id");

  using V = geometry_msgs::Vector3Stamped;
  for (const auto& kind : {std::make_pair(cr::kMaxWindSpeed, "wind"), std::make_pair(cr::kMaxCurrentSpeed, "current")}) {
    const double limit = kind.first;
    const std::function<std::string(const V&)> vec = [limit](const V& m) {
      return cr::vectorProblem(m, "world", limit, "m/s");
    };
    expectEveryFieldChecked(V(), xyz<V>("vector", [](V& m) -> auto& { return m.vector; }, limit, "m/s"), vec);
    expectFrameChecked<V>(V(), "world", [](V& m) -> auto& { return m.header.frame_id; }, vec, "header.frame_id");
  }

  using A = geometry_msgs::AccelStamped;
  const std::function<std::string(const A&)> accel = [](const A& m) { return cr::accelProblem(m.accel); };
  std::vector<Field<A>> fa =
      xyz<A>("accel.linear", [](A& m) -> auto& { return m.accel.linear; }, cr::kMaxAcceleration, "m/s^2");
  append(fa, xyz<A>("accel.angular", [](A& m) -> auto& { return m.accel.angular; }, cr::kMaxAngularAcceleration,
                    "rad/s^2"));
  expectEveryFieldChecked(A(), fa, accel);
}

TEST(InputChecks, EveryImuAndNavSatFixField) {
  using I = sensor_msgs::Imu;
  I imu;
  imu.orientation.w = 1.0;
  const std::function<std::string(const I&)> check = [](const I& m) { return cr::imuProblem(m, "b/imu_link"); };
  std::vector<Field<I>> f = xyz<I>("angular_velocity", [](I& m) -> auto& { return m.angular_velocity; },
                                   cr::kMaxRate, "rad/s");
  append(f, xyz<I>("linear_acceleration", [](I& m) -> auto& { return m.linear_acceleration; },
                   cr::kMaxAcceleration, "m/s^2"));
  expectEveryFieldChecked(imu, f, check);
  expectUnitQuaternionChecked<I>(imu, "orientation", [](I& m) -> auto& { return m.orientation; }, check);
  expectFrameChecked<I>(imu, "b/imu_link", [](I& m) -> auto& { return m.header.frame_id; }, check, "header.frame_id");
  imu.orientation_covariance[0] = -1.0;  // "no orientation estimate" (REP 145): not checked
  imu.angular_velocity_covariance[4] = kNan;
  EXPECT_EQ(check(imu), "");

  using N = sensor_msgs::NavSatFix;
  const std::function<std::string(const N&)> fix = [](const N& m) { return cr::navSatFixProblem(m, "b/gps_link"); };
  struct Limit {
    const char* name;
    double N::*field;
    double lo, hi;
    const char* unit;
  };
  for (const Limit& l : {Limit{"latitude", &N::latitude, -90, 90, "deg"},
                         Limit{"longitude", &N::longitude, -180, 180, "deg"},
                         Limit{"altitude", &N::altitude, -1e4, 1e5, "m"}}) {
    for (double bad : {kNan, kInf, -kInf, 1.5 * l.hi, 1.5 * l.lo, 1e300}) {
      N m;
      m.*l.field = bad;
      EXPECT_EQ(fix(m), std::string(l.name) + " = " + formatNumber(bad) + ": must be in [" + formatNumber(l.lo) +
                            ", " + formatNumber(l.hi) + "] [" + l.unit + "]");
      ++cases;
    }
    for (double edge : {l.lo, l.hi}) {
      N m;
      m.*l.field = edge;
      EXPECT_EQ(fix(m), "");
    }
  }
  expectFrameChecked<N>(N(), "b/gps_link", [](N& m) -> auto& { return m.header.frame_id; }, fix, "header.frame_id");
}

TEST(InputChecks, EveryTwistAndPointField) {
  using T = geometry_msgs::TwistStamped;
  const std::function<std::string(const T&)> twist = [](const T& m) { return cr::twistProblem(m, "world"); };
  std::vector<Field<T>> f = xyz<T>("twist.linear", [](T& m) -> auto& { return m.twist.linear; }, cr::kMaxSpeed, "m/s");
  append(f, xyz<T>("twist.angular", [](T& m) -> auto& { return m.twist.angular; }, cr::kMaxRate, "rad/s"));
  expectEveryFieldChecked(T(), f, twist);
  expectFrameChecked<T>(T(), "world", [](T& m) -> auto& { return m.header.frame_id; }, twist, "header.frame_id");

  using P = geometry_msgs::PointStamped;
  const std::function<std::string(const P&)> point = [](const P& m) {
    return cr::pointProblem(m.point, "point", cr::kMaxPosition, "m");
  };
  expectEveryFieldChecked(P(), xyz<P>("point", [](P& m) -> auto& { return m.point; }, cr::kMaxPosition, "m"), point);
}

TEST(InputChecks, ProblemsJoin) {
  EXPECT_EQ(cr::joinProblems("", ""), "");
  EXPECT_EQ(cr::joinProblems("a", ""), "a");
  EXPECT_EQ(cr::joinProblems("", "b"), "b");
  EXPECT_EQ(cr::joinProblems("a", "b"), "a; b");
  std::printf("bad-input cases tried: %d\n", cases);
}
