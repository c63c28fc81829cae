<?xml version="1.0"?>
<package format="2">
  <name>catamaran_sim</name>
  <version>0.1.0</version>
  <description>
    Six-degree-of-freedom simulation of a wing-sail catamaran for ROS 1: a ROS-free core that
    reproduces Fossen's Otter USV hull model, the `simulate` program, and (as they land) the
    dynamics, actuator, environment, sensor and example autopilot nodes.
  </description>
  <maintainer email="catamaran-sim@example.org">catamaran_sim developers</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>rosbag_storage</depend>
  <depend>topic_tools</depend>
  <depend>diagnostic_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>joint_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
