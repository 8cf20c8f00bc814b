<library path="lib/librobot_driver_nodelet">
  <class name="robot_driver/Driver"
         type="robot_driver::ros_adapter::DriverNodelet"
         base_class_type="nodelet::Nodelet">
    <description>
      Driver of the thesis robot's boards: wheel encoders and dynamos, NMEA compass, sonar
      belt and turrets, ultrasonic beacons; cmd_vel to the motor board; /diagnostics.
    </description>
  </class>
</library>
