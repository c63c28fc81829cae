#!/usr/bin/env python3
"""rostest (faults_fast.test): a lockstep run as fast as possible with the nodes as processes,
where the dynamics node steps on roscpp's poll thread as soon as the last input of an exchange
has arrived, and its own thread only supervises. From the node's diagnostics (once a wall
second) and /rosout:
(1) the poll thread takes nearly every exchange, and every exchange waits for every input; the
    node runs under SCHED_BATCH (the launch's batch_scheduling default as fast as possible);
(2) ~pause stops sim time (a service, on the node's own thread, under the node's lock) and
    un-pausing starts it again;
(3) actuator_node crashes (SIGKILL) and is started again 1 s later: the outage costs one
    ~lockstep_timeout, with one WARN; sim time runs on meanwhile; the new node is waited for
    again (one INFO), and from then on every exchange waits for it again, on the poll thread."""
import os
import signal
import sys
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Log
from std_srvs.srv import SetBool

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

NS = "/catamaran"
DYN = NS + "/dynamics_node"
TIMEOUT = 0.3     # ~lockstep_timeout of faults_fast.test [s wall]
STEP = 0.01       # [s]; one exchange per step
OUTAGE = 1.0      # [s wall] from the kill to the start of the new process
POLL = "exchanges stepped on the poll thread"
INPUTS = ["actuator_wrench", "disturbance_wrench", "current"]
LOG_DIR = os.environ.get("ROS_HOME", "/tmp")


class FastLockstepFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.procs = []
        cls.rosout = u.Rosout()
        cls.diag = u.NodeDiagnostics(DYN + ":")
        u.start_when_wired(NS)
        u.wait_for(lambda: cls.sim_time(cls.diag.latest()) > 1.0, 30, "1 s of the run")

    @classmethod
    def tearDownClass(cls):
        for p in cls.procs:
            u.stop_process(p)

    @staticmethod
    def sim_time(d):
        return float(d["sim_time [s]"]) if d else -1.0

    def counts(self, d):
        return {k: (int(d[k + " odometry not waited for"]), int(d[k + " lockstep timeouts"])) for k in INPUTS}

    def check_every_exchange_waited(self, what):
        """Between two diagnostics at least 1.5 s of wall time apart: each exchange waited for
        every input, and the poll thread stepped at least 95 % of them."""
        wa, a = self.diag.after(time.time())
        wb, b = self.diag.after(time.time() + 1.5)
        exchanges = (self.sim_time(b) - self.sim_time(a)) / STEP
        on_poll = int(b[POLL]) - int(a[POLL])
        print("[ measured ] %s: %.0f exchanges between two diagnostics %.1f s apart, %d of them stepped on the "
              "poll thread" % (what, exchanges, wb - wa, on_poll))
        self.assertGreater(exchanges, 500, "as fast as possible: hundreds of exchanges a second")
        self.assertGreaterEqual(on_poll, 0.95 * exchanges - 1)
        self.assertEqual(self.counts(a), self.counts(b), "an exchange not waited for, or a timeout")
        for k in INPUTS:
            self.assertEqual(b[k + " absent"], "false")

    def test_1_poll_thread_steps_and_waits_for_every_input(self):
        self.check_every_exchange_waited("running")
        d = self.diag.latest()
        self.assertEqual(d["stepping thread"], "SCHED_BATCH", "launched under SCHED_BATCH (batch_scheduling)")
        for k in INPUTS:
            self.assertEqual(self.counts(d)[k], (0, 0))

    def test_2_pause_and_resume(self):
        pause = rospy.ServiceProxy(DYN + "/pause", SetBool)
        self.assertTrue(pause(True).success)
        a = self.diag.after(time.time() + 0.2)[1]
        b = self.diag.after(time.time() + 1.0)[1]
        print("[ measured ] paused: sim time %.2f s then %.2f s" % (self.sim_time(a), self.sim_time(b)))
        self.assertEqual(a["paused"], "true")
        self.assertLessEqual(self.sim_time(b) - self.sim_time(a), STEP + 1e-9, "sim time stopped")
        self.assertTrue(pause(False).success)
        c = self.diag.after(time.time() + 1.0)[1]
        self.assertGreater(self.sim_time(c) - self.sim_time(b), 5.0, "running again")
        self.check_every_exchange_waited("after the pause")

    def test_3_actuator_node_crash_and_respawn(self):
        pid = u.node_pid(NS + "/actuator_node")
        w_kill = time.time()
        s_kill = self.sim_time(self.diag.latest())
        os.kill(pid, signal.SIGKILL)
        time.sleep(OUTAGE)
        s_restart = self.sim_time(self.diag.after(time.time())[1])
        self.procs.append(u.start_node("actuator_node", "actuator_node", NS,
                                       os.path.join(LOG_DIR, "faults_fast_actuator.log")))
        u.wait_for(lambda: self.diag.latest()["actuator_wrench absent"] == "false" and
                   int(self.diag.latest()["actuator_wrench returns"]) == 1, 30, "actuator_wrench back")
        d = self.diag.latest()
        warns = self.rosout.select(node=DYN, level=Log.WARN, contains="absent", since=w_kill)
        infos = self.rosout.select(node=DYN, level=Log.INFO, contains="answering again", since=w_kill)
        crawl = OUTAGE / TIMEOUT * STEP  # one step per timeout: what the outage must not become
        print("[ measured ] actuator_node killed: sim time %.2f s at the kill, %.2f s when the new node started "
              "(a crawl of one step per timeout: %.3f s); %d WARN, %d INFO: %s"
              % (s_kill, s_restart, crawl, len(warns), len(infos), " | ".join(m.msg for m in warns + infos)))
        self.assertEqual(len(warns), 1, "one warning per outage")
        self.assertIn("actuator_wrench", warns[0].msg)
        self.assertEqual(len(infos), 1, "the return is logged once")
        self.assertGreater(s_restart - s_kill, 100 * crawl, "the run went on without the actuator node")
        self.assertEqual((int(d["actuator_wrench outages"]), int(d["actuator_wrench returns"])), (1, 1))
        self.assertLessEqual(int(d["actuator_wrench lockstep timeouts"]), 1, "at most one timeout: the crash")
        self.check_every_exchange_waited("after the actuator node's return")


if __name__ == "__main__":
    rospy.init_node("test_faults_fast")
    rostest.rosrun("catamaran_sim", "test_faults_fast", FastLockstepFaults)
