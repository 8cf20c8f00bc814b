# The ring8.yaml layout with narrower cones (20 degrees, full aperture): the environment fusion
# maps with it from configuration alone (robot_driver/config/robot.yaml documents every key;
# test/environment_ring8.test). The thesis robot's base, wheels and compass, a ring of 8 belt
# transducers 45 degrees apart, no turrets, beacon receivers or cameras.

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
  min_range: 0.30       # m
  max_range: 5.0        # m
  field_of_view: 0.3491 # rad, 20 degrees
  rate: 2.0             # Hz, a full ring reading
  z: 0.30               # m
  transducers:          # on a 0.25 m circle, index 0 forward, counter-clockwise
    - {name: ring_0, x: 0.250, y: 0.000, yaw_deg: 0}
    - {name: ring_1, x: 0.177, y: 0.177, yaw_deg: 45}
    - {name: ring_2, x: 0.000, y: 0.250, yaw_deg: 90}
    - {name: ring_3, x: -0.177, y: 0.177, yaw_deg: 135}
    - {name: ring_4, x: -0.250, y: 0.000, yaw_deg: 180}
    - {name: ring_5, x: -0.177, y: -0.177, yaw_deg: -135}
    - {name: ring_6, x: 0.000, y: -0.250, yaw_deg: -90}
    - {name: ring_7, x: 0.177, y: -0.177, yaw_deg: -45}
