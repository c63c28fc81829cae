#!/usr/bin/env python3
"""rostest node (environment_record.test): once every node is connected, un-pauses the dynamics
node, records wind, current, wave elevation and odometry by stamp until sim time reaches
~duration and writes them to ~out as JSON (floats as repr: lossless), with the environment
node's count of wind and current sent ahead from its first diagnostics after the end."""
import json
import os
import sys
import time
import unittest

import rosgraph
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import Vector3Stamped
from nav_msgs.msg import Odometry
from std_srvs.srv import SetBool

from catamaran_sim.msg import SeaState

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

NS = "/catamaran"


def odom_values(m):
    p, o, t = m.pose.pose.position, m.pose.pose.orientation, m.twist.twist
    return [p.x, p.y, p.z, o.x, o.y, o.z, o.w, t.linear.x, t.linear.y, t.linear.z,
            t.angular.x, t.angular.y, t.angular.z]


class RecordEnvironment(unittest.TestCase):
    def test_record(self):
        out = rospy.get_param("~out")
        duration = float(rospy.get_param("~duration", 5.0))
        data = {"wind": {}, "current": {}, "elevation": {}, "odom": {}}

        def keep(name, value):
            return lambda m: data[name].setdefault(str(m.header.stamp.to_nsec()), value(m))

        vec = lambda m: [m.vector.x, m.vector.y, m.vector.z]  # noqa: E731
        subs = [("wind", Vector3Stamped, vec), ("current", Vector3Stamped, vec),
                ("waves", SeaState, lambda m: m.elevation), ("odom", Odometry, odom_values)]
        for topic, typ, value in subs:
            name = "elevation" if topic == "waves" else topic
            rospy.Subscriber(NS + "/" + topic, typ, keep(name, value), queue_size=None, tcp_nodelay=True)
        sent_ahead = []  # the environment node's "wind and current sent ahead", newest last

        def on_diagnostics(m):
            for st in m.status:
                if st.name.startswith(NS + "/environment_node"):
                    sent_ahead.extend(int(v.value) for v in st.values if v.key == "wind and current sent ahead")

        rospy.Subscriber("/diagnostics", DiagnosticArray, on_diagnostics, queue_size=10)
        master = rosgraph.Master("/record_environment")

        def connected():
            _, subs_, _ = master.getSystemState()
            s = dict(subs_)
            return (len(s.get(NS + "/odom", [])) >= 3 and len(s.get(NS + "/wind", [])) >= 2 and
                    len(s.get(NS + "/actuator_wrench", [])) >= 1 and len(s.get(NS + "/current", [])) >= 3)

        u.wait_for(connected, 30, "the nodes to connect")
        time.sleep(1.0)  # let the TCP connections settle before the first step
        rospy.wait_for_service(NS + "/dynamics_node/pause", 30)
        rospy.ServiceProxy(NS + "/dynamics_node/pause", SetBool)(False)
        end = str(int(round(duration * 1e9)))
        u.wait_for(lambda: all(end in d for d in data.values()), 10 * duration + 60,
                   "every topic at t = %g s" % duration)
        snapshot = {k: dict(v) for k, v in data.items()}
        for k, v in snapshot.items():
            self.assertGreater(len(v), 0.9 * duration / 0.01, "%s: too few messages" % k)
        # The environment node's diagnostics come once a wall second: one after the end.
        seen = len(sent_ahead)
        u.wait_for(lambda: len(sent_ahead) > seen, 10, "the environment node's diagnostics")
        snapshot["sent_ahead"] = sent_ahead[-1]
        with open(out, "w") as f:
            json.dump(snapshot, f)


if __name__ == "__main__":
    rospy.init_node("record_environment")
    rostest.rosrun("catamaran_sim", "record_environment", RecordEnvironment)
