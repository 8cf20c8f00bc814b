# The information contribution {t, X, Y, H} that a state-fusion node broadcasts to its peers
# after its own measurement passed internal validation (thesis eqs. 3.40-3.41 and 3.60).
#
#   X = H^T R^-1 z      information vector        (state_dim)
#   Y = H^T R^-1 H      information matrix        (state_dim x state_dim, row-major)
#   H                   observation model         (measurement_dim x state_dim, row-major)
#
# For a nonlinear observation model h, z is the linearised pseudo-measurement
# z - h(x-) + H x-, so that X = H^T R^-1 (z - h(x-) + H x-).
#
# header.stamp is the time the measurement was taken, not the time it was sent: receivers
# sort, assimilate or discard contributions by this stamp (thesis 3.4).

Header header
string sender            # name of the sending node (its logical sensor); receivers map names to
                         # their own peer ids, so any name and any order of joining works
uint32 slot              # sender's measurement slot, counting rejected and missing slots too,
                         # so that receivers can count the contributions they did not receive
string layout            # name of the exchanged state layout; a receiver with another one rejects
                         # (and counts) the contribution: "common" = (x, y, yaw), n = 3 (appendix D
                         # variant B); "thesis_shared" = (x, y, yaw, yaw_c, x_e, y_e), n = 6 (variant A)
uint8 state_dim          # n
uint8 measurement_dim    # m = dim z
float64[] information_vector   # X, n values
float64[] information_matrix   # Y, n*n values, row-major
float64[] observation_matrix   # H, m*n values, row-major
float64[] reference            # the sender's prior of the n exchanged states, about which X was
                               # linearised (receivers compare headings on its 2*pi branch);
                               # n values, NaN where unknown, or empty: unknown
