<!-- One state-fusion node (its parameters: the `name` block of state_fusion_nodes.yaml, loaded
     by state_fusion.launch), as a nodelet in `manager` or as its own process. Topics are
     relative: include it inside the fusion namespace. -->
<launch>
  <arg name="name"/>
  <arg name="manager" default="fusion_manager"/>
  <arg name="as_nodelet" default="true"/>
  <arg name="filter_config"/>
  <arg name="initial_pose" default=""/>     <!-- "[x, y, yaw]"; empty: start_pose_file's -->
  <arg name="start_pose_file" default=""/>  <!-- a world.yaml with start {x, y, yaw_deg} -->

  <rosparam if="$(eval initial_pose != '')" param="$(arg name)/initial_pose"
            subst_value="true">$(arg initial_pose)</rosparam>
  <param if="$(eval initial_pose == '')" name="$(arg name)/start_pose_file"
         value="$(arg start_pose_file)"/>
  <param name="$(arg name)/filter_config" value="$(arg filter_config)"/>
  <node if="$(arg as_nodelet)" pkg="nodelet" type="nodelet" name="$(arg name)"
        args="load fusion_nodes/StateFusion /$(arg manager)" output="screen">
  </node>
  <node unless="$(arg as_nodelet)" pkg="fusion_nodes" type="state_fusion_node" name="$(arg name)"
        output="screen">
  </node>
</launch>
