# Environment fusion (thesis chapter 4): per-cell Bayesian network parameters.
# Read by fusion_core/environment/environment_models.h (loadEnvironmentModels); see
# docs/environment_fusion.md for the interpretations. Defaults reproduce the thesis robot.
#
# Numbers: `.inf` is YAML's infinity (disables a bound or a forgetting factor).

# Bound of each sensor's accumulated evidence |ln Lambda(+)/Lambda(-)| (thesis A.21 accumulation).
# The thesis gives no bound, but its reaction times after a long constant input (Fig 4-28: ~15
# readings for a weak change, ~2 for a strong one) need one. ln 19 = 2.944439 clamps the normalised
# accumulated lambda to [0.05, 0.95]. .inf = unbounded (Elfes mode).
evidence_bound: 2.944439

# Belief above which a cell is declared occupied (thesis 4.7.2 / Ch. 6: 0.64, experimental).
occupied_threshold: 0.64

# The cell node's a-priori information.
prior:
  # P(occupied) of a cell with no a-priori map (principle of indifference: 0.5).
  occupied: 0.5
  # Forgetting of the a-priori information (thesis 4.6.1.1): pi <- M_x pi every period_s, with
  # M_x = [[s, 1-s], [1-s, s]], s = exp(-period_s / time_constant_s) (eq. 4.25). The thesis's 4.6
  # examples use tau0 = 5.85 s at 0.3 s (M_x = [[0.95, 0.05], [0.05, 0.95]], eq. 4.26), which
  # forgets a loaded map in about 13 s; a map is loaded to serve a whole mission, so here
  # tau0 = 7200 s: a map's 0.8 / 0.2 priors are still 0.68 / 0.32 (occupied / free at the 0.64 /
  # 0.36 thresholds) after the robot's 30 min autonomy (App. C) unless sensors contradict them,
  # and fade over hours (global_map_test: AprioriMapOutlivesAMissionUnlessContradicted). A prior
  # of 0.5 is unaffected; time_constant_s: .inf disables it.
  forgetting:
    time_constant_s: 7200.0
    period_s: 1.0

# One entry per environment sensor (a sensing unit: the whole sonar ring is one sensor).
# model: sonar | vision | tabulated
#   sonar / vision (parametric, Fig 4-12-like): with g(r) = 1 / (1 + (r / half_range_m)^exponent)
#   and a(theta) = exp(-theta^2 / (2 angular_sigma^2)),
#     P(+|occupied) = 0.5 + (hit_near - 0.5) g a,   P(+|free) = 0.5 - (0.5 - false_alarm_near) g a.
#   So P(+|occ) > P(+|free) at every finite range and both -> 0.5 with distance. The defaults make
#   sonar more reliable than vision below ~5 m and vision better beyond (thesis 4.5.2); the thesis
#   gives these curves only as a plot, so the numbers are this implementation's choice.
#     hit_near            P(+|occupied) on axis at range 0, in (0.5, 1]
#     false_alarm_near    P(+|free) on axis at range 0, in [0, 0.5)
#     half_range_m        range at which the gap to 0.5 halves, > 0
#     exponent            steepness of the decay with range, > 0
#     angular_sigma_deg   off-axis angle at which the gap falls to exp(-1/2) of its axis value
#     field_of_view_deg   full aperture; cells outside get the uninformative CPT (0.5, 0.5)
#   tabulated (user-defined): ranges_m (strictly increasing, >= 0), angles_deg (off-axis magnitude,
#   strictly increasing, >= 0), hit and false_alarm tables [range][angle] of probabilities with
#   hit > false_alarm everywhere; bilinear interpolation, values held beyond the axes' ends;
#   optional field_of_view_deg (default 360).
# positive_reading   lambda_ext (lambda(occupied), lambda(free)) of a reading asserting an object;
#                    only the ratio matters. Thesis 4.5.3 uses (0.7, 0.2); 4.7.2 (real sonar) (0.8, 0.2).
# negative_reading   lambda_ext of a reading asserting no object (mirror of the positive one).
# forgetting         forgetting of this sensor's information (thesis 4.6.1.2): the normalised
#                    accumulated Lambda <- M_x Lambda every period_s, M_x as for the prior with this
#                    sensor's time_constant_s. Thesis Table 6-2: sonar ring measures every 1 s and
#                    forgets at 10 s, turrets 0.6 s / 20 s; read here as tau0 = 10 s / 20 s applied
#                    at the measuring period (the thesis does not say whether 10 s is tau0 or the
#                    forgetting period). time_constant_s: .inf disables it.
sensors:
  sonar_ring:
    model: sonar
    positive_reading: [0.7, 0.2]
    negative_reading: [0.2, 0.7]
    hit_near: 0.95
    false_alarm_near: 0.08
    half_range_m: 3.0
    exponent: 2.0
    angular_sigma_deg: 12.5   # half of the 25 deg sonar cone
    field_of_view_deg: 360
    forgetting:
      time_constant_s: 10.0
      period_s: 1.0
  sonar_turret:
    model: sonar
    positive_reading: [0.8, 0.2]
    negative_reading: [0.2, 0.8]
    hit_near: 0.95
    false_alarm_near: 0.08
    half_range_m: 3.0
    exponent: 2.0
    angular_sigma_deg: 12.5
    field_of_view_deg: 360
    forgetting:
      time_constant_s: 20.0
      period_s: 0.6
  vision:
    model: vision
    positive_reading: [0.7, 0.2]
    negative_reading: [0.2, 0.7]
    hit_near: 0.80
    false_alarm_near: 0.22
    half_range_m: 4.06        # with the sonar's 3 m: crossover at 4.99 m
    exponent: 2.0
    angular_sigma_deg: 30.0
    field_of_view_deg: 45.0   # per camera (thesis 4.7.3)
    forgetting:               # not in Table 6-2: disabled (few, slow images)
      time_constant_s: .inf
      period_s: 1.0
  # A planar laser scanner or a 3-D sensor's slice (fusion_nodes kinds laser_scan and
  # point_cloud): every bearing of the scan is the beam's own axis, so the reliability depends
  # on range only (the same at every angle, all round); precise near, fading to 20 m. Not from
  # the thesis (it had no laser): this implementation's choice, to be replaced by a scanner's
  # measured table.
  laser:
    model: tabulated
    positive_reading: [0.7, 0.2]
    negative_reading: [0.2, 0.7]
    ranges_m: [0.0, 5.0, 10.0, 20.0]
    angles_deg: [0.0, 180.0]
    hit:
      - [0.95, 0.95]
      - [0.90, 0.90]
      - [0.80, 0.80]
      - [0.60, 0.60]
    false_alarm:
      - [0.05, 0.05]
      - [0.08, 0.08]
      - [0.15, 0.15]
      - [0.35, 0.35]
    field_of_view_deg: 360
    forgetting:
      time_constant_s: .inf
      period_s: 1.0
