# The fault of test/environment_sensor_judgement.test: the whole sonar belt (every transducer,
# the group name) reads 0.6 m long from 20 s on, as a ring whose speed-of-sound compensation
# went wrong would. The turrets stay healthy.
faults:
  - {sensor: sonar_belt, type: bias, start: 20.0, end: 60.0, value: 0.6}
