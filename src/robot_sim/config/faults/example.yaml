# A fault schedule (robot_sim, docs/simulator.md). Each entry makes one sensor misbehave from
# `start` to `end`, seconds of simulated time (start inclusive, end exclusive):
#   type: silent     no readings (its board sends nothing)
#         stuck      repeats the last value it produced before `start`
#         bias       adds `value`: m for ranges, rad for the compass, m/s for the dynamos,
#                    counts for the encoders, grey levels for cameras
#         noisy      adds Gaussian noise of standard deviation `value` (same units)
#         link_cut   the sensor works, but its logical sensor's fusion node loses its link;
#                    `direction`: incoming, outgoing or both (default). Announced on sim/faults.
# Sensor names: wheels (encoders + dynamos), encoders, dynamos, compass, beacons,
# beacon_rx_left, beacon_rx_right, sonar (all ultrasound), sonar_belt, sonar_belt_00 ..
# sonar_belt_11, turrets, turret_front, turret_rear, turret_front_rx_left ..., cameras,
# camera_left, camera_right. Link names: the `links` list of sim.yaml.
faults:
  # Thesis 3.5.2, Case 2, Exp. 1: the beacon receiver loses its signal for a while.
  - {sensor: beacons, type: silent, start: 20.0, end: 40.0}
  # Exp. 2: the beacon node loses its incoming communication.
  - {sensor: beacons, type: link_cut, start: 60.0, end: 80.0, direction: incoming}
  - {sensor: compass, type: bias, start: 30.0, end: 45.0, value: 0.1745}   # +10 degrees
  - {sensor: sonar_belt_00, type: stuck, start: 10.0, end: 25.0}
  - {sensor: dynamos, type: noisy, start: 50.0, end: 55.0, value: 0.05}
