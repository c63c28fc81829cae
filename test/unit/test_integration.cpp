// Integration: RK4 convergence, the quaternion option against the Euler option, and a
// capsize (through 360 deg of roll, and through theta = 90 deg) survived by the quaternion.
#include <gtest/gtest.h>

#include <cmath>

#include "catamaran_sim/model/kinematics.h"
#include "test_support.h"

namespace cm = catamaran_sim::model;
using cm::StateVector;
using cm::Vec2;
using cm::Vec6;

namespace {

double maxAbsDiff(const std::vector<cm::Row>& a, const std::vector<cm::Row>& b, int first_col,
                  int last_col) {
  EXPECT_EQ(a.size(), b.size());
  double e = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    for (int j = first_col; j <= last_col; ++j) e = std::max(e, std::abs(a[i][j] - b[i][j]));
  return e;
}

}  // namespace

TEST(Integration, HalvingTheRk4StepChangesTheReferenceTurnByLessThan1e6) {
  cm::Scenario s = test_support::loadScenarioFile("c_turn_rk4.yaml");
  const auto coarse = test_support::runScenario(s);
  s.step = 0.005;
  s.steps *= 2;
  s.output_every *= 2;
  const auto fine = test_support::runScenario(s);
  const double pose_vel = maxAbsDiff(coarse, fine, 1, 12);  // eta [m, rad] and nu [m/s, rad/s]
  double prop_rel = 0;                                       // propeller speeds, relative
  for (size_t i = 0; i < coarse.size(); ++i)
    for (int j = 13; j <= 14; ++j)
      prop_rel = std::max(prop_rel, std::abs(coarse[i][j] - fine[i][j]) / std::max(1.0, std::abs(fine[i][j])));
  std::printf("[ measured ] h 0.01 vs 0.005 over 60 s: eta/nu max abs %.3g, propeller max rel %.3g\n",
              pose_vel, prop_rel);
  EXPECT_LT(pose_vel, 1e-6);
  EXPECT_LT(prop_rel, 1e-6);
}

TEST(Integration, QuaternionAttitudeAgreesWithEulerOnTheReferenceTurn) {
  cm::Scenario s = test_support::loadScenarioFile("c_turn_rk4.yaml");
  const auto euler = test_support::runScenario(s);
  s.attitude = cm::Attitude::kQuaternion;
  const auto quat = test_support::runScenario(s);
  const double e = maxAbsDiff(euler, quat, 1, 14);
  std::printf("[ measured ] quaternion vs Euler, all columns over 60 s: max abs %.3g\n", e);
  // Not to rounding: the quaternion's restoring is the one at any attitude, which differs from
  // Fossen's linear one by terms of third order (G55 theta^3 / 6 and rho g A_w z theta^2 / 2
  // at the turn's 0.03 rad of pitch and 4.6 cm of heave: 0.01 N m, 0.15 N); they move the 60 s
  // turn by about a millimetre. An error in the kinematics would show at first order (metres).
  EXPECT_LT(e, 5e-3);
  EXPECT_GT(quat.back()[6], 12.9);  // psi is unwrapped: 12.99 rad after 60 s
}

TEST(Integration, SemiImplicitEulerUpdatesVelocityBeforePosition) {
  // One step from rest with a surge force F: nu1 = h F/M11-ish, and x already moves by h u1
  // (plain forward Euler would leave x at 0 after the first step).
  const auto m = test_support::otterModel();
  cm::Inputs in;
  in.tau_external(0) = 100.0;
  StateVector x = cm::makeState(Vec6::Zero(), Vec6::Zero(), Vec2::Zero(), 0, cm::Attitude::kEuler);
  const StateVector d = m->derivative(x, in, cm::Attitude::kEuler);
  cm::step(*m, cm::Integrator::kSemiImplicitEuler, cm::Attitude::kEuler, in, 0.01, x);
  EXPECT_DOUBLE_EQ(x(cm::kNu), 0.01 * d(cm::kNu));
  EXPECT_DOUBLE_EQ(x(cm::kPos), 0.01 * x(cm::kNu));
}

namespace {

/// Applies a constant external moment and checks the quaternion run stays finite, unit and
/// continuous; returns the total rotation angle integrated from the body rates [rad].
double capsize(int axis, double moment, double seconds, int* blowups) {
  const auto m = test_support::otterModel();
  cm::Inputs in;
  in.tau_external(axis) = moment;
  StateVector x = cm::makeState(Vec6::Zero(), Vec6::Zero(), Vec2::Zero(), 0, cm::Attitude::kQuaternion);
  double turned = 0.0, max_jump = 0.0, max_rate = 0.0;
  const double h = 0.01;
  for (int k = 0; k < seconds / h; ++k) {
    const cm::Vec4 q_prev = x.segment<4>(cm::kAtt);
    cm::step(*m, cm::Integrator::kRk4, cm::Attitude::kQuaternion, in, h, x);
    if (!x.allFinite()) ++*blowups;
    EXPECT_NEAR(x.segment<4>(cm::kAtt).norm(), 1.0, 1e-12);
    max_jump = std::max(max_jump, (x.segment<4>(cm::kAtt) - q_prev).norm());
    max_rate = std::max(max_rate, x.segment<3>(cm::kNu + 3).norm());
    turned += h * std::abs(x(cm::kNu + axis));
  }
  // Continuity: no step moves the unit quaternion by more than the body rate allows,
  // |dq| <= |w| h / 2 (plus 10% for the change of w within a step); no sign flips.
  EXPECT_LT(max_jump, 1.1 * 0.5 * max_rate * h);
  std::printf("[ measured ] largest body rate %.1f rad/s, largest quaternion step %.4f\n", max_rate, max_jump);
  return turned;
}

}  // namespace

TEST(Integration, QuaternionSurvivesARollMomentThatTurnsTheBoatOverThrough360Degrees) {
  // 4000 N m exceeds the largest righting moment G44 = 967 N m (at 90 deg of heel): the boat
  // rolls over and over.
  int blowups = 0;
  const double turned = capsize(3, 4000.0, 10.0, &blowups);
  EXPECT_EQ(blowups, 0);
  std::printf("[ measured ] roll capsize: turned %.1f rad in 10 s\n", turned);
  EXPECT_GT(turned, 2 * M_PI);
}

TEST(Integration, QuaternionSurvivesPitchingThroughNinetyDegrees) {
  // The Euler-angle kinematics are singular at theta = +-90 deg (1/cos theta); the quaternion
  // is not. 6000 N m exceeds the largest pitch restoring moment, G55' = 2743 N m.
  int blowups = 0;
  const double turned = capsize(4, 6000.0, 6.0, &blowups);
  EXPECT_EQ(blowups, 0);
  EXPECT_GT(turned, M_PI);
}
