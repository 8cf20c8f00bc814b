# Parameters of the environment fusion nodelets (thesis chapter 4; docs/environment_nodes.md,
# "ROS adapters"). launch/environment_fusion.launch loads this file in the root namespace: each
# top-level key is a node's private namespace: `environment_fusion` that of
# fusion_nodes/EnvironmentFusion; `environment_sonar_belt`, `environment_turrets` and
# `environment_vision` those of the fusion_nodes/EnvironmentSensor nodelets.
# The algorithms' parameters are fusion_core's, in two files the launch file passes to every
# node: `models_file` (config/environment_models.yaml: sensor models, reading likelihoods,
# forgetting factors, evidence bound, default prior, occupied threshold) and `map_config`
# (config/environment_map.yaml: grid resolution and origin, evidence geometry, export mode,
# a-priori map probabilities, OctoMap layer). Here are only the ROS-side choices.

environment_fusion:
  frame_id: map              # frame of every map output (REP-105 world frame)
  # A-priori map: `prior_file` (a map_server PGM + YAML) if set, else the latched `prior_map`
  # topic (the simulator's); its cells become priors as map_config's prior_map says. Evidence
  # of a resolution other than map_config's grid.resolution is rejected.
  prior_file: ""
  prior_topic: prior_map
  # s of ROS time between two applications of the prior forgetting (models_file's
  # prior.forgetting; the result does not depend on this period, only its granularity).
  prior_forgetting_period: 1.0
  # Outputs, in the node's private namespace (environment_fusion/...; `map` itself is left to
  # map_server or a SLAM node; remap e.g. environment_fusion/map:=map to feed amcl):
  # `~map` (latched, full; map_server's trinary mode by default: map_config's
  # map.export_mode, the thresholds the models' occupied threshold and map.free_threshold) and
  # `~map_probability` (the belief in percent) every map_period s, their changed cells
  # (`~map_updates`, `~map_probability_updates`) every update_period s, `~octomap_binary` and
  # `~octomap_full` (with the beliefs) every octomap_period s; s of ROS time, 0 disables one.
  # `~static_map` (nav_msgs/GetMap) returns `~map` now.
  map_period: 2.0
  update_period: 0.5
  octomap_period: 5.0
  # A sensor that sends nothing for sensor_timeout s is reported STALE in the diagnostics; its
  # last evidence stays in the map (thesis Case I: a failed sensor simply sends nothing and the
  # others go on), unless drop_silent_sensors is true, which withdraws it after the timeout.
  sensor_timeout: 10.0
  drop_silent_sensors: false
  # The network's judgement of each sensor (fusion_core sensor_agreement.h), one status per
  # sensor on /diagnostics ("<node>: sensor <name>"; ERROR = contradicts the rest of the
  # network). Each cell a sensor reports is compared with the prior times the other sensors'
  # messages where both are confident (|log ratio| >= agreement_confident_log_ratio, no unit;
  # 0.5754 = ln(0.64/0.36), an opinion that alone would pass the occupied / free threshold):
  # where the rest says occupied the sensor hits or misses, where it says free the sensor
  # agrees or raises a false alarm (thesis Table 4-1's errors, judged against the network).
  # Only cells whose message is new or moved by agreement_min_message_change (log ratio) are
  # compared, not those a patch re-sends because the sensor's slow forgetting touched them.
  # Counts are remembered with agreement_time_constant_s (s); each kind is judged after
  # agreement_min_cells compared cells (count, decayed); a sensor is flagged when its miss or
  # false-alarm share exceeds agreement_contradiction_threshold (fraction; on the corridor
  # mission the healthy belt misses up to ~33 %, the turrets ~5 %, a biased or stuck belt
  # ~80 %). A sensor all of whose compared cells of one kind turn contradictory is flagged
  # within time_constant ln(1/(1-threshold)) = 3.5 s (sensor_agreement_test); the belt reading
  # 0.6 m long or stuck within 8 s (3 s and 5 s measured; test/environment_sensor_judgement.test).
  agreement_confident_log_ratio: 0.5754
  agreement_time_constant_s: 5.0
  agreement_min_message_change: 0.1
  agreement_min_cells: 30.0
  agreement_contradiction_threshold: 0.5
  # Robot path for rviz (`~robot_path`, nav_msgs/Path): the pose source's frame, sampled every
  # path_period s (0 disables it) when it moved 2 cm; at most path_max_poses poses (count),
  # the oldest tenth dropped when full (2000 at 0.5 s: the last 1000 s or more).
  path_frame: truth/base_link
  path_period: 0.5
  path_max_poses: 2000
  # The planner's local map (`~local_map`, nav_msgs/OccupancyGrid in frame_id, `~map`'s mode):
  # a local_map_size m square (thesis Ch. 6: 2.5 m, i.e. 25 cells at 10 cm; rounded to an odd
  # cell count so the robot's cell is the centre one) centred on path_frame's position, cells
  # the map does not hold -1; published every local_map_period s of ROS time (0 disables it).
  local_map_size: 2.5
  local_map_period: 0.5

# One logical environment sensor per node (thesis 4.5.1: "always one per sensor; the whole
# ultrasonic ring counts as one sensor").
#   model            key under `sensors:` in fusion_core's models file
#   kind             sonar (sensor_msgs/Range topics), vision (a depth image, 32FC1 in m or
#                    16UC1 in mm), laser_scan (a sensor_msgs/LaserScan) or point_cloud (a
#                    horizontal slice of a sensor_msgs/PointCloud2); the last three go through
#                    the range-scan evidence (fusion_core scan_evidence.h)
#   range_topics     the transducers of the logical sensor
#   pose_frame       the robot's pose in `map_frame`: truth/base_link (the simulator's ground
#                    truth) until the state fusion publishes map -> base_link; the sensor frames
#                    hang off base_frame (the driver's tf), so the sensor's pose is
#                    map -> pose_frame composed with base_frame -> sensor frame
#   publish_period   s between two CellEvidence messages (the changed cells since the last)
#   max_stamp_age    s; a reading older than this (against ROS time) is rejected as stale
#   future_tolerance_s  s; a reading stamped further ahead of ROS time is rejected as future
#                    (default 2.0: through the driver at 10x real time the belt's readings
#                    arrive up to ~0.25 s ahead of this node's /clock; a sensor computer's
#                    clock offset adds to it). Within it a reading waits for its transforms
#   tf_wait          s of ROS time past its stamp a reading waits for its transforms before it
#                    is rejected (no transform); waiting readings never block the others
#   max_pending      count of readings waiting for transforms at most (default 50); beyond it the
#                    oldest is dropped. Every rejection is counted by reason in /diagnostics and
#                    in the SensorStatus message
#   min_range_m, max_range_m  m, the range limits of a scan (vision, laser_scan, point_cloud;
#                    default map_config's vision min_range / max_range); a laser's own
#                    range_min / range_max narrow them; a range beyond is no echo. A Range
#                    carries its own limits and field of view: one wider or longer than the
#                    sensor model's reliability table extends the table (counted,
#                    "reliability table extensions")
#   silence_timeout  s without any reading after which the sensor reports LIFECYCLE_FAILED
#   range_sensors    belt or turrets: the Range topics of every belt transducer or every turret
#                    receiver of robot_file (robot.yaml, set by the launch file); or
#   range_topics     the Range topics, listed
#   sweep_deg        per turret name of robot_file: angles (deg from the turret's zero step) it
#                    sweeps back and forth, one step every sweep_period s, through turret_service
#                    (the driver's fusion_msgs/TurretCommand); one angle: pointed once; unset:
#                    left where it is
# Overrides of fusion_core's values for this sensor (unset: fusion_core's):
#   forgetting_time_constant  s, tau0 of the sensor-information forgetting (<= 0: off), applied
#                    every period_s of the model. Explained by fusion_core's
#                    map_building_test.cpp (SensorForgettingClearsATrailFreeSpaceCannot), which
#                    reads these values: where later readings see no echo (open space; no echo is
#                    no evidence here) free space never clears a moving obstacle's trail, the
#                    thesis's sensor forgetting does (4.6). The models file's Table 6-2 values
#                    (tau0 10 s belt, 20 s turrets) clear it in seconds but also lose a wall not
#                    re-seen for a minute (the thesis: "for map building the forgetting must be
#                    slower"). 600 s / 1200 s (60 times Table 6-2, its 1:2 ratio) keep a wall seen
#                    from the 3 m mapping range above 0.64 for the 72 s corridor mission and clear
#                    a trail within 10 minutes; free space clears trails where it is seen sooner.
#   forgetting_interval  s of ROS time between two applications of that forgetting (0: every
#                    publish_period). Each application changes, and so re-sends, every cell of
#                    the local map; the result does not depend on the interval (only its
#                    granularity), so with the slow mapping values it is applied every 10 s.
#   no_echo_is_free  whether a reading without echo (+Inf, REP 117) clears its cone up to
#                    max_range. The sonar misses a plane seen more than ~20 deg off its normal
#                    (specular reflection): along a corridor the 45-degree transducers see no
#                    echo from the walls beside them, and a free no-echo cone would erase
#                    those walls. false: no echo is no evidence.
#   sensor           the logical sensor's name in CellEvidence, SensorStatus and diagnostics
environment_sonar_belt:
  sensor: sonar_belt
  model: sonar_ring
  kind: sonar
  # The Range topics of every belt transducer of the robot's description (~robot_file,
  # robot.yaml, set by environment_fusion.launch); or list them: range_topics: [sonar/...].
  range_sensors: belt
  map_frame: map
  pose_frame: truth/base_link
  base_frame: base_link
  publish_period: 0.5
  max_stamp_age: 3.0
  tf_wait: 1.0
  silence_timeout: 5.0
  forgetting_time_constant: 600.0   # s; see forgetting_time_constant above (map_building_test)
  forgetting_interval: 10.0
  no_echo_is_free: false
  arc_thickness: 0.2
  mapping_range: 3.0
  far_echo_is_free: false
environment_turrets:
  sensor: turrets
  model: sonar_turret
  kind: sonar
  range_sensors: turrets  # every receiver of every turret of robot.yaml
  map_frame: map
  pose_frame: truth/base_link
  base_frame: base_link
  publish_period: 0.5
  max_stamp_age: 3.0
  tf_wait: 1.0
  silence_timeout: 5.0
  forgetting_time_constant: 1200.0  # s; see forgetting_time_constant above (map_building_test)
  forgetting_interval: 10.0
  no_echo_is_free: false
  arc_thickness: 0.2
  mapping_range: 3.0
  far_echo_is_free: false
  # The belt looks mostly forward (7 of 12 transducers): the turrets look sideways, sweeping
  # 30 degrees either side of the perpendicular (front turret left, rear turret right: its zero
  # step looks backwards), one step per reading (Table 6-2: 0.6 s).
  sweep_deg:
    turret_front: [60, 90, 120]
    turret_rear: [60, 90, 120]
  sweep_period: 0.6
  turret_service: sonar/turret_command
# The vision sensor (not started by default: environment_fusion.launch vision:=true).
#   depth_topic / camera_info_topic  the simulator's 32FC1 depth image and its intrinsics
#   rows             central rows averaged into one range scan (the 2-D map's slice)
#   column_step      use every n-th column (one bearing each)
environment_vision:
  sensor: vision
  model: vision
  kind: vision
  depth_topic: camera/left/depth/image_raw
  camera_info_topic: camera/left/camera_info
  rows: 5
  column_step: 4
  map_frame: map
  pose_frame: truth/base_link
  base_frame: base_link
  publish_period: 1.0
  max_stamp_age: 3.0
  tf_wait: 1.0
# A laser scanner (not started by default: environment_fusion.launch laser:=true). Its model
# is a key of models_file (`laser`: the same reliability at every bearing, all round).
#   scan_topic       the sensor_msgs/LaserScan topic; its frame hangs off base_frame
environment_laser:
  sensor: laser
  model: laser
  kind: laser_scan
  scan_topic: scan
  max_range_m: 8.0
  map_frame: map
  pose_frame: truth/base_link
  base_frame: base_link
  publish_period: 0.5
  max_stamp_age: 3.0
  tf_wait: 1.0
  silence_timeout: 5.0
# A 3-D sensor's point cloud (not started by default: environment_fusion.launch cloud:=true):
# the points between slice_min_height_m and slice_max_height_m (m above base_frame) become a
# planar scan from the cloud frame's origin, slice_beams bearings over +-slice_half_span_deg
# (deg) of the cloud frame's x axis, each the nearest point's distance.
#   cloud_topic      the sensor_msgs/PointCloud2 topic (float32 or float64 fields x, y, z)
environment_cloud:
  sensor: cloud
  model: laser
  kind: point_cloud
  cloud_topic: points
  slice_min_height_m: 0.1
  slice_max_height_m: 1.0
  slice_beams: 360
  slice_half_span_deg: 180.0
  max_range_m: 8.0
  map_frame: map
  pose_frame: truth/base_link
  base_frame: base_link
  publish_period: 0.5
  max_stamp_age: 3.0
  tf_wait: 1.0
  silence_timeout: 5.0
