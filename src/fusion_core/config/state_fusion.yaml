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
  # G = dt * selection (appendix D), so G Q G^T grows with dt^2 (dt_squared, the thesis);
  # dt treats Q as a continuous white-noise density instead.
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
