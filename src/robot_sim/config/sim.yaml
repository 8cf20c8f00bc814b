# robot_sim parameters (read by robot_sim_core's loadSimConfig and by the robot_sim node).
#
# The robot's geometry, the sensors' placement, ranges, cones and measurement rates are not
# here: they come from robot_driver/config/robot.yaml, which the driver reads too (the rates
# there are Table 6-2's periods). This file holds what only a simulator needs: the noise on
# the truth side of every device, timing offsets, cameras, the scripted route and the node.
# Units are SI, angles in degrees where a key ends in _deg. Where the thesis gives a figure
# it is cited; "choice" marks a value the thesis leaves open.

seed: 1                     # every noise stream derives from it: same seed, same run
physics_step: 0.01          # s; motor response and noise update at this step; readings are
                            # taken at their exact instants in between
truth_rate: 50.0            # Hz of sim/ground_truth and the map -> truth/base_link transform

motion:
  motor_time_constant: 0.15       # s, response of the speed-stabilised motors (choice)
  speed_noise_stddev: 0.005       # m/s, wheel speed noise while turning, Gauss-Markov (choice)
  speed_noise_correlation_time: 0.5  # s
  slip_mean: 0.0                  # fraction of the rim speed lost on the ground (choice)
  slip_stddev: 0.01               # 1 % slip noise per wheel (choice)
  slip_correlation_time: 2.0      # s
  # Systematic odometry error: the true robot differs from robot.yaml's geometry, which the
  # driver's dead reckoning uses, so odometry drifts as on a real robot (1.0: none). A wheel's
  # effective radius is off by tenths of a percent to a percent (tyre wear, load, tolerance),
  # the contact points' spacing by one or two (tyre width); Borenstein's UMBmark measures such
  # errors on real robots (choice within those ranges).
  radius_scale_left: 0.995        # true / nominal effective radius of the left wheel
  radius_scale_right: 1.007       # of the right wheel
  track_scale: 1.015              # true / nominal distance between the contact points
  blocked_wheel_spin: 0.5         # pushing against an obstacle, the wheels spin on the floor
                                  #   at this fraction of their driven speed: the encoders
                                  #   count, the robot does not move (0: stall; choice)
  command_timeout: 1.0            # s without a command stops the wheels (6.2.2 watchdog)

wheel_board:                # HCTL-2020 counters and dynamos, one frame
  phase: 0.025              # s, instant of the first reading (all > 0: ROS time 0 is "unset")
  dynamo_stddev: 0.005      # m/s; App. C: "precisely" (choice)
  dynamo_scale_error: 0.0   # fraction
  glitch_probability: 0.0   # per reading, one counter bit flips (exercises glitch detection)

compass:                    # Azimuth 314AC; lag tau from robot.yaml (4 s, eq. 3.81)
  phase: 0.13
  noise_stddev_deg: 1.0     # App. D R_c = pi/180 and Table 6-1's 0.0175 rad, read as a
                            # standard deviation (Ch. 3: an error "of one or two degrees")
  resolution_deg: 0.1       # App. C
  # The installed compass's deviation: the deviation_table of this driver-format file
  # (relative to this one), which the driver is given too in simulation.
  calibration_file: compass.yaml

beacons:                    # receivers and rate from robot.yaml (sigma 0.02 m, T = 1.5 s)
  phase: 0.37
  max_range: 15.0           # m; the thesis shows a limited range, no figure (choice)
  emitter_clearance: 0.15   # m; obstacle cells this near an emitter do not hide it (wall mounts)

sonar:                      # belt and turrets; cones, ranges and rates from robot.yaml
  belt_phase: 0.05
  pattern: circular         # circular, front_only or alternating; the driver may change it
  # dead_zone: 0.6          # m; default robot.yaml sonar_belt.min_range (0.30); 0.6 is the
                            #   long-range mode of 6.3.3.2. An obstacle nearer than it is
                            #   reported "too close" (echo, range 0; the driver: -Inf)
  critical_angle_deg: 20.0  # a plane seen further off its normal reflects away (Leonard; choice)
  # Echo amplitude, dB above the receiver's threshold (docs/simulator.md "Sonar"): an echo is
  # heard when echo_snr_1m_db - spreading_db_per_decade log10(r) - absorption_db_per_m 2 (r - 1)
  # - beam_edge_loss_db (off-axis / half cone)^2 (- diffuse_loss_db) + N(0, fluctuation) > 0.
  echo_snr_1m_db: 30.0          # a plane on the axis at normal incidence, 1 m (choice: a wall
                                #   on the axis is heard to 5 m, 97 % at 5 m)
  spreading_db_per_decade: 20.0 # geometric spreading, dB per decade of range (a plane mirror)
  absorption_db_per_m: 1.3      # air at 40 kHz, 20 C, 50 % humidity, per metre of path
  beam_edge_loss_db: 20.0       # two-way beam pattern loss at the nominal cone's edge
                                #   (robot.yaml field_of_view / 2), Gaussian in the angle
  diffuse_loss_db: 6.0          # corners, edges and posts return less than a plane (choice)
  amplitude_fluctuation_db: 3.0 # pulse-to-pulse standard deviation (air turbulence; choice)
  range_stddev: 0.01        # m (choice)
  range_stddev_per_metre: 0.01  # extra m per m of range (choice)
  miss_probability: 0.01    # echo lost to interference, beyond the amplitude model (choice)
  spurious_probability: 0.02  # false echo, uniform over the range (choice; 6.3.3.1)
  surface_window_cells: 2   # half-size of the window that fits wall directions (5 x 5 cells)
  corner_eigen_ratio: 0.4   # fits less elongated than this reflect diffusely (corners, posts)

turrets:
  # phases: [0.05, 0.35]    # s, one per turret of robot.yaml; default: evenly spread over
                            #   the period from 0.05 s (front 0.05, rear 0.35: half apart)
  turn_rate_deg: 180.0      # deg/s of the steppers (choice)
  missed_step_probability: 0.0  # per step; resetting the turret clears the error

cameras:                    # the vision sensor's stereo pair (4.7.3: 45 degrees per camera)
  phase: 0.21
  # The image model of each camera of robot.yaml's cameras (by name; that file places them).
  units:
    - {name: left, fov_deg: 45.0, width: 320, height: 240, rate: 1.0, max_range: 15.0,
       noise_stddev: 2.0, depth: true}
    - {name: right, fov_deg: 45.0, width: 320, height: 240, rate: 1.0, max_range: 15.0,
       noise_stddev: 2.0, depth: true}

# A generic robot's sensors, not the thesis's: to test the fusion on the messages any ROS robot
# gives (docs/simulator.md "Generic IMU and GNSS"). Off by default; the launch's imu:=true and
# gnss:=true (node parameters ~imu, ~gnss) enable them over this file. Both publish in direct
# and pty mode, and their mounts as static transforms base_link -> frame (frame prefix applied).
imu:                        # sensor_msgs/Imu on imu/data: orientation and gyro, no accelerometer
  enabled: false
  frame: imu_link
  rate: 100.0               # Hz
  phase: 0.005              # s, instant of the first reading
  position: [0.0, 0.0, 0.2] # m, imu_link's origin in base_link
  roll_deg: 180.0           # the mount, fixed axes x, y, z as URDF rpy: upside down and
  pitch_deg: 0.0            #   turned left, to test rotated mounts (choice)
  yaw_deg: 90.0
  gyro_noise_density_deg: 0.01    # deg/s/sqrt(Hz), white (angle random walk 0.6 deg/sqrt(h));
                                  #   per reading sigma = density x sqrt(rate) = 0.1 deg/s
  gyro_bias_deg: [0.0, 0.0, 0.05] # deg/s, constant, in imu_link's axes (not in the covariance)
  roll_pitch_stddev_deg: 0.5      # white noise of the orientation's roll and pitch
  yaw_stddev_deg: 1.0             # white noise of its yaw
  yaw_drift_rate_deg: 0.005       # deg/s, a constant yaw drift (18 deg/h, a MEMS AHRS without
                                  #   magnetometer; choice); not in the covariance, as on a
                                  #   real device: the covariance holds the white parts only

gnss:                       # sensor_msgs/NavSatFix on gps/fix, status STATUS_FIX
  enabled: false
  frame: gps_link
  rate: 5.0                 # Hz
  phase: 0.1                # s
  position: [0.0, 0.0, 0.6] # m, the antenna in base_link (lever arm)
  datum:                    # the WGS-84 point of the map frame's origin; map x east, y north
    latitude: 40.4509       # deg (Madrid, Ciudad Universitaria; choice)
    longitude: -3.7275      # deg, east positive
    altitude: 650.0         # m above the ellipsoid
  horizontal_stddev: 0.5    # m, white, east and north each (an SBAS-aided fix; choice)
  vertical_stddev: 1.0      # m, white; position_covariance is diag(h^2, h^2, v^2) ENU, known

route:                      # built-in waypoint follower for the world's route
  enabled: true
  control_period: 0.1       # s (the real robot: 0.5 s, 6.3.1)
  arrival_tolerance: 0.15   # m
  turn_in_place_deg: 35.0   # larger heading errors stop and turn first
  heading_gain: 2.0         # rad/s per rad
  max_yaw_rate: 1.5         # rad/s
  slow_down_distance: 0.6   # m before a stop
  min_speed: 0.08           # m/s while approaching a stop

# Logical-sensor nodes whose network link a fault may cut (the fusion nodes' names).
links: [odometry, compass, beacons, dynamos, sonar_belt, turrets, vision]

node:                       # the ROS node only
  output: direct            # direct: publish the driver's topics; pty: drive the board emulators
  real_time_factor: 1.0     # simulated seconds per wall second; 0 runs as fast as it can
  clock_step: 0.01          # s of simulated time per /clock message and loop turn
  duration: 0.0             # s of simulated time, then the node exits; 0: until shut down
  device_dir: /tmp/robot_sim  # pty mode: links <device_dir>/<board> to the emulators' ptys
  compass_handoff: 0.05     # s of wall time, pty mode: before each compass sentence the encoder
                            #   board announces the time and the clock waits (at most this)
                            #   until the driver read both, so that the '$' is stamped with its
                            #   measurement instant (the compass has no board clock); 0: off
