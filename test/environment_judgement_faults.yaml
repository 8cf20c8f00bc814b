# The faults of test/environment_sensor_judgement.test, on the whole sonar belt (every
# transducer: the group name); the turrets stay healthy. From 20 s to 30 s it reads 0.6 m long,
# as a ring whose speed-of-sound compensation went wrong would; from 42 s to 56 s every
# transducer is stuck at its last range (a hung board) while the robot drives on.
faults:
  - {sensor: sonar_belt, type: bias, start: 20.0, end: 30.0, value: 0.6}
  - {sensor: sonar_belt, type: stuck, start: 42.0, end: 56.0}
