# Compass calibration (loaded into the driver's private `compass` namespace). Headings are
# degrees clockwise from north, as NMEA prints them:
#   magnetic = sensor + deviation(sensor)     true = magnetic + variation
# and the published yaw is REP-103: yaw = pi/2 - true, counter-clockwise from east.

# Magnetic variation (declination) of the site, degrees, east positive. A property of the
# place, not of the robot: the launch file can override it (variation_deg:=...).
variation_deg: 0.0

# Where deviation and variation come from: auto (the HDG sentence's own fields when the
# compass fills them, else this file), configuration (always this file) or sentence.
deviation_source: auto
variation_source: auto

# HDM is defined as deviation-corrected, but many compasses print the raw sensor heading in
# it. false: apply deviation_table to HDM too. (The thesis does not say which the 314AC sends.)
hdm_is_deviation_corrected: false

# Residual deviation from a swing calibration: [sensor_heading_deg, deviation_deg (east +)],
# linearly and periodically interpolated. Empty: no deviation. The steel of a 60 kg robot
# typically gives a few degrees; measure yours by turning the robot through known headings.
deviation_table: []
#  - [0.0, 0.0]
#  - [90.0, 0.0]
#  - [180.0, 0.0]
#  - [270.0, 0.0]
