#!/usr/bin/env python3
"""rostest (capsize.test): the sailing catamaran, on a beam reach with its wing at 1.2 rad, is
hit by a 40 m/s gust (environment_node's dynamic_reconfigure wind_speed, from 5 m/s). It
capsizes: the dynamics node reports it with one WARN line and in its diagnostics, once, though
the boat goes on rolling about 90 deg and over; the state stays finite (the quaternion
attitude's restoring at any attitude, Hydrostatics::restoringAtAttitude: the node never stops
integrating, no ERROR); no topic of the namespace ever carries a non-finite number; the
dynamics node's log is not flooded."""
import math
import os
import sys
import threading
import time
import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rosgraph_msgs.msg import Log

from catamaran_sim.msg import ActuatorCommand

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

NS = "/catamaran"
DYN = NS + "/dynamics_node"
GUST_AT = 2.0     # [s sim]
GUST = 40.0       # [m/s]
AFTER = 5.0       # [s sim] watched after the capsize


def heel_deg(odom):
    """Angle between base_link's up axis and the world's up [deg] (FLU/ENU: the same as FRD/NED)."""
    q = odom.pose.pose.orientation
    return math.degrees(math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (q.x * q.x + q.y * q.y)))))


class Capsize(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rosout = u.Rosout()
        cls.diag, cls.level = {}, None
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls._on_diag, queue_size=None)
        u.wait_for(lambda: all(u.node_alive(NS + "/" + n) for n in ("dynamics_node", "actuator_node",
                                                                     "environment_node")), 60, "the nodes")
        time.sleep(1.0)
        cls.rec = u.Recorder(all_of=NS, keep=[NS + "/odom"])
        cls.cmd = rospy.Publisher(NS + "/cmd", ActuatorCommand, queue_size=10)
        threading.Thread(target=cls._command_stream, daemon=True).start()
        cls.w_start = time.time()
        u.start_when_wired(NS)

    @classmethod
    def _on_diag(cls, arr):
        values, level, _ = u.diag_values(arr, DYN + ":")
        if values is not None:
            cls.diag, cls.level = values, level

    @classmethod
    def _command_stream(cls):
        c = ActuatorCommand()
        c.header.frame_id = "catamaran/base_link"
        c.sail_angle = 1.2
        while not rospy.is_shutdown():
            c.header.stamp = rospy.Time.now()
            cls.cmd.publish(c)
            time.sleep(0.05)  # wall: 0.1 s of sim time at real-time factor 2

    @classmethod
    def now(cls):
        m = cls.rec.last(NS + "/odom")
        return m.header.stamp.to_sec() if m else 0.0

    def test_capsize_in_a_gust(self):
        u.wait_for(lambda: self.now() >= GUST_AT, 60, "the run to reach the gust")
        client = dynamic_reconfigure.client.Client(NS + "/environment_node", timeout=30)
        client.update_configuration({"wind_speed": GUST})
        t_gust = self.now()
        u.wait_for(lambda: self.diag.get("capsizes", "0") != "0", 60, "the capsize")
        t_cap = float(self.diag["last capsize at [s]"])
        # Watch on: the node goes on stepping (a blow-up would stop it with an ERROR).
        u.wait_for(lambda: self.now() > t_cap + AFTER or self.level == DiagnosticStatus.ERROR, 60,
                   "%.0f s after the capsize" % AFTER)
        time.sleep(2.0)  # the last lines and diagnostics
        odom = [m for _, m in self.rec.since(NS + "/odom", 0.0)]
        heels = [heel_deg(m) for m in odom]
        later = [h for m, h in zip(odom, heels) if m.header.stamp.to_sec() > t_cap]
        crossings = sum(1 for a, b in zip(later, later[1:]) if (a - 90) * (b - 90) < 0)
        dyn = self.rosout.select(node=DYN, since=self.w_start)
        warns = [m for m in dyn if m.level == Log.WARN and "capsized" in m.msg]
        errors = [m for m in dyn if m.level >= Log.ERROR]
        stopped = self.level == DiagnosticStatus.ERROR
        print("[ measured ] gust %.0f m/s at t = %.2f s; capsized at t = %.2f s; largest heel %.1f deg (odometry), "
              "%s deg (node); heel crossed 90 deg %d times after it; %d dynamics_node /rosout lines since the start: "
              "%s; integration %s; last odometry at %.2f s" % (
                  GUST, t_gust, t_cap, max(heels), self.diag["largest heel [deg]"], crossings, len(dyn),
                  " | ".join("[%d] %s" % (m.level, m.msg) for m in dyn),
                  "stopped (non-finite state, kept the last finite one)" if stopped else "went on", self.now()))
        self.assertGreater(max(heels), 90.0)
        self.assertEqual(len(warns), 1, "one capsize, one line")
        self.assertEqual(self.diag["capsizes"], "1")
        self.assertEqual(self.rec.bad, {}, "non-finite numbers (topic: first one)")
        self.assertTrue(all(math.isfinite(h) for h in heels))
        # The state stays finite: the node went on integrating to the end of the watch.
        self.assertFalse(stopped, "the state became non-finite")
        self.assertEqual(errors, [])
        self.assertGreater(self.now(), t_cap + AFTER)
        # The capsize and the lines of an end or re-arming: no flood.
        self.assertLessEqual(len(dyn), 4)


if __name__ == "__main__":
    rospy.init_node("test_capsize")
    rostest.rosrun("catamaran_sim", "test_capsize", Capsize)
