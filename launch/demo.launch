<?xml version="1.0"?>
<!-- The default demo (README): the catamaran sails the triangle of config/courses/triangle.yaml
     under the example autopilot in a steady 5 m/s breeze from the north
     (config/environment/steady_breeze.yaml), headless, in lockstep, as fast as possible, and
     records a bag; the launch ends when the autopilot has rounded the last mark.
     roslaunch catamaran_sim demo.launch [bag:=FILE] [rviz:=true real_time_factor:=1] -->
<launch>
  <arg name="real_time_factor" default="0" doc="sim seconds per wall second; 0 = as fast as possible (1 with rviz)"/>
  <arg name="rviz" default="false" doc="watch it live (then real_time_factor:=1 is sensible)"/>
  <arg name="record" default="true" doc="record the run to `bag`"/>
  <arg name="bag" default="$(optenv HOME /tmp)/catamaran_demo.bag" doc="bag file written when record:=true"/>
  <arg name="course" default="$(find catamaran_sim)/config/courses/triangle.yaml"/>
  <arg name="environment_file" default="$(find catamaran_sim)/config/environment/steady_breeze.yaml"/>
  <arg name="lockstep" default="true"/>
  <arg name="yaw" default="1.5707963267948966" doc="initial ROS yaw [rad]; pi/2 = heading north"/>
  <arg name="duration" default="0.0" doc="stop after this much sim time [s]; 0 = at the finish"/>
  <include file="$(find catamaran_sim)/launch/simulation.launch">
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="environment_file" value="$(arg environment_file)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="autopilot" value="true"/>
    <arg name="course" value="$(arg course)"/>
    <arg name="autopilot_exit_when_done" value="true"/>
  </include>
</launch>
