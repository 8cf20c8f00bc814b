# robot_driver parameters (private namespace of the driver node/nodelet). Read by
# src/ros/driver_params.cpp; launch/driver.launch loads this file and sets the ports, the
# robot description and the beacon map from its arguments. The geometry, counts per
# revolution and rates come from robot.yaml, not from here.
#
# Strict: a value of the wrong type (a number given a word, an integer given 2.5, a flag
# given 1) stops the driver with an error naming the parameter; a key the driver does not
# know is a warning naming it. Each board section's `enabled: false` describes a robot
# without that board: the driver runs without it and reports it on /diagnostics.

robot_file: ""          # robot description (config/robot.yaml); set by the launch file
beacons_file: ""        # the world's beacons.yaml (emitter positions); set by the launch file;
                        # needed only with the beacon board
odom_frame: odom        # parent of base_link in odometry/wheel and its tf (REP-105)
publish_odom_tf: true   # broadcast odom -> base_link from the wheel odometry
frame_prefix: ""        # prepended to every frame id and joint name (tf_prefix style, e.g.
                        #   robot1/); the URDF takes the same (launch arg frame_prefix).
                        #   The sensor frames come from robot_state_publisher, not the driver.
pose_unobserved_variance: 1.0e6  # z, roll, pitch (and their rates) of odometry/wheel: planar robot
reconnect_period: 1.0   # s between attempts to reopen a missing or failed serial device
stale_periods: 5.0      # a device is stale (WARN) after this many of its periods without data
command_timeout: 1.0    # s a sonar service call waits for the board's acknowledgement
clock_sync_period: 2.0  # s between IDENT requests; their prompt answers synchronise board time
diagnostic_period: 1.0  # s between /diagnostics reports (diagnostic_updater)

# Board time: every board frame carries its measurement time on the board's clock. With
# use_board_time the driver maps it to ROS time (docs/robot_driver.md "Time"): the offset of
# the IDENT round trip with the smallest error bound, capped by the minimum (arrival - board
# time) over clock_window s, so stamps are measurement times, not arrival times.
# Off: stamp = arrival - receive_latency.
use_board_time: true
clock_window: 30.0      # s of one-way samples (arrival - board time) whose minimum bounds the offset
clock_max_round_trip: 0.05  # s; an IDENT answered later than this is a late sample, rejected
board_clock_is_ros_time: false  # true: the board clock counts ROS time (the simulator's
                        #   emulated boards, launch/simulated_robot.launch): stamps are the
                        #   board times, unwrapped near ros::Time::now(), with no estimate;
                        #   a compass '$' arrives no earlier than the encoder board's time
receive_latency: 0.0    # s, only used when use_board_time is false

encoders:               # motor / encoder board: HCTL-2020 counters, dynamos, wheel speeds
  enabled: true         # false: the robot has no such board (port not needed)
  port: /dev/robot/encoders
  baud: 115200          # the board protocol's default rate (doc/board_protocol.md)
  framing: 8N1
  speed_margin: 1.5     # a count step beyond wheels.max_speed x this is a glitch
  slack_counts: 4       # counts always tolerated (latch jitter, quantisation)
  dynamo_check: true    # also reject counts the dynamo speeds contradict (+-256 byte-read glitches)
  dynamo_tolerance: 0.3 # m/s the counts may lie outside the two bounding dynamo readings
  resync_after: 3       # consecutive glitches after which the counters are re-anchored
  variance_per_metre: 1.0e-4   # m^2 per m travelled, per wheel (1 cm std per metre; slip, radius)
  dynamo_speed_stddev: 0.01    # m/s, per wheel: the twist covariance of odometry/wheel
  command_rate: 10.0    # Hz at which wheel speed setpoints are sent (thesis: control every 0.5 s)
  cmd_vel_timeout: 0.5  # s without cmd_vel before the wheels are commanded to stop

compass:                # Azimuth 314AC, NMEA 0183; calibration in config/compass.yaml
  enabled: true         # false: the robot has no such board (port not needed)
  port: /dev/robot/compass
  baud: 4800            # NMEA 0183 default
  framing: 8N1
  talkers: [HC]         # accepted talker IDs (HC: magnetic compass); others are ignored, counted
  sentences: [HDG, HDM, HDT]   # accepted heading sentences; others are ignored, counted
  require_checksum: true       # NMEA 0183 v2+ makes it mandatory; false accepts sentences without
  latency: 0.0          # s between the heading's measurement and its sentence's '$' (the
                        #   compass has no clock: stamp = '$' arrival - latency); 0 in simulation
  yaw_stddev: 0.0175    # rad (1 deg): Table 6-1's compass R; the tenths of a degree are unreliable
  roll_pitch_variance: 1.0e6   # rad^2 in compass/imu: the compass does not measure them

sonar:                  # sonar board: 12-transducer belt, two turrets
  enabled: true         # false: the robot has no such board (port not needed)
  port: /dev/robot/sonar
  baud: 115200
  framing: 8N1
  pattern: circular     # belt observation pattern at start: front_only, circular, alternating
  max_range: 5.0        # m, belt range/power at start (within robot.yaml's 0.30-5 m)

beacons:                # beacon board: two receivers, the world's emitters
  enabled: true         # false: the robot has no such board (port not needed)
  port: /dev/robot/beacons
  baud: 115200
  framing: 8N1
  max_range: 30.0       # m; longer ranges are rejected as implausible
