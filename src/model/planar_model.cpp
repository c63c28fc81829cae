#include "catamaran_sim/model/planar_model.h"

namespace catamaran_sim {
namespace model {

bool parseHullModel(const std::string& name, HullModel* out) {
  if (name == "6dof") *out = HullModel::k6Dof;
  else if (name == "3dof") *out = HullModel::k3Dof;
  else if (name == "3dof_simplified") *out = HullModel::k3DofSimplified;
  else return false;
  return true;
}

const char* hullModelName(HullModel m) {
  switch (m) {
    case HullModel::k3Dof: return "3dof";
    case HullModel::k3DofSimplified: return "3dof_simplified";
    default: return "6dof";
  }
}

Mat3 planarBlock(const Mat6& M) {
  Mat3 M3;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M3(i, j) = M(kPlanarDof[i], kPlanarDof[j]);
  return M3;
}

Vec3 simplifiedCoriolis(const Mat3& M3, const Vec3& nu3) {
  const double u = nu3(0), v = nu3(1), r = nu3(2);
  const double m11 = M3(0, 0), m22 = M3(1, 1);
  // C(nu) = [0 0 -m22 v; 0 0 m11 u; m22 v -m11 u 0] (eq 3.59 with m11 != m22), times nu.
  return Vec3(-m22 * v * r, m11 * u * r, m22 * v * u - m11 * u * v);
}

}  // namespace model
}  // namespace catamaran_sim
