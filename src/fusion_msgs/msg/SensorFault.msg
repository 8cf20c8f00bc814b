# One fault the simulator injects (robot_sim, docs/simulator.md).
string sensor            # sensor or group name (compass, sonar_belt_03, beacons, ...)
string type              # silent, stuck, bias, noisy or link_cut
float64 value            # bias, or noise standard deviation; SI units of the sensor
string direction         # link_cut only: incoming, outgoing or both
time start               # the fault is active from start (inclusive) to end (exclusive)
time end
