<!-- The robot's boards (robot_driver's launch/driver.launch, documented there) with the
     shared nodelet manager. The mission and the simulated robot include this file; every
     argument is passed on.
       start_manager:=true|false  start `manager` here (through include/nodelet_manager.launch,
                                  which the sanitizer build relies on) -->
<launch>
  <arg name="port_dir" default="/dev/robot"/>
  <arg name="encoder_port" default="$(arg port_dir)/encoders"/>
  <arg name="compass_port" default="$(arg port_dir)/compass"/>
  <arg name="sonar_port" default="$(arg port_dir)/sonar"/>
  <arg name="beacon_port" default="$(arg port_dir)/beacons"/>
  <arg name="compass_baud" default="4800"/>
  <arg name="robot_file" default="$(find robot_driver)/config/robot.yaml"/>
  <arg name="beacons_file" default="$(find robot_driver)/config/beacons.yaml"/>
  <arg name="compass_file" default="$(find robot_driver)/config/compass.yaml"/>
  <arg name="variation_deg" default=""/>
  <arg name="as_nodelet" default="true"/>
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="required" default="false"/>
  <arg name="diagnostic_period" default="1.0"/>
  <arg name="frame_prefix" default=""/>
  <arg name="robot_state" default="true"/>

  <include if="$(eval as_nodelet and start_manager)" file="$(dirname)/include/nodelet_manager.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(find robot_driver)/launch/driver.launch">
    <arg name="port_dir" value="$(arg port_dir)"/>
    <arg name="encoder_port" value="$(arg encoder_port)"/>
    <arg name="compass_port" value="$(arg compass_port)"/>
    <arg name="sonar_port" value="$(arg sonar_port)"/>
    <arg name="beacon_port" value="$(arg beacon_port)"/>
    <arg name="compass_baud" value="$(arg compass_baud)"/>
    <arg name="robot_file" value="$(arg robot_file)"/>
    <arg name="beacons_file" value="$(arg beacons_file)"/>
    <arg name="compass_file" value="$(arg compass_file)"/>
    <arg name="variation_deg" value="$(arg variation_deg)"/>
    <arg name="as_nodelet" value="$(arg as_nodelet)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="required" value="$(arg required)"/>
    <arg name="diagnostic_period" value="$(arg diagnostic_period)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
    <arg name="robot_state" value="$(arg robot_state)"/>
  </include>
</launch>
