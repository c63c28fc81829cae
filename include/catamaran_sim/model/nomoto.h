/// \file nomoto.h
/// \brief Identification of the first-order Nomoto model of yaw (Nomoto et al. 1957; Fossen
/// 2021, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., §7.2, eq 7.39)
///   T r_dot + r = K delta
/// from a turning test of the vessel model: steady straight running at a set speed, then a
/// step of the steering command at t = 0. The input of the model is the steering the hull
/// gets, delta(t), as recorded: the rudder angle behind its servo (rate limit and lag), or the
/// half difference of the propeller speeds behind their lag. The response to it,
///   r(t) = K y_T(t) + r_0 exp(-t / T),  T y_T' + y_T = delta(t), y_T(0) = 0,
/// (for a constant delta: r(t) = K delta + (r_0 - K delta) exp(-t / T)) is fitted by a 1-D
/// search on T (golden section on log T) with K, for each T, by linear least squares; r_0 is
/// the measured r at the step.
#pragma once

#include <vector>

#include "catamaran_sim/model/vessel_model.h"

namespace catamaran_sim {
namespace model {

/// \brief The steering input of the test.
enum class SteeringInput {
  kRudder,              ///< delta = rudder angle command [rad]; K [1/s]
  kDifferentialThrust,  ///< delta = dn: n_port = n + dn, n_starboard = n - dn [rad/s]; K [-]
};

struct NomotoModel {
  double K = 0.0;          ///< gain [1/s] (rudder) or [(rad/s)/(rad/s)] (differential thrust)
  double T = 0.0;          ///< time constant [s]
  double rms_error = 0.0;  ///< RMS of r_fit - r over the fitted samples [rad/s]
  double max_error = 0.0;  ///< max |r_fit - r| over the fitted samples [rad/s]
};

/// \brief r(t) of the model after a step delta at t = 0 from r_0 [rad/s].
double nomotoResponse(const NomotoModel& m, double delta, double r0, double t);

/// \brief r(t_i) of the model driven by delta(t_i) (linear between samples; y_T by the exact
/// exponential update over each interval with the interval's mean input), from r_0.
std::vector<double> nomotoSimulate(const NomotoModel& m, const std::vector<double>& t,
                                   const std::vector<double>& delta, double r0);

/// \brief Least-squares fit of (t_i >= 0 increasing, r_i) to the response to the input
/// delta_i (not all zero; t_0 = 0 holds r_0). T is searched in [0.01, 1000] s.
NomotoModel fitNomoto(const std::vector<double>& t, const std::vector<double>& r,
                      const std::vector<double>& delta);
/// \brief The same for a step of constant delta != 0 at t = 0.
NomotoModel fitNomoto(const std::vector<double>& t, const std::vector<double>& r, double delta);

/// \brief One turning test: its settings and the recorded response.
struct TurningTest {
  SteeringInput input = SteeringInput::kRudder;
  double speed = 1.0;       ///< straight-running speed before the step [m/s]
  double delta = 0.1;       ///< step of the steering input [rad or rad/s]
  double settle = 60.0;     ///< straight running before the step [s]
  double duration = 20.0;   ///< recorded after the step [s]
  double step = 0.01;       ///< RK4 step [s]
  Attitude attitude = Attitude::kEuler;
};
struct TurningResponse {
  double n = 0.0;             ///< common propeller speed that holds `speed` straight [rad/s]
  double u0 = 0.0;            ///< surge speed at the step [m/s]
  std::vector<double> t, r;   ///< time after the step [s], yaw rate [rad/s]
  /// \brief The steering the hull gets: rudder angle [rad], or (n_port - n_starboard) / 2 of
  /// the saturated propeller speeds minus its value before the step [rad/s].
  std::vector<double> delta;
};

/// \brief The propeller speed (both propellers) at which the vessel runs straight at steady
/// `speed` [m/s] after `settle` seconds from rest (bisection of a straight-running
/// simulation); a negative result if `speed` is out of reach of the propellers.
double propellerSpeedFor(const VesselModel& model, double speed, double settle, double h,
                         Attitude attitude);

/// \brief Runs the test on the model (any hull model): straight at `speed`, then the step;
/// returns the response at every step.
TurningResponse runTurningTest(const VesselModel& model, const TurningTest& test);

}  // namespace model
}  // namespace catamaran_sim
