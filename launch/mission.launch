<!-- The robot mission. scripts/mission.sh runs it; arguments:
       mode:=sim        the simulated robot (default)
       mode:=hardware   the real robot's boards
       mode:=bag        replay a recording: bag:=/path/to/file.bag
       duration:=S      mission length in seconds (sim and hardware)
       output_dir:=DIR  where the recorded bag and the mission's outputs are written -->
<launch>
  <arg name="mode" default="sim"/>
  <arg name="bag" default=""/>
  <arg name="duration" default="30"/>
  <arg name="output_dir" default="$(env PWD)/output"/>
  <arg name="record" default="true"/>

  <!-- Replayed data carries its own clock. -->
  <param name="use_sim_time" value="true" if="$(eval mode == 'bag')"/>

  <include file="$(dirname)/state_fusion.launch"/>

  <!-- The real robot's boards: the driver in the same nodelet manager (ports: /dev/robot/*). -->
  <include if="$(eval mode == 'hardware')" file="$(dirname)/driver.launch">
    <arg name="start_manager" value="false"/>
  </include>

  <!-- The simulated robot: robot_sim on ptys read by the real driver (its nodelet joins the
       fusion manager). -->
  <include if="$(eval mode == 'sim')" file="$(dirname)/simulated_robot.launch">
    <arg name="start_manager" value="false"/>
  </include>

  <node if="$(eval mode == 'bag')" pkg="rosbag" type="play" name="player"
        args="--clock --quiet $(arg bag)" required="true" output="screen"/>

  <!-- The recorder ends the mission after `duration` seconds (required="true"). -->
  <node if="$(eval mode != 'bag' and record)" pkg="rosbag" type="record" name="recorder"
        args="--all --output-name=$(arg output_dir)/mission.bag --duration=$(arg duration)"
        required="true" output="screen"/>
</launch>
