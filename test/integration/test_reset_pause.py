#!/usr/bin/env python3
"""rostest: ~reset returns the state exactly (to the initial state, bit for bit, and to a given
pose and twist); ~pause stops sim time and un-pausing resumes it; a pose or twist with a NaN,
an Inf, a value beyond the limits or a non-unit orientation is refused, naming the field."""
import math
import os
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from std_srvs.srv import SetBool

from catamaran_sim.srv import Reset, ResetRequest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bad_input_utils as b  # noqa: E402
import sim_test_utils as u  # noqa: E402

NS = "/catamaran"


def pose_twist(m):
    p, o, t = m.pose.pose.position, m.pose.pose.orientation, m.twist.twist
    return (p.x, p.y, p.z, o.w, o.x, o.y, o.z, t.linear.x, t.linear.y, t.linear.z,
            t.angular.x, t.angular.y, t.angular.z)


class ResetPause(unittest.TestCase):
    def setUp(self):
        self.msgs = []
        self.clock = None
        self.odom_sub = rospy.Subscriber(NS + "/odom", Odometry, lambda m: self.msgs.append(m), queue_size=None)
        rospy.Subscriber("/clock", Clock, self._on_clock)
        rospy.wait_for_service(NS + "/dynamics_node/reset", 30)
        self.reset = rospy.ServiceProxy(NS + "/dynamics_node/reset", Reset)
        self.pause = rospy.ServiceProxy(NS + "/dynamics_node/pause", SetBool)

    def _on_clock(self, m):
        self.clock = m.clock

    def _after(self, n_before):
        u.wait_for(lambda: len(self.msgs) > n_before, 20, "odometry after the call")
        return self.msgs[n_before]

    def test_reset_and_pause(self):
        u.wait_for(lambda: self.odom_sub.get_num_connections() > 0, 30, "the odometry connection")
        self.assertTrue(self.pause(False).success)
        u.wait_for(lambda: len(self.msgs) > 0, 30, "odometry")
        first = self.msgs[0]
        self.assertEqual(first.header.stamp.to_sec(), 0.0)
        pub = rospy.Publisher(NS + "/actuator_wrench", WrenchStamped, queue_size=10)
        w = WrenchStamped()
        w.wrench.force.x, w.wrench.torque.z = 150.0, 30.0
        for _ in range(40):  # drive it away from the start for about 2 s
            pub.publish(w)
            rospy.sleep(0.05)
        w.wrench.force.x, w.wrench.torque.z = 0.0, 0.0
        for _ in range(5):
            pub.publish(w)
            rospy.sleep(0.05)
        self.assertGreater(abs(self.msgs[-1].pose.pose.position.y - first.pose.pose.position.y), 0.1)

        # Pause first, so that the odometry after each reset is the reset state itself.
        self.assertTrue(self.pause(True).success)
        time.sleep(0.3)  # wall: sim time is stopped
        c0 = self.clock
        time.sleep(1.0)  # wall
        self.assertEqual(self.clock, c0, "sim time must not advance while paused")

        n = len(self.msgs)
        self.assertTrue(self.reset(ResetRequest(to_initial=True)).success)
        self.assertTrue(self.pause(False).success)
        after = self._after(n)
        self.assertEqual(pose_twist(after), pose_twist(first), "to_initial must restore the state exactly")
        self.assertGreater(after.header.stamp, c0, "sim time resumes (and never runs backwards)")

        self.assertTrue(self.pause(True).success)
        time.sleep(0.3)  # wall: sim time is stopped
        req = ResetRequest(to_initial=False)
        req.pose.position.x, req.pose.position.y, req.pose.position.z = 3.0, -2.0, 0.01
        yaw = 0.7
        req.pose.orientation.w, req.pose.orientation.z = math.cos(yaw / 2), math.sin(yaw / 2)
        req.twist.linear.x, req.twist.angular.z = 0.8, 0.05
        n = len(self.msgs)
        self.assertTrue(self.reset(req).success)
        self.assertTrue(self.pause(False).success)
        got = pose_twist(self._after(n))
        want = (3.0, -2.0, 0.01, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2), 0.8, 0.0, 0.0, 0.0, 0.0, 0.05)
        for g, e in zip(got, want):
            self.assertAlmostEqual(g, e, delta=1e-12)

        bad = ResetRequest(to_initial=False)
        bad.pose.orientation.w = 2.0  # not a unit quaternion
        r = self.reset(bad)
        self.assertFalse(r.success)
        self.assertIn("pose.orientation = (2, 0, 0, 0): must be a unit quaternion", r.message)
        # NaN, Inf or beyond the limits in any field of the pose or twist: refused, named.
        cases = 0
        for path, limit, unit in [("pose.position", 1e7, "m"), ("twist.linear", 1e3, "m/s"),
                                  ("twist.angular", 1e3, "rad/s")]:
            for axis in "xyz":
                for v in b.bad_numbers(limit):
                    bad = ResetRequest(to_initial=False)
                    bad.pose.orientation.w = 1.0
                    b.set_field(bad, path + "." + axis, v)
                    r = self.reset(bad)
                    self.assertFalse(r.success)
                    self.assertIn(b.range_text(path + "." + axis, v, -limit, limit, unit), r.message)
                    cases += 1
        print("bad-input cases tried: %d" % (cases + 1))


if __name__ == "__main__":
    rospy.init_node("test_reset_pause")
    rostest.rosrun("catamaran_sim", "test_reset_pause", ResetPause)
