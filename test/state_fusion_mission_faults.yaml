# The fault schedule of test/state_fusion_mission.test: the thesis's Case 2 experiments
# (3.5.2) in the 5-minute lab_loop mission.
faults:
  # Exp. 1: the beacon receiver loses its signal.
  - {sensor: beacons, type: silent, start: 80.0, end: 120.0}
  # Exp. 2: the beacon node loses its incoming communication.
  - {sensor: beacons, type: link_cut, start: 180.0, end: 220.0, direction: incoming}
