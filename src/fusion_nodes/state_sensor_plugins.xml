<library path="lib/libfusion_nodes_state_sensors">
  <class name="fusion_nodes/ImuSensor" type="fusion_nodes::ImuSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>sensor_msgs/Imu: its orientation as the robot's heading (model compass, the
      compass's lagged heading; model yaw, without lag) or its angular velocity as the yaw rate
      (model yaw_rate, layout velocity); a rotated mount through tf.</description>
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
  <class name="fusion_nodes/OdometryTwistSensor" type="fusion_nodes::OdometryTwistSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>nav_msgs/Odometry twist as the velocity layout's speed and yaw rate (model
      body_velocity, speed or yaw_rate), with the message's covariance.</description>
  </class>
  <class name="fusion_nodes/NavSatFixSensor" type="fusion_nodes::NavSatFixSensor"
         base_class_type="fusion_nodes::LogicalSensor">
    <description>sensor_msgs/NavSatFix as the antenna's position in a local ENU map frame
      (model gnss; datum from the first fix or configured; lever arm).</description>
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
