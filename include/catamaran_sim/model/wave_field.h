/// \file wave_field.h
/// \brief Irregular waves as N regular components with seeded phases (and directions, when
/// short-crested), their free-surface elevation, and the first-order wave loads of seed 001
/// eqs 3.36-3.37 at the boat.
///
/// Component i travels TOWARDS the NED heading chi_i with amplitude A_i, frequency w_i, deep-
/// water wave number k_i = w_i^2 / g and phase phi_i (Fossen 2011 §8.2):
///   zeta(N, E, t) = sum_i A_i cos(theta_i),  theta_i = w_i t - k_i (N cos chi_i + E sin chi_i) + phi_i
/// Evaluated at the moving boat, d theta_i / dt = w_i - k_i U cos(beta_i): the phase runs at
/// the encounter frequency of seed eq 3.37 without integrating it, so a change of speed never
/// jumps the phase.
#pragma once

#include <vector>

#include "catamaran_sim/model/environment_params.h"
#include "catamaran_sim/model/types.h"

namespace catamaran_sim {
namespace model {

struct WaveComponent {
  double amplitude;     ///< A_i [m]
  double omega;         ///< w_i [rad/s]
  double wave_number;   ///< k_i = w_i^2 / g [rad/m]
  double direction_to;  ///< chi_i, heading it travels towards, NED [rad]
  double phase;         ///< phi_i [rad]
  double cos_chi, sin_chi;
};

class WaveField {
 public:
  WaveField(const WaveParams& p, double g);
  /// \brief Free-surface elevation, positive up, at (north, east) [m] at time t [m].
  double elevation(double north, double east, double t) const;
  /// \brief The one-sided spectrum of the sea state S(omega) [m^2 s/rad].
  double spectrum(double omega) const;
  /// \brief sum A_i^2 / 2: the elevation variance of the discrete sea [m^2].
  double variance() const;
  double peakFrequency() const { return omega_p_; }
  const std::vector<WaveComponent>& components() const { return components_; }
  const WaveParams& params() const { return p_; }
  bool calm() const { return components_.empty(); }

 private:
  friend class WaveLoads;
  WaveParams p_;
  double omega_p_;
  std::vector<WaveComponent> components_;
  /// The components one array each (fast_trig.h): A, w, k cos chi, k sin chi, phi, A k.
  std::vector<double> amplitude_, omega_, k_cos_, k_sin_, phase_, slope_amplitude_, cos_chi_, sin_chi_;
};

/// \brief Encounter frequency w_e = w - k U cos(beta) (Fossen 2011 eq. 8.84), beta the
/// direction the wave travels relative to the bow (0 following sea, pi head sea) [rad/s].
double encounterFrequency(double omega, double wave_number, double speed, double beta);

/// \brief First-order wave loads on a box L x B x T (seed 001 eq 3.36; Fossen 1994 §3.3.2):
///   X = -rho g B L T sum cos(beta_i) s_i,  Y = -rho g B L T sum sin(beta_i) s_i,
///   N = -(1/24) rho g B L (L^2 - B^2) sum sin(2 beta_i) s_i^2,  Z = K = M = 0,
/// with s_i = A_i k_i sin(theta_i) the slope of component i at the CO (seed eq 3.37, 2 pi /
/// lambda_i = k_i) and beta_i = chi_i - psi its direction relative to the bow.
/// Signs: the slope force pushes down the slope (Froude-Krylov, -rho g V grad zeta), and the
/// yaw moment turns the boat towards beam seas; seed 001 writes +, with beta measured as the
/// heading relative to the waves (beta_seed = -beta), which gives the same yaw moment.
class WaveLoads {
 public:
  /// \brief length L, beam B, draft T [m]; rho [kg/m^3]; g [m/s^2].
  WaveLoads(double rho, double g, double length, double beam, double draft);
  /// \brief Wrench at the CO, body FRD [N, N m], for the CO at (north, east), heading psi.
  /// `elevation`, if given, receives zeta at the CO [m] (same phases, no extra cost).
  Vec6 wrench(const WaveField& waves, double north, double east, double psi, double t,
              double* elevation = nullptr) const;
  double forceGain() const { return force_gain_; }
  double yawGain() const { return yaw_gain_; }

 private:
  double force_gain_;  ///< rho g B L T [N]
  double yaw_gain_;    ///< rho g B L (L^2 - B^2) / 24 [N m]
};

}  // namespace model
}  // namespace catamaran_sim
