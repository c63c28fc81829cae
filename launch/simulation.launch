<?xml version="1.0"?>
<!-- The catamaran simulation: one boat in namespace `ns`, owning sim time (/clock).
     roslaunch catamaran_sim simulation.launch [rviz:=true] [real_time_factor:=0] [lockstep:=true]
     Frames (REP 103/105): world (ENU, shared), NS/base_link (FLU at the CO), helpers world_ned
     and NS/base_link_frd (Fossen's frames). -->
<launch>
  <arg name="ns" default="catamaran" doc="namespace of the boat; its frames are NS/base_link, ..."/>
  <arg name="vessel" default="catamaran.yaml" doc="vessel file in config/ (or an absolute path)"/>
  <arg name="real_time_factor" default="1.0" doc="sim seconds per wall second; 0 = as fast as possible"/>
  <arg name="lockstep" default="false" doc="step only when every lockstep input stamped t_k has arrived"/>
  <arg name="lockstep_inputs" default="" doc="YAML list among actuator_wrench, disturbance_wrench, current; '' = those of the running nodes"/>
  <arg name="actuators" default="true" doc="false: no actuator_node (another node publishes actuator_wrench)"/>
  <arg name="environment" default="true" doc="false: no environment_node"/>
  <arg name="sensors" default="true" doc="false: no sensor_node (imu, gps/fix, gps/vel, wind_sensor)"/>
  <arg name="environment_file" default="$(find catamaran_sim)/config/environment/calm.yaml"
       doc="wind, current and waves (config/environment/*.yaml), as a scenario's environment: block"/>
  <arg name="wind_speed" default="" doc="[m/s]; '' = the environment file's"/>
  <arg name="wind_direction_from_deg" default="" doc="where the wind blows from, clockwise from north [deg]; '' = the file's"/>
  <arg name="current_speed" default="" doc="[m/s]; '' = the file's"/>
  <arg name="current_direction_to_deg" default="" doc="where the current sets to, clockwise from north [deg]; '' = the file's"/>
  <arg name="wave_height" default="" doc="significant wave height [m]; '' = the file's"/>
  <arg name="seed" default="" doc="one seed for gusts, current and waves; '' = the file's"/>
  <arg name="rviz" default="false" doc="start rviz with config/rviz/catamaran.rviz"/>
  <arg name="record" default="false" doc="record the namespace's topics, tf and /clock to `bag`"/>
  <arg name="bag" default="$(optenv HOME /tmp)/catamaran_sim.bag" doc="bag file written when record:=true"/>
  <arg name="record_chunk_kb" default="768" doc="bag chunk size [kB], [1, 1048576]: the recorder holds one chunk in memory, and keeps about 2 kB of index per chunk written until the file closes (the 24-hour soak uses 4096, split at 512 MB)"/>
  <arg name="record_split_mb" default="0" doc="with record:=true, a new bag file once the last holds this many MB, [0, 1048576]; 0: one file. As rosbag record --split: bag run.bag is written as run_0.bag, run_1.bag, ...; closing a file frees its chunk index, so the recorder's memory stays flat however long the run"/>
  <arg name="step" default="0.01" doc="integration step [s]"/>
  <arg name="autopilot_prefix" default=""
       doc="launch-prefix of autopilot_node as a process (not with nodelets): a debugger, or bash -c 'sleep 3; exec &quot;$0&quot; &quot;$@&quot;' to start it late"/>
  <arg name="command_delay" default="false"
       doc="lockstep with autopilot:=true: the autopilot's cmd of a tick takes effect at the first odometry after the tick, as in real time, instead of at the tick's own; the autopilot then answers beside the next exchange"/>
  <arg name="environment_ahead" default="true"
       doc="lockstep: the environment node sends the wind and current of the next exchange with each answer, so that the actuator and sensor nodes need not wait for it (they match them by stamp; false for receivers of your own that take the latest)"/>
  <arg name="nodelets" default="false" doc="true: the nodes run as nodelets of one process (zero-copy messages)"/>
  <arg name="nodelet_threads" default="1" doc="worker threads for the nodelets' callbacks"/>
  <arg name="nodelet_single_thread" default="true" doc="nodelets:=true: every nodelet's callbacks on the dynamics node's stepping thread (false: on nodelet_threads worker threads)"/>
  <arg name="exchange_period" default="0.0"
       doc="lockstep: the nodes exchange state and wrenches every this [s], holding the wrenches in between; 0 = every step"/>
  <arg name="cpu_wake_latency_us" default="-1"
       doc="dynamics_node holds this CPU wake-up latency [us] (PM QoS, /dev/cpu_dma_latency, needs root) while it runs; -1 = leave the machine alone; 0 helps where waking an idle CPU is slow (BENCHMARKS.md)"/>
  <arg name="batch_scheduling" default="$(eval float(arg('real_time_factor')) == 0.0)"
       doc="the nodes as processes under SCHED_BATCH (a woken node does not preempt the one that woke it: faster lockstep); default: as fast as possible (real_time_factor 0)"/>
  <arg name="realtime_priority" default="0"
       doc="SCHED_FIFO priority (1-99) of the dynamics node's stepping thread, for a steadier period in real time (needs root or an rtprio limit); 0 = the normal policy; only with real_time_factor > 0"/>
  <arg name="clock_max_rate" default="200"
       doc="at most this many /clock messages per wall second [Hz]; 0 = one at every step (lockstep: every exchange)"/>
  <arg name="x" default="0.0" doc="initial east position in world [m]"/>
  <arg name="y" default="0.0" doc="initial north position in world [m]"/>
  <arg name="yaw" default="1.5707963267948966" doc="initial ROS yaw [rad]; pi/2 = heading north"/>
  <arg name="duration" default="0.0" doc="stop after this much sim time [s]; 0 = run until shut down"/>
  <arg name="autopilot" default="false" doc="true: the example autopilot sails `course` (needs the sensors)"/>
  <arg name="course" default="$(find catamaran_sim)/config/courses/triangle.yaml"
       doc="the autopilot's course (config/courses/*.yaml: marks, mark_radius)"/>
  <arg name="autopilot_exit_when_done" default="false" doc="true: the launch ends when the autopilot has sailed the course"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find catamaran_sim)/launch/boat.launch">
    <arg name="ns" value="$(arg ns)"/>
    <arg name="vessel" value="$(arg vessel)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_inputs" value="$(arg lockstep_inputs)"/>
    <arg name="actuators" value="$(arg actuators)"/>
    <arg name="environment" value="$(arg environment)"/>
    <arg name="sensors" value="$(arg sensors)"/>
    <arg name="environment_file" value="$(arg environment_file)"/>
    <arg name="wind_speed" value="$(arg wind_speed)"/>
    <arg name="wind_direction_from_deg" value="$(arg wind_direction_from_deg)"/>
    <arg name="current_speed" value="$(arg current_speed)"/>
    <arg name="current_direction_to_deg" value="$(arg current_direction_to_deg)"/>
    <arg name="wave_height" value="$(arg wave_height)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="owns_clock" value="true"/>
    <arg name="step" value="$(arg step)"/>
    <arg name="exchange_period" value="$(arg exchange_period)"/>
    <arg name="environment_ahead" value="$(arg environment_ahead)"/>
    <arg name="command_delay" value="$(arg command_delay)"/>
    <arg name="autopilot_prefix" value="$(arg autopilot_prefix)"/>
    <arg name="cpu_wake_latency_us" value="$(arg cpu_wake_latency_us)"/>
    <arg name="clock_max_rate" value="$(arg clock_max_rate)"/>
    <arg name="realtime_priority" value="$(arg realtime_priority)"/>
    <arg name="batch_scheduling" value="$(arg batch_scheduling)"/>
    <arg name="nodelets" value="$(arg nodelets)"/>
    <arg name="nodelet_threads" value="$(arg nodelet_threads)"/>
    <arg name="nodelet_single_thread" value="$(arg nodelet_single_thread)"/>
    <arg name="x" value="$(arg x)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="yaw" value="$(arg yaw)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="autopilot" value="$(arg autopilot)"/>
    <arg name="course" value="$(arg course)"/>
    <arg name="autopilot_exit_when_done" value="$(arg autopilot_exit_when_done)"/>
    <!-- Recording: the simulation starts once the recorder listens to every topic, and ends
         a second after the last step, so that the bag holds every message from t = 0. -->
    <arg name="start_paused" value="$(arg record)"/>
    <arg name="end_linger" value="$(eval 1.0 if arg('record') else 0.0)"/>
  </include>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz"
        args="-d $(find catamaran_sim)/config/rviz/catamaran.rviz -f world"/>

  <!-- rosbag record on every topic of the namespace, /tf, /tf_static, /clock, /diagnostics,
       started before the first step (scripts/record_run.py). Required: if the recorder cannot
       start, the launch ends (the run would otherwise wait, paused, for ever). -->
  <node if="$(arg record)" name="record" pkg="catamaran_sim" type="record_run.py" output="screen" required="true">
    <param name="bag" value="$(arg bag)"/>
    <param name="namespace" value="/$(arg ns)"/>
    <param name="chunk_size_kb" value="$(arg record_chunk_kb)"/>
    <param name="split_size_mb" value="$(arg record_split_mb)"/>
    <param if="$(arg nodelets)" name="nodelet_manager" value="/$(arg ns)/nodelet_suite"/>
  </node>
</launch>
