<!-- The state fusion for a robot that is not the thesis's, from standard messages only
     (fusion_nodes/config/generic_robot_nodes.yaml): a node for the wheel odometry's twist
     (nav_msgs/Odometry), one for an IMU's yaw rate (sensor_msgs/Imu, any mount through tf)
     and, with gnss:=true, one for a GNSS receiver (sensor_msgs/NavSatFix), plus the
     best-estimate selector; no fusion centre. Copy the YAML for your robot.
       config:=FILE        the nodes' parameters
       gnss:=false         fuse the GNSS receiver too
       world:=lab          the simulator world whose start is the initial pose (or
                           start_pose_file:=, initial_pose:="[x, y, yaw]")
       as_nodelets:=true   nodelets in one manager, or separate processes -->
<launch>
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="as_nodelets" default="true"/>
  <arg name="config" default="$(find fusion_nodes)/config/generic_robot_nodes.yaml"/>
  <arg name="filter_config" default="$(find fusion_nodes)/config/state_filter.yaml"/>
  <arg name="selector_config" default="$(find fusion_nodes)/config/best_estimate_selector.yaml"/>
  <arg name="gnss" default="false"/>
  <arg name="world" default="lab"/>
  <arg name="initial_pose" default=""/>
  <arg name="start_pose_file" default="$(find robot_sim)/worlds/$(arg world)/world.yaml"/>
  <arg name="selector_rate" default="20.0"/>

  <include if="$(eval as_nodelets and start_manager)" file="$(dirname)/include/nodelet_manager.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <group ns="fusion">
    <rosparam command="load" file="$(arg config)"/>
    <node pkg="nodelet" type="nodelet" name="best_estimate_selector" output="screen"
          args="$(eval ('load fusion_nodes/BestEstimateSelector /' + manager) if as_nodelets else 'standalone fusion_nodes/BestEstimateSelector')">
      <rosparam command="load" file="$(arg selector_config)"/>
      <param name="rate" value="$(arg selector_rate)"/>
      <!-- Without GNSS nothing absolute is fused: map is the start's frame. -->
      <param name="publish_map_tf" value="$(arg gnss)"/>
    </node>
    <include file="$(dirname)/include/state_fusion_node.launch">
      <arg name="name" value="wheel_odometry"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="as_nodelet" value="$(arg as_nodelets)"/>
      <arg name="filter_config" value="$(arg filter_config)"/>
      <arg name="initial_pose" value="$(arg initial_pose)"/>
      <arg name="start_pose_file" value="$(arg start_pose_file)"/>
    </include>
    <include file="$(dirname)/include/state_fusion_node.launch">
      <arg name="name" value="imu"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="as_nodelet" value="$(arg as_nodelets)"/>
      <arg name="filter_config" value="$(arg filter_config)"/>
      <arg name="initial_pose" value="$(arg initial_pose)"/>
      <arg name="start_pose_file" value="$(arg start_pose_file)"/>
    </include>
    <include if="$(arg gnss)" file="$(dirname)/include/state_fusion_node.launch">
      <arg name="name" value="gnss"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="as_nodelet" value="$(arg as_nodelets)"/>
      <arg name="filter_config" value="$(arg filter_config)"/>
      <arg name="initial_pose" value="$(arg initial_pose)"/>
      <arg name="start_pose_file" value="$(arg start_pose_file)"/>
    </include>
  </group>
</launch>
