// The capsize detector (model/capsize.h): heel from both attitude options, one report per
// capsize with hysteresis and a dwell before re-arming (simulate's report: test_simulate).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "catamaran_sim/model/capsize.h"
#include "catamaran_sim/model/vessel_state.h"

namespace cm = catamaran_sim::model;
using cm::CapsizeDetector;
using Event = CapsizeDetector::Event;

namespace {
constexpr double kDeg = M_PI / 180.0;

/// Feeds heel angles [deg] at 0.01 s intervals from t0; returns the events that are not kNone.
std::vector<Event> feed(CapsizeDetector& d, const std::vector<double>& heel_deg, double* t) {
  std::vector<Event> out;
  for (double h : heel_deg) {
    const Event e = d.update(*t, std::cos(h * kDeg));
    if (e != Event::kNone) out.push_back(e);
    *t += 0.01;
  }
  return out;
}

std::vector<double> hold(double deg, int n) { return std::vector<double>(n, deg); }
}  // namespace

TEST(Capsize, HeelIsTheTiltOfTheBodyDownAxisForBothAttitudes) {
  for (double phi : {0.0, 0.3, -1.2, 1.6, 2.5, -3.0})
    for (double theta : {0.0, 0.4, -1.0, 1.5}) {
      cm::Vec6 eta;
      eta << 0, 0, 0, phi, theta, 0.7;
      const auto xe = cm::makeState(eta, cm::Vec6::Zero(), cm::Vec2::Zero(), 0, cm::Attitude::kEuler);
      const auto xq = cm::makeState(eta, cm::Vec6::Zero(), cm::Vec2::Zero(), 0, cm::Attitude::kQuaternion);
      const double want = std::cos(phi) * std::cos(theta);
      EXPECT_NEAR(cm::cosHeel(xe, cm::Attitude::kEuler), want, 1e-15);
      EXPECT_NEAR(cm::cosHeel(xq, cm::Attitude::kQuaternion), want, 1e-15);
      // Beyond 90 deg of heel exactly when |roll| > 90 deg (|pitch| < 90 deg).
      EXPECT_EQ(cm::cosHeel(xq, cm::Attitude::kQuaternion) < 0.0, std::abs(phi) > M_PI / 2);
    }
}

TEST(Capsize, ReportedOnceWhileRollingAbout90DegreesOrLyingInverted) {
  CapsizeDetector d;
  double t = 0.0;
  std::vector<double> heel = {0, 30, 60, 85, 89.9};
  EXPECT_TRUE(feed(d, heel, &t).empty()) << "no capsize up to 90 deg";
  EXPECT_EQ(feed(d, {90.1}, &t), std::vector<Event>{Event::kCapsized});
  EXPECT_NEAR(d.lastCapsizeTime(), 0.05, 1e-12);
  // Rolling about 90 deg, down to 35 deg: crosses 90 again and again, never upright.
  std::vector<double> rolling;
  for (int k = 0; k < 2000; ++k) rolling.push_back(90.0 + 55.0 * std::sin(0.05 * k));
  EXPECT_TRUE(feed(d, rolling, &t).empty());
  EXPECT_TRUE(feed(d, hold(180.0, 500), &t).empty()) << "inverted";
  EXPECT_TRUE(d.capsized());
  EXPECT_EQ(d.count(), 1u);
  EXPECT_NEAR(d.maxHeel(), M_PI, 1e-9);
}

TEST(Capsize, RearmedOnlyAfterTheBoatHasBeenWellUprightForTheDwell) {
  CapsizeDetector d;  // 90 deg, back within 30 deg for 3 s
  double t = 0.0;
  EXPECT_EQ(feed(d, {10, 100}, &t), std::vector<Event>{Event::kCapsized});
  // Rolling over and over: upright for an instant each turn (0.2 s here) is not enough.
  for (int turn = 0; turn < 20; ++turn) {
    EXPECT_TRUE(feed(d, hold(5.0, 20), &t).empty());
    EXPECT_TRUE(feed(d, hold(150.0, 20), &t).empty());
  }
  // Back at 40 deg for long: not within 30 deg, still capsized.
  EXPECT_TRUE(feed(d, hold(40.0, 1000), &t).empty());
  // Within 30 deg for 2.99 s, then a wave to 35 deg: the dwell starts again.
  EXPECT_TRUE(feed(d, hold(20.0, 299), &t).empty());
  EXPECT_TRUE(feed(d, {35.0}, &t).empty());
  EXPECT_TRUE(d.capsized());
  // Within 30 deg for 3 s: re-armed, and the next capsize is reported.
  EXPECT_EQ(feed(d, hold(20.0, 301), &t), std::vector<Event>{Event::kUpright});
  EXPECT_FALSE(d.capsized());
  EXPECT_EQ(feed(d, {60, 95, 120}, &t), std::vector<Event>{Event::kCapsized});
  EXPECT_EQ(d.count(), 2u);
  // Non-finite input is ignored.
  EXPECT_EQ(d.update(t, NAN), Event::kNone);
  EXPECT_TRUE(d.capsized());
}

TEST(Capsize, ZeroDwellRearmsAtOnce) {
  CapsizeDetector d(M_PI / 2, M_PI / 6, 0.0);
  double t = 0.0;
  const std::vector<Event> e = feed(d, {100, 50, 29, 100}, &t);
  EXPECT_EQ(e, (std::vector<Event>{Event::kCapsized, Event::kUpright, Event::kCapsized}));
}
