// Invariants and derived constants of the Otter hull (notes = ../shared/model/otter_hull_notes.md).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "catamaran_sim/model/kinematics.h"
#include "test_support.h"

namespace cm = catamaran_sim::model;
using cm::Mat6;
using cm::Vec2;
using cm::Vec6;

namespace {

// Mirror in the body xz-plane (port <-> starboard): y, phi, psi, v, p, r change sign.
const Vec6 kMirror6 = (Vec6() << 1, -1, 1, -1, 1, -1).finished();

cm::StateVector mirror(const cm::StateVector& x) {
  cm::StateVector m = x;
  m.segment<3>(cm::kPos) = x.segment<3>(cm::kPos).cwiseProduct(kMirror6.head<3>());
  m.segment<3>(cm::kAtt) = x.segment<3>(cm::kAtt).cwiseProduct(kMirror6.tail<3>());
  m.segment<6>(cm::kNu) = x.segment<6>(cm::kNu).cwiseProduct(kMirror6);
  m(cm::kProp) = x(cm::kProp + 1);
  m(cm::kProp + 1) = x(cm::kProp);
  return m;
}

cm::Inputs mirror(const cm::Inputs& in) {
  cm::Inputs m = in;
  m.n_cmd = Vec2(in.n_cmd(1), in.n_cmd(0));
  m.tau_external = in.tau_external.cwiseProduct(kMirror6);
  m.current_ned(1) = -in.current_ned(1);
  return m;
}

Vec6 randomVec6(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  Vec6 v;
  for (int i = 0; i < 6; ++i) v(i) = d(rng);
  return v;
}

}  // namespace

TEST(HullModel, DerivedConstantsMatchTheNotes) {
  const auto m = test_support::otterModel();
  const cm::RigidBody& rb = m->rigidBody();
  EXPECT_DOUBLE_EQ(rb.totalMass(), 80.0);
  EXPECT_NEAR(rb.cg()(0), 0.153125, 1e-15);
  EXPECT_NEAR(rb.cg()(2), -0.246875, 1e-15);
  EXPECT_NEAR(rb.inertia()(0, 0), 16.6789, 1e-4);
  EXPECT_NEAR(rb.inertia()(1, 1), 21.5167, 1e-4);
  EXPECT_NEAR(rb.inertia()(2, 2), 15.1021, 1e-4);
  EXPECT_NEAR(rb.inertia()(0, 2), 2.51665, 1e-5);
  const Mat6& M_RB = rb.massMatrix();
  EXPECT_NEAR(M_RB(0, 4), -19.75, 1e-12);
  EXPECT_NEAR(M_RB(1, 3), 19.75, 1e-12);
  EXPECT_NEAR(M_RB(1, 5), 12.25, 1e-12);
  EXPECT_NEAR(M_RB(2, 4), -12.25, 1e-12);
  EXPECT_NEAR(M_RB(3, 5), 5.540869, 1e-6);
  const Vec6 M_A = m->addedMass().massMatrix().diagonal();
  const Vec6 M_A_notes = (Vec6() << 5.5, 82.5, 55, 3.33578, 17.2134, 25.6736).finished();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(M_A(i), M_A_notes(i), 1e-4) << i;
  const Vec6 M_notes = (Vec6() << 85.5, 162.5, 135, 24.8905, 45.4816, 42.6515).finished();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m->massMatrix()(i, i), M_notes(i), 1e-4) << i;

  const cm::Hydrostatics& hs = m->hydrostatics();
  EXPECT_NEAR(hs.volume(), 0.0780488, 1e-7);
  EXPECT_NEAR(hs.draft(), 0.195122, 1e-6);
  EXPECT_NEAR(hs.gmTransverse(), 1.232500, 1e-6);
  EXPECT_NEAR(hs.gmLongitudinal(), 3.111255, 1e-6);
  const Mat6& G = hs.stiffness();
  EXPECT_NEAR(G(2, 2), 7541.44, 0.01);
  EXPECT_NEAR(G(3, 3), 967.266, 0.001);
  EXPECT_NEAR(G(2, 4), 1508.29, 0.01);
  EXPECT_NEAR(G(4, 2), 1508.29, 0.01);
  EXPECT_NEAR(G(4, 4), 2743.37, 0.01);
  EXPECT_NEAR(hs.stiffnessAtCf()(4), 2441.71, 0.01);

  const Vec6 D_notes = (Vec6() << 77.5544, 162.5, 605.404, 62.0654, 266.597, 42.6515).finished();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(m->damping().linear()(i), D_notes(i), 1e-3) << i;
  EXPECT_NEAR(m->crossflow().dragCoefficient(), 1.0041844709897610, 1e-15);
  EXPECT_NEAR(m->propellers().maxSpeed(), 103.9309, 1e-4);
  EXPECT_NEAR(m->propellers().minSpeed(), -101.7367, 1e-4);
}

TEST(HullModel, RestoringAtAttitudeIsTheLinearOneAtSmallAnglesAndBoundedBeyond) {
  // Hydrostatics::restoringAtAttitude (the quaternion option) against Fossen's -G eta.
  const auto m = test_support::otterModel();
  const cm::Hydrostatics& hs = m->hydrostatics();
  auto atAttitude = [&](double z, double phi, double theta) {
    return hs.restoringAtAttitude(z, cm::rotationZyx(cm::EulerTrig(phi, theta, 0.4)));
  };
  // 1. Small angles: the difference is of third order (it falls 1000-fold when z and the
  //    angles fall 10-fold) and a small part of the wrench.
  double diff[2];
  for (int k = 0; k < 2; ++k) {
    const double e = k == 0 ? 1e-3 : 1e-4;  // [m, rad]
    const Vec6 lin = hs.restoring(0.7 * e, e, -0.5 * e);
    const Vec6 att = atAttitude(0.7 * e, e, -0.5 * e);
    diff[k] = (att - lin).norm();
    EXPECT_LT(diff[k], 1e-4 * lin.norm()) << e;
  }
  std::printf("[ measured ] restoring at attitude - linear: %.3g (angles 1e-3), %.3g (1e-4)\n", diff[0], diff[1]);
  EXPECT_GT(diff[0] / diff[1], 500.0);
  EXPECT_LT(diff[0] / diff[1], 2000.0);
  // 2. The righting moment is the metacentric one, G44 sin(heel), until the windward pontoon
  //    lifts; then the one-pontoon moment W (y_pont cos - BG sin), which falls to zero; none
  //    beyond (lying on its side or inverted).
  const double G44 = hs.stiffnessAtCf()(3);
  double lift_heel = 0.0;
  const double limit = hs.rollMomentLimit(&lift_heel);
  std::printf("[ measured ] Otter: largest righting moment %.1f N m at %.1f deg of heel (G44 %.1f N m/rad, W %.1f N)\n",
              limit, lift_heel * 180 / M_PI, G44, hs.weight());
  double largest = 0.0, last_righting = 0.0;
  for (double phi = -M_PI; phi <= M_PI; phi += 0.001) {
    const double K = atAttitude(0.0, phi, 0.0)(3);
    largest = std::max(largest, std::abs(K));
    EXPECT_LE(K * phi, 0.0) << "righting, never heeling, at " << phi;
    if (std::abs(phi) < lift_heel) EXPECT_NEAR(K, -G44 * std::sin(phi), 1e-9) << phi;
    if (K != 0.0) last_righting = std::max(last_righting, std::abs(phi));
  }
  std::printf("[ measured ] no righting moment beyond %.1f deg of heel\n", last_righting * 180 / M_PI);
  EXPECT_NEAR(largest, limit, 1e-3 * limit);
  EXPECT_GT(last_righting, lift_heel);
  EXPECT_LT(last_righting, M_PI / 2);
  EXPECT_EQ(atAttitude(0.0, M_PI - 1e-6, 0.0)(3), 0.0) << "inverted";
  EXPECT_LT((atAttitude(0.05, M_PI - 1e-9, 0.2) - atAttitude(0.05, -M_PI + 1e-9, 0.2)).norm(), 1e-4);
  EXPECT_GT((hs.restoring(0.05, M_PI - 1e-9, 0.2) - hs.restoring(0.05, -M_PI + 1e-9, 0.2)).norm(), 6000.0)
      << "the linear one jumps by 2 pi G44 there";
  // 3. Inverted and 0.1 m deep: the heave force is NED up (it lifts the boat); the linear one,
  //    fixed in body axes, pushes it down. On its side it is the whole vertical force too.
  const cm::Mat3 R = cm::rotationZyx(cm::EulerTrig(M_PI, 0.0, 0.0));
  const double up_att = (R * atAttitude(0.1, M_PI, 0.0).head<3>())(2);
  const double up_lin = (R * hs.restoring(0.1, M_PI, 0.0).head<3>())(2);
  EXPECT_NEAR(up_att, -hs.stiffnessAtCf()(2) * 0.1, 1e-9);
  EXPECT_GT(up_lin, 0.0);
  const cm::Mat3 R_side = cm::rotationZyx(cm::EulerTrig(M_PI / 2, 0.0, 0.4));
  EXPECT_NEAR((R_side * atAttitude(0.1, M_PI / 2, 0.0).head<3>())(2), -hs.stiffnessAtCf()(2) * 0.1, 1e-9);
}

TEST(HullModel, MassMatrixIsSymmetricPositiveDefinite) {
  const auto m = test_support::otterModel();
  const Mat6& M = m->massMatrix();
  EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(M);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 1.0);  // [kg or kg m^2]; smallest is about 22
}

TEST(HullModel, CoriolisAndCentripetalTermsDoNoWork) {
  // nu^T (C_RB(nu) + C_A(nu)) nu = 0 for any nu when there is no current (skew-symmetric C).
  const auto m = test_support::otterModel();
  std::mt19937 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec6 nu = randomVec6(rng, 3.0);
    const Vec6 c = m->rigidBody().coriolis(nu) + m->addedMass().coriolis(nu);
    const double scale = c.norm() * nu.norm();
    EXPECT_LE(std::abs(nu.dot(c)), 1e-13 * scale) << "nu = " << nu.transpose();
  }
}

TEST(HullModel, DerivativeIsPortStarboardMirrorSymmetric) {
  const auto m = test_support::otterModel();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec6 eta = randomVec6(rng, 0.3), nu = randomVec6(rng, 1.5);
    cm::Inputs in;
    in.n_cmd = Vec2(80.0, 30.0) + 10 * Vec2::Random();
    in.tau_external = randomVec6(rng, 50.0);
    in.current_ned = Vec2(0.3, -0.2);
    const cm::StateVector x = cm::makeState(eta, nu, Vec2(70, 40), 0.0, cm::Attitude::kEuler);
    const cm::StateVector d = m->derivative(x, in, cm::Attitude::kEuler);
    const cm::StateVector dm = m->derivative(mirror(x), mirror(in), cm::Attitude::kEuler);
    EXPECT_LE((mirror(d) - dm).cwiseAbs().maxCoeff(), 1e-12 * (1 + d.cwiseAbs().maxCoeff()));
  }
}

TEST(HullModel, BoatMovingWithTheCurrentFeelsNoHydrodynamicForce) {
  // nu_r = 0 when the boat moves exactly with the water: damping, crossflow and Coriolis vanish.
  const auto m = test_support::otterModel();
  const double psi = 0.7, beta = 2.0, Vc = 0.5;  // heading [rad], current to [rad], [m/s]
  cm::Inputs in;
  in.current_ned = Vc * Vec2(std::cos(beta), std::sin(beta));
  const Vec6 nu = (Vec6() << Vc * std::cos(beta - psi), Vc * std::sin(beta - psi), 0, 0, 0, 0).finished();
  const Vec6 eta = (Vec6() << 0, 0, 0, 0, 0, psi).finished();
  cm::HullForces f;
  m->derivative(cm::makeState(eta, nu, Vec2::Zero(), 0, cm::Attitude::kEuler), in,
                cm::Attitude::kEuler, &f);
  EXPECT_LE(f.damping.norm(), 1e-13);
  EXPECT_LE(f.crossflow.norm(), 1e-13);
  EXPECT_LE(f.coriolis.norm(), 1e-13);
}

TEST(HullModel, CurrentAccelerationFollowsTheTurningBodyFrame) {
  // A boat drifting with a steady current while it yaws at r: in body axes the current
  // velocity rotates, nu_c_dot = [r v_c, -r u_c] (notes §9). With nu_r = 0 and no other force
  // the body-frame acceleration is exactly that.
  const auto m = test_support::otterModel();
  const double psi = 0.3, Vc = 0.4, r = 0.1;
  cm::Inputs in;
  in.current_ned = Vec2(Vc, 0.0);  // setting north
  const double u_c = Vc * std::cos(-psi), v_c = Vc * std::sin(-psi);
  Vec6 nu;
  nu << u_c, v_c, 0, 0, 0, r;
  Vec6 eta = Vec6::Zero();
  eta(5) = psi;
  cm::VesselParams p = test_support::otterParams();
  p.rigid_body.payload_mass = 0.0;  // no payload weight, so g_0 = 0 at rest
  p.hydrodynamics.yaw_time_constant = 1e4;  // no yaw damping to speak of
  p.hydrodynamics.yaw_quadratic_factor = 0.0;
  cm::Problems problems;
  const auto model = cm::VesselModel::create(p, &problems);
  ASSERT_TRUE(model) << problems.str();
  cm::HullForces f;
  const cm::StateVector d = model->derivative(cm::makeState(eta, nu, Vec2::Zero(), 0, cm::Attitude::kEuler),
                                              in, cm::Attitude::kEuler, &f);
  // nu_r = [0, 0, 0, 0, 0, r]: only yaw damping (tiny) and crossflow from r act.
  const Vec6 nu_r_dot = model->massMatrix().inverse() * f.total;
  EXPECT_NEAR(d(cm::kNu) - nu_r_dot(0), r * v_c, 1e-15);
  EXPECT_NEAR(d(cm::kNu + 1) - nu_r_dot(1), -r * u_c, 1e-15);
}

TEST(HullModel, PropellersThrustSaturateAndTurnToStarboardWhenPortIsFaster) {
  const auto m = test_support::otterModel();
  const cm::Propellers& prop = m->propellers();
  Vec6 t = prop.wrench(Vec2(90, 60));
  EXPECT_NEAR(t(0), 0.01108 * (8100 + 3600), 1e-12);
  EXPECT_NEAR(t(5), 0.395 * 0.01108 * (8100 - 3600), 1e-12);  // N > 0: yaw to starboard
  t = prop.wrench(Vec2(-50, -50));
  EXPECT_NEAR(t(0), -2 * 0.006445 * 2500, 1e-12);              // astern uses k_neg
  const Vec2 s = prop.saturate(Vec2(500, -500));
  EXPECT_DOUBLE_EQ(s(0), prop.maxSpeed());
  EXPECT_DOUBLE_EQ(s(1), prop.minSpeed());
  EXPECT_NEAR(prop.wrench(s)(0), 119.682 - 66.708, 1e-9);      // the two thrust limits [N]
  const Vec2 rate = prop.rate(Vec2(90, 0), Vec2(40, 0));
  EXPECT_DOUBLE_EQ(rate(0), 500.0);                           // (90 - 40) / 0.1 s
}

TEST(HullModel, QuadraticYawDampingAddsTenTimesRateTerm) {
  const auto m = test_support::otterModel();
  Vec6 nu = Vec6::Zero();
  nu(5) = 0.5;
  const double D66 = m->damping().linear()(5);
  EXPECT_NEAR(m->damping().tau(nu)(5), -D66 * (1 + 10 * 0.5) * 0.5, 1e-12);
  EXPECT_NEAR(m->damping().tau(-nu)(5), D66 * (1 + 10 * 0.5) * 0.5, 1e-12);
}

TEST(HullModel, HoernerTableIsInterpolatedAndClampedLikeNumpyInterp) {
  EXPECT_DOUBLE_EQ(cm::hoernerDragCoefficient(0.001, 1.0), 1.9661);  // below the table
  EXPECT_DOUBLE_EQ(cm::hoernerDragCoefficient(10.0, 1.0), 0.5593);   // above it
  EXPECT_NEAR(cm::hoernerDragCoefficient(2 * 0.9880, 1.0), 0.8284, 1e-15);
  // B/(2T) = 0.74, half way between 0.6464 and 0.8336:
  EXPECT_NEAR(cm::hoernerDragCoefficient(1.48, 1.0), (0.9986 + 0.8796) / 2, 1e-12);
}

TEST(HullModel, TrimMomentBallastFollowsItsFirstOrderLag) {
  // Seed 000 §9 alternative: tau_trim' = (280 - tau_trim) / 5, g_0 = [0 0 0 0 tau_trim 0]
  // subtracted. After 5 s from 0 the moment is 280 (1 - 1/e).
  cm::VesselParams p = test_support::otterParams();
  p.ballast.model = cm::BallastModel::kTrimMoment;
  cm::Problems problems;
  const auto m = cm::VesselModel::create(p, &problems);
  ASSERT_TRUE(m) << problems.str();
  cm::StateVector x = cm::makeState(Vec6::Zero(), Vec6::Zero(), Vec2::Zero(), 0.0, cm::Attitude::kEuler);
  cm::HullForces f;
  m->derivative(x, cm::Inputs(), cm::Attitude::kEuler, &f);
  EXPECT_EQ(f.ballast, Vec6::Zero());  // no payload weight wrench with this model
  for (int k = 0; k < 500; ++k) cm::step(*m, cm::Integrator::kRk4, cm::Attitude::kEuler, cm::Inputs(), 0.01, x);
  EXPECT_NEAR(x(cm::kTrim), 280.0 * (1.0 - std::exp(-1.0)), 1e-9);
  m->derivative(x, cm::Inputs(), cm::Attitude::kEuler, &f);
  EXPECT_DOUBLE_EQ(f.ballast(4), -x(cm::kTrim));
}
