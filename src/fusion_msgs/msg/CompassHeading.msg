# One heading of the magnetic compass, as received and as converted.
Header header            # stamp: reception time of the sentence; frame_id: compass frame
string sentence          # NMEA formatter it came from: HDG, HDM or HDT
float64 sensor_heading_deg     # heading reported by the sensor, clockwise from magnetic north
float64 magnetic_heading_deg   # after deviation correction
float64 true_heading_deg       # after variation (declination): clockwise from true north
float64 yaw                    # rad, REP-103: counter-clockwise from east, in (-pi, pi]
float64 yaw_variance           # rad^2
