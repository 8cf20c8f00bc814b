# ROS-side parameters of planner_quadtree's nodelets (src/ros/, docs/planner.md "ROS side").
# Every top-level key is one node's private namespace; launch/planner.launch also loads
# config/planner.yaml (the core's parameters) into both. Every key must be present and known
# (src/ros/planner_params.cpp refuses missing, unknown, mistyped and out-of-range values,
# naming the key). Units: SI (m, s, rad, Hz).

planner:                      # planner_quadtree/Planner: map, goals, paths, navigator
  ros:
    map_frame: map            # the fixed frame of the map, paths and setpoints (REP-105)
    robot_frame: base_link    # the robot's pose is the tf map -> robot_frame (the state fusion)
    map_source: grid          # grid: nav_msgs/OccupancyGrid on `map` + map_msgs/OccupancyGridUpdate
                              # on `map_updates`; octomap: octomap_msgs/Octomap on `octomap`
    octomap_min_z: -0.25      # m, OctoMap leaves with centres in [min_z, max_z] make the 2-D map
    octomap_max_z: 0.25       # m (the environment fusion's tree is one layer at z = 0)
    navigator_period: 0.2     # s between navigator steps (setpoints); within motor control's
                              # setpoint_timeout (1.5 s)
    transform_timeout: 0.2    # s to wait for a goal's or the robot's transform
    footprint_margin: -0.05   # m added to the robot's half size for the obstacle check along
                              # the path; negative so that a shortest path running along a
                              # grown obstacle's edge is not itself an obstacle (the pose noise)
    clear_radius: 0.6         # m, unknown cells within this distance of the robot's centre are
                              # planned as free: the robot stands there, and the fused map leaves
                              # them unknown (the sonar's 0.3 m dead zone); occupied ones stay,
                              # except under the robot's own footprint (robot_size_x/y), which is
                              # always planned free: nothing else can be where the robot is
    obstacle_horizon: 2.0     # m of path ahead checked for obstacles (slow down and stop)
    blocked_replan_period: 2.0  # s between global replans while stopped before an obstacle
    blocked_timeout: 20.0     # s stopped with no path before the goal is aborted
    marker_period: 1.0        # s between MarkerArrays on ~markers (0: none)
    diagnostic_period: 1.0    # s between /diagnostics

motor_control:                # planner_quadtree/MotorControl: setpoints -> cmd_vel
  ros:
    map_frame: map            # frame of the setpoints and of the pose lookup
    robot_frame: base_link    # the pose is the tf map -> robot_frame; its stamp ages (stale)
    bumper_topic: bumper      # std_msgs/Bool, true: pressed (emergency stop, latched until
                              # released and ~reset_bumper is called)
    command_rate: 10.0        # Hz of cmd_vel (the driver stops the wheels after its
                              # cmd_vel_timeout, 0.5 s)
    diagnostic_period: 1.0    # s between /diagnostics
