<!-- The simulator of the thesis robot (docs/simulator.md).
       world:=lab|corridor|hall     a ready world (or world_dir:=/path/to/world)
       output:=direct|pty           publish the driver's topics, or feed the board emulators
                                    on ptys (links in device_dir) for the real driver
       real_time_factor:=R          simulated seconds per wall second; 0: as fast as it can
       faults:=/path/schedule.yaml  a fault schedule (config/faults/example.yaml)
       seed:=N                      override sim.yaml's seed (-1 keeps it)
       duration:=S                  stop after S simulated seconds (0: never)
       route:=false                 do not drive the world's scripted route
       cameras:=false               do not render camera images
       imu:=true|false              the generic robot's IMU on imu/data (default: sim.yaml's
                                    imu.enabled, off)
       gnss:=true|false             its GNSS receiver on gps/fix (default: gnss.enabled, off)
       paused:=true                 start with the clock stopped; call sim/unpause
       clock_step:=S                simulated seconds per /clock message (0.01)
       robot_description_file:=F    the robot's layout (robot_driver/config/robot.yaml, or
                                    config/robots/ring8.yaml)
       frame_prefix:=P              prepended to every frame and joint name
     In direct mode it also starts robot_state_publisher with the robot's URDF
     (robot_driver's robot_state.launch); in pty mode the driver's launch does.
     It sets /use_sim_time: every node of the launch runs on the simulator's /clock. -->
<launch>
  <arg name="world" default="lab"/>
  <arg name="world_dir" default="$(find robot_sim)/worlds/$(arg world)"/>
  <arg name="output" default="direct"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="faults" default=""/>
  <arg name="seed" default="-1"/>
  <arg name="duration" default="0"/>
  <arg name="route" default="true"/>
  <arg name="cameras" default="true"/>
  <arg name="imu" default=""/>
  <arg name="gnss" default=""/>
  <arg name="config" default="$(find robot_sim)/config/sim.yaml"/>
  <arg name="robot_description_file" default="$(find robot_driver)/config/robot.yaml"/>
  <arg name="device_dir" default="/tmp/robot_sim"/>
  <arg name="required" default="false"/>
  <arg name="paused" default="false"/>
  <arg name="clock_step" default="0.01"/>
  <arg name="frame_prefix" default=""/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="robot_sim" type="robot_sim" name="robot_sim" output="screen"
        required="$(arg required)">
    <param name="robot_description_file" value="$(arg robot_description_file)"/>
    <param name="config" value="$(arg config)"/>
    <param name="world" value="$(arg world_dir)"/>
    <param name="faults" value="$(arg faults)"/>
    <param name="output" value="$(arg output)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="duration" value="$(arg duration)"/>
    <param name="route" value="$(arg route)"/>
    <param name="cameras" value="$(arg cameras)"/>
    <param if="$(eval arg('imu') != '')" name="imu" type="bool" value="$(arg imu)"/>
    <param if="$(eval arg('gnss') != '')" name="gnss" type="bool" value="$(arg gnss)"/>
    <param name="device_dir" value="$(arg device_dir)"/>
    <param name="paused" value="$(arg paused)"/>
    <param name="clock_step" value="$(arg clock_step)"/>
    <param name="frame_prefix" value="$(arg frame_prefix)"/>
  </node>
  <include if="$(eval output == 'direct')" file="$(find robot_driver)/launch/robot_state.launch">
    <arg name="robot_file" value="$(arg robot_description_file)"/>
    <arg name="frame_prefix" value="$(arg frame_prefix)"/>
  </include>
</launch>
