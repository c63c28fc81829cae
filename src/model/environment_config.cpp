#include "catamaran_sim/model/environment_config.h"

namespace catamaran_sim {
namespace model {

namespace {
uint64_t readSeed(YamlReader& r, Problems& p) {
  const long seed = r.integer("seed", 1);
  if (seed < 0) p.add(r.prefix() + "seed", std::to_string(seed), ">= 0 (an integer)");
  return static_cast<uint64_t>(std::max(seed, 0L));
}
}  // namespace

void readEnvironment(YamlReader env, EnvironmentParams* out, Problems* problems) {
  EnvironmentParams e;
  Problems p;
  {
    YamlReader r = env.child("wind", false);
    WindParams& w = e.wind;
    w.speed = r.number("speed", w.speed);
    w.direction_from_deg = r.number("direction_from_deg", w.direction_from_deg);
    w.reference_height = r.number("reference_height", w.reference_height);
    w.roughness_length = r.number("roughness_length", w.roughness_length);
    w.gusts = r.boolean("gusts", w.gusts);
    w.gust_components = static_cast<int>(r.integer("gust_components", w.gust_components));
    w.direction_std_deg = r.number("direction_std_deg", w.direction_std_deg);
    w.direction_time_constant = r.number("direction_time_constant", w.direction_time_constant);
    w.seed = readSeed(r, p);
    r.finish();
  }
  {
    YamlReader r = env.child("current", false);
    CurrentParams& c = e.current;
    c.speed = r.number("speed", c.speed);
    c.direction_to_deg = r.number("direction_to_deg", c.direction_to_deg);
    c.speed_std = r.number("speed_std", c.speed_std);
    c.direction_std_deg = r.number("direction_std_deg", c.direction_std_deg);
    c.time_constant = r.number("time_constant", c.time_constant);
    c.seed = readSeed(r, p);
    r.finish();
  }
  {
    YamlReader r = env.child("waves", false);
    WaveParams& w = e.waves;
    w.significant_height = r.number("significant_height", w.significant_height);
    w.peak_period = r.number("peak_period", w.peak_period);
    w.direction_from_deg = r.number("direction_from_deg", w.direction_from_deg);
    const std::string spectrum =
        r.text("spectrum", "jonswap", {"jonswap", "pierson_moskowitz"});
    w.spectrum = spectrum == "pierson_moskowitz" ? WaveSpectrum::kPiersonMoskowitz
                                                 : WaveSpectrum::kJonswap;
    w.gamma = r.number("gamma", w.gamma);
    w.spreading_exponent = r.number("spreading_exponent", w.spreading_exponent);
    w.components = static_cast<int>(r.integer("components", w.components));
    w.min_frequency_ratio = r.number("min_frequency_ratio", w.min_frequency_ratio);
    w.max_frequency_ratio = r.number("max_frequency_ratio", w.max_frequency_ratio);
    w.seed = readSeed(r, p);
    r.finish();
  }
  env.finish();
  problems->append(p);
  // Not again for a key already reported (a wrong type reads as NaN).
  problems->appendUnlessKnown(e.validate(env.prefix()));
  *out = e;
}

}  // namespace model
}  // namespace catamaran_sim
