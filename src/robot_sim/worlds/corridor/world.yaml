# A corridor 20 m long and 2.3 m wide with doors to three side rooms: people cross it and
# walk along it (moving-object detection, Ch. 6, 6.2.2.2); a trolley stands against the
# south wall where the a-priori map shows nothing. The robot drives to the far end and back.
name: corridor
description: Corridor with people crossing and walking, an unmapped trolley
map: map.yaml
prior: prior.yaml
beacons: beacons.yaml
wall_height: 2.5

start: {x: 1.0, y: 3.1, yaw_deg: 0.0}

magnetic:
  variation_deg: -2.5
  disturbances:
    - {name: lift_motor, x: 14.5, y: 5.5, radius: 2.5, peak_deg: 15.0}

moving_obstacles:
  - name: crossing        # leaves the south room, crosses ahead of the robot, enters the north room
    shape: circle
    radius: 0.25
    speed: 0.6
    mode: once
    start_time: 8.0
    path: [[8.0, 1.0], [8.0, 5.5]]
  - name: walker          # walks the corridor's north side, against the robot
    shape: circle
    radius: 0.25
    speed: 0.5
    mode: pingpong
    start_time: 0.0
    path: [[18.0, 3.95], [5.0, 3.95]]
  - name: cart            # pushed in and out of the north-east room
    shape: box
    length: 0.8
    width: 0.5
    height: 1.0
    speed: 0.3
    mode: pingpong
    start_time: 20.0
    path: [[14.5, 5.8], [14.5, 4.0]]

route:
  loop: false
  speed: 0.5
  waypoints:
    - {x: 1.0, y: 3.1, wait: 5.0}
    - {x: 18.8, y: 3.1, wait: 2.0}
    - {x: 1.2, y: 3.1, speed: 0.7}
