# The fault schedule of the simulator rostests (test/sim_*.test): one fault of each kind.
faults:
  - {sensor: compass, type: silent, start: 20.0, end: 30.0}
  - {sensor: beacon_rx_left, type: bias, start: 42.0, end: 54.0, value: 0.5}   # at (2), at rest
  - {sensor: sonar_belt_06, type: stuck, start: 40.0, end: 50.0}
  - {sensor: beacons, type: link_cut, start: 50.0, end: 55.0, direction: incoming}
