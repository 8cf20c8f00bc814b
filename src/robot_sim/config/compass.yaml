# The simulated robot's compass installation, in the driver's format (robot_driver's
# config/compass.yaml). The simulator gives its compass this deviation (sim.yaml
# compass.calibration_file); launch the driver with compass_file:= this file, so that it
# corrects exactly what is simulated. The variation belongs to the world (world.yaml
# magnetic.variation_deg): pass it to the driver with variation_deg:=.
#   magnetic = sensor + deviation(sensor)     true = magnetic + variation
variation_deg: 0.0
deviation_source: configuration
variation_source: configuration
hdm_is_deviation_corrected: false
# [sensor_heading_deg, deviation_deg (east +)]: a mild one-cycle curve, as the steel of a
# 60 kg robot gives (choice; the thesis gives no deviation).
deviation_table:
  - [0.0, 1.0]
  - [90.0, 2.0]
  - [180.0, -1.0]
  - [270.0, -2.0]
