# Range from one robot-mounted ultrasonic beacon receiver to one fixed emitter.
Header header            # stamp: measurement time; frame_id: the receiver's frame
uint8 receiver           # receiver index (robot.yaml beacon_receivers)
uint8 emitter            # emitter index (the world's beacons.yaml)
float64 range            # m
float64 variance         # m^2
