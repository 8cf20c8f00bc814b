<library path="lib/libfusion_nodes_nodelets">
  <class name="fusion_nodes/BestEstimateSelector"
         type="fusion_nodes::BestEstimateSelectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      The thesis's "distri": keeps the latest estimate of every state-fusion node and publishes
      the selected one at a fixed rate as pose, odometry and tf (map -> odom); offers set_pose
      and reset.
    </description>
  </class>
  <class name="fusion_nodes/StateFusion"
         type="fusion_nodes::StateFusionNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      One state logical sensor's fusion node (no fusion centre): its local Kalman filter,
      information contributions to and from its peers with internal and external validation,
      its estimate (fusion_msgs/NodeEstimate), accounting and diagnostics.
    </description>
  </class>
  <class name="fusion_nodes/EnvironmentSensor"
         type="fusion_nodes::EnvironmentSensorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      One environment logical sensor's node (sonar belt, turrets, vision): fuses its readings
      into its local map and sends the changed cells' lambda messages (fusion_msgs/CellEvidence).
    </description>
  </class>
  <class name="fusion_nodes/EnvironmentFusion"
         type="fusion_nodes::EnvironmentFusionNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      The environment fusion node: the global Bayesian occupancy map from every sensor's
      evidence and the a-priori map; publishes ~map (trinary), ~map_probability, their updates,
      ~octomap_binary, ~octomap_full; ~static_map (GetMap), ~save_map.
    </description>
  </class>
</library>
