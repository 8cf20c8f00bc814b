# The lab's fixed ultrasonic emitters (docs/INTERFACES.md), high in two opposite corners.
frame: map
emitters:
  - {name: emitter_0, x: 0.3, y: 7.7, z: 2.5}   # m
  - {name: emitter_1, x: 11.7, y: 0.3, z: 2.5}
