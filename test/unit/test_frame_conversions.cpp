// The NED/FRD <-> ENU/FLU conversions against known vectors, and their round trips.
#include <gtest/gtest.h>

#include <random>

#include "catamaran_sim/model/kinematics.h"
#include "catamaran_sim/ros/frame_conversions.h"
#include "catamaran_sim/ros/msg_conversions.h"

namespace fr = catamaran_sim::frames;
namespace cm = catamaran_sim::model;
namespace rg = catamaran_sim::ros_glue;
using fr::Quat;
using fr::Vec3;

namespace {
Quat fromEuler(double phi, double theta, double psi) {
  const cm::Vec4 q = cm::quaternionFromEuler(phi, theta, psi);
  return Quat(q(0), q(1), q(2), q(3));
}
double rosYaw(const Quat& q) {  // yaw of a z-y-x (roll-pitch-yaw) decomposition
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}
}  // namespace

TEST(FrameConversions, PositionsSwapNorthEastAndFlipDown) {
  EXPECT_EQ(fr::nedToEnu(Vec3(1, 2, 3)), Vec3(2, 1, -3));  // 1 m north, 2 east, 3 down
  EXPECT_EQ(fr::enuToNed(Vec3(2, 1, -3)), Vec3(1, 2, 3));
}

TEST(FrameConversions, BodyVectorsFlipYAndZ) {
  EXPECT_EQ(fr::frdToFlu(Vec3(1, 2, 3)), Vec3(1, -2, -3));  // starboard -> -left, down -> -up
  EXPECT_EQ(fr::fluToFrd(Vec3(1, -2, -3)), Vec3(1, 2, 3));
  // A positive FRD yaw rate r (turning to starboard, clockwise from above) is a negative ROS
  // yaw rate.
  EXPECT_LT(fr::frdToFlu(Vec3(0, 0, 0.2)).z(), 0.0);
}

TEST(FrameConversions, HeadingNorthIsRosYawPlusHalfPi) {
  const Quat q = fr::nedFrdToEnuFlu(Quat::Identity());  // psi = 0: bow north
  EXPECT_NEAR(rosYaw(q), M_PI / 2, 1e-15);
  EXPECT_NEAR(rosYaw(fr::nedFrdToEnuFlu(fromEuler(0, 0, M_PI / 2))), 0.0, 1e-15);  // east
  EXPECT_NEAR(fr::psiToRosYaw(0.3), M_PI / 2 - 0.3, 0);
  // Body forward seen in world: north (psi = 0) is ENU +y.
  const Vec3 fwd = q * Vec3(1, 0, 0);
  EXPECT_NEAR(fwd.y(), 1.0, 1e-15);
}

TEST(FrameConversions, OrientationAgreesWithRotatingVectorsThroughEachFrame) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> a(-3, 3), b(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Quat q_ned_frd = fromEuler(a(rng), b(rng), a(rng));
    const Vec3 v_flu(a(rng), a(rng), a(rng));
    // Two routes to the same world ENU vector: convert the attitude, or the vectors.
    const Vec3 via_attitude = fr::nedFrdToEnuFlu(q_ned_frd) * v_flu;
    const Vec3 via_vectors = fr::nedToEnu(q_ned_frd * fr::fluToFrd(v_flu));
    EXPECT_LE((via_attitude - via_vectors).norm(), 1e-14);
    // Round trip of the attitude.
    const Quat back = fr::enuFluToNedFrd(fr::nedFrdToEnuFlu(q_ned_frd));
    EXPECT_NEAR(std::abs(back.dot(q_ned_frd)), 1.0, 1e-15);
  }
}

TEST(FrameConversions, StaticHelperFramesMapTheAxes) {
  // world -> world_ned: NED north (1,0,0) is ENU +y; down is ENU -z.
  EXPECT_LE((fr::enuFromNed() * Vec3(1, 0, 0) - Vec3(0, 1, 0)).norm(), 1e-15);
  EXPECT_LE((fr::enuFromNed() * Vec3(0, 0, 1) - Vec3(0, 0, -1)).norm(), 1e-15);
  // base_link -> base_link_frd: FRD starboard (0,1,0) is FLU -y.
  EXPECT_LE((fr::frdFromFlu() * Vec3(0, 1, 0) - Vec3(0, -1, 0)).norm(), 1e-15);
}

TEST(FrameConversions, WrenchAndTwistMessagesRoundTrip) {
  cm::Vec6 tau;
  tau << 1, 2, 3, 4, 5, 6;
  const geometry_msgs::Wrench w = rg::wrenchFrdToMsg(tau);
  EXPECT_EQ(w.force.y, -2);
  EXPECT_EQ(w.torque.z, -6);
  EXPECT_EQ(rg::wrenchMsgToFrd(w), tau);
  const geometry_msgs::Twist t = rg::twistToMsg(tau);
  EXPECT_EQ(t.linear.z, -3);
  EXPECT_EQ(t.angular.x, 4);
  const geometry_msgs::Pose p = rg::poseToMsg(Vec3(1, 2, 3), Quat::Identity());
  EXPECT_EQ(p.position.x, 2);
  EXPECT_EQ(p.position.y, 1);
  EXPECT_EQ(p.position.z, -3);
}

TEST(FrameConversions, NonFiniteFieldsAreDetected) {  // every field: test_input_checks
  geometry_msgs::Wrench w;
  EXPECT_EQ(rg::wrenchProblem(w), "");
  w.torque.y = std::nan("");
  EXPECT_EQ(rg::wrenchProblem(w), "wrench.torque.y = nan: must be in [-1e+07, 1e+07] [N m]");
  geometry_msgs::Vector3 v;
  v.z = INFINITY;
  EXPECT_EQ(rg::vectorProblem(v, "v", 1.0, "m"), "v.z = inf: must be in [-1, 1] [m]");
}
