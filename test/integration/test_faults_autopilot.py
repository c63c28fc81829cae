#!/usr/bin/env python3
"""rostest (faults_autopilot.test): the whole boat (dynamics, actuator, environment, sensor and
autopilot nodes) in lockstep at real-time factor 1, sailing the default course.
(1) A stalled clock: the dynamics node is paused for 4 s of wall time. No node crashes, none
logs more than a line or two, nothing non-finite is published; after un-pausing, sim time goes
on, every odometry stamp is answered by the actuator and environment nodes, every control tick
by the autopilot, with no lockstep timeout.
(2) A silent autopilot: autopilot_node is killed (SIGKILL). The actuator node stops waiting
for its commands once the odometry has run on past a control tick by more than
command_timeout, and its failsafe engages one odometry period after command_timeout of sim time
from the last command: rudders centred (joint_states too), wing feathered. The run goes on in
lockstep; nothing non-finite is published on any topic of the namespace."""
import os
import signal
import sys
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from rosgraph_msgs.msg import Clock, Log
from std_srvs.srv import SetBool

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

NS = "/catamaran"
DYN, ACT, AP = NS + "/dynamics_node", NS + "/actuator_node", NS + "/autopilot_node"
NODES = [DYN, ACT, NS + "/environment_node", NS + "/sensor_node", AP]
STEP = 0.01            # [s]
CONTROL_PERIOD = 0.1   # the autopilot's [s]
COMMAND_TIMEOUT = 0.5  # the actuator node's [s sim]
STALL = 4.0            # [s wall]
STORED = ["odom", "actuator_wrench", "disturbance_wrench", "current", "cmd", "actuator_state", "joint_states"]


def topic(name):
    return NS + "/" + name


class FaultsAutopilot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rosout = u.Rosout()
        cls.diag = {}
        cls.clock = None
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls._on_diag, queue_size=None)
        rospy.Subscriber("/clock", Clock, cls._on_clock, queue_size=None)
        # Every topic of the namespace (all advertised by now: the dynamics node is paused).
        u.wait_for(lambda: all(u.node_alive(n) for n in NODES), 60, "the five nodes")
        time.sleep(1.0)
        cls.rec = u.Recorder(all_of=NS, keep=[topic(n) for n in STORED])
        cls.pause = rospy.ServiceProxy(DYN + "/pause", SetBool)
        u.start_when_wired(NS)
        u.wait_for(lambda: cls.now() > 3.0, 60, "3 s of the course")

    @classmethod
    def _on_diag(cls, arr):
        for s in arr.status:
            cls.diag[s.name.split(":")[0]] = {kv.key: kv.value for kv in s.values}

    @classmethod
    def _on_clock(cls, m):
        cls.clock = m.clock

    @classmethod
    def now(cls):
        m = cls.rec.last(topic("odom"))
        return m.header.stamp.to_sec() if m else 0.0

    def lockstep(self, t0, t1):
        """Problems with lockstep in (t0, t1] of sim time, waiting until the run is past t1."""
        u.wait_for(lambda: self.now() > t1 + 0.2, 30, "the run to reach %.1f s" % t1)
        n, problems = u.lockstep_problems(self.rec, topic("odom"),
                                          [topic(k) for k in ("actuator_wrench", "disturbance_wrench", "current")],
                                          t0, t1, STEP)
        n_cmd, cmd_problems = u.lockstep_problems(self.rec, topic("odom"), [topic("cmd")], t0, t1, STEP,
                                                  period=CONTROL_PERIOD)
        return n, problems + cmd_problems

    def test_1_stalled_clock(self):
        self.assertTrue(self.pause(True).success)
        time.sleep(0.3)  # the step in progress ends and its answers arrive
        w0, c0, t0 = time.time(), self.clock, self.now()
        counts0 = dict(self.rec.counts)
        time.sleep(STALL)
        w1 = time.time()
        self.assertEqual(self.clock, c0, "sim time stands still while paused")
        lines = self.rosout.select(since=w0, until=w1, exclude=(rospy.get_name(),))
        published = {k: v - counts0.get(k, 0) for k, v in self.rec.counts.items() if v != counts0.get(k, 0)}
        alive = [n for n in NODES if u.node_alive(n)]
        print("[ measured ] stall of %.1f s wall at t = %.2f s: %d /rosout lines (%s); messages published in it: %s; "
              "nodes alive: %d of %d" % (w1 - w0, t0, len(lines), " | ".join(m.msg for m in lines), published,
                                         len(alive), len(NODES)))
        # Every node is driven by the odometry: in a stall none has anything to say. The bound, 2,
        # leaves room for one once-only lockstep warning (the autopilot's) and one more line.
        self.assertLessEqual(len(lines), 2)
        self.assertEqual(alive, NODES, "no node crashed")
        self.assertEqual(self.rec.bad, {}, "non-finite numbers (topic: first one)")
        # The run goes on after the stall, in lockstep, without a timeout.
        self.assertTrue(self.pause(False).success)
        w_run = time.time()
        n, problems = self.lockstep(t0, t0 + 2.0)
        self.assertEqual(problems, [])
        dyn = self.diag[DYN]
        outages = {k: dyn[k] for k in dyn if k.endswith(" outages") or k.endswith("lockstep timeouts")}
        print("[ measured ] after the stall: sim time %.2f -> %.2f s in %.1f s wall; %d odometry stamps in lockstep "
              "with actuator, environment and autopilot; dynamics node %s" % (t0, self.now(), time.time() - w_run, n,
                                                                              outages))
        self.assertTrue(all(v == "0" for v in outages.values()), outages)

    def test_2_silent_autopilot(self):
        pid = u.node_pid(AP)
        self.assertFalse(self.rec.last(topic("actuator_state")).failsafe, "the autopilot is sailing")
        w_kill = time.time()
        os.kill(pid, signal.SIGKILL)
        u.wait_for(lambda: any(m.failsafe for _, m in self.rec.since(topic("actuator_state"), w_kill)), 30,
                   "the failsafe")
        w_failsafe = time.time() - w_kill
        last_cmd = max(m.header.stamp for _, m in self.rec.since(topic("cmd"), 0.0))
        states = [m for _, m in self.rec.since(topic("actuator_state"), w_kill - 1.0)]
        first = next(s for s in states if s.failsafe)
        delay = (first.header.stamp - last_cmd).to_sec()
        self.assertTrue(all(not s.failsafe for s in states if s.header.stamp < first.header.stamp))
        # Safe: the rudders at 0 within their travel at the rate limit (0.6 rad at 2 rad/s and the lag).
        t_safe = first.header.stamp.to_sec()
        u.wait_for(lambda: self.now() > t_safe + 6.0, 60, "6 s of sim time in the failsafe")
        joints = [m for _, m in self.rec.since(topic("joint_states"), w_kill)]
        idx = {n: i for i, n in enumerate(joints[0].name)}
        centred = next(m for m in joints if m.header.stamp.to_sec() > t_safe and
                       all(abs(m.position[idx[j]]) < 1e-3 for j in ("rudder_port_joint", "rudder_starboard_joint")))
        after = [s for s in self.rec.since(topic("actuator_state"), w_kill) if s[1].header.stamp.to_sec() > t_safe]
        self.assertTrue(all(s.failsafe for _, s in after), "the failsafe holds: no command comes")
        feathered = next((s for _, s in after if abs(s.sail_angle_of_attack) < 0.01 and abs(s.sail_lift) < 0.5), None)
        self.assertIsNotNone(feathered, "the wing feathers")
        warns = {n: self.rosout.select(node=n, level=Log.WARN, since=w_kill) for n in (DYN, ACT)}
        n, problems = self.lockstep(t_safe + 6.0, t_safe + 7.0)
        print("[ measured ] autopilot killed: failsafe %.3f s of sim time after its last command (command_timeout "
              "%.1f s), seen %.1f s wall after the kill; rudders centred in joint_states %.2f s and wing feathered %.2f s "
              "after that (angle of attack %.1e rad); WARN lines: dynamics %d (%s), actuator %d (%s); then %d "
              "odometry stamps in lockstep" % (
                  delay, COMMAND_TIMEOUT, w_failsafe, centred.header.stamp.to_sec() - t_safe,
                  feathered.header.stamp.to_sec() - t_safe, feathered.sail_angle_of_attack, len(warns[DYN]),
                  " | ".join(m.msg for m in warns[DYN]), len(warns[ACT]), " | ".join(m.msg for m in warns[ACT]), n))
        # One odometry period after the timeout, as without an autopilot (actuator_failsafe.test).
        self.assertGreater(delay, COMMAND_TIMEOUT - STEP - 1e-6)
        self.assertLessEqual(delay, COMMAND_TIMEOUT + 2 * STEP + 1e-6)
        self.assertLess(centred.header.stamp.to_sec() - t_safe, 1.0)
        # The dynamics node waited once for the actuator node (which waited for the dead
        # autopilot): at most one outage, one line.
        self.assertLessEqual(len(warns[DYN]), 1)
        self.assertEqual(len([m for m in warns[ACT] if "silent" in m.msg]), 1)
        self.assertLessEqual(len(warns[ACT]), 3, "silent, failsafe, and at most one more")
        self.assertEqual([p for p in problems if "/cmd" not in p], [], "lockstep goes on without the autopilot")
        self.assertEqual(self.rec.bad, {}, "non-finite numbers (topic: first one)")


if __name__ == "__main__":
    rospy.init_node("test_faults_autopilot")
    rostest.rosrun("catamaran_sim", "test_faults_autopilot", FaultsAutopilot)
