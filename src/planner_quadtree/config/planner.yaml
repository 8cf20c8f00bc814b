# Parameters of the quadtree planner, navigator and motor control (thesis 5.3.2-5.3.4).
# Read by planner_quadtree's core (loadPlannerParameters, src/core/config/); every key must be
# present and known. Defaults are the thesis's values where it gives one (marked "thesis"),
# otherwise our choice (marked [I], see docs/planner.md). Units: SI (m, s, rad).

quadtree:
  occupied_threshold: 0.64   # belief above which a cell is Occupied (thesis 6.3.3.1)
  free_threshold: 0.64       # belief at or below which a cell is Free; between: Unknown
  unknown_as: mixed          # unknown cells make a cell Mixed or Full: mixed | full
  min_cell_size: 0.1         # m, smallest cell of the tree (thesis: the 10 cm grid cell)
  refined_cell_size: 0.1     # m, smallest cell where the path asks for refinement [I]

roadmap:
  robot_size_x: 0.65         # m, X_robot of eq. 5.8 (thesis App. C: 65 x 65 cm)
  robot_size_y: 0.65         # m, Y_robot of eq. 5.8
  footprint_visibility: true # true: the robot's square sweeps the segment (exact, safe);
                             # false: the thesis's bare segment test (eq. 5.9) [I]
  search: astar              # astar | dijkstra (the thesis's search)

refinement:
  path_distance: 0.5         # m, Mixed cells this close to the path are split [I]
  keep_radius: 1.0           # m, never within this distance of the robot (5.3.3.2) [I]

local_planner:
  window_size: 2.5           # m, side of the window centred on the robot (thesis 6.2.1)
  safety_radius: 0.5         # m, zone around a new obstacle whose path nodes are replanned [I]

safety_zones:
  safety_radius: 1.0         # m, safety circle; leaving it asks for a new local map [I]
  corridor_half_width: 0.15  # m, manoeuvre corridor beyond the robot's half size [I]

navigator:
  max_speed: 0.1             # m/s, the real robot's speed (thesis 6.3.3.2)
  lookahead_min: 0.3         # m, setpoint distance ahead at rest [I]
  lookahead_time: 3.0        # s, plus the speed times this (speed-dependent, 5.3.3.2) [I]
  deceleration: 0.05         # m/s^2, slow-down profile before an obstacle [I]
  stop_distance: 0.2         # m, stop this far before an obstacle on the path [I]
  deviation_margin: 0.15     # m, off the path beyond this: deviation correction [I]
  correction_speed: 0.5      # fraction of max_speed while correcting [I]
  goal_tolerance: 0.1        # m [I]

drive:
  track: 0.5                 # m, d of eq. 5.1 (robot_driver's config/robot.yaml)
  max_wheel_speed: 0.2       # m/s, per wheel [I]
  max_yaw_rate: 0.5          # rad/s [I]
  control_period: 0.5        # s, motor-control period (thesis 6.3.1)
  rotate_in_place: 0.5       # rad, heading error above which the robot turns on the spot [I]

tracking:                    # the proportional law of 5.3.2.2 (eqs. 5.3-5.7); no gains in the thesis
  k_tangential: 0.4          # (m/s)/m, along-track error e_tan [I]
  k_normal: 0.6              # (m/s)/m, cross-track error e_nor [I]
  k_heading: 0.1             # (m/s)/rad, heading error e_g [I]

safety_monitor:
  setpoint_timeout: 1.5      # s, watchdog: three motor-control periods [I]
  pose_timeout: 1.5          # s, three fused-pose periods of 0.5 s (thesis 6.3.1) [I]
  max_position_std: 0.5      # m, stop when the fused pose is more uncertain [I]
  max_heading_std: 0.35      # rad [I]
