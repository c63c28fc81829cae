#!/usr/bin/env python3
"""rostest (faults_respawn.test): peers of the dynamics node die and come back in the middle of
a lockstep run at real-time factor 1 with ~lockstep_timeout 0.3 s.
(1) actuator_node is killed (SIGKILL: a crash, it stays registered) and started again 1 s
later; (2) environment_node is shut down (rosnode kill: its publishers go) and started again (the
actuator node, which waits for its wind, falls silent one exchange later: a second WARN).
In each outage the dynamics node waits for the missing inputs once, warns once and steps on at
its real-time factor, holding their last values (not one step per timeout); when the peer
answers again lockstep resumes: every odometry stamp is answered by it again. The restarted
actuator node starts in its failsafe and stays there until it hears a command. Odometry,
wrenches, current and actuator states stay finite throughout."""
import os
import signal
import sys
import threading
import time
import unittest

import rosnode
import rospy
import rostest
from geometry_msgs.msg import Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log

from catamaran_sim.msg import ActuatorCommand, ActuatorState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

NS = "/catamaran"
DYN = NS + "/dynamics_node"
TIMEOUT = 0.3     # ~lockstep_timeout of faults_respawn.test [s wall]
STEP = 0.01       # [s]; odometry every step
OUTAGE = 1.0      # [s wall] from the kill to the start of the new process (which takes ~1.5 s more)
LOG_DIR = os.environ.get("ROS_HOME", "/tmp")


class Faults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.procs = []
        cls.rosout = u.Rosout()
        cls.diags = u.NodeDiagnostics(DYN + ":")
        cls.rec = u.Recorder([(NS + "/odom", Odometry), (NS + "/actuator_wrench", WrenchStamped),
                              (NS + "/disturbance_wrench", WrenchStamped), (NS + "/current", Vector3Stamped),
                              (NS + "/actuator_state", ActuatorState)])
        cls.cmd_pub = rospy.Publisher(NS + "/cmd", ActuatorCommand, queue_size=10)
        cls.commanding = threading.Event()
        cls.commanding.set()
        u.start_when_wired(NS)
        threading.Thread(target=cls._command_stream, daemon=True).start()
        u.wait_for(lambda: cls.last("odom") and cls.last("odom").header.stamp.to_sec() > 1.0, 30,
                   "1 s of the run")

    @classmethod
    def tearDownClass(cls):
        for p in cls.procs:
            u.stop_process(p)

    @property
    def diag(self):
        """The dynamics node's latest diagnostics {key: value}."""
        return self.diags.latest()

    @classmethod
    def last(cls, name):
        return cls.rec.last(NS + "/" + name)

    @classmethod
    def since(cls, name, wall):
        return cls.rec.since(NS + "/" + name, wall)

    @classmethod
    def _command_stream(cls):
        c = ActuatorCommand()
        c.header.frame_id = "catamaran/base_link"
        c.rudder_angle, c.sail_angle = 0.1, 0.6
        while not rospy.is_shutdown():
            if cls.commanding.is_set():
                c.header.stamp = rospy.Time.now()
                cls.cmd_pub.publish(c)
            try:
                rospy.sleep(0.05)
            except rospy.ROSInterruptException:
                return

    def assert_finite(self):
        self.assertEqual(self.rec.bad, {}, "non-finite numbers (topic: first one)")

    def outage(self, kill, node_type, inputs):
        """Kills a node with `kill`, starts it again after OUTAGE s, waits until every input in
        `inputs` is back; returns the wall and sim times of kill and return."""
        before = {k: (int(self.diag[k + " outages"]), int(self.diag[k + " returns"])) for k in inputs}
        w_kill = time.time()
        s_kill = self.last("odom").header.stamp.to_sec()
        kill()
        time.sleep(OUTAGE)
        self.procs.append(u.start_node(node_type, node_type, NS,
                                       os.path.join(LOG_DIR, "faults_%s_%d.log" % (node_type, len(self.procs)))))

        def back():
            d = self.diag
            return all(d[k + " absent"] == "false" and int(d[k + " outages"]) == before[k][0] + 1 and
                       int(d[k + " returns"]) == before[k][1] + 1 for k in inputs)
        # The first answer of the new process marks the return; the diagnostics confirm it.
        u.wait_for(lambda: all(self.since(k, w_kill + OUTAGE) for k in inputs), 30, "the answers of the new " + node_type)
        w_back = min(self.since(k, w_kill + OUTAGE)[0][0] for k in inputs)
        s_back = min(self.since(k, w_kill + OUTAGE)[0][1].header.stamp.to_sec() for k in inputs)
        u.wait_for(back, 10, "the diagnostics to show %s back" % ", ".join(inputs))
        return w_kill, s_kill, w_back, s_back

    def check_outage(self, what, w_kill, s_kill, w_back, s_back, inputs, later=()):
        """`inputs` go absent together, in one WARN; `later` ones (silent because of them) in one more."""
        wall = w_back - w_kill
        # Sim time during the outage, from the odometry that arrived in it.
        during = [m.header.stamp.to_sec() for w, m in self.since("odom", w_kill) if w <= w_back]
        advanced = max(during) - s_kill
        crawl = wall / TIMEOUT * STEP  # one step per timeout: the behaviour this replaces
        warns = self.rosout.select(node=DYN, level=Log.WARN, contains="absent", since=w_kill)
        infos = self.rosout.select(node=DYN, level=Log.INFO, contains="answering again", since=w_kill)
        print("[ measured ] %s: outage %.2f s wall, sim time advanced %.2f s in it (real-time factor 1: %.2f "
              "expected; a crawl of one step per %.1f s timeout: %.3f s); %d WARN and %d INFO lines from the "
              "dynamics node: %s" % (what, wall, advanced, wall, TIMEOUT, crawl, len(warns), len(infos),
                                     " | ".join(m.msg for m in warns + infos)))
        self.assertEqual(len(warns), 1 + (1 if later else 0), "one warning per outage")
        for k in inputs:
            self.assertIn(k, warns[0].msg)
        for k in later:
            self.assertIn(k, warns[1].msg)
            self.assertNotIn(k, warns[0].msg)
        self.assertGreaterEqual(len(infos), 1, "the return is logged")
        self.assertLessEqual(len(infos), len(inputs) + len(later))
        # At real-time factor 1 sim time keeps pace with the wall clock, but for the one timeout.
        self.assertGreater(advanced, 0.8 * (wall - TIMEOUT) - 0.1)
        self.assertGreater(advanced, 20 * crawl)
        self.assertLess(s_back - s_kill, wall + 0.5, "no faster than real time either")

    def check_lockstep(self, inputs, seconds=1.0):
        """Over the next `seconds` of sim time every odometry stamp is answered by each input."""
        t0 = self.last("odom").header.stamp.to_sec()
        u.wait_for(lambda: self.last("odom").header.stamp.to_sec() > t0 + seconds + 0.2, 30, "the run to go on")
        n, problems = u.lockstep_problems(self.rec, NS + "/odom", [NS + "/" + k for k in inputs], t0, t0 + seconds,
                                          STEP)
        self.assertEqual(problems, [])
        return n

    def test_1_actuator_node_crash_and_respawn(self):
        self.commanding.clear()  # no command from here: the new node must start in its failsafe
        pid = u.node_pid(NS + "/actuator_node")
        self.assertFalse(self.last("actuator_state").failsafe, "commanded before the crash")
        w_kill, s_kill, w_back, s_back = self.outage(lambda: os.kill(pid, signal.SIGKILL), "actuator_node",
                                                     ["actuator_wrench"])
        self.check_outage("actuator_node killed", w_kill, s_kill, w_back, s_back, ["actuator_wrench"])
        # The new node: failsafe from its first message, rudders centred, until a command.
        u.wait_for(lambda: self.last("odom").header.stamp.to_sec() > s_back + 0.5, 30, "0.5 s after the return")
        fresh = [m for _, m in self.since("actuator_state", w_kill + OUTAGE)]
        self.assertGreater(len(fresh), 25)
        self.assertTrue(all(s.failsafe and s.rudder_angle == 0.0 for s in fresh),
                        "the new actuator node is in its failsafe until it hears a command")
        w_cmd = time.time()
        self.commanding.set()
        u.wait_for(lambda: any(not m.failsafe for _, m in self.since("actuator_state", w_cmd)), 20,
                   "the failsafe to clear on a command")
        u.wait_for(lambda: abs(self.last("actuator_state").rudder_angle - 0.1) < 1e-3, 20, "the rudder at 0.1 rad")
        n = self.check_lockstep(["actuator_wrench", "disturbance_wrench", "current"])
        print("[ measured ] new actuator_node: %d states in failsafe before the first command; then %d odometry "
              "stamps in a row each answered by actuator_wrench, disturbance_wrench and current"
              % (len(fresh), n))
        self.assertEqual((int(self.diag["actuator_wrench outages"]), int(self.diag["actuator_wrench returns"])),
                         (1, 1))
        self.assert_finite()

    def test_2_environment_node_shutdown_and_respawn(self):
        inputs = ["disturbance_wrench", "current"]
        # The actuator node waits for the wind of each stamp (lockstep_environment): it falls
        # silent with the environment and comes back after it. It has the wind of the next
        # exchange already (sent ahead), so it falls silent one exchange after the environment:
        # a second outage, in a second WARN.
        w_kill, s_kill, w_back, s_back = self.outage(lambda: rosnode.kill_nodes([NS + "/environment_node"]),
                                                     "environment_node", inputs)
        u.wait_for(lambda: self.diag["actuator_wrench absent"] == "false", 20, "actuator_wrench back")
        self.check_outage("environment_node shut down", w_kill, s_kill, w_back, s_back, inputs,
                          later=["actuator_wrench"])
        n = self.check_lockstep(inputs + ["actuator_wrench"])
        print("[ measured ] after the environment's return: %d odometry stamps in a row answered by every input; "
              "outages %s" % (n, {k: self.diag[k + " outages"] for k in inputs + ["actuator_wrench"]}))
        for k in inputs:
            self.assertEqual((int(self.diag[k + " outages"]), int(self.diag[k + " returns"])), (1, 1))
        self.assertEqual(int(self.diag["actuator_wrench outages"]), 2)
        self.assert_finite()


if __name__ == "__main__":
    rospy.init_node("test_faults_respawn")
    rostest.rosrun("catamaran_sim", "test_faults_respawn", Faults)
