# The thesis robot (Appendix C and Ch. 6): its geometry and the placement of its sensors.
# The one description of the robot's layout, read by robot_driver (frames, conversions,
# Range fields; RobotDescription in include/robot_driver/config/robot_description.h),
# robot_sim (the simulated robot) and scripts/robot_urdf.py (the URDF that
# robot_state_publisher turns into the sensors' transforms, which the fusion nodes use).
# Every key is required unless marked optional; an error names the key.
#
# Any number of belt transducers, turrets and beacon receivers works, zero included: a
# robot without turrets or beacon receivers omits that section (see
# src/robot_sim/config/robots/ring8.yaml, 8 transducers and nothing else). Names must be
# unique once turned into frames (below); the lists' order is the boards' index order.
#
# Frames (docs/INTERFACES.md): base_frame; compass.frame; sonar_<transducer name>;
# <turret name>_link turned by the revolute <turret name>_joint, with
# <turret name>_<receiver name> on it; <beacon receiver name>; camera_<name>_link and
# camera_<name>_optical_frame. A frame prefix (driver ~frame_prefix, robot_urdf.py
# --prefix) is prepended to all of them and to the joint names.
#
# Frames follow REP-103/105: x forward, y left, z up, angles counter-clockwise, radians
# unless a key ends in _deg. Positions are of the sensor relative to base_link, which is the
# midpoint between the two wheel contact points, on the floor.

base_frame: base_link

footprint:            # App. C: 65 x 65 cm, 1.75 m high (the beacon receivers), about 60 kg
  length: 0.65        # m, along x
  width: 0.65         # m, along y
  height: 1.75        # m
  mass: 60.0          # kg

wheels:
  # Wheel radius and track are not in the thesis; these are plausible values for a 65 cm
  # two-wheeled indoor robot. Change them for your robot.
  radius: 0.10        # m
  track: 0.50         # m, distance between the wheels' contact points
  max_speed: 1.0      # m/s; the Ch. 3 trajectory turns at 1 m/s, its fastest speed
  left_joint: left_wheel_joint
  right_joint: right_wheel_joint

encoders:
  # HP HEDS-5500 on each wheel through an HCTL-2020 decoder with a 16-bit up/down counter.
  # "2000 pasos por vuelta" (App. C) read as 500 CPR x 4 quadrature.
  counts_per_revolution: 2000
  gear_ratio: 1.0       # encoder revolutions per wheel revolution; the thesis does not say
  counter_bits: 16
  read_rate: 20.0       # Hz at which the driver reads the counters (encoder board period)
  left_direction: 1     # +1 if the count grows when the wheel drives forward, else -1
  right_direction: 1

dynamos:
  # Tachogenerators built into the 150 W motors: wheel speed without integration.
  rate: 20.0            # Hz

compass:
  # Azimuth 314AC, NMEA 0183 over serial, one sentence per second (App. C).
  frame: compass_link
  x: 0.0
  y: 0.0
  z: 1.20
  yaw_deg: 0.0          # mounting yaw of the compass's forward axis in base_link
  rate: 1.0             # Hz
  time_constant: 4.0    # s, first-order lag of its reading (Ch. 3, eq. 3.81)

sonar_belt:
  # 12 transducers at 40 kHz: 7 front, 2 on each side, 1 rear (Ch. 6). Range 0.30-5 m
  # (App. C); the thesis gives no beam width: 25 degrees is typical of 40 kHz transducers.
  # Ring order: index 0 looks forward, indices grow counter-clockwise. 0-256 entries.
  frequency_khz: 40.0
  min_range: 0.30       # m, dead zone of the short-range mode
  max_range: 5.0        # m
  field_of_view: 0.4363 # rad, full cone angle (25 degrees)
  rate: 1.0             # Hz, a full belt reading (Table 6-2: T_measure = 1 s)
  z: 0.40               # m, height of the belt
  transducers:
    - {name: belt_00, x: 0.325, y: 0.00, yaw_deg: 0}
    - {name: belt_01, x: 0.325, y: 0.10, yaw_deg: 15}
    - {name: belt_02, x: 0.325, y: 0.20, yaw_deg: 30}
    - {name: belt_03, x: 0.310, y: 0.310, yaw_deg: 45}
    - {name: belt_04, x: 0.10, y: 0.325, yaw_deg: 90}
    - {name: belt_05, x: -0.15, y: 0.325, yaw_deg: 90}
    - {name: belt_06, x: -0.325, y: 0.00, yaw_deg: 180}
    - {name: belt_07, x: -0.15, y: -0.325, yaw_deg: -90}
    - {name: belt_08, x: 0.10, y: -0.325, yaw_deg: -90}
    - {name: belt_09, x: 0.310, y: -0.310, yaw_deg: -45}
    - {name: belt_10, x: 0.325, y: -0.20, yaw_deg: -30}
    - {name: belt_11, x: 0.325, y: -0.10, yaw_deg: -15}

turrets:
  # Two rotating triaural turrets, front and rear: one 40 kHz emitter and three receivers
  # each, turned by a stepper in 3 degree steps over 0-360 degrees (App. C, Ch. 6).
  # Receiver offsets are lateral (along the turret's y axis); the thesis does not give them.
  # Optional section; 0-256 units of 1-8 receivers each (one flag bit per receiver).
  step_deg: 3.0
  min_range: 0.30
  max_range: 5.0
  field_of_view: 0.4363
  rate: 1.6667          # Hz (Table 6-2: T_measure = 0.6 s)
  units:
    - name: turret_front
      x: 0.20
      y: 0.0
      z: 0.60
      zero_yaw_deg: 0       # direction of the turret's zero step in base_link
      receivers:
        - {name: rx_left, offset: 0.06}
        - {name: rx_centre, offset: 0.0}
        - {name: rx_right, offset: -0.06}
    - name: turret_rear
      x: -0.20
      y: 0.0
      z: 0.60
      zero_yaw_deg: 180
      receivers:
        - {name: rx_left, offset: 0.06}
        - {name: rx_centre, offset: 0.0}
        - {name: rx_right, offset: -0.06}

beacon_receivers:
  # Two receivers mounted high on either side (App. C); the fixed emitters' positions are
  # part of the world, not of the robot (see the world's beacons.yaml). Optional section.
  rate: 0.6667          # Hz (Table 6-2: T_measure = 1.5 s)
  range_stddev: 0.02    # m; "precisión de centímetros"
  units:
    - {name: beacon_rx_left, x: 0.0, y: 0.30, z: 1.75}
    - {name: beacon_rx_right, x: 0.0, y: -0.30, z: 1.75}

cameras:
  # Optional. The vision sensor's stereo pair (4.7.3); their image model (field of view,
  # resolution, noise) is the simulator's (robot_sim/config/sim.yaml, by name).
  - {name: left, x: 0.30, y: 0.06, z: 1.10, yaw_deg: 0.0}
  - {name: right, x: 0.30, y: -0.06, z: 1.10, yaw_deg: 0.0}
