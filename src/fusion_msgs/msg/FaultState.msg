# What the simulator is doing wrong on purpose right now (topic sim/faults, latched, sent
# whenever it changes): the active faults, and the state of every logical sensor's link.
# A fusion node whose link is down drops what it would receive or send (thesis 3.5.2,
# Case 2, Exp. 2); the sensor itself keeps measuring.
Header header            # stamp: the instant of the change
SensorFault[] active
LinkState[] links
