# The environment models of the two-sonar robot (robot_sim/config/robots/two_sonar.yaml;
# test/environment_two_sonar.test): its sensor model is a table, defined here only. Keys as in
# fusion_core/config/environment_models.yaml (which documents each); the top-level values are
# that file's.
evidence_bound: 2.944439
occupied_threshold: 0.64
prior:
  occupied: 0.5
  forgetting:
    time_constant_s: 7200.0
    period_s: 1.0
sensors:
  # Two 30 degree sonars (full aperture): reliable near and on axis, less so far and at the
  # cone's edge; outside the cone uninformative.
  side_sonar:
    model: tabulated
    positive_reading: [0.7, 0.2]
    negative_reading: [0.2, 0.7]
    ranges_m: [0.0, 1.0, 2.0, 4.0]
    angles_deg: [0.0, 7.5, 15.0]
    hit:
      - [0.95, 0.90, 0.75]
      - [0.90, 0.86, 0.72]
      - [0.82, 0.78, 0.66]
      - [0.65, 0.62, 0.56]
    false_alarm:
      - [0.06, 0.10, 0.25]
      - [0.09, 0.12, 0.28]
      - [0.16, 0.19, 0.34]
      - [0.33, 0.36, 0.44]
    field_of_view_deg: 30.0
    forgetting:
      time_constant_s: 10.0
      period_s: 1.0
