# Motion of base_link between two encoder readings, with its covariance: the odometer's
# measurement, and the control input u = [D, dtheta] of the thesis's vehicle model (3.80).
Header header            # stamp: end of the interval; frame_id: base_link
time start               # beginning of the interval
float64 dx               # m, displacement in base_link at `start`
float64 dy               # m
float64 dtheta           # rad, counter-clockwise
float64 distance         # m, D = (d_left + d_right) / 2, signed
float64[9] covariance    # row-major covariance of (dx, dy, dtheta)
