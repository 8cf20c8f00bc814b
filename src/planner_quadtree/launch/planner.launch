<!-- The quadtree planner and navigator, and motor control (docs/planner.md), as nodelets in
     one manager (or as separate nodes, as_nodelets:=false).
       config:=FILE        the core's parameters (config/planner.yaml), loaded into both
       ros_config:=FILE    the ROS side's (config/planner_ros.yaml)
       map_source:=grid    grid: map + map_updates (nav_msgs/OccupancyGrid + updates);
                           octomap: an octomap_msgs/Octomap
       map_topic:=, map_updates_topic:=, octomap_topic:=   their topics (default: the
                           environment fusion's belief layer, map_probability, in percent)
       occupied_threshold:=0.6, free_threshold:=0.6   override config's quadtree thresholds
                           (thesis 0.64) for this input: the fusion's a-priori obstacles sit at
                           a belief of 0.64, which its percent layer rounds to 64 (not above
                           0.64), and its trinary map (environment_fusion/map) leaves every
                           uncertain cell unknown (-1), which the quadtree must block
       pose_topic:=fusion/pose   PoseWithCovarianceStamped whose covariance motor control checks
       robot_frame:=base_link    the pose is tf map -> robot_frame
       cmd_vel_topic:=cmd_vel    motor control's output (the driver's input)
       motor_robot_frame:=F      motor control's pose frame (default robot_frame)
       navigator:=true           false: motor control alone (setpoints from elsewhere)
     Goals: move_base_simple/goal (rviz "2D Nav Goal") or the move_base action
     (move_base_msgs/MoveBaseAction). Outputs: planner/global_plan, planner/local_plan,
     planner/markers, planner/setpoint, cmd_vel, /diagnostics. -->
<launch>
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="as_nodelets" default="true"/>
  <arg name="config" default="$(find planner_quadtree)/config/planner.yaml"/>
  <arg name="ros_config" default="$(find planner_quadtree)/config/planner_ros.yaml"/>
  <arg name="map_source" default="grid"/>
  <arg name="map_topic" default="environment_fusion/map_probability"/>
  <arg name="map_updates_topic" default="environment_fusion/map_probability_updates"/>
  <arg name="octomap_topic" default="environment_fusion/octomap_full"/>
  <arg name="pose_topic" default="fusion/pose"/>
  <arg name="robot_frame" default="base_link"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>
  <arg name="occupied_threshold" default="0.6"/>
  <arg name="free_threshold" default="0.6"/>
  <arg name="motor_robot_frame" default="$(arg robot_frame)"/>
  <arg name="navigator" default="true"/>

  <include if="$(eval as_nodelets and start_manager)"
           file="$(dirname)/../../../launch/include/nodelet_manager.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <!-- Every top-level key of ros_config is one node's private namespace. -->
  <rosparam command="load" file="$(arg ros_config)"/>
  <rosparam command="load" ns="planner" file="$(arg config)"/>
  <rosparam command="load" ns="motor_control" file="$(arg config)"/>
  <param name="planner/quadtree/occupied_threshold" value="$(arg occupied_threshold)"/>
  <param name="planner/quadtree/free_threshold" value="$(arg free_threshold)"/>
  <param name="planner/ros/map_source" value="$(arg map_source)"/>
  <param name="planner/ros/robot_frame" value="$(arg robot_frame)"/>
  <param name="motor_control/ros/robot_frame" value="$(arg motor_robot_frame)"/>

  <node pkg="nodelet" type="nodelet" name="planner" output="screen"
        if="$(eval as_nodelets and navigator)"
        args="load planner_quadtree/Planner /$(arg manager)">
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_updates_topic)"/>
    <remap from="octomap" to="$(arg octomap_topic)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="motor_control" output="screen" if="$(arg as_nodelets)"
        args="load planner_quadtree/MotorControl /$(arg manager)">
    <remap from="setpoint" to="planner/setpoint"/>
    <remap from="pose" to="$(arg pose_topic)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>

  <node pkg="planner_quadtree" type="planner_node" name="planner" output="screen"
        if="$(eval not as_nodelets and navigator)">
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_updates_topic)"/>
    <remap from="octomap" to="$(arg octomap_topic)"/>
  </node>
  <node pkg="planner_quadtree" type="motor_control_node" name="motor_control" output="screen"
        unless="$(arg as_nodelets)">
    <remap from="setpoint" to="planner/setpoint"/>
    <remap from="pose" to="$(arg pose_topic)"/>
    <remap from="cmd_vel" to="$(arg cmd_vel_topic)"/>
  </node>
</launch>
