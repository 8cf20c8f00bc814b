# The estimate of one state-fusion node, sent to the best-estimate selector (the thesis's
# "distri" actor), which forwards the best one.

Header header            # stamp: time the estimate refers to; frame_id: the world frame
string node              # name of the node (its logical sensor)
uint8 status

# Node status values
uint8 STATUS_OK = 0           # own sensor and peers both contribute
uint8 STATUS_NO_SENSOR = 1    # own sensor silent or annulled; estimate from peers and model only
uint8 STATUS_ISOLATED = 2     # no peer contributions received lately; own sensor only
uint8 STATUS_PREDICTING = 3   # neither: prediction only, covariance grows
uint8 STATUS_FAILED = 4       # the node cannot produce an estimate (e.g. not initialised)

# Planar pose (x, y, yaw) as a 3-D pose with z = 0, roll = pitch = 0 (REP-103 units).
# The covariance uses the standard 6x6 layout; the (x, y, yaw) block is filled in.
geometry_msgs/PoseWithCovariance pose

# The node's full local state, including sensor-specific augmented states (for example the
# compass lag state or the odometer biases). Only the common (x, y, yaw) part is fused.
string[] state_names
float64[] state
float64[] state_covariance     # row-major, len(state)^2
