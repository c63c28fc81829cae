#include "catamaran_sim/model/environment.h"

#include <cmath>

namespace catamaran_sim {
namespace model {

namespace {
/// Height of the wind the actuators see: the sail's centre of effort, else the windage
/// centroid, else 1 m [m].
double windHeightOf(const VesselParams& v) {
  if (v.rig.has_sail) return -v.rig.sail.position(2);
  if (v.has_windage) return v.windage.lateral_centroid_height;
  return 1.0;
}
}  // namespace

Environment::Environment(const EnvironmentParams& params, const VesselModel& vessel)
    : p_(params),
      wind_(params.wind),
      current_(params.current),
      waves_(params.waves, vessel.params().constants.g),
      wave_loads_(vessel.params().constants.rho, vessel.params().constants.g,
                  vessel.params().rigid_body.length,
                  2.0 * vessel.params().hydrostatics.pontoon_beam, vessel.hydrostatics().draft()),
      wind_height_(windHeightOf(vessel.params())),
      hull_wind_height_(vessel.params().has_windage
                            ? vessel.params().windage.lateral_centroid_height
                            : wind_height_) {
  const VesselParams& v = vessel.params();
  if (v.has_windage) windage_ = std::make_unique<HullWindage>(v.windage, v.rig.rho_air);
  steady_current_ = current_.velocityNed(0.0);
  windAt(0.0, &steady_wind_ned_, &steady_wind_hull_ned_);
}

// Inlined by force: called out of line it made every sample 230 ns slower (BM_EnvironmentSample).
__attribute__((always_inline)) inline void Environment::windAt(double t, Vec3* at_sail,
                                                               Vec3* at_hull) const {
  // One evaluation of the wind direction and reference speed serves both heights.
  const double speed = wind_.referenceSpeed(t), from = wind_.directionFrom(t);
  const Vec3 unit_to = -Vec3(std::cos(from), std::sin(from), 0.0);
  *at_sail = speed * wind_.profileFactor(wind_height_) * unit_to;
  *at_hull = speed * wind_.profileFactor(hull_wind_height_) * unit_to;
}

EnvironmentSample Environment::fluids(double t) const {
  EnvironmentSample s;
  // Calm air (speed 0; gusts need a speed) and a steady current are the same at every t:
  // taken once, at construction, by the same code.
  if (wind_.params().speed > 0.0) {
    windAt(t, &s.wind_ned, &s.wind_hull_ned);
  } else {
    s.wind_ned = steady_wind_ned_;
    s.wind_hull_ned = steady_wind_hull_ned_;
  }
  s.current_ned = current_.params().varies() ? current_.velocityNed(t) : steady_current_;
  return s;
}

EnvironmentSample Environment::sample(double t, double north, double east, double psi,
                                      const Vec6& nu) const {
  EnvironmentSample s = fluids(t);
  if (windage_) s.wind_on_hull = windage_->wrench(nu, psi, s.wind_hull_ned);
  if (!waves_.calm()) s.waves = wave_loads_.wrench(waves_, north, east, psi, t, &s.elevation);
  return s;
}

}  // namespace model
}  // namespace catamaran_sim
