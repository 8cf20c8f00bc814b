<!-- The robot mission. scripts/mission.sh runs it; arguments:
       mode:=sim        the simulated robot (default)
       mode:=hardware   the real robot's boards
       mode:=bag        replay a recording: bag:=/path/to/file.bag
       duration:=S      mission length in seconds (sim and hardware)
       output_dir:=DIR  where the recorded bag and the mission's outputs are written
       world:=lab       the simulated world (robot_sim/worlds: lab, corridor, hall)
       real_time_factor:=R  simulated seconds per wall second (sim)
       environment:=true    run the environment fusion (the fused map; sim and bag)
       pose_source:=fused   the map's robot pose: fused (the state fusion's map -> base_link,
                            default) or truth (the simulator's ground truth, for evaluation)
       planner:=true        the quadtree planner, navigator and motor control (sim, hardware)
                            (planner_quadtree/launch/planner.launch; goals: move_base action,
                            move_base_simple/goal)
       route:=true          sim: drive the world's scripted route; false: cmd_vel (the planner)
     scripts/mission.sh ends the mission: after `duration` it calls environment_fusion/save_map
     (map.pgm + map.yaml, map_probability.png + .yaml, map.bt, map.ot, map.png in output_dir) and stops the launch; the recorder's
     own limit (`duration` + record_margin) is only a safety net. -->
<launch>
  <arg name="mode" default="sim"/>
  <arg name="bag" default=""/>
  <arg name="duration" default="30"/>
  <arg name="output_dir" default="$(env PWD)/output"/>
  <arg name="record" default="true"/>
  <arg name="record_margin" default="60"/>
  <arg name="world" default="lab"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="environment" default="true"/>
  <arg name="pose_source" default="fused"/>
  <arg name="planner" default="true"/>
  <arg name="route" default="true"/>

  <!-- Replayed data carries its own clock. -->
  <param name="use_sim_time" value="true" if="$(eval mode == 'bag')"/>

  <include file="$(dirname)/state_fusion.launch">
    <arg name="world" value="$(arg world)"/>
  </include>

  <!-- Environment fusion: the sonar belt and turrets into the global map, at the robot's
       fused pose (map -> odom from the state fusion's selector, odom -> base_link from the
       wheel odometry), or at the simulator's ground truth (truth/base_link, also in a
       replayed bag) with pose_source:=truth. -->
  <include if="$(eval environment and mode != 'hardware')" file="$(dirname)/environment_fusion.launch">
    <arg name="start_manager" value="false"/>
    <arg name="pose_frame" value="$(eval 'truth/base_link' if pose_source == 'truth' else 'base_link')"/>
  </include>

  <include if="$(eval planner and mode != 'bag')" file="$(find planner_quadtree)/launch/planner.launch">
    <arg name="start_manager" value="false"/>
  </include>

  <!-- The real robot's boards: the driver in the same nodelet manager (ports: /dev/robot/*). -->
  <include if="$(eval mode == 'hardware')" file="$(dirname)/driver.launch">
    <arg name="start_manager" value="false"/>
  </include>

  <!-- The simulated robot: robot_sim on ptys read by the real driver (its nodelet joins the
       fusion manager). -->
  <include if="$(eval mode == 'sim')" file="$(dirname)/simulated_robot.launch">
    <arg name="start_manager" value="false"/>
    <arg name="world" value="$(arg world)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="route" value="$(arg route)"/>
  </include>

  <!-- mission.sh saves the map when the bag has been played, then stops the launch. The
       recorded outputs of the environment fusion are replayed under /recorded, so that they
       do not mix with those computed now. -->
  <node if="$(eval mode == 'bag')" pkg="rosbag" type="play" name="player" output="screen"
        args="--clock --quiet $(arg bag) /environment_fusion/map:=/recorded/environment_fusion/map /environment_fusion/map_updates:=/recorded/environment_fusion/map_updates /environment_fusion/map_probability:=/recorded/environment_fusion/map_probability /environment_fusion/map_probability_updates:=/recorded/environment_fusion/map_probability_updates /environment_fusion/octomap_binary:=/recorded/environment_fusion/octomap_binary /environment_fusion/octomap_full:=/recorded/environment_fusion/octomap_full /environment/evidence:=/recorded/environment/evidence /environment/sensor_status:=/recorded/environment/sensor_status /environment_fusion/robot_path:=/recorded/environment_fusion/robot_path"/>

  <!-- The recorder ends the mission at the latest `record_margin` s after `duration`. It
       leaves out /clock: a replay publishes its own (the player's clock option); and the
       simulator's measurement record (sim/measured/*, the driver's topics again). -->
  <node if="$(eval mode != 'bag' and record)" pkg="rosbag" type="record" name="recorder"
        args="$(eval '--all --exclude=/clock|/sim/measured/.* --output-name=' + arg('output_dir') + '/mission.bag --duration=' + str(arg('duration') + arg('record_margin')))"
        required="true" output="screen"/>
</launch>
