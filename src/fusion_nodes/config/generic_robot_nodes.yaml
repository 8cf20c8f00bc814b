# The state fusion for a robot that is not the thesis's, from standard messages only
# (launch/state_fusion_generic.launch; every key is documented in state_fusion_nodes.yaml):
# wheel odometry as a nav_msgs/Odometry twist, an IMU (sensor_msgs/Imu) mounted in any
# orientation (tf gives the mount) and, optionally, a GNSS receiver (sensor_msgs/NavSatFix).
# Layout velocity: every node carries (x, y, theta, v, omega) and no node needs a control
# input. The values below are for the simulator's generic sensors (robot_sim's sim.yaml,
# sections imu and gnss; test/state_fusion_generic*.test); for another robot change the
# topics, the floors and the GNSS datum.

generic_defaults: &generic_defaults
  layout: velocity
  initial_pose: [0.0, 0.0, 0.0]
  initial_variance: [0.01, 0.01, 0.003]
  augmented_variance: 0.01        # v (m^2/s^2) and omega (rad^2/s^2) at the start: standing
  # W as densities (state_filter.yaml noise_scaling: dt): the pose follows v and omega; these
  # change by the robot's accelerations (about 0.5 m/s^2 and 1 rad/s^2 here).
  process_noise: {x: 1.0e-5, y: 1.0e-5, theta: 1.0e-6, v: 0.25, omega: 1.0}
  covariance: reading             # every message carries its covariance
  control:
    type: none

# nav_msgs/Odometry twist: forward speed and yaw rate. Wheel odometry reports its random
# noise only; the floor stands for slip and a wrong wheel radius (5 cm/s, 0.05 rad/s).
wheel_odometry:
  <<: *generic_defaults
  sensor:
    type: fusion_nodes/OdometryTwistSensor
    topic: odometry/wheel
    model: body_velocity
    expected_period: 0.02
    future_tolerance: 0.5
  measurement_variance: [0.0025, 0.0025]   # (m/s)^2, (rad/s)^2 when a message has none
  covariance_floor: [0.0025, 0.0025]

# sensor_msgs/Imu angular velocity as the yaw rate, rotated from the mount into base_link.
# The floor covers the gyro's uncompensated bias (0.05 deg/s in the simulator).
imu:
  <<: *generic_defaults
  sensor:
    type: fusion_nodes/ImuSensor
    topic: imu/data
    model: yaw_rate
    base_frame: base_link
    expected_period: 0.01
    future_tolerance: 0.5
  measurement_variance: [1.0e-5]           # (rad/s)^2
  covariance_floor: [1.0e-5]

# sensor_msgs/NavSatFix: the antenna's position in the local ENU frame of `datum`, the map
# frame. The datum is the simulator's (sim.yaml gnss.datum), so that map is the world's frame.
gnss:
  <<: *generic_defaults
  sensor:
    type: fusion_nodes/NavSatFixSensor
    topic: gps/fix
    lever_arm: [0.0, 0.0]
    datum: [40.4509, -3.7275, 650.0]
    expected_period: 0.2
    future_tolerance: 0.5
  measurement_variance: [0.25, 0.25]       # m^2 when a fix has no covariance
  covariance_floor: [0.01, 0.01]
