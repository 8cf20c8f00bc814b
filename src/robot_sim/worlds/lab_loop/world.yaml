# The laboratory of the thesis's real runs (Ch. 6, 6.3.2, Figs. 6-7 and 6-8). The thesis
# gives no dimensions; this is a 12 x 8 m room with benches, a steel cabinet, a column, a
# bookshelf and a desk. Two boxes are missing from the robot's a-priori map (prior.pgm): one
# stands on the way from point (1) to point (2), the other hides beacon emitter_1 for part
# of the run, as in Fig. 6-11. Maps drawn by scripts/make_worlds.py.
# lab_loop: the same room, maps and beacons (links to ../lab), with the route from (1) to (2) and back
# driven in a loop, for long missions (test/state_fusion_mission.test: 5 minutes).
name: lab_loop
description: Thesis laboratory, route from (1) to (2) and back, looped
map: map.yaml            # true world (map_server)
prior: prior.yaml        # a-priori map given to the robot
beacons: beacons.yaml    # fixed ultrasonic emitters
wall_height: 2.5         # m, for the camera

start: {x: 1.2, y: 1.6, yaw_deg: 0.0}   # point (1)

magnetic:
  variation_deg: -2.5    # declination, east positive: about Ciudad Real's in 1998 (west)
  disturbances:          # heading error at the centre, tapering to zero at the radius
    - {name: steel_cabinet, x: 6.0, y: 7.6, radius: 2.0, peak_deg: 12.0}
    - {name: column_rebar, x: 6.0, y: 4.0, radius: 1.8, peak_deg: -5.0}

moving_obstacles:        # scripted paths: loop, pingpong or once; circle or box
  - name: visitor
    shape: circle
    radius: 0.25
    height: 1.7
    speed: 0.5
    mode: pingpong
    start_time: 0.0
    path: [[2.0, 5.2], [4.5, 6.6]]

route:                   # the scripted mission, driven from the true pose (no planner)
  loop: true
  speed: 0.4             # m/s unless a waypoint says otherwise
  waypoints:
    - {x: 1.2, y: 1.6, wait: 10.0}    # (1): stand still while the estimators start
    - {x: 4.6, y: 1.8}                # under the unmapped box
    - {x: 7.0, y: 3.3}                # below the column
    - {x: 9.1, y: 3.5}                # above the unmapped cabinet (emitter_1 hidden)
    - {x: 10.5, y: 5.2, wait: 5.0}    # (2)
    - {x: 9.1, y: 3.5}                # and back the same way
    - {x: 7.0, y: 3.3}
    - {x: 4.6, y: 1.8}
