# A robot with two sonars only, looking left and right (a wall follower's layout): the
# thesis robot's base, wheels and compass and a belt of 2 transducers, no turrets, beacon
# receivers or cameras. The environment fusion maps with it from configuration alone, its
# sensor model a table in test/two_sonar_models.yaml (test/environment_two_sonar.test).

base_frame: base_link

footprint:
  length: 0.50        # m
  width: 0.50         # m
  height: 0.60        # m
  mass: 30.0          # kg

wheels:
  radius: 0.08        # m
  track: 0.40         # m
  max_speed: 0.8      # m/s
  left_joint: left_wheel_joint
  right_joint: right_wheel_joint

encoders:
  counts_per_revolution: 2000
  gear_ratio: 1.0
  counter_bits: 16
  read_rate: 20.0       # Hz
  left_direction: 1
  right_direction: 1

dynamos:
  rate: 20.0            # Hz

compass:
  frame: compass_link
  x: -0.10
  y: 0.0
  z: 0.55
  yaw_deg: 90.0         # mounted turned left: its heading is the robot's plus 90 degrees
  rate: 1.0             # Hz
  time_constant: 4.0    # s

sonar_belt:
  frequency_khz: 40.0
  min_range: 0.20       # m
  max_range: 4.0        # m
  field_of_view: 0.5236 # rad, 30 degrees
  rate: 4.0             # Hz, both transducers
  z: 0.30               # m
  transducers:
    - {name: side_left, x: 0.0, y: 0.25, yaw_deg: 90}
    - {name: side_right, x: 0.0, y: -0.25, yaw_deg: -90}
