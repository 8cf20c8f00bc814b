# Wheel-encoder counts from the HCTL-2020 counters, unwrapped by the driver.
Header header            # stamp: time the counters were latched
int64 left               # cumulative count since the driver started, forward positive
int64 right
uint16 left_raw          # the 16-bit counter values as read
uint16 right_raw
uint32 glitches          # readings rejected so far as impossible jumps
