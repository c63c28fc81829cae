<?xml version="1.0"?>
<!-- Two boats side by side under one shared world: boat1 owns /clock, boat2 follows it.
     Each has its own frames (boat1/base_link, boat2/base_link, ...). -->
<launch>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="rviz" default="false"/>
  <arg name="duration" default="0.0"/>
  <arg name="environment_file" default="$(find catamaran_sim)/config/environment/calm.yaml"
       doc="wind, current and waves around both boats (config/environment/*.yaml)"/>
  <param name="/use_sim_time" value="true"/>
  <include file="$(find catamaran_sim)/launch/boat.launch">
    <arg name="ns" value="boat1"/>
    <arg name="owns_clock" value="true"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="environment_file" value="$(arg environment_file)"/>
  </include>
  <include file="$(find catamaran_sim)/launch/boat.launch">
    <arg name="ns" value="boat2"/>
    <arg name="owns_clock" value="false"/>
    <arg name="x" value="5.0"/>
    <arg name="environment_file" value="$(arg environment_file)"/>
  </include>
  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz"
        args="-d $(find catamaran_sim)/config/rviz/catamaran.rviz -f world"/>
</launch>
