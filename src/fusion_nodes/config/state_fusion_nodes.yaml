# The ROS state fusion (launch/state_fusion.launch, docs/state_nodes.md): one
# fusion_nodes/StateFusion node per state logical sensor, no fusion centre, and the selector.
# One top-level key per node (its private namespace under fusion/); `defaults` is merged into
# each node with YAML's merge key. The filter options shared by all (gates, epsilon, listen
# window, process model) are in state_filter.yaml (parameter filter_config, set by the launch).
# Units: SI, radians (REP-103); frames REP-105.
#
# Per node:
#   sensor/type            the logical sensor, a class of fusion_nodes/state_sensor_plugins.xml.
#                          Required.
#   sensor/topic           its input topic (each sensor has a default, below).
#   sensor/model           the measurement model, where the sensor offers a choice: ImuSensor
#                          compass (the lagged heading theta_c, default), yaw or yaw_rate (its
#                          angular velocity; layout velocity); PoseSensor pose (default) or
#                          position; OdometryTwistSensor body_velocity (default), speed or
#                          yaw_rate (layout velocity).
#   sensor/base_frame      ImuSensor: the robot's frame the mount is looked up in. Default base_link.
#   sensor/lever_arm       NavSatFixSensor: [x, y] of the antenna in base_link, m. Default [0, 0].
#   sensor/datum           NavSatFixSensor: [latitude_deg, longitude_deg, altitude_m] of the map
#                          origin (ENU, REP-105). Default: the first valid fix.
#   sensor/sampling_period s, fuse one reading per period (the thesis's "sampling period"
#                          command; SensorCommand SET_PERIOD changes it). 0: every reading. Default 0.
#   sensor/expected_period s, the sensor's own period; no reading for stale_periods of them is
#                          life cycle FAILED. Default 1.0.
#   sensor/stale_periods   default 5.
#   sensor/future_tolerance s, a reading stamped later than now + this is rejected (time
#                          synchronisation). Default 0.1; 0.5 below: under a simulated clock 10
#                          times faster than the wall, 10 ms of delivery delay is 0.1 s.
#   sensor/enabled         false: eliminated at start (SensorCommand ENABLE brings it in). Default true.
#   layout                 exchanged state layout: thesis_shared (appendix D variant A: every node
#                          carries and sends x, y, theta, theta_c, x_e, y_e), common (variant B and
#                          the unicycle: only x, y, theta sent) or velocity (x, y, theta, v, omega:
#                          robots whose odometry gives a twist). Every node of a network must use
#                          the same one; a contribution of another layout is refused and counted.
#                          Default thesis_shared.
#   measurement_variance   the fixed R's diagonal, one value per measured quantity (m^2, rad^2,
#                          (m/s)^2, (rad/s)^2). Required.
#   covariance             fixed (R = measurement_variance, the thesis; default) or reading (the
#                          message's own covariance; measurement_variance when it has none,
#                          counted in /diagnostics as "fixed R fallback").
#   covariance_override    [one variance per quantity, .nan keeps the message's] replaces chosen
#                          variances of a reading's covariance. Default none.
#   covariance_floor       [one minimum variance per quantity]: a driver reporting 0 does not make
#                          the filter overconfident. Default none.
#   process_noise          W per state: {x, y (m^2/s), theta, theta_c (rad^2/s), x_e, y_e (m^2/s),
#                          v (m^2/s^3), omega (rad^2/s^3)} as a density (filter_config
#                          noise_scaling: dt). Missing states: 0.
#   initial_pose           [x, y, yaw] in map, m and rad. Default [0, 0, 0].
#   start_pose_file        a simulator world.yaml: its start {x, y, yaw_deg} replaces
#                          initial_pose (the launch sets it from world:=). Default empty.
#   initial_variance       [var x, var y, var yaw]. Default [1000, 1000, 1000] (the thesis's P(0|0)).
#   augmented_variance     initial variance of theta_c, x_e, y_e. Default 1000.
#   assimilate_peers       false: a standalone node (own sensor only). Default true.
#   control/type           the control input u = (V, omega) every node predicts with: increment
#                          (fusion_msgs/OdometryIncrement, the driver's), odometry (the twist of a
#                          nav_msgs/Odometry), twist (geometry_msgs/Twist, e.g. cmd_vel: the
#                          thesis's demanded control) or none. Default increment.
#   control/topic          default odometry/increment.
#   link_name              this node's link in sim/faults (the simulator's link cuts); empty:
#                          ignore sim/faults. Default empty.
#   peer_timeout           s without a peer contribution: the estimate's status says ISOLATED. Default 2.
#   sensor_timeout         s without an own reading: status NO_SENSOR. Default 5.
#   diagnostic_period      s between /diagnostics and accounting reports. Default 1.
#   map_frame              frame of the estimates. Default map.
#   contributions_topic, estimates_topic, faults_topic: defaults contributions, estimates, sim/faults.

defaults: &defaults
  layout: thesis_shared
  initial_pose: [0.0, 0.0, 0.0]
  initial_variance: [0.25, 0.25, 0.05]
  augmented_variance: 0.25
  # Odometry-driven prediction: the process noise stands for the odometry's errors (slip,
  # wheel radius). Every node has the same W, so that each alone would be the centralized filter.
  # Values from test/state_fusion_mission.test (5 minutes, the simulator's systematic odometry
  # error, beacon outage): mean NEES 2.8 of 3 expected, 86 % of the poses within its 95 %
  # bounds; 4 times more W gives a covariance 2.5 times too large (mean NEES 1.2).
  # The odometer's biases x_e, y_e wander fast enough to absorb its drift.
  process_noise: {x: 0.0003, y: 0.0003, theta: 0.0002, theta_c: 0.0, x_e: 0.005, y_e: 0.005}
  control: {type: increment, topic: odometry/increment}
  peer_timeout: 2.0
  sensor_timeout: 5.0
  diagnostic_period: 1.0

# The encoders (the thesis's S3): the driver's odometry increments dead-reckoned into a pose,
# (not launched by default, state_fusion.launch odometry:=true: with control/type increment
# every node already predicts with these increments, and fusing them again counts them twice),
# z = (x + x_e, y + y_e, theta). One reading per 0.5 s (the thesis's Ch. 6 cycle): successive
# dead-reckoned poses are not independent, and R is per reading. R: the thesis's R_e = 0.2 I.
odometry:
  <<: *defaults
  sensor: {type: fusion_nodes/OdometryIncrementSensor, topic: odometry/increment,
           sampling_period: 0.5, expected_period: 0.05, future_tolerance: 0.5}
  measurement_variance: [0.2, 0.2, 0.2]
  link_name: odometry

# The compass (S1): sensor_msgs/Imu yaw (ENU), the lagged heading theta_c (tau = 4 s).
# R: sigma 3 deg, the simulator's 1 deg of noise plus the lab's magnetic disturbances (up to
# 5 and 12 deg near the column and the cabinet), which the filter does not model.
compass:
  <<: *defaults
  sensor: {type: fusion_nodes/ImuSensor, topic: compass/imu, model: compass,
           base_frame: base_link, expected_period: 1.0, future_tolerance: 0.5}
  measurement_variance: [0.0027]
  link_name: compass

# The ultrasonic beacons (S2): the four receiver-emitter ranges (robot.yaml's receivers, the
# world's emitters: robot_description_file and beacons_file are set by the launch). A set is
# the four ranges within set_window s; an emitter hidden by an obstacle leaves it incomplete
# (counted, not fused). R: the simulator's 0.02 m per range.
beacons:
  <<: *defaults
  sensor: {type: fusion_nodes/BeaconRangeSensor, topic: beacons/ranges, set_window: 0.1,
           expected_period: 1.5, future_tolerance: 0.5}
  measurement_variance: [0.0004, 0.0004, 0.0004, 0.0004]
  link_name: beacons
