#!/usr/bin/env python3
"""rostest: NaN, +-Inf and out-of-range values in every float field a node uses, and wrong
frame_ids, on every topic each node subscribes to (dynamics, actuator, environment, sensor and
autopilot nodes of the whole boat `catamaran`, in lockstep; and a lone dynamics node `lone`
that follows its clock) are refused: counted in the node's diagnostics, with the field, the
value and the allowed range in its last problem and a warning; every node keeps running; and
no NaN or Inf appears in any float of any message on any topic, the whole time. Then a wrench
within the limits that still overwhelms the lone hull stops its integration with an ERROR and
no non-finite state is published."""
import os
import re
import sys
import time
import unittest

import rosnode
import rospy
import rostest
from catamaran_sim.msg import ActuatorCommand
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import AccelStamped, PointStamped, TwistStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import Imu, NavSatFix
from std_msgs.msg import Float64

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bad_input_utils as b  # noqa: E402
import sim_test_utils as u  # noqa: E402

NS, LONE = "/catamaran", "/lone"
# The limits of model/input_limits.h.
POSITION, SPEED, RATE, ACCEL, ANG_ACCEL = 1e7, 1e3, 1e3, 1e4, 1e5
WIND, CURRENT, FORCE, TORQUE, TWO_PI = 200.0, 50.0, 1e7, 1e7, 6.283185307179586


def xyz(path, limit, unit):
    return [(path + "." + a, -limit, limit, unit) for a in "xyz"]


class Topic:
    """A subscribed topic: its message, the float fields the nodes check (path, lo, hi, unit),
    unit quaternions, frame fields and the nodes that receive it with their diagnostics key."""

    def __init__(self, name, cls, receivers, fields=(), quaternions=(), frames=(), queue=100, make=None):
        self.name, self.cls, self.receivers = name, cls, receivers
        self.fields, self.quaternions, self.frames = list(fields), list(quaternions), list(frames)
        self.queue, self.make = queue, make or cls

    def good(self):
        m = self.make()
        for q in self.quaternions:
            b.set_field(m, q + ".w", 1.0)
        return m

    def cases(self):
        """(message, the problem text the receivers must report) for every bad value."""
        out = []
        for path, lo, hi, unit in self.fields:
            for v in [b.NAN, b.INF, -b.INF, 1.5 * hi, 1.5 * lo, 1e300]:
                m = self.good()
                b.set_field(m, path, v)
                out.append((m, b.range_text(path, v, lo, hi, unit)))
        for q in self.quaternions:
            for part in "wxyz":
                for v in (b.NAN, b.INF, -b.INF):
                    m = self.good()
                    b.set_field(m, q + "." + part, v)
                    out.append((m, "%s.%s = %s: must be finite [-]" % (q, part, b.fmt(v))))
            for w, norm in ((2.0, "2"), (0.0, "0")):
                m = self.good()
                b.set_field(m, q + ".w", w)
                out.append((m, "%s = (norm %s): must be a unit quaternion" % (q, norm)))
        for path, expected in self.frames:
            for bad in ("wrong_frame", expected + " ", "/" + expected):
                m = self.good()
                b.set_field(m, path, bad)
                out.append((m, "%s = '%s': must be '%s' (or empty)" % (path, bad, expected)))
        return out


def command():
    c = ActuatorCommand()
    c.propeller_speed = [0.0, 0.0]
    return c


def dynamics_topics(ns):
    dyn = ns + "/dynamics_node"
    base = ns[1:] + "/base_link"
    wrench = xyz("wrench.force", FORCE, "N") + xyz("wrench.torque", TORQUE, "N m")
    return [Topic(ns + "/actuator_wrench", WrenchStamped, [(dyn, "actuator_wrench rejected")], wrench,
                  frames=[("header.frame_id", base)]),
            Topic(ns + "/disturbance_wrench", WrenchStamped, [(dyn, "disturbance_wrench rejected")], wrench,
                  frames=[("header.frame_id", base)]),
            Topic(ns + "/current", Vector3Stamped, [(dyn, "current rejected")] +
                  ([(ns + "/actuator_node", "current rejected")] if ns == NS else []),
                  xyz("vector", CURRENT, "m/s"), frames=[("header.frame_id", "world")])]


def boat_topics():
    act, env, sen, ap = (NS + "/" + n for n in ("actuator_node", "environment_node", "sensor_node", "autopilot_node"))
    base = "catamaran/base_link"
    odom = xyz("pose.pose.position", POSITION, "m") + xyz("twist.twist.linear", SPEED, "m/s") + \
        xyz("twist.twist.angular", RATE, "rad/s")
    return [
        Topic(NS + "/cmd", ActuatorCommand, [(act, "rejected commands")], frames=[("header.frame_id", base)],
              make=command),
        Topic(NS + "/odom", Odometry, [(act, "odom rejected"), (env, "odom rejected"), (sen, "odom rejected")], odom,
              ["pose.pose.orientation"], [("header.frame_id", "world"), ("child_frame_id", base)]),
        Topic(NS + "/wind", Vector3Stamped, [(act, "wind rejected"), (sen, "wind rejected")], xyz("vector", WIND, "m/s"),
              frames=[("header.frame_id", "world")]),
        Topic(NS + "/accel", AccelStamped, [(sen, "accel rejected")],
              xyz("accel.linear", ACCEL, "m/s^2") + xyz("accel.angular", ANG_ACCEL, "rad/s^2"),
              frames=[("header.frame_id", base)]),
        Topic(NS + "/imu", Imu, [(ap, "imu rejected")],
              xyz("angular_velocity", RATE, "rad/s") + xyz("linear_acceleration", ACCEL, "m/s^2"), ["orientation"],
              [("header.frame_id", "catamaran/imu_link")]),
        Topic(NS + "/gps/fix", NavSatFix, [(ap, "gps/fix rejected")],
              [("latitude", -90, 90, "deg"), ("longitude", -180, 180, "deg"), ("altitude", -1e4, 1e5, "m")],
              frames=[("header.frame_id", "catamaran/gps_link")]),
        Topic(NS + "/gps/vel", TwistStamped, [(ap, "gps/vel rejected")],
              xyz("twist.linear", SPEED, "m/s") + xyz("twist.angular", RATE, "rad/s"),
              frames=[("header.frame_id", "world")]),
        Topic(NS + "/wind_sensor", Vector3Stamped, [(ap, "wind_sensor rejected")], xyz("vector", WIND, "m/s"),
              frames=[("header.frame_id", "catamaran/wind_sensor_link")]),
        Topic(NS + "/goal", PointStamped, [(ap, "goal rejected")], xyz("point", POSITION, "m, world ENU"),
              frames=[("header.frame_id", "world")], queue=10),
        Topic(NS + "/autopilot_node/heading_setpoint", Float64, [(ap, "heading_setpoint rejected")],
              [("data", -TWO_PI, TWO_PI, "rad, ROS yaw")], queue=10),
    ]


def command_cases():
    """NaN and Inf in each field of a command are refused; beyond the limits it is saturated."""
    fields = [("rudder_angle", "rad"), ("sail_angle", "rad"), ("propeller_speed[0]", "rad/s"),
              ("propeller_speed[1]", "rad/s")]
    refused, saturated = [], []
    for path, unit in fields:
        for v in (b.NAN, b.INF, -b.INF):
            m = command()
            b.set_field(m, path, v)
            refused.append((m, "%s = %s: must be finite [%s]" % (path, b.fmt(v), unit)))
        for v in (1e300, -1e300):
            m = command()
            b.set_field(m, path, v)
            saturated.append((m, path.split("[")[0] + " "))
    return refused, saturated


class BadInput(unittest.TestCase):
    def setUp(self):
        self.diag = {}  # node name -> (values, level)
        self.warnings = {}  # node name -> its WARN lines
        self.odom = {NS: [], LONE: []}
        rospy.Subscriber("/diagnostics", DiagnosticArray, self._on_diag, queue_size=100)
        rospy.Subscriber("/rosout", Log, self._on_log, queue_size=1000)
        for ns in self.odom:
            rospy.Subscriber(ns + "/odom", Odometry, lambda m, ns=ns: self.odom[ns].append(m), queue_size=None)

    def _on_diag(self, m):
        for s in m.status:
            self.diag[s.name.split(":")[0]] = ({kv.key: kv.value for kv in s.values}, s.level)

    def _on_log(self, m):
        if m.level == Log.WARN:
            self.warnings.setdefault(m.name, []).append(m.msg)

    def count(self, node, key):
        values = self.diag.get(node, ({}, 0))[0]
        return int(values[key]) if key in values else -1

    def last_problem(self, node):
        return self.diag.get(node, ({}, 0))[0].get("last problem", "")

    def send_rounds(self, jobs):
        """Sends each job's messages (topic, [(msg, text)], receivers with their diagnostics key);
        jobs whose receivers differ go in one round. After each round every receiver must have
        counted them all and name the last one's problem."""
        rounds = []
        for job in jobs:
            nodes = {r[0] for r in job[2]}
            for rnd in rounds:
                if not nodes & rnd[0]:
                    rnd[0].update(nodes)
                    rnd[1].append(job)
                    break
            else:
                rounds.append([set(nodes), [job]])
        for _, round_jobs in rounds:
            pending = [(topic, list(cases), receivers) for topic, cases, receivers in round_jobs]
            while any(cases for _, cases, _ in pending):
                targets = []
                for topic, cases, receivers in pending:
                    chunk = cases[:topic.queue - 2]
                    del cases[:len(chunk)]
                    base = [(node, key, self.count(node, key)) for node, key in receivers]
                    for m, _ in chunk:
                        if hasattr(m, "header"):
                            m.header.stamp = rospy.Time(0)
                        topic.pub.publish(m)
                    targets += [(node, key, n + len(chunk)) for node, key, n in base]
                try:
                    u.wait_for(lambda: all(self.count(n, k) == want for n, k, want in targets), 30, "counts")
                except AssertionError:
                    raise AssertionError("rejections not counted (node, key, wanted, counted): %s" %
                                         [(n, k, want, self.count(n, k)) for n, k, want in targets])
            for topic, cases, receivers in round_jobs:
                for node, _ in receivers:
                    self.assertIn(cases[-1][1], self.last_problem(node), "%s on %s" % (node, topic.name))

    def test_bad_messages_are_refused_and_nothing_non_finite_is_published(self):
        nodes = [NS + "/" + n for n in ("dynamics_node", "actuator_node", "environment_node", "sensor_node",
                                        "autopilot_node")] + [LONE + "/dynamics_node"]
        u.wait_for(lambda: all(n in self.diag for n in nodes), 60, "diagnostics of %s" % nodes)
        u.wait_for(lambda: len(self.odom[NS]) > 10 and len(self.odom[LONE]) > 10, 60, "odometry of both boats")
        monitor = b.FiniteMonitor()
        topics = dynamics_topics(NS) + dynamics_topics(LONE) + boat_topics()
        for t in topics:
            t.pub = rospy.Publisher(t.name, t.cls, queue_size=1000)
        # Every receiver connected to this test's publisher, by name (a count of connections would
        # count this test's own subscribers and the recorder's too, and pass before the receivers).
        connected = lambda t: {c.endpoint_id for c in t.pub.impl.connections}  # noqa: E731
        for t in topics:
            u.wait_for(lambda: {n for n, _ in t.receivers} <= connected(t), 30, "subscribers of " + t.name)
        time.sleep(0.5)  # rospy: a publisher connected to a subscriber may not deliver at once

        jobs = [(t, t.cases(), t.receivers) for t in topics if t.cls is not ActuatorCommand]
        cmd = next(t for t in topics if t.cls is ActuatorCommand)
        refused, saturated = command_cases()
        jobs.append((cmd, refused + cmd.cases(), cmd.receivers))
        jobs.append((cmd, saturated, [(NS + "/actuator_node", "saturated commands")]))
        t0 = time.time()
        self.send_rounds(jobs)
        messages = sum(len(cases) for _, cases, _ in jobs)
        checks = sum(len(cases) * len(receivers) for _, cases, receivers in jobs)
        print("[ measured ] %d bad messages on %d topics in %.1f s, each refused by every node subscribed: "
              "%d node-message cases" % (messages, len(topics), time.time() - t0, checks))
        print("bad-input cases tried: %d" % checks)

        # Each node warned, naming a field, a value and its range; all are still running.
        for n in nodes:
            self.assertTrue(any(" = " in w and "must be" in w for w in self.warnings.get(n, [])),
                            "%s: no warning naming a field: %s" % (n, self.warnings.get(n)))
            self.assertEqual(self.diag[n][1], DiagnosticStatus.WARN, n)
            self.assertTrue(rosnode.rosnode_ping(n, max_count=1), n + " is not running")
        # The lone boat integrated nothing; the whole boat goes on.
        self.assertLess(abs(self.odom[LONE][-1].twist.twist.linear.x), 0.2)
        stamp = self.odom[NS][-1].header.stamp
        u.wait_for(lambda: self.odom[NS][-1].header.stamp > stamp + rospy.Duration(0.5), 20, "the boat going on")

        # A wrench within the limits that the hull cannot take: the lone state becomes
        # non-finite within a step; integration stops with an ERROR, nothing non-finite is sent.
        huge = WrenchStamped()
        huge.header.stamp = self.odom[LONE][-1].header.stamp
        huge.wrench.torque.x = TORQUE
        next(t for t in topics if t.name == LONE + "/actuator_wrench").pub.publish(huge)
        u.wait_for(lambda: self.diag[LONE + "/dynamics_node"][1] == DiagnosticStatus.ERROR, 20, "an ERROR (lone)")
        problem = self.last_problem(LONE + "/dynamics_node")
        m = re.search(r"non-finite in the step from t = ([0-9.]+) s", problem)
        self.assertTrue(m, problem)
        # Sim time goes on (the whole boat's clock) one more second; the lone state stays at the
        # last finite one: no odometry stamped after the step that failed.
        failed = rospy.Time(0, int(round(float(m.group(1)) * 1e9)))
        u.wait_for(lambda: self.odom[NS][-1].header.stamp > failed + rospy.Duration(1.0), 20, "sim time going on")
        self.assertLessEqual(max(o.header.stamp for o in self.odom[LONE]), failed,
                             "integration must stop after the blow-up")
        monitor.close()
        print("[ measured ] %d messages on %d topics checked: every float finite" % (monitor.checked,
                                                                                   len(monitor.topics)))
        self.assertGreater(monitor.checked, 1000)
        self.assertEqual(monitor.bad[:10], [], "non-finite values were published")


if __name__ == "__main__":
    rospy.init_node("test_bad_input")
    rostest.rosrun("catamaran_sim", "test_bad_input", BadInput)
