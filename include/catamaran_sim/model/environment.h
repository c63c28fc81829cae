/// \file environment.h
/// \brief Wind, current and waves around one vessel: what the environment node publishes and
/// what `simulate` feeds the hull, from one place. The disturbances (wind on the hull and wave
/// loads) are evaluated at the state of t_k and held over the step, like every external wrench.
#pragma once

#include <memory>

#include "catamaran_sim/model/environment_fields.h"
#include "catamaran_sim/model/hull_windage.h"
#include "catamaran_sim/model/vessel_model.h"
#include "catamaran_sim/model/wave_field.h"

namespace catamaran_sim {
namespace model {

/// \brief Everything the environment gives at one instant, Fossen's frames.
struct EnvironmentSample {
  Vec3 wind_ned = Vec3::Zero();       ///< true wind at the sail's reference height [m/s]
  Vec3 wind_hull_ned = Vec3::Zero();  ///< true wind at the hull's lateral centroid [m/s]
  Vec2 current_ned = Vec2::Zero();    ///< water velocity, north and east [m/s]
  double elevation = 0.0;             ///< wave elevation at the CO, up [m]
  Vec6 wind_on_hull = Vec6::Zero();   ///< body FRD about the CO [N, N m]
  Vec6 waves = Vec6::Zero();          ///< body FRD about the CO [N, N m]
  Vec6 disturbance() const { return wind_on_hull + waves; }
};

class Environment {
 public:
  /// \brief `params` must be valid (EnvironmentParams::validate empty). The wave-load box is
  /// L x (2 B_pont) x T of the two pontoons (T the hydrostatic draft), the windage that of the
  /// vessel file's `windage` section (none without it).
  Environment(const EnvironmentParams& params, const VesselModel& vessel);
  /// \brief At time t [s] for the CO at (north, east) [m], heading psi [rad], velocity nu.
  EnvironmentSample sample(double t, double north, double east, double psi, const Vec6& nu) const;
  /// \brief The wind (both heights) and the current at time t [s], which depend on time alone:
  /// sample() without the loads and the elevation (those stay zero). The environment node sends
  /// them one lockstep exchange ahead with it.
  EnvironmentSample fluids(double t) const;
  /// \brief Height of the published wind: the sail's centre of effort, or for a vessel
  /// without a sail the hull's lateral centroid (1 m without windage data) [m].
  double windHeight() const { return wind_height_; }
  double hullWindHeight() const { return hull_wind_height_; }
  const WindField& wind() const { return wind_; }
  const CurrentField& current() const { return current_; }
  const WaveField& waves() const { return waves_; }
  const WaveLoads& waveLoads() const { return wave_loads_; }
  const HullWindage* windage() const { return windage_.get(); }
  const EnvironmentParams& params() const { return p_; }

 private:
  EnvironmentParams p_;
  WindField wind_;
  CurrentField current_;
  WaveField waves_;
  WaveLoads wave_loads_;
  std::unique_ptr<HullWindage> windage_;  ///< null for a vessel file without `windage`
  double wind_height_, hull_wind_height_;
  /// \brief The true wind at t at the sail's and at the hull's height, NED [m/s].
  void windAt(double t, Vec3* at_sail, Vec3* at_hull) const;
  Vec2 steady_current_;  ///< the current when it does not vary [m/s]
  Vec3 steady_wind_ned_, steady_wind_hull_ned_;  ///< the wind when calm (zeros) [m/s]
};

}  // namespace model
}  // namespace catamaran_sim
