# Status of one logical sensor: its life cycle state, timing and counts (thesis 2.3.2).

Header header
string sensor            # name of the logical sensor
uint8 kind
uint8 KIND_STATE = 0          # feeds the state fusion (Kalman)
uint8 KIND_ENVIRONMENT = 1    # feeds the environment fusion (Bayes)

uint8 lifecycle
uint8 LIFECYCLE_CREATED = 0   # defined, not yet producing data
uint8 LIFECYCLE_ACTIVE = 1    # producing data that is fused
uint8 LIFECYCLE_ANNULLED = 2  # running, but its data is ignored until re-enabled
uint8 LIFECYCLE_REMOVED = 3   # excluded from the fusion for the rest of the run
uint8 LIFECYCLE_FAILED = 4    # expected data did not arrive in time

float64 period                # configured sampling period, s
time last_measurement         # stamp of the last measurement received
uint32 measurements           # measurements received
uint32 rejected               # measurements rejected (parse errors, validation, ...)
string message                # human-readable detail of the current state
