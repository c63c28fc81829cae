/// \file planar_model.h
/// \brief The reduced-order hull models of seed 001 §3.7, chosen by the vessel file's (or the
/// scenario's) `model` key, and their 3x3 matrices taken from the 6-DOF hull:
///   eta_dot = J(psi) nu,  M3 nu_r_dot = tau3 - C3(nu_r) nu_r - (D3 + D_n3(nu_r)) nu_r
/// with nu = [u v r], eta = [x y psi] (seed 001 eqs 3.46-3.48 and 3.55-3.57; Fossen 2021,
/// Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed., §6.5, eqs 6.94-6.98).
///
/// The seed's assumptions, as this code applies them:
///  1. Heave, roll and pitch are ignored: z = phi = theta = 0 and w = p = q = 0 are held in
///     the 18-element state, and every force is evaluated there (heel-dependent terms at zero
///     heel). The surge, sway and yaw rows and columns of the 6-DOF M, C and D are kept, so the
///     couplings through z_g (M_15 = m z_g, M_24 = -m z_g) drop out.
///  2. I_xy = I_yz = 0 (xz-plane symmetry, eq 3.45): with y_g = 0 as well, M3 has the
///     structure of eq 3.49 (no surge-yaw entry). A vessel with y_g != 0 keeps its M_16 =
///     -m y_g: the extraction does not assume it away, only the docs of eq 3.49 do.
///  3. CG and CB on one vertical: the restoring forces have no X, Y, N at zero heel and trim.
///
/// Corrections to the seed (checked against Fossen 2021 eqs 6.43-6.46, 6.56-6.60):
///  - eq 3.50: the (1,3) entry reads "-m(x_g r + v) + Y_vdot v - Y_rdot r"; C must be
///    skew-symmetric (nu^T C nu = 0), so it is "-m(x_g r + v) + Y_vdot v + Y_rdot r", the
///    negative of the (3,1) entry "m(x_g r + v) - Y_vdot v - Y_rdot r".
///  - eq 3.52: the (3,3) entry reads "N_|v|r |v| + X_|r|r |r|"; it is N_|r|r |r| (yaw moment
///    from yaw rate), and the (2,3) entry lacks Fossen's Y_|r|r |r|. Eqs 3.51-3.52 also drop
///    the minus sign of Fossen's D = -[X_u ...] (the hydrodynamic derivatives are negative);
///    here D3 and D_n3 are positive (dissipative) as -(D + D_n) nu in eq 3.47 requires.
///  - eqs 3.59, 3.61: m_xy = m - X_udot = m - Y_vdot holds only for equal surge and sway added
///    mass; the Otter's differ (0.1 m and 1.5 m), so the simplified model keeps m11 and m22
///    apart: C = [0 0 -m22 v; 0 0 m11 u; m22 v -m11 u 0], still skew. Likewise d_xy of eq 3.63
///    is kept as two diagonal entries d11 = -X_u, d22 = -Y_v.
#pragma once

#include <string>

#include "catamaran_sim/model/types.h"

namespace catamaran_sim {
namespace model {

/// \brief Which equations of motion the hull integrates.
enum class HullModel {
  k6Dof,            ///< the full 6-DOF model (notes §10)
  k3Dof,            ///< standard 3-DOF horizontal model (seed 001 §3.7.1, eqs 3.46-3.54)
  k3DofSimplified,  ///< simplified 3-DOF model: diagonal M and D, no D_n (eqs 3.55-3.64)
};

/// \brief "6dof" | "3dof" | "3dof_simplified"; false if unknown.
bool parseHullModel(const std::string& name, HullModel* out);
/// \brief The key value of a model ("6dof", ...).
const char* hullModelName(HullModel m);
/// \brief The names parseHullModel accepts, for Problems.
inline const char* hullModelChoices() { return "6dof, 3dof, 3dof_simplified"; }

/// \brief The surge, sway and yaw indices (u, v, r) into the 6-DOF nu and tau.
constexpr int kPlanarDof[3] = {0, 1, 5};

/// \brief The rows and columns u, v, r of a 6x6 matrix: M3 = P M P^T, P = [e1 e2 e6]^T.
Mat3 planarBlock(const Mat6& M);

/// \brief The simplified model's Coriolis and centripetal product for diagonal
/// M3 = diag(m11, m22, m33) (seed 001 eq 3.59, corrected as in the file comment):
///   C(nu) nu = [-m22 v r, m11 u r, (m22 - m11) u v]   [N, N, N m]
/// (the last entry is the Munk moment of a diagonal-mass hull).
Vec3 simplifiedCoriolis(const Mat3& M3, const Vec3& nu3);

}  // namespace model
}  // namespace catamaran_sim
