# The fixed ultrasonic beacon emitters of a world (docs/INTERFACES.md): an example with the
# layout of the simulator's default world. On the real robot, measure the emitters and pass
# your file to the driver (launch/driver.launch beacons_file:=...). The index of an emitter
# in this list is the emitter number the beacon board reports.
frame: map            # frame the positions are given in
emitters:
  - {name: emitter_0, x: 0.5, y: 9.5, z: 2.5}   # m
  - {name: emitter_1, x: 9.5, y: 9.5, z: 2.5}
