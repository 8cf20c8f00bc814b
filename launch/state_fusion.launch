<!-- State fusion (docs/state_nodes.md): one fusion_nodes/StateFusion node per state logical
     sensor (no fusion centre; they exchange information contributions on
     fusion/contributions) and the best-estimate selector ("distri"), as nodelets in one
     manager, or as separate processes (as_nodelets:=false, e.g. for sensors on other hosts).
       config:=FILE              the nodes' parameters (fusion_nodes/config/state_fusion_nodes.yaml)
       filter_config:=FILE       the filter options shared by all (fusion_nodes/config/state_filter.yaml)
       compass:=, beacons:=true|false   which of the robot's sensors take part
       odometry:=false           also the odometer node (the thesis's S3). Off by default: its
                                 readings integrate the same increments every node already
                                 predicts with (control/type increment), so fusing them counts
                                 the odometry twice (measured in test/state_fusion_mission.test:
                                 mean NEES 95 and a lock-out after a 40 s beacon outage; without
                                 it 2.8 and a 0.2 m worst error)
       world:=lab                the simulator world: its beacons.yaml gives the emitters (or
                                 beacons_file:=), its world.yaml's start the initial pose
       initial_pose:="[x, y, yaw]"  the robot's start in map (m, rad) instead of the world's
       selector_rate:=20         Hz of pose, odometry and tf (2.0: the thesis's 0.5 s)
       publish_map_tf:=true      map -> odom from the fused pose
     Set pose: service fusion/best_estimate_selector/set_pose or rviz's "2D Pose Estimate"
     (initialpose); reset: fusion/best_estimate_selector/reset; annul/restore a sensor:
     fusion/<sensor>/command (fusion_msgs/SensorCommand). -->
<launch>
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="as_nodelets" default="true"/>
  <arg name="config" default="$(find fusion_nodes)/config/state_fusion_nodes.yaml"/>
  <arg name="filter_config" default="$(find fusion_nodes)/config/state_filter.yaml"/>
  <arg name="selector_config" default="$(find fusion_nodes)/config/best_estimate_selector.yaml"/>
  <arg name="odometry" default="false"/>
  <arg name="compass" default="true"/>
  <arg name="beacons" default="true"/>
  <arg name="world" default="lab"/>
  <arg name="initial_pose" default=""/>
  <arg name="start_pose_file" default="$(find robot_sim)/worlds/$(arg world)/world.yaml"/>
  <arg name="beacons_file" default="$(find robot_sim)/worlds/$(arg world)/beacons.yaml"/>
  <arg name="robot_description_file" default="$(find robot_driver)/config/robot.yaml"/>
  <arg name="selector_rate" default="20.0"/>
  <arg name="publish_map_tf" default="true"/>

  <include if="$(eval as_nodelets and start_manager)" file="$(dirname)/include/nodelet_manager.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <group ns="fusion">
    <rosparam command="load" file="$(arg config)"/>
    <param name="beacons/sensor/beacons_file" value="$(arg beacons_file)"/>
    <param name="beacons/sensor/robot_description_file" value="$(arg robot_description_file)"/>

    <node pkg="nodelet" type="nodelet" name="best_estimate_selector" output="screen"
          args="$(eval ('load fusion_nodes/BestEstimateSelector /' + manager) if as_nodelets else 'standalone fusion_nodes/BestEstimateSelector')">
      <rosparam command="load" file="$(arg selector_config)"/>
      <param name="rate" value="$(arg selector_rate)"/>
      <param name="publish_map_tf" value="$(arg publish_map_tf)"/>
    </node>

    <include file="$(dirname)/include/state_fusion_node.launch" if="$(arg odometry)">
      <arg name="name" value="odometry"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="as_nodelet" value="$(arg as_nodelets)"/>
      <arg name="filter_config" value="$(arg filter_config)"/>
      <arg name="initial_pose" value="$(arg initial_pose)"/>
      <arg name="start_pose_file" value="$(arg start_pose_file)"/>
    </include>
    <include file="$(dirname)/include/state_fusion_node.launch" if="$(arg compass)">
      <arg name="name" value="compass"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="as_nodelet" value="$(arg as_nodelets)"/>
      <arg name="filter_config" value="$(arg filter_config)"/>
      <arg name="initial_pose" value="$(arg initial_pose)"/>
      <arg name="start_pose_file" value="$(arg start_pose_file)"/>
    </include>
    <include file="$(dirname)/include/state_fusion_node.launch" if="$(arg beacons)">
      <arg name="name" value="beacons"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="as_nodelet" value="$(arg as_nodelets)"/>
      <arg name="filter_config" value="$(arg filter_config)"/>
      <arg name="initial_pose" value="$(arg initial_pose)"/>
      <arg name="start_pose_file" value="$(arg start_pose_file)"/>
    </include>
  </group>
</launch>
