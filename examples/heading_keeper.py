#!/usr/bin/env python3
"""The smallest autopilot: keeps the catamaran on a compass heading with the rudder, trims
the wing to the apparent wind, from the sensor topics only. A starting point for your own
(README, "Connecting your own autopilot").

Subscribes: imu (sensor_msgs/Imu: orientation in world ENU, yaw rate about base_link +z),
            wind_sensor (geometry_msgs/Vector3Stamped: apparent air velocity at the masthead,
            where the air moves TO, in the sensor's FLU frame)
Publishes:  cmd (catamaran_sim/ActuatorCommand) at 10 Hz of sim time
Parameters: ~heading_deg (compass, clockwise from north, default 90), ~kp [rad/rad] 1.0,
            ~kd [rad per rad/s] 1.5, ~angle_of_attack [rad] 0.15
"""
import math

import rospy
from catamaran_sim.msg import ActuatorCommand
from geometry_msgs.msg import Vector3Stamped
from sensor_msgs.msg import Imu


class HeadingKeeper:
    def __init__(self):
        self.setpoint = math.radians(rospy.get_param("~heading_deg", 90.0))
        self.kp = rospy.get_param("~kp", 1.0)
        self.kd = rospy.get_param("~kd", 1.5)
        self.aoa = rospy.get_param("~angle_of_attack", 0.15)
        self.heading = self.yaw_rate = self.awa = None
        self.pub = rospy.Publisher("cmd", ActuatorCommand, queue_size=10)
        rospy.Subscriber("imu", Imu, self.on_imu, queue_size=10)
        rospy.Subscriber("wind_sensor", Vector3Stamped, self.on_wind, queue_size=10)
        rospy.Timer(rospy.Duration(0.1), self.control)

    def on_imu(self, m):
        q = m.orientation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))  # ROS yaw, ENU
        self.heading = math.pi / 2 - yaw  # compass: clockwise from north
        self.yaw_rate = -m.angular_velocity.z  # compass turns clockwise when ROS yaw turns CCW
        # (both in rad and rad/s)

    def on_wind(self, m):
        self.awa = math.atan2(-m.vector.y, -m.vector.x)  # where the apparent wind comes FROM, + port

    def control(self, _):
        if self.heading is None or self.awa is None:
            return
        error = math.remainder(self.setpoint - self.heading, 2 * math.pi)
        # A positive rudder angle turns the boat clockwise (to starboard): rudder = k * error.
        rudder = max(-0.5, min(0.5, self.kp * error - self.kd * self.yaw_rate))
        # The wing's leading edge points at delta from the bow; angle of attack = AWA - delta.
        sail = self.awa - math.copysign(self.aoa, self.awa)
        cmd = ActuatorCommand()
        cmd.header.stamp = rospy.Time.now()
        cmd.rudder_angle = rudder
        cmd.sail_angle = sail
        self.pub.publish(cmd)


if __name__ == "__main__":
    rospy.init_node("heading_keeper")
    HeadingKeeper()
    rospy.spin()
