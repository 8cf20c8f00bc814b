<library path="lib/libfusion_nodes_nodelets">
  <class name="fusion_nodes/BestEstimateSelector"
         type="fusion_nodes::BestEstimateSelectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Keeps the latest estimate of every state-fusion node and publishes the most precise
      one (minimum covariance determinant) as the robot's pose.
    </description>
  </class>
</library>
