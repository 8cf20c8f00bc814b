# An open hall for the trajectory of the chapter 3 simulations (3.5.2, Fig. 3-6): straight
# runs at 0.5 and 1 m/s and a 180-degree turn at full speed, between two rows of pillars. A
# pallet and a bin are not in the a-priori map; a forklift circulates along the south side.
name: hall
description: Open hall, chapter 3 trajectory with a 180 degree turn at 1 m/s
map: map.yaml
prior: prior.yaml
beacons: beacons.yaml
wall_height: 5.0

start: {x: 2.0, y: 7.0, yaw_deg: 0.0}

magnetic:
  variation_deg: -2.5
  disturbances:
    - {name: switchboard, x: 15.0, y: 13.5, radius: 3.0, peak_deg: 10.0}

moving_obstacles:
  - name: forklift
    shape: box
    length: 2.0
    width: 1.0
    height: 2.2
    speed: 1.2
    mode: loop
    start_time: 0.0
    path: [[3.0, 1.6], [27.0, 1.6]]

route:
  loop: false
  waypoints:
    - {x: 2.0, y: 7.0, wait: 5.0}
    - {x: 10.0, y: 7.0, speed: 0.5}
    - {x: 20.0, y: 7.0, speed: 1.0}
    # the 180-degree turn at 1 m/s, radius 2.5 m around (20, 9.5)
    - {x: 21.29, y: 7.35, speed: 1.0}
    - {x: 22.17, y: 8.25, speed: 1.0}
    - {x: 22.5, y: 9.5, speed: 1.0}
    - {x: 22.17, y: 10.75, speed: 1.0}
    - {x: 21.25, y: 11.67, speed: 1.0}
    - {x: 20.0, y: 12.0, speed: 1.0}
    - {x: 10.0, y: 12.0, speed: 1.0}
    - {x: 2.0, y: 12.0, speed: 0.5, wait: 10.0}
