// Micro-benchmarks of the catamaran_sim core (Google Benchmark 1.7). Times are wall time per
// iteration [ns]; counters are per wall second. Run: build-dir/bench_core (see BENCHMARKS.md).
#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "catamaran_sim/model/environment.h"
#include "catamaran_sim/model/integrator.h"
#include "catamaran_sim/model/scenario.h"
#include "catamaran_sim/model/simulation.h"
#include "catamaran_sim/model/vessel_config.h"
#include "catamaran_sim/model/vessel_model.h"

namespace cm = catamaran_sim::model;

namespace {

const std::string kConfigDir = CATAMARAN_SIM_CONFIG_DIR;

// A vessel of config/, built once; aborts if the file is bad.
std::unique_ptr<cm::VesselModel> loadVessel(const std::string& file) {
  cm::VesselParams params;
  cm::Problems problems;
  std::unique_ptr<cm::VesselModel> m;
  if (cm::loadVesselParams(kConfigDir + "/" + file, &params, &problems))
    m = cm::VesselModel::create(params, &problems);
  if (!m) {
    std::fputs(problems.str(file + ": ").c_str(), stderr);
    std::abort();
  }
  return m;
}

const cm::VesselModel& otter() {
  static const std::unique_ptr<cm::VesselModel> model = loadVessel("otter_usv.yaml");
  return *model;
}

// The Otter as the standard and the simplified 3-DOF horizontal models (planar_model.h).
const cm::VesselModel& otterPlanar(cm::HullModel hm) {
  static std::unique_ptr<cm::VesselModel> models[3];
  auto& m = models[static_cast<int>(hm)];
  if (!m) {
    cm::VesselParams params;
    cm::Problems problems;
    if (cm::loadVesselParams(kConfigDir + "/otter_usv.yaml", &params, &problems)) {
      params.model = hm;
      m = cm::VesselModel::create(params, &problems);
    }
    if (!m) {
      std::fputs(problems.str("otter_usv.yaml: ").c_str(), stderr);
      std::abort();
    }
  }
  return *m;
}

// The sailing catamaran: hull with resistance, two daggerboards, two rudders, the wing.
const cm::VesselModel& catamaran() {
  static const std::unique_ptr<cm::VesselModel> model = loadVessel("catamaran.yaml");
  return *model;
}

// A realistic moving state: turning at ~1.5 m/s with small roll/pitch [m, rad, m/s, rad/s].
cm::StateVector movingState(cm::Attitude attitude) {
  cm::Vec6 eta, nu;
  eta << 10.0, -5.0, 0.01, 0.02, -0.01, 0.5;
  nu << 1.5, -0.1, 0.02, 0.01, -0.01, 0.2;
  return cm::makeState(eta, nu, cm::Vec2(90.0, 60.0), 0.0, attitude);
}

cm::Inputs turnInputs() {
  cm::Inputs in;
  in.n_cmd << 90.0, 60.0;  // [rad/s] port, starboard (the reference C-turn)
  return in;
}

void BM_Derivative(benchmark::State& state) {
  const cm::VesselModel& model = otter();
  const cm::Inputs in = turnInputs();
  cm::StateVector x = movingState(cm::Attitude::kEuler);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    cm::StateVector dx = model.derivative(x, in, cm::Attitude::kEuler);
    benchmark::DoNotOptimize(dx);
  }
}

// Close-hauled sailing: 5 m/s true wind from the port bow, sail and rudder trimmed.
cm::Inputs sailingInputs() {
  cm::Inputs in;
  in.wind_ned = cm::Vec3(-5.0, 0.0, 0.0);  // from north [m/s]
  in.sail_cmd = 0.4;                        // [rad]
  in.rudder_cmd = 0.02;                     // [rad]
  return in;
}

// One step per iteration; the state keeps evolving, reset every 10000 steps (100 s at h = 0.01).
void runSteps(benchmark::State& state, cm::Integrator integrator, cm::Attitude attitude,
              const cm::VesselModel& model = otter(), const cm::Inputs& in = turnInputs()) {
  const double h = 0.01;  // [s]
  cm::StateVector x0 = movingState(attitude);
  model.constrainToPlane(x0, attitude);  // no-op for the 6-DOF model
  cm::StateVector x = x0;
  long k = 0;
  for (auto _ : state) {
    if (++k == 10000) {
      k = 0;
      x = x0;
    }
    cm::step(model, integrator, attitude, in, h, x);
    benchmark::DoNotOptimize(x);
  }
  if (!x.allFinite()) state.SkipWithError("state became non-finite");
}

void BM_Rk4Step(benchmark::State& state) {
  runSteps(state, cm::Integrator::kRk4, cm::Attitude::kEuler);
}
void BM_Rk4StepQuaternion(benchmark::State& state) {
  runSteps(state, cm::Integrator::kRk4, cm::Attitude::kQuaternion);
}
void BM_SemiImplicitEulerStep(benchmark::State& state) {
  runSteps(state, cm::Integrator::kSemiImplicitEuler, cm::Attitude::kEuler);
}
// One RK4 step of the Otter as the standard 3-DOF model (issue 8); the moving state's roll,
// pitch, heave and their rates are held at zero by the model.
void BM_Rk4Step3Dof(benchmark::State& state) {
  runSteps(state, cm::Integrator::kRk4, cm::Attitude::kEuler, otterPlanar(cm::HullModel::k3Dof));
}
void BM_Rk4Step3DofSimplified(benchmark::State& state) {
  runSteps(state, cm::Integrator::kRk4, cm::Attitude::kEuler,
           otterPlanar(cm::HullModel::k3DofSimplified));
}
// The full sailing RK4 step: hull, resistance, keels, rudders, sail and their servos.
void BM_Rk4StepSailing(benchmark::State& state) {
  runSteps(state, cm::Integrator::kRk4, cm::Attitude::kEuler, catamaran(), sailingInputs());
}
void BM_Rk4StepSailingQuaternion(benchmark::State& state) {
  runSteps(state, cm::Integrator::kRk4, cm::Attitude::kQuaternion, catamaran(), sailingInputs());
}

// The whole model in a full sea: every step samples the environment at t_k (NORSOK gusts,
// 64 harmonics; wind direction and current speed and direction, 32 Gauss-Markov harmonics
// each; waves of `components` harmonics, short-crested; wind on the hull) and takes one RK4
// step of the sailing catamaran with it, as `simulate` does.
void BM_Rk4StepSailingInFullEnvironment(benchmark::State& state) {
  cm::EnvironmentParams e;
  e.wind.speed = 6.0;
  e.wind.direction_from_deg = 30.0;
  e.wind.gusts = true;
  e.current = {0.3, 120.0, 0.05, 5.0, 300.0, 1};
  e.waves.significant_height = 0.3;
  e.waves.peak_period = 3.0;
  e.waves.spreading_exponent = 2.0;
  e.waves.components = static_cast<int>(state.range(0));
  if (!e.validate().empty()) {
    state.SkipWithError(e.validate().str().c_str());
    return;
  }
  const cm::VesselModel& model = catamaran();
  const cm::Environment env(e, model);
  const double h = 0.01;  // [s]
  const cm::StateVector x0 = movingState(cm::Attitude::kEuler);
  cm::StateVector x = x0;
  cm::Inputs in = sailingInputs();
  long k = 0;
  for (auto _ : state) {
    if (++k == 10000) {
      k = 0;
      x = x0;
    }
    const cm::EnvironmentSample s =
        env.sample(k * h, x(cm::kPos), x(cm::kPos + 1), x(cm::kAtt + 2), x.segment<6>(cm::kNu));
    in.wind_ned = s.wind_ned;
    in.current_ned = s.current_ned;
    in.tau_external = s.disturbance();
    cm::step(model, cm::Integrator::kRk4, cm::Attitude::kEuler, in, h, x);
    benchmark::DoNotOptimize(x);
  }
  if (!x.allFinite()) state.SkipWithError("state became non-finite");
}

// The environment sample alone (the same sea).
void BM_EnvironmentSample(benchmark::State& state) {
  cm::EnvironmentParams e;
  e.wind.speed = 6.0;
  e.wind.gusts = true;
  e.current = {0.3, 120.0, 0.05, 5.0, 300.0, 1};
  e.waves.significant_height = 0.3;
  e.waves.peak_period = 3.0;
  e.waves.components = static_cast<int>(state.range(0));
  const cm::Environment env(e, catamaran());
  const cm::Vec6 nu = (cm::Vec6() << 1.5, -0.1, 0, 0, 0, 0.2).finished();
  double t = 0;
  for (auto _ : state) {
    t += 0.01;
    benchmark::DoNotOptimize(env.sample(t, 3.0, 4.0, 0.5, nu));
  }
}

// The reference scenario (60 s, 6000 RK4 steps, 601 rows) in-process, every row formatted as
// shortest round-trip CSV text into a string like `simulate` does (no file I/O, no YAML parse).
void BM_SimulateCTurn(benchmark::State& state) {
  cm::Scenario scenario;
  cm::Problems problems;
  if (!cm::loadScenario(kConfigDir + "/scenarios/c_turn_rk4.yaml", kConfigDir, &scenario,
                        &problems, nullptr)) {
    state.SkipWithError(problems.str().c_str());
    return;
  }
  const auto model = cm::VesselModel::create(scenario.vessel, &problems);
  if (!model) {
    state.SkipWithError(problems.str().c_str());
    return;
  }
  std::string csv;
  csv.reserve(1 << 18);
  for (auto _ : state) {
    csv.clear();
    for (int i = 0; i < 15; ++i) (csv += i ? "," : "") += cm::kRowColumns[i];
    csv += '\n';
    cm::Simulation sim(*model, scenario);
    const cm::RunResult res = sim.run([&csv](const cm::Row& r) {
      char buf[32];
      for (size_t i = 0; i < r.size(); ++i) {
        if (i) csv += ',';
        csv.append(buf, std::to_chars(buf, buf + sizeof(buf), r[i]).ptr);
      }
      csv += '\n';
    });
    benchmark::DoNotOptimize(csv.data());
    benchmark::ClobberMemory();
    if (!res.finite) {
      state.SkipWithError("the C-turn blew up");
      return;
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(n * scenario.duration, benchmark::Counter::kIsRate);  // [s/s]
  state.counters["steps_per_s"] =
      benchmark::Counter(n * scenario.steps, benchmark::Counter::kIsRate);  // [1/s]
  state.counters["csv_bytes"] = static_cast<double>(csv.size());             // [B] per run
}

}  // namespace

BENCHMARK(BM_Derivative);
BENCHMARK(BM_Rk4Step);
BENCHMARK(BM_Rk4StepQuaternion);
BENCHMARK(BM_SemiImplicitEulerStep);
BENCHMARK(BM_Rk4Step3Dof);
BENCHMARK(BM_Rk4Step3DofSimplified);
BENCHMARK(BM_Rk4StepSailing);
BENCHMARK(BM_Rk4StepSailingQuaternion);
BENCHMARK(BM_Rk4StepSailingInFullEnvironment)->Arg(100);
BENCHMARK(BM_EnvironmentSample)->Arg(100);
BENCHMARK(BM_SimulateCTurn)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
