#!/usr/bin/env python3
"""rostest (in topics.test, launched with realtime_priority:=20): the dynamics node runs its
stepping thread and roscpp's poll thread under SCHED_FIFO at priority 20, and no other of its
threads; its diagnostics say so and give how late the published steps came (a finite number of
milliseconds). Where the system refuses a real-time policy (no root, no rtprio limit), the node
must say so and run every thread at the normal policy; the kernel's view is checked either way."""
import math
import os
import sys
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

NODE = "/catamaran/dynamics_node"
PRIORITY = 20
SCHED_FIFO = 1


def thread_policies(pid):
    """[(thread id, policy, rt priority)] from /proc/PID/task/*/stat (fields 41 and 40)."""
    out = []
    for tid in sorted(os.listdir("/proc/%d/task" % pid)):
        with open("/proc/%d/task/%s/stat" % (pid, tid)) as f:
            fields = f.read().rsplit(")", 1)[1].split()  # after the command name
        out.append((int(tid), int(fields[38]), int(fields[37])))  # stat fields 41, 40
    return out


class RealtimePriority(unittest.TestCase):
    def test_stepping_and_poll_threads_only(self):
        diag = {}

        def on_diag(m):
            values, _, _ = u.diag_values(m, NODE + ": simulation")
            if values and values.get("poll thread", "not yet") != "not yet":
                diag.update(values)

        rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag, queue_size=100)
        u.wait_for(lambda: diag, 30, "the dynamics node's diagnostics with its poll thread's policy")
        threads = thread_policies(u.node_pid(NODE))
        fifo = [t for t in threads if t[1] == SCHED_FIFO]
        stepping = diag["stepping thread"]
        if stepping == "SCHED_OTHER":  # refused: the node runs on, at the normal policy
            self.assertEqual(fifo, [], "a thread at SCHED_FIFO though the node reports none")
            self.skipTest("no real-time policy here: %s" % diag["poll thread"])
        self.assertEqual(stepping, "SCHED_FIFO %d" % PRIORITY)
        self.assertEqual(diag["poll thread"], "SCHED_FIFO %d" % PRIORITY)
        self.assertEqual(len(fifo), 2, "exactly the stepping and poll threads, of %s" % threads)
        self.assertTrue(all(t[2] == PRIORITY for t in fifo), threads)
        for key in ("pacing lateness p99 [ms]", "pacing lateness max [ms]"):
            value = float(diag[key])
            self.assertTrue(math.isfinite(value) and value >= 0.0, "%s = %s" % (key, diag[key]))
        self.assertLessEqual(float(diag["pacing lateness p99 [ms]"]), float(diag["pacing lateness max [ms]"]))


if __name__ == "__main__":
    rospy.init_node("test_realtime_priority")
    rostest.rosrun("catamaran_sim", "realtime_priority", RealtimePriority)
