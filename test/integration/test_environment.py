#!/usr/bin/env python3
"""rostest of environment_node (environment.test): the wind and current vectors are the air and
water velocities in world ENU (wind from the east blows toward -x, a current setting north is
+y); every odometry stamp is answered with wind, current, disturbance_wrench (and its parts) and
waves carrying the same stamp; the wind on the hull of a boat heading north with the wind from
the east pushes toward +y in base_link (port, FLU) and the boat drifts west (-x in world)."""
import math
import os
import sys
import time
import unittest

import rosgraph
import rospy
import rostest
from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from std_srvs.srv import SetBool

from catamaran_sim.msg import SeaState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

NS = "/catamaran"
SIM_SECONDS = 10.0
TOPICS = {"wind": Vector3Stamped, "current": Vector3Stamped, "disturbance_wrench": WrenchStamped,
          "disturbance_wrench/wind_on_hull": WrenchStamped, "disturbance_wrench/waves": WrenchStamped,
          "waves": SeaState}


def force(w):
    return (w.wrench.force.x, w.wrench.force.y, w.wrench.force.z,
            w.wrench.torque.x, w.wrench.torque.y, w.wrench.torque.z)


class Environment(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.msgs = {name: {} for name in TOPICS}
        cls.odom = {}

        def keep(store):
            return lambda m: store.setdefault(m.header.stamp.to_nsec(), m)

        rospy.Subscriber(NS + "/odom", Odometry, keep(cls.odom), queue_size=None, tcp_nodelay=True)
        for name, typ in TOPICS.items():
            rospy.Subscriber(NS + "/" + name, typ, keep(cls.msgs[name]), queue_size=None, tcp_nodelay=True)
        master = rosgraph.Master("/test_environment")

        def connected():
            pubs = dict(master.getSystemState()[0])
            return all(len(pubs.get(NS + "/" + n, [])) >= 1 for n in TOPICS)

        u.wait_for(connected, 30, "environment_node to advertise its topics")
        time.sleep(1.0)  # let the TCP connections settle before the first step
        rospy.wait_for_service(NS + "/dynamics_node/pause", 30)
        rospy.ServiceProxy(NS + "/dynamics_node/pause", SetBool)(False)
        end = int(SIM_SECONDS * 1e9)
        u.wait_for(lambda: any(k >= end for k in list(cls.odom)) and
                   all(any(k >= end for k in list(cls.msgs[n])) for n in TOPICS),
                   60, "%g s of sim time" % SIM_SECONDS)
        cls.stamps = sorted(k for k in list(cls.odom) if k <= end)

    def test_every_odometry_answered_with_the_same_stamp(self):
        self.assertGreaterEqual(len(self.stamps), int(SIM_SECONDS / 0.01))
        for name in TOPICS:
            missing = [k for k in self.stamps if k not in self.msgs[name]]
            self.assertEqual(missing[:5], [], "%s: no message for %d odometry stamps" % (name, len(missing)))
        for k in self.stamps[::50]:
            self.assertEqual(self.msgs["wind"][k].header.frame_id, "world")
            self.assertEqual(self.msgs["current"][k].header.frame_id, "world")
            self.assertEqual(self.msgs["waves"][k].header.frame_id, "world")
            self.assertEqual(self.msgs["disturbance_wrench"][k].header.frame_id, "catamaran/base_link")

    def test_wind_and_current_vectors_in_enu(self):
        for k in self.stamps:
            w = self.msgs["wind"][k].vector
            # From the east = toward the west; the log profile below the 10 m reference height
            # takes off at most 28 % at 0.5 m (z0 = 2e-4 m): 3.6 m/s <= |w| <= 5 m/s.
            self.assertLess(w.x, -3.5)
            self.assertGreater(w.x, -5.0 - 1e-12)
            self.assertAlmostEqual(w.y, 0.0, places=12)
            self.assertEqual(w.z, 0.0)
            c = self.msgs["current"][k].vector
            self.assertAlmostEqual(c.x, 0.0, places=12)
            self.assertAlmostEqual(c.y, 0.5, places=12)
            self.assertEqual(c.z, 0.0)
        xs = {self.msgs["wind"][k].vector.x for k in self.stamps}
        self.assertEqual(len(xs), 1, "no gusts: the same wind at every stamp")
        print("[ measured ] wind at the published height: %.4f m/s toward the west" % -xs.pop())

    def test_calm_sea_state(self):
        for k in self.stamps[::20]:
            s = self.msgs["waves"][k]
            self.assertEqual(s.significant_height, 0.0)
            self.assertEqual(s.components, 0)
            self.assertEqual(s.elevation, 0.0)
            self.assertEqual(force(self.msgs["disturbance_wrench/waves"][k]), (0.0,) * 6)

    def test_wind_on_the_hull_pushes_west_and_the_boat_drifts_west(self):
        for k in self.stamps[::10]:
            total = force(self.msgs["disturbance_wrench"][k])
            parts = [a + b for a, b in zip(force(self.msgs["disturbance_wrench/wind_on_hull"][k]),
                                           force(self.msgs["disturbance_wrench/waves"][k]))]
            for a, b in zip(total, parts):
                self.assertAlmostEqual(a, b, delta=1e-9 * (1 + abs(a)))
        first = self.odom[self.stamps[0]]
        last = self.odom[self.stamps[-1]]
        eta, _ = u.odom_to_fossen(first)
        self.assertAlmostEqual(eta[5], 0.0, places=6)  # heading north
        # Heading north, base_link +y (FLU) points west: the wind from the east pushes toward +y.
        fy = force(self.msgs["disturbance_wrench"][self.stamps[0]])[1]
        self.assertGreater(fy, 1.0, "the wind from the east must push the hull toward base_link +y")
        # The first seconds, before the current (0.5 m/s past a boat at rest: sternway) turns the
        # keel into a sideways force of its own. Without the wind nothing pushes sideways (the
        # current sets along the heading): x would stay 0.
        five = self.odom[self.stamps[0] + int(5e9)]
        dx = five.pose.pose.position.x - first.pose.pose.position.x
        dy = last.pose.pose.position.y - first.pose.pose.position.y
        print("[ measured ] wind on the hull at rest %.3f N toward +y (west); drift: %.3f m east in 5 s, "
              "%.3f m north in %.1f s" % (fy, dx, dy, (self.stamps[-1] - self.stamps[0]) * 1e-9))
        self.assertLess(dx, -0.02, "the boat must drift west (world -x)")
        self.assertGreater(dy, 0.5, "and north with the 0.5 m/s current")


if __name__ == "__main__":
    rospy.init_node("test_environment")
    rostest.rosrun("catamaran_sim", "test_environment", Environment)
