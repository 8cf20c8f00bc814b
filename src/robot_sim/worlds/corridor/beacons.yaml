# The corridor's emitters, one at each end: beyond 15 m the far one is out of range.
frame: map
emitters:
  - {name: emitter_0, x: 0.3, y: 4.3, z: 2.4}
  - {name: emitter_1, x: 19.7, y: 2.3, z: 2.4}
