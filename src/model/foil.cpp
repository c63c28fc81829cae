#include "catamaran_sim/model/foil.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace catamaran_sim {
namespace model {

std::shared_ptr<Polar> Polar::table(std::vector<double> alpha_deg, std::vector<double> cl,
                                    std::vector<double> cd) {
  auto p = std::make_shared<Polar>();
  bool whole = !alpha_deg.empty() && alpha_deg.front() == 0.0 && alpha_deg.back() == 180.0;
  for (double a : alpha_deg) whole = whole && a == std::floor(a);
  for (double& a : alpha_deg) a *= M_PI / 180.0;
  p->alpha_ = std::move(alpha_deg);
  p->cl_ = std::move(cl);
  p->cd_ = std::move(cd);
  if (whole) {  // linear between whole-degree nodes: sampling at every degree loses nothing
    p->cl_deg_.resize(181);
    p->cd_deg_.resize(181);
    for (int d = 0; d <= 180; ++d) p->coefficients(d * M_PI / 180.0, &p->cl_deg_[d], &p->cd_deg_[d]);
    p->uniform_ = true;
  }
  return p;
}

std::shared_ptr<Polar> Polar::sinusoidal(double k1, double cd0) {
  auto p = std::make_shared<Polar>();
  p->sinusoidal_ = true;
  p->k1_ = k1;
  p->cd0_ = cd0;
  return p;
}

std::shared_ptr<Polar> Polar::load(const std::string& path, Problems* problems) {
  std::ifstream in(path);
  if (!in) {
    problems->add("(polar file)", path, "cannot be opened");
    return nullptr;
  }
  std::vector<double> a, cl, cd;
  std::string line;
  bool header = false;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      if (line.rfind("alpha_deg,cl,cd", 0) != 0) {
        problems->add("(polar file)", path, "line " + std::to_string(n) + " must be the header alpha_deg,cl,cd");
        return nullptr;
      }
      continue;
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    double x, y, z;
    if (!(ss >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || z <= 0 ||
        (!a.empty() && x <= a.back())) {
      problems->add("(polar file)", path + ":" + std::to_string(n),
                    "rows must be three finite numbers, alpha increasing, cd > 0");
      return nullptr;
    }
    a.push_back(x);
    cl.push_back(y);
    cd.push_back(z);
  }
  if (a.size() < 2 || a.front() != 0.0 || a.back() != 180.0) {
    problems->add("(polar file)", path, "must cover alpha 0 to 180 deg");
    return nullptr;
  }
  return table(a, cl, cd);
}

void Polar::coefficientsGeneral(double alpha, double* cl, double* cd) const {
  if (alpha > M_PI || alpha <= -M_PI) alpha = std::remainder(alpha, 2.0 * M_PI);  // (-pi, pi]
  if (sinusoidal_) {
    *cl = k1_ * std::sin(2.0 * alpha);
    *cd = cd0_ + k1_ * (1.0 - std::cos(2.0 * alpha));
    return;
  }
  const double a = std::abs(alpha);
  if (uniform_) {
    const double deg = a * (180.0 / M_PI);
    const int i = std::min(static_cast<int>(deg), 179);
    const double f = deg - i;
    const double l = cl_deg_[i] + f * (cl_deg_[i + 1] - cl_deg_[i]);
    *cl = alpha < 0 ? -l : l;
    *cd = cd_deg_[i] + f * (cd_deg_[i + 1] - cd_deg_[i]);
    return;
  }
  const auto it = std::upper_bound(alpha_.begin(), alpha_.end(), a);
  const size_t i = std::min<size_t>(std::max<size_t>(it - alpha_.begin(), 1), alpha_.size() - 1);
  const double f = (a - alpha_[i - 1]) / (alpha_[i] - alpha_[i - 1]);
  const double l = cl_[i - 1] + f * (cl_[i] - cl_[i - 1]);
  *cl = alpha < 0 ? -l : l;  // symmetric section: C_L odd, C_D even
  *cd = cd_[i - 1] + f * (cd_[i] - cd_[i - 1]);
}

double Polar::minDrag() const {
  return sinusoidal_ ? cd0_ : *std::min_element(cd_.begin(), cd_.end());
}

double Polar::maxDrag() const {
  return sinusoidal_ ? cd0_ + 2.0 * k1_ : *std::max_element(cd_.begin(), cd_.end());
}

void FoilParams::validate(Problems& p, const std::string& k) const {
  p.requireRange(k + "area", area, 0.0, 100.0, "m^2", true);
  p.requireRange(k + "aspect_ratio", aspect_ratio, 0.0, 100.0, "-", true);
  p.requireRange(k + "oswald_efficiency", oswald_efficiency, 0.0, 1.0, "-", true);
  p.requireRange(k + "parasitic_drag_area", parasitic_drag_area, 0.0, 100.0, "m^2");
  for (int i = 0; i < 3; ++i)
    p.requireRange(k + "position[" + std::to_string(i) + "]", position(i), -50.0, 50.0, "m");
  // The sinusoidal model's coefficients: checked for a tabulated section too, where they have
  // no effect, since a value out of range is a mistake all the same.
  p.requireRange(k + "k1", k1, 0.0, 5.0, "-", true);
  p.requireRange(k + "cd0", cd0, 0.0, 1.0, "-");
}

Foil::Foil(const FoilParams& p, std::shared_ptr<const Polar> polar, double rho)
    : p_(p), polar_(std::move(polar)), half_rho_area_(0.5 * rho * p.area),
      // Finite span (Prandtl lifting line; e.g. Anderson, Fundamentals of Aerodynamics, §5.3):
      // the lift slope of a wing of aspect ratio AR is about AR/(AR+2) of the section's, and
      // the trailing vortices add induced drag C_L^2 / (pi e AR).
      lift_factor_(p.aspect_ratio / (p.aspect_ratio + 2.0)),
      induced_factor_(1.0 / (M_PI * p.oswald_efficiency * p.aspect_ratio)),
      cd_min_(polar_->minDrag()),
      // A finite wing broadside to the flow drags less than its 2-D section (about 2.0): its
      // largest drag is C_D,max = 1.11 + 0.018 AR (Viterna and Corrigan 1982, for AR < 50);
      // the section drag above its minimum is scaled to reach that at 90 deg.
      drag_factor_(std::min(1.0, (1.11 + 0.018 * p.aspect_ratio - polar_->minDrag()) /
                                     (polar_->maxDrag() - polar_->minDrag()))) {}

FoilLoad Foil::load(double delta, const Vec6& nu, const Vec3& fluid_body) const {
  return load(std::cos(delta), std::sin(delta), nu, fluid_body, true);
}

FoilLoad Foil::load(double cos_delta, double sin_delta, const Vec6& nu, const Vec3& fluid_body,
                    bool with_flow_direction) const {
  FoilLoad out;
  // Fluid velocity relative to the foil at its centre of pressure, body FRD [m/s].
  const Vec3 v_cp = nu.head<3>() + nu.tail<3>().cross(p_.position);
  const double vx = fluid_body(0) - v_cp(0), vy = fluid_body(1) - v_cp(1);  // section plane
  const double V = std::sqrt(vx * vx + vy * vy);
  out.speed = V;
  if (!(V > 1e-9)) return out;
  const double ux = vx / V, uy = vy / V;
  const double tx = -cos_delta, ty = sin_delta;  // chord, leading to trailing edge
  out.alpha = std::atan2(tx * uy - ty * ux, tx * ux + ty * uy);
  if (with_flow_direction) out.flow_from = std::atan2(-uy, -ux);
  double cl, cd;
  polar_->coefficients(out.alpha, &cl, &cd);
  cl *= lift_factor_;
  cd = cd_min_ + drag_factor_ * (cd - cd_min_) + cl * cl * induced_factor_;
  const double q = half_rho_area_ * V * V;  // q A [N]
  out.lift = q * cl;
  out.drag = q * cd + half_rho_area_ / p_.area * p_.parasitic_drag_area * V * V;
  // Lift along z x u = (-u_y, u_x, 0), drag along u.
  const Vec3 F(out.lift * -uy + out.drag * ux, out.lift * ux + out.drag * uy, 0.0);
  out.wrench << F, p_.position.cross(F);
  return out;
}

}  // namespace model
}  // namespace catamaran_sim
