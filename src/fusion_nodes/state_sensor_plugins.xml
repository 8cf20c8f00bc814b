<library path="lib/libfusion_nodes_state_sensors">
  <class name="fusion_nodes/ImuYawSensor" type="fusion_nodes::ImuYawSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>sensor_msgs/Imu orientation as the robot's heading: the compass's lagged heading
      (model compass) or a heading without lag (model yaw); a rotated mount through tf.</description>
  </class>
  <class name="fusion_nodes/OdometryIncrementSensor" type="fusion_nodes::OdometryIncrementSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>fusion_msgs/OdometryIncrement (the driver's encoders) dead-reckoned into the
      odometer's pose, anchored in the map (model odometer).</description>
  </class>
  <class name="fusion_nodes/OdometryPoseSensor" type="fusion_nodes::OdometryPoseSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>nav_msgs/Odometry pose as the odometer's pose, anchored in the map (model
      odometer).</description>
  </class>
  <class name="fusion_nodes/PoseSensor" type="fusion_nodes::PoseSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>geometry_msgs/PoseWithCovarianceStamped in the map frame (model pose or
      position).</description>
  </class>
  <class name="fusion_nodes/BeaconRangeSensor" type="fusion_nodes::BeaconRangeSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>fusion_msgs/BeaconRange (2 receivers x 2 emitters) as the four ranges of the
      thesis's beacon system (model beacon_ranges).</description>
  </class>
</library>
