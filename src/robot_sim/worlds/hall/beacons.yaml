# The hall's emitters, high on the north wall.
frame: map
emitters:
  - {name: emitter_0, x: 8.0, y: 13.7, z: 3.0}
  - {name: emitter_1, x: 22.0, y: 13.7, z: 3.0}
