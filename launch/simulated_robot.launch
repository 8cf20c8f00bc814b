<!-- The simulated robot: robot_sim feeds the board emulators on ptys and the real driver
     reads them, so everything above the driver sees the robot as on the hardware.
       world:=lab|corridor|hall     the world (robot_sim/worlds)
       real_time_factor:=R          simulated seconds per wall second
       faults:=FILE                 a fault schedule (robot_sim/config/faults/)
       route:=true|false            drive the world's scripted route (false: cmd_vel drives)
       variation_deg:=D             the world's magnetic.variation_deg, for the driver
       start_manager:=true|false    start the nodelet manager the driver loads into
       paused:=false                start with the clock stopped (sim/unpause)
       robot_file:=FILE             the robot's layout, for the simulator, the driver and the
                                    URDF (robot_driver/config/robot.yaml)
       frame_prefix:=P              prepended to every frame and joint name -->
<launch>
  <arg name="world" default="lab"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="faults" default=""/>
  <arg name="route" default="true"/>
  <arg name="seed" default="-1"/>
  <arg name="duration" default="0"/>
  <arg name="cameras" default="true"/>
  <arg name="paused" default="false"/>
  <arg name="clock_step" default="0.01"/>
  <arg name="variation_deg" default="-2.5"/>  <!-- all the ready worlds use -2.5 -->
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="port_dir" default="/tmp/$(anon simulated_robot)"/>
  <arg name="robot_file" default="$(find robot_driver)/config/robot.yaml"/>
  <arg name="frame_prefix" default=""/>

  <include file="$(find robot_sim)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="output" value="pty"/>
    <arg name="device_dir" value="$(arg port_dir)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="faults" value="$(arg faults)"/>
    <arg name="route" value="$(arg route)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="cameras" value="$(arg cameras)"/>
    <arg name="paused" value="$(arg paused)"/>
    <arg name="clock_step" value="$(arg clock_step)"/>
    <arg name="robot_description_file" value="$(arg robot_file)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <include file="$(dirname)/driver.launch">
    <arg name="port_dir" value="$(arg port_dir)"/>
    <arg name="beacons_file" value="$(find robot_sim)/worlds/$(arg world)/beacons.yaml"/>
    <arg name="compass_file" value="$(find robot_sim)/config/compass.yaml"/>
    <arg name="variation_deg" value="$(arg variation_deg)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="$(arg start_manager)"/>
    <arg name="robot_file" value="$(arg robot_file)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
  <!-- The ptys appear when the simulator starts: retry opening them quickly. The emulated
       boards' clocks count simulated time: stamps are their board times, no estimate. -->
  <rosparam ns="robot_driver">
    reconnect_period: 0.2
    board_clock_is_ros_time: true
  </rosparam>
</launch>
