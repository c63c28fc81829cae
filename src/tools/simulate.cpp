// simulate: runs a scenario YAML with the catamaran_sim core, no ROS master needed, and writes
// a CSV (DESIGN.md §6). Exit status: 0 done, 1 I/O error, 2 bad usage or bad input (one line
// per problem, no CSV written), 3 numerical blow-up (rows up to it are kept, reported).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "catamaran_sim/model/scenario.h"
#include "catamaran_sim/model/simulation.h"
#include "config_dir.h"
#include "csv_writer.h"
#include "progress_bar.h"

namespace cm = catamaran_sim::model;
namespace ct = catamaran_sim::tools;

namespace {

const char* kUsage =
    "usage: simulate SCENARIO.yaml [--out TRAJ.csv] [--quiet]\n"
    "  Runs the scenario and writes a CSV (columns t,x,y,z,phi,theta,psi,u,v,w,p,q,r,n1,n2;\n"
    "  NED/FRD, SI, radians). Default output: SCENARIO's name with .csv, in the current folder.\n";

std::string defaultOutput(const std::string& scenario) {
  std::string base = scenario.substr(scenario.find_last_of('/') + 1);
  const auto dot = base.find_last_of('.');
  if (dot != std::string::npos) base = base.substr(0, dot);
  return base + ".csv";
}


}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, out_path;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out_path = argv[++i];
    else if (a == "--quiet") quiet = true;
    else if (a == "-h" || a == "--help") { std::fputs(kUsage, stdout); return 0; }
    else if (!a.empty() && a[0] != '-' && scenario_path.empty()) scenario_path = a;
    else { std::fprintf(stderr, "simulate: unexpected argument '%s'\n%s", a.c_str(), kUsage); return 2; }
  }
  if (scenario_path.empty()) { std::fputs(kUsage, stderr); return 2; }
  if (out_path.empty()) out_path = defaultOutput(scenario_path);

  cm::Scenario scenario;
  cm::Problems problems;
  std::vector<std::string> warnings;
  if (!cm::loadScenario(scenario_path, ct::configDir(), &scenario, &problems, &warnings)) {
    std::fputs(problems.str(scenario_path + ": ").c_str(), stderr);
    return 2;
  }
  for (const auto& w : warnings) std::fprintf(stderr, "simulate: warning: %s\n", w.c_str());
  const auto model = cm::VesselModel::create(scenario.vessel, &problems);
  if (!model) {
    std::fputs(problems.str(scenario.vessel_file + ": ").c_str(), stderr);
    return 2;
  }

  ct::CsvWriter csv;
  if (!csv.open(out_path)) {
    std::fprintf(stderr, "simulate: cannot write %s: %s\n", out_path.c_str(), std::strerror(errno));
    return 1;
  }
  ct::ProgressBar bar(scenario.duration);
  cm::Simulation sim(*model, scenario);
  const std::vector<int> columns = sim.columns();
  std::vector<std::string> names;
  for (int c : columns) names.push_back(cm::kRowColumns[c]);
  csv.header(names);
  std::vector<double> values(columns.size());
  const auto write = [&](const cm::Row& r) {
    for (size_t i = 0; i < columns.size(); ++i) values[i] = r[columns[i]];
    csv.row(values.data(), static_cast<int>(values.size()));
  };
  const cm::RunResult res = sim.run(write, [&](double f) { bar.update(f); });
  bar.finish();
  // Each capsize once (model/capsize.h): the detector re-arms only when the boat is upright again.
  for (const cm::CapsizeEvent& c : res.capsizes)
    std::fprintf(stderr,
                 "simulate: capsized at t = %.6g s: roll %.1f deg, pitch %.1f deg (heel beyond %.0f deg; "
                 "reported again only after the boat has been back within %.0f deg of upright for %g s)\n",
                 c.time, c.roll * 180.0 / M_PI, c.pitch * 180.0 / M_PI,
                 cm::CapsizeDetector::kDefaultCapsizeAngle * 180.0 / M_PI,
                 cm::CapsizeDetector::kDefaultUprightAngle * 180.0 / M_PI, cm::CapsizeDetector::kDefaultUprightDwell);
  if (!csv.commit()) {
    std::fprintf(stderr, "simulate: writing %s failed: %s\n", out_path.c_str(), std::strerror(errno));
    return 1;
  }
  if (!res.finite) {
    std::fprintf(stderr,
                 "simulate: ERROR: the state became non-finite at t = %.6g s (step %ld); the %ld "
                 "finite steps before it are in %s\n",
                 res.blowup_time, res.steps_done + 1, res.steps_done, out_path.c_str());
    return 3;
  }
  if (!quiet)
    std::fprintf(stderr, "simulate: %ld steps of %g s (%g s) -> %s\n", scenario.steps, scenario.step,
                 scenario.duration, out_path.c_str());
  if (!quiet && !res.capsizes.empty())
    std::fprintf(stderr, "simulate: %zu capsize(s); largest heel %.1f deg\n", res.capsizes.size(),
                 res.max_heel * 180.0 / M_PI);
  return 0;
}
