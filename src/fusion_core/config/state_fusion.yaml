# Parameters of the state fusion: the distributed, asynchronous, validated EKF of thesis
# chapter 3 (fusion_core/state, loader: src/state/state_fusion_config.cpp).
# Defaults are the thesis's appendix D values. Where the thesis gives no value (digest 16)
# the choice is marked OPEN and explained. Units: SI, angles in radians, REP-103 (theta CCW
# from the map x axis).

# Appendix D offers two models (9 and 10 of the digest):
#   shared      variant A: every node and the centralized filter carry the same 6 states
#               (x, y, theta, theta_c, x_e, y_e) and exchange all 6 (direct comparison with
#               the centralized filter);
#   per_sensor  variant B: each node carries (x, y, theta) plus its own sensor's states and
#               only (x, y, theta) is exchanged.
# OPEN: the thesis does not say which one produced its figures and tables; shared is used
# because its results are the ones compared with the centralized filter.
model_variant: shared

process:
  compass_time_constant: 4.0       # tau, s (3.81)
  # Compass lag row of F. The printed [0 0 1/tau -1/tau] is the continuous-time row (digest
  # 10.3.2); euler = [0 0 dt/tau 1-dt/tau] ("modelo de primer orden"), exact = exponential,
  # literal = as printed (reproduction only: it makes the compass prediction meaningless).
  compass_discretisation: euler
  # Odometer bias rows of F: random_walk = identity (3.82); literal = zero rows as printed.
  bias_model: random_walk
  # G = dt * selection (appendix D), so G Q G^T grows with dt^2 (dt_squared, the thesis:
  # keep it to reproduce the chapter-3 tables); dt treats Q as a continuous white-noise
  # density added once per interval; integrated integrates the density through the model
  # over every segment (then Q is in state unit^2 / s, the compass lag uses the exact
  # exponential, and the covariance does not depend on how often a node predicts; see
  # robot.process.noise_scaling). Both dt forms depend on the call rate.
  noise_scaling: dt_squared
  initial_variance: 1000.0         # P(0|0) = 1000 I, x(0|0) = 0 (D.23-D.24)
  # OPEN: process noise of the nodes in the shared (variant A) model. per_sensor = each node
  # its own sensor's Q/G as listed in appendix D (the default: it gives the bounded beacon
  # node of Fig. 3-12, since the compass and odometer nodes add no x, y noise and the beacon
  # node keeps the odometer bias); centralized = every node uses the centralized filter's Q
  # (below), the reading under which the thesis's "equal to the centralized filter when
  # every datum is validated" (L1876) holds exactly. Variant B always uses per-sensor noise.
  shared_model_noise: per_sensor

validation:
  # OPEN: no gamma, confidence or dof in the thesis. dof = dim z (dim of the contribution's
  # H for external tests); the confidence is the chi-square quantile used as gamma.
  internal_confidence: 0.99
  external_confidence: 0.99
  # new = the thesis's test (3.56-3.58); rao = Rao's (3.48-3.49); rao_simplified = (3.51)
  # covariance; none = accept everything.
  external_method: new
  # Rao's S is singular for sensors that see fewer quantities than states (the compass):
  # accept = assimilate such contributions unvalidated, reject = drop them (both counted).
  rao_untestable: accept

timing:
  # OPEN: epsilon, the assimilation interval of 3.61-3.63: data within +-epsilon of the last
  # update are assimilated together without prediction. 10 ms: below the 0.1 s sensor period
  # and above the sensors' sampling jitter of the experiments.
  epsilon: 0.01
  # OPEN: t_accept (tacepta, Fig. 3-4): a physical reading older than its request by more
  # than this is rejected; a younger one is used.
  accept_delay: 0.02
  # How a late reading within t_accept is stamped: request (the thesis: "its time is taken
  # as the request instant") or observation (its own stamp).
  late_reading_stamp: request
  # OPEN: Delta t_i, the listen window after a node's own observation before it assimilates
  # what it received (Fig. 3-3).
  listen_window: 0.05
  # Extension (not in the thesis): s, a received contribution stamped later than the
  # receiver's clock (the time the nodelet passes with it) by more than this is rejected and
  # counted per sender (`future`); a sender with a wrong clock must not pull the estimate
  # ahead. 0.5 s is well above the network delays and sensor jitter of a ROS system.
  future_tolerance: 0.5

selection:
  # The thesis adopts min_det (3.5.3); bhattacharyya = distance to the mean of the estimates
  # (OPEN: the reference covariance is the covariance of the mixture of the estimates).
  rule: min_det
  max_age: 1.0                     # s, an older estimate is not a candidate

centralized:
  # OPEN: appendix D gives per-sensor Q only. sum = the sum of the three nodes' G Q G^T;
  # beacon / compass / odometer = that node's.
  process_noise: sum

# Per sensor: R (variances, diagonal) and the process noise of its node: Q entries keyed by
# the state G puts them on (G = dt * selection, appendix D). With the compass R = pi/180
# literal (digest 10.3.8: sigma = 7.6 deg; pi/180 may have meant sigma = 1 deg).
sensors:
  compass:                         # S1, H = [0 0 0 1 (0 0)], z = theta_c
    measurement_variance: [0.017453292519943295]
    process_noise: {theta: 20.0}
  beacon:                          # S2, H = [I3 | 0], z = (x, y, theta)
    # pose = the thesis's pre-trilaterated (x, y, theta); ranges = the four receiver-emitter
    # ranges (nonlinear, linearised pseudo-measurements for the peers).
    model: pose
    measurement_variance: [0.01, 0.01, 0.01]
    range_variance: 0.0004         # m^2, ranges model
    receivers: [[0.0, 0.3], [0.0, -0.3]]      # m, body frame (appendix C: on the robot's sides)
    emitters: [[0.5, 9.5], [9.5, 9.5]]        # m, map frame (as in a world's beacons.yaml)
    emitter_height: 0.0            # m above the receivers
    process_noise: {x: 14.0, y: 14.0, theta: 4.0}
  odometer:                        # S3, z = (x + x_e, y + y_e, theta)
    measurement_variance: [0.2, 0.2, 0.2]
    # Digest 10.3.4: G_e as printed in D.46: x_e and y_e get var 8, theta var 2.
    process_noise: {theta: 2.0, x_e: 8.0, y_e: 8.0}

# Robots other than the thesis's (any ROS robot with standard messages): one node per logical
# sensor, all in one state layout, built by fusion_core/state/node_factory.h. Not used by the
# chapter-3 experiments.
robot:
  # unicycle = (x, y, theta); the odometry twist (or cmd_vel) is the control input
  #            (addControl), the measurements are planar_pose, yaw and gnss_position.
  # velocity = (x, y, theta, v, omega); speed and yaw rate are states (random walks), so
  #            body_velocity (an odometry twist) and yaw_rate (a gyro) are measurements too.
  # Contributions carry their layout; a node rejects and counts those of another one.
  state_layout: unicycle
  process:
    # integrated (default): the covariance does not depend on the call rate (see above);
    # dt_squared / dt: the thesis's forms.
    noise_scaling: integrated
    # White-noise densities W per state, unit^2 / s: x, y (m^2/s, wheel slip), theta
    # (rad^2/s), v (m^2/s^3, acceleration), omega (rad^2/s^3). v and omega: velocity layout.
    noise_density: {x: 0.0, y: 0.0, theta: 0.0, v: 0.25, omega: 0.25}
    # Unicycle layout: noise density of the control input, speed (m^2/s) and turn rate
    # (rad^2/s), entering through B = df/du.
    control_noise_density: {speed: 0.01, turn_rate: 0.01}
    # P(0) per state (m^2, rad^2, (m/s)^2, (rad/s)^2). The start is the odom origin; raise x,
    # y and theta (e.g. 1000) when an absolute sensor (GNSS) must find the robot.
    initial_variance: {x: 1.0, y: 1.0, theta: 1.0, v: 1.0, omega: 1.0}
  # Per measurement model: variance = the fixed R (diagonal, one per component of the full
  # model); covariance = reading (use the message's covariance, every standard ROS message
  # has one; the fixed R if a reading has none, counted) or fixed; override = one variance
  # per component replacing the reading's (.nan keeps it; an overridden component loses its
  # correlations); floor = the smallest variance per component (a driver reporting 0 would
  # make the filter overconfident). A covariance that is not positive definite after
  # override and floor rejects the reading (counted, diagnosed).
  measurements:
    planar_pose:      # any subset of (x, y, yaw): m^2, m^2, rad^2 (PoseWithCovariance, Odometry pose)
      variance: [0.01, 0.01, 0.01]
      covariance: reading
      override: []
      floor: [1.0e-6, 1.0e-6, 1.0e-6]
    yaw:              # rad^2 (an IMU's orientation, a compass without lag)
      variance: [0.01]
      covariance: reading
      override: []
      floor: [1.0e-6]
    yaw_rate:         # (rad/s)^2 (an IMU's angular_velocity.z); velocity layout
      variance: [1.0e-4]
      covariance: reading
      override: []
      floor: [1.0e-8]
    body_velocity:    # speed (m/s)^2, yaw rate (rad/s)^2 (an Odometry twist); velocity layout
      variance: [0.01, 0.01]
      covariance: reading
      override: []
      floor: [1.0e-6, 1.0e-8]
    gnss_position:    # east, north, m^2 (NavSatFix position_covariance, ENU)
      variance: [4.0, 4.0]
      covariance: reading
      override: []
      floor: [0.01, 0.01]
  # Datum of the local ENU frame (= the map frame) of GNSS fixes: first_fix, or
  # [latitude deg, longitude deg, altitude m] (WGS-84).
  gnss_datum: first_fix
