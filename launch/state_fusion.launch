<!-- State fusion: the best-estimate selector (and, as they are added, one Kalman node per
     state logical sensor), as nodelets in one manager. -->
<launch>
  <arg name="manager" default="fusion_manager"/>
  <arg name="start_manager" default="true"/>
  <include if="$(arg start_manager)" file="$(dirname)/include/nodelet_manager.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <group ns="fusion">
    <node pkg="nodelet" type="nodelet" name="best_estimate_selector"
          args="load fusion_nodes/BestEstimateSelector /$(arg manager)" output="screen">
      <rosparam command="load" file="$(find fusion_nodes)/config/best_estimate_selector.yaml"/>
    </node>
  </group>
</launch>
