<!-- The robot's boards: robot_driver as a nodelet in a running manager (default) or as a
     node, and robot_state_publisher with the robot's URDF (robot_state.launch), which gives
     every sensor frame. The workspace's launch/driver.launch starts the manager and
     includes this file.
       port_dir:=DIR            the four devices are DIR/encoders, DIR/compass, DIR/sonar,
                                DIR/beacons (udev symlinks on the robot, the emulators' links
                                in simulation); or set each port:
       encoder_port:= compass_port:= sonar_port:= beacon_port:=
       compass_baud:=4800       NMEA speed of the compass
       beacons_file:=FILE       the world's beacon emitters
       variation_deg:=D         magnetic variation of the site (east positive)
       robot_file:=FILE         the robot's layout (config/robot.yaml)
       frame_prefix:=P          prepended to every frame and joint name (tf_prefix style)
       robot_state:=true|false  start robot_state_publisher with the URDF of robot_file
       as_nodelet:=true|false   nodelet in `manager`, or a node
       required:=false          end the launch when the driver dies -->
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
  <arg name="required" default="false"/>
  <arg name="diagnostic_period" default="1.0"/>
  <arg name="frame_prefix" default=""/>
  <arg name="robot_state" default="true"/>

  <include if="$(arg robot_state)" file="$(dirname)/robot_state.launch">
    <arg name="robot_file" value="$(arg robot_file)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>

  <!-- Parameters, shared by both variants (the node reads ~, the nodelet its private ns). -->
  <group ns="robot_driver">
    <rosparam command="load" file="$(find robot_driver)/config/driver.yaml"/>
    <rosparam command="load" file="$(arg compass_file)" ns="compass"/>
    <param name="robot_file" value="$(arg robot_file)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)"/>
    <param name="beacons_file" value="$(arg beacons_file)"/>
    <param name="encoders/port" value="$(arg encoder_port)"/>
    <param name="compass/port" value="$(arg compass_port)"/>
    <param name="compass/baud" value="$(arg compass_baud)"/>
    <param name="sonar/port" value="$(arg sonar_port)"/>
    <param name="beacons/port" value="$(arg beacon_port)"/>
    <param name="diagnostic_period" value="$(arg diagnostic_period)"/>
    <param if="$(eval variation_deg != '')" name="compass/variation_deg" value="$(arg variation_deg)"/>
  </group>

  <node if="$(arg as_nodelet)" pkg="nodelet" type="nodelet" name="robot_driver"
        args="load robot_driver/Driver /$(arg manager)" output="screen" required="$(arg required)"/>
  <node unless="$(arg as_nodelet)" pkg="robot_driver" type="robot_driver_node" name="robot_driver"
        output="screen" required="$(arg required)"/>
</launch>
