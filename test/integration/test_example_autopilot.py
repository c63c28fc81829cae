#!/usr/bin/env python3
"""rostest (example_autopilot.test): the example heading keeper turns the catamaran from east
to south-east (135 deg) within 30 s of sim time and then holds it within 15 deg, sailing at
more than 0.3 m/s, over the next 30 s. Checked against ground truth (odom)."""
import math
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry


def compass_deg(q):
    yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
    return math.degrees(math.pi / 2 - yaw) % 360.0


class ExampleAutopilot(unittest.TestCase):
    def test_bears_away_and_holds(self):
        samples = []
        rospy.Subscriber("/catamaran/odom", Odometry,
                         lambda m: samples.append((m.header.stamp.to_sec(), compass_deg(m.pose.pose.orientation),
                                                   math.hypot(m.twist.twist.linear.x, m.twist.twist.linear.y))))
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        while not rospy.is_shutdown() and (not samples or samples[-1][0] < 60.0):
            rospy.sleep(0.5)
            self.assertLess(rospy.Time.now(), deadline + rospy.Duration(30.0), "the simulation stalled")
        held = [(h, v) for t, h, v in samples if t >= 30.0]
        worst = max(abs(math.remainder(h - 135.0, 360.0)) for h, _ in held)
        speed = sum(v for _, v in held) / len(held)
        print("[ measured ] heading error after 30 s: at most %.1f deg; mean speed %.2f m/s" % (worst, speed))
        self.assertLess(worst, 15.0)
        self.assertGreater(speed, 0.3)


if __name__ == "__main__":
    rospy.init_node("test_example_autopilot")
    rostest.rosrun("catamaran_sim", "example_autopilot", ExampleAutopilot)
