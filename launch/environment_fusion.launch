<!-- Environment fusion (thesis chapter 4): one fusion_nodes/EnvironmentSensor per logical
     environment sensor (the sonar belt, the turrets and, with vision:=true, the vision sensor)
     and the fusion_nodes/EnvironmentFusion global map, as nodelets in one manager (topics,
     services and parameters: docs/INTERFACES.md, "Environment fusion").
       params:=FILE          the nodelets' parameters (fusion_nodes/config/environment_fusion.yaml)
       models_file:=FILE     fusion_core's sensor models and forgetting factors
       map_config:=FILE      fusion_core's map parameters (grid, evidence geometry, OctoMap)
       belt:= turrets:= vision:= laser:= cloud:=true|false   which logical sensors run
       pose_frame:=FRAME     the robot's pose source in `map` (truth/base_link: the simulator)
       prior_file:=FILE      a map_server YAML to use as the a-priori map instead of prior_map
       robot_file:=FILE      the robot's layout, whose sonar topics the sensor nodes read -->
<launch>
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="params" default="$(find fusion_nodes)/config/environment_fusion.yaml"/>
  <arg name="models_file" default="$(find fusion_core)/config/environment_models.yaml"/>
  <arg name="map_config" default="$(find fusion_core)/config/environment_map.yaml"/>
  <arg name="belt" default="true"/>
  <arg name="turrets" default="true"/>
  <arg name="vision" default="false"/>
  <arg name="laser" default="false"/>
  <arg name="cloud" default="false"/>
  <arg name="pose_frame" default="truth/base_link"/>
  <arg name="prior_file" default=""/>
  <arg name="robot_file" default="$(find robot_driver)/config/robot.yaml"/>

  <include if="$(arg start_manager)" file="$(dirname)/include/nodelet_manager.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <!-- Every top-level key of the file is one node's private namespace. -->
  <rosparam command="load" file="$(arg params)"/>

  <node pkg="nodelet" type="nodelet" name="environment_fusion" output="screen"
        args="load fusion_nodes/EnvironmentFusion /$(arg manager)">
    <param name="models_file" value="$(arg models_file)"/>
    <param name="map_config" value="$(arg map_config)"/>
    <param name="path_frame" value="$(arg pose_frame)"/>
    <param name="prior_file" value="$(arg prior_file)"/>
  </node>
  <node if="$(arg belt)" pkg="nodelet" type="nodelet" name="environment_sonar_belt"
        output="screen" args="load fusion_nodes/EnvironmentSensor /$(arg manager)">
    <param name="models_file" value="$(arg models_file)"/>
    <param name="map_config" value="$(arg map_config)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
    <param name="robot_file" value="$(arg robot_file)"/>
  </node>
  <node if="$(arg turrets)" pkg="nodelet" type="nodelet" name="environment_turrets"
        output="screen" args="load fusion_nodes/EnvironmentSensor /$(arg manager)">
    <param name="models_file" value="$(arg models_file)"/>
    <param name="map_config" value="$(arg map_config)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
    <param name="robot_file" value="$(arg robot_file)"/>
  </node>
  <node if="$(arg vision)" pkg="nodelet" type="nodelet" name="environment_vision"
        output="screen" args="load fusion_nodes/EnvironmentSensor /$(arg manager)">
    <param name="models_file" value="$(arg models_file)"/>
    <param name="map_config" value="$(arg map_config)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
  </node>
  <node if="$(arg laser)" pkg="nodelet" type="nodelet" name="environment_laser"
        output="screen" args="load fusion_nodes/EnvironmentSensor /$(arg manager)">
    <param name="models_file" value="$(arg models_file)"/>
    <param name="map_config" value="$(arg map_config)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
  </node>
  <node if="$(arg cloud)" pkg="nodelet" type="nodelet" name="environment_cloud"
        output="screen" args="load fusion_nodes/EnvironmentSensor /$(arg manager)">
    <param name="models_file" value="$(arg models_file)"/>
    <param name="map_config" value="$(arg map_config)"/>
    <param name="pose_frame" value="$(arg pose_frame)"/>
  </node>
</launch>
