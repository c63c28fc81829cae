/// \file environment_fields.h
/// \brief Wind and current as functions of sim time (and height for the wind), built once from
/// their parameters and seeds. Pure functions of t: step- and real-time-factor independent.
#pragma once

#include "catamaran_sim/model/environment_params.h"
#include "catamaran_sim/model/harmonic_process.h"
#include "catamaran_sim/model/types.h"

namespace catamaran_sim {
namespace model {

class WindField {
 public:
  explicit WindField(const WindParams& p);
  /// \brief Speed at the reference height [m/s], gusts included, never negative.
  double referenceSpeed(double t) const;
  /// \brief Where the wind blows FROM at time t, clockwise from north [rad].
  double directionFrom(double t) const;
  /// \brief Logarithmic profile U(z) / U(z_ref) = ln(z / z0) / ln(z_ref / z0) (DNV-RP-C205
  /// (2010) eq. 2.12); heights below 0.1 m count as 0.1 m [-].
  double profileFactor(double height) const;
  /// \brief True wind (air velocity, where it blows TO) at `height` above the water, NED [m/s].
  Vec3 velocityNed(double t, double height) const;
  /// \brief Variance of the gust harmonics, and of the NORSOK spectrum over the same band
  /// [(m/s)^2]; both 0 without gusts.
  double gustVariance() const { return gust_.variance(); }
  double gustBandVariance() const { return band_variance_; }
  const HarmonicProcess& gusts() const { return gust_; }
  const WindParams& params() const { return p_; }

 private:
  WindParams p_;
  HarmonicProcess gust_;       ///< speed fluctuation at the reference height [m/s]
  HarmonicProcess direction_;  ///< direction fluctuation [rad]
  double band_variance_ = 0.0;
  double log_ref_;             ///< ln(z_ref / z0)
};

class CurrentField {
 public:
  explicit CurrentField(const CurrentParams& p);
  /// \brief Water velocity, north and east [m/s].
  Vec2 velocityNed(double t) const;
  double speed(double t) const;
  /// \brief Where it sets TO, clockwise from north [rad].
  double directionTo(double t) const;
  const CurrentParams& params() const { return p_; }

 private:
  CurrentParams p_;
  HarmonicProcess speed_, direction_;  ///< unit-variance Gauss-Markov harmonics, scaled
};

}  // namespace model
}  // namespace catamaran_sim
