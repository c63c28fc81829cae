#include "catamaran_sim/model/sailing_polar.h"

#include <cmath>
#include <memory>

#include "catamaran_sim/model/environment_fields.h"
#include "catamaran_sim/model/hull_windage.h"
#include "catamaran_sim/model/integrator.h"

namespace catamaran_sim {
namespace model {

PolarPoint steadySailing(const VesselModel& model, double tws, double twa, int side,
                         double sail_ease, const PolarSettings& s) {
  // The wind comes from north (NED x); the boat heads psi_t = side * twa, so side = +1 puts
  // the wind on the port bow. The sail is eased to leeward: trailing edge to starboard for
  // side = +1 (positive angle).
  const double psi_t = side * twa;
  Inputs in;
  in.wind_ned = Vec3(-tws, 0.0, 0.0);
  in.sail_cmd = side * sail_ease;
  Vec6 eta = Vec6::Zero(), nu = Vec6::Zero();
  eta(5) = psi_t;
  nu(0) = s.initial_speed;  // under way, so that the rudders steer from the start
  StateVector x = makeState(eta, nu, Vec2::Zero(), 0.0, Attitude::kEuler);
  x(kSail) = in.sail_cmd;
  // Wind on the hull above water, at its centroid height under the default log profile
  // through the sail's centre of effort (environment_fields.h).
  const VesselParams& vp = model.params();
  std::unique_ptr<HullWindage> windage;
  Vec3 hull_wind = Vec3::Zero();
  if (vp.has_windage) {
    windage = std::make_unique<HullWindage>(vp.windage, vp.rig.rho_air);
    WindParams w;
    w.reference_height = vp.rig.has_sail ? -vp.rig.sail.position(2) : 10.0;
    hull_wind = WindField(w).profileFactor(vp.windage.lateral_centroid_height) * in.wind_ned;
  }
  double integral = 0.0;
  const long settle = std::lround(s.settle_time / s.step), total = settle + std::lround(s.average_time / s.step);
  double sum_u = 0, sum_v = 0, sum_phi = 0, sum_rud = 0, sum_e2 = 0, sum_vn = 0, sum_ve = 0;
  for (long k = 0; k < total; ++k) {
    const double e = std::remainder(x(kAtt + 2) - psi_t, 2.0 * M_PI);
    if (std::abs(integral * s.ki) < 0.6) integral += e * s.step;  // anti-windup at the travel
    in.rudder_cmd = -(s.kp * e + s.kd * x(kNu + 5) + s.ki * integral);
    if (windage) in.tau_external = windage->wrench(x.segment<6>(kNu), x(kAtt + 2), hull_wind);
    step(model, Integrator::kRk4, Attitude::kEuler, in, s.step, x);
    if (!x.allFinite()) return PolarPoint{tws, twa, side};
    if (k >= settle) {
      const double c = std::cos(x(kAtt + 2)), sn = std::sin(x(kAtt + 2));
      sum_u += x(kNu);
      sum_v += x(kNu + 1);
      sum_vn += c * x(kNu) - sn * x(kNu + 1);  // ground velocity (small angles) north, east
      sum_ve += sn * x(kNu) + c * x(kNu + 1);
      sum_phi += x(kAtt);
      sum_rud += x(kRudder);
      sum_e2 += e * e;
    }
  }
  const double n = static_cast<double>(total - settle);
  PolarPoint p;
  p.true_wind_speed = tws;
  p.true_wind_angle = twa;
  p.side = side;
  p.sail_angle = in.sail_cmd;
  p.boat_speed = std::hypot(sum_vn, sum_ve) / n;
  p.vmg = sum_vn / n;  // toward the wind = toward north
  p.heel = sum_phi / n;
  p.rudder_angle = sum_rud / n;
  p.leeway = std::atan2(sum_v, sum_u);
  p.heading_error = std::sqrt(sum_e2 / n);
  // Held its heading and moves ahead: a boat blown astern head to wind is not sailing.
  p.steady = p.heading_error < 0.05 && sum_u > 0.0;
  return p;
}

PolarPoint bestTrim(const VesselModel& model, double tws, double twa, int side,
                    const PolarSettings& s) {
  const auto speed = [&](double ease) { return steadySailing(model, tws, twa, side, ease, s); };
  // Coarse scan over [0, pi] (a symmetric wing may sail with the wind on either face; the
  // scan finds the right one), then golden-section search around the best.
  double best_ease = 0;
  PolarPoint best;
  best.boat_speed = -1;
  for (int i = 0; i < s.trim_scan; ++i) {
    const double ease = M_PI * i / (s.trim_scan - 1);
    const PolarPoint p = speed(ease);
    if (p.steady && p.boat_speed > best.boat_speed) {
      best = p;
      best_ease = ease;
    }
  }
  if (best.boat_speed < 0) return speed(best_ease);  // never steady: report the first try
  const double width = M_PI / (s.trim_scan - 1);
  double a = std::max(0.0, best_ease - width), b = std::min(M_PI, best_ease + width);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  PolarPoint pc = speed(c), pd = speed(d);
  for (int i = 0; i < s.trim_refine; ++i) {
    if (pc.boat_speed > pd.boat_speed) {
      b = d, d = c, pd = pc;
      c = b - g * (b - a);
      pc = speed(c);
    } else {
      a = c, c = d, pc = pd;
      d = a + g * (b - a);
      pd = speed(d);
    }
  }
  for (const PolarPoint* p : {&pc, &pd})
    if (p->steady && p->boat_speed > best.boat_speed) best = *p;
  return best;
}

}  // namespace model
}  // namespace catamaran_sim
