<!-- The catamaran_sim nodes as nodelets (src/nodelets/catamaran_nodelets.cpp). -->
<library path="lib/libcatamaran_nodelets">
  <class name="catamaran_sim/DynamicsNodelet" type="catamaran_sim::ros_glue::DynamicsNodelet" base_class_type="nodelet::Nodelet">
    <description>dynamics_node: the hull model, odometry, tf, /clock, lockstep</description>
  </class>
  <class name="catamaran_sim/ActuatorNodelet" type="catamaran_sim::ros_glue::ActuatorNodelet" base_class_type="nodelet::Nodelet">
    <description>actuator_node: rudders, wing sail, propellers, their servos and the actuator wrench</description>
  </class>
  <class name="catamaran_sim/EnvironmentNodelet" type="catamaran_sim::ros_glue::EnvironmentNodelet" base_class_type="nodelet::Nodelet">
    <description>environment_node: wind, current, waves and the disturbance wrench</description>
  </class>
  <class name="catamaran_sim/SensorNodelet" type="catamaran_sim::ros_glue::SensorNodelet" base_class_type="nodelet::Nodelet">
    <description>sensor_node: IMU, GNSS fix and velocity, masthead wind sensor</description>
  </class>
  <class name="catamaran_sim/AutopilotNodelet" type="catamaran_sim::ros_glue::AutopilotNodelet" base_class_type="nodelet::Nodelet">
    <description>autopilot_node: the example heading, sail-trim and waypoint autopilot</description>
  </class>
  <class name="catamaran_sim/BagRecorderNodelet" type="catamaran_sim::ros_glue::BagRecorderNodelet" base_class_type="nodelet::Nodelet">
    <description>bag_recorder: every message of ~topics into the bag ~bag, losing none</description>
  </class>
</library>
