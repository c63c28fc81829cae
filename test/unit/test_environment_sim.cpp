// The environment acting on a whole boat through `Simulation` (the core `simulate` runs): a
// boat without a sail drifts with the current, wind on the hull pushes it downwind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "catamaran_sim/model/scenario.h"
#include "catamaran_sim/model/simulation.h"
#include "test_support.h"

using namespace catamaran_sim::model;

namespace {

/// The Otter with its payload in the displacement: Fossen's payload-weight model alone pushes
/// the boat ahead at 0.083 m/s in still water (the trim creep of test_hull_model), which is
/// not a drift with the current.
std::string otterWithoutCreep() {
  std::ifstream in(std::string(CATAMARAN_SIM_CONFIG_DIR) + "/otter_usv.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string from = "model: payload_weight";
  text.replace(text.find(from), from.size(), "model: in_displacement");
  return test_support::writeTempFile("otter_no_creep.yaml", text);
}

struct Drift {
  double north, east;  ///< mean ground velocity over the last part of the run [m/s]
};

Drift driftOf(const std::string& environment, double duration, double average_from) {
  const std::string vessel = otterWithoutCreep();
  const std::string path = test_support::writeTempFile(
      "drift.yaml", "vessel: " + vessel + "\nstep: 0.01\nduration: " + std::to_string(duration) +
                        "\noutput_every: 100\nenvironment:\n" + environment);
  Scenario s;
  Problems p;
  EXPECT_TRUE(loadScenario(path, CATAMARAN_SIM_CONFIG_DIR, &s, &p, nullptr)) << p.str();
  const auto rows = test_support::runScenario(s);
  const Row* a = nullptr;
  for (const Row& r : rows)
    if (!a && r[0] >= average_from - 1e-9) a = &r;
  const Row& b = rows.back();
  return {(b[1] - (*a)[1]) / (b[0] - (*a)[0]), (b[2] - (*a)[2]) / (b[0] - (*a)[0])};
}

}  // namespace

TEST(EnvironmentSim, BoatWithoutSailDriftsWithTheCurrent) {
  const double speed = 0.5, to_deg = 30.0;
  const Drift d = driftOf("  current: {speed: 0.5, direction_to_deg: 30}\n", 120.0, 60.0);
  const double vn = speed * std::cos(to_deg * M_PI / 180), ve = speed * std::sin(to_deg * M_PI / 180);
  const double err = std::hypot(d.north - vn, d.east - ve) / speed;
  std::printf("[ measured ] drift (%.4f, %.4f) m/s N, E vs current (%.4f, %.4f): error %.3f %%\n",
              d.north, d.east, vn, ve, 100 * err);
  EXPECT_LT(err, 0.02);
}

TEST(EnvironmentSim, WindOnTheHullPushesTheBoatDownwind) {
  for (double from_deg : {0.0, 90.0, 180.0, 270.0, 45.0}) {
    const Drift d = driftOf("  wind: {speed: 10.0, direction_from_deg: " + std::to_string(from_deg) + "}\n",
                            120.0, 60.0);
    const double bearing = std::atan2(d.east, d.north) * 180 / M_PI;  // where the boat goes
    const double downwind = std::remainder(from_deg + 180.0, 360.0);
    const double off = std::remainder(bearing - downwind, 360.0);
    std::printf("[ measured ] wind 10 m/s from %g deg: drift %.3f m/s towards %.1f deg "
                "(downwind %.0f deg, %.1f deg off)\n", from_deg, std::hypot(d.north, d.east),
                bearing, downwind, off);
    EXPECT_GT(std::hypot(d.north, d.east), 0.05);
    // Along a body axis the force is along the wind; at 45 deg the boat first turns to the
    // heading where the wind's yaw moment vanishes, and then drifts downwind too.
    EXPECT_LT(std::abs(off), from_deg == 45.0 ? 5.0 : 1.0);
  }
}

TEST(EnvironmentSim, CalmEnvironmentKeepsTheReferenceRun) {
  // The reference turn is unchanged by a calm sea and zero wind with any seed (the environment
  // adds exact zeros).
  Scenario s = test_support::loadScenarioFile("c_turn_rk4.yaml");
  const auto base = test_support::runScenario(s);
  s.environment.waves.seed = 99;
  s.environment.wind.seed = 42;
  const auto again = test_support::runScenario(s);
  ASSERT_EQ(base.size(), again.size());
  for (size_t i = 0; i < base.size(); ++i)
    for (size_t j = 0; j < base[i].size(); ++j) EXPECT_EQ(base[i][j], again[i][j]);
}

TEST(EnvironmentSim, WavesMoveTheBoatAndStayFinite) {
  const std::string vessel = otterWithoutCreep();
  const std::string path = test_support::writeTempFile(
      "waves.yaml", "vessel: " + vessel +
                        "\nstep: 0.01\nduration: 120\noutput_every: 10\nenvironment:\n"
                        "  waves: {significant_height: 0.4, peak_period: 3.0, direction_from_deg: 45,"
                        " spreading_exponent: 2, seed: 4}\n");
  Scenario s;
  Problems p;
  ASSERT_TRUE(loadScenario(path, CATAMARAN_SIM_CONFIG_DIR, &s, &p, nullptr)) << p.str();
  const auto rows = test_support::runScenario(s);
  ASSERT_EQ(rows.size(), 1201u);
  double max_sway = 0, max_yaw_rate = 0;
  for (const Row& r : rows) {
    for (double v : r) ASSERT_TRUE(std::isfinite(v));
    max_sway = std::max(max_sway, std::abs(r[8]));
    max_yaw_rate = std::max(max_yaw_rate, std::abs(r[12]));
  }
  std::printf("[ measured ] Hs 0.4 m from 45 deg: max |v| %.3f m/s, max |r| %.3f rad/s\n", max_sway,
              max_yaw_rate);
  EXPECT_GT(max_sway, 0.01);
  EXPECT_GT(max_yaw_rate, 1e-3);
  EXPECT_LT(max_sway, 2.0);
}
