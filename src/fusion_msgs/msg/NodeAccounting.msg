# The accounting of one state-fusion node (thesis tables 3-1..3-9): its own sensor's readings
# and, per peer, what it did with that peer's contributions. Counts since the node's filter was
# last created (start, set pose or reset).
Header header            # stamp: when the counts were taken
string node              # the receiving node (its logical sensor)
uint32 slots             # own measurement slots
uint32 readings          # own readings offered to the filter
uint32 validated         # passed internal validation
uint32 internal_rejected # failed internal validation (table 3-1)
uint32 late              # older than their request by more than t_accept
uint32 obsolete          # older than the last update - epsilon
uint32 invalid           # wrong size, non-finite, or a failed factorisation
uint32 future            # stamped in the future beyond the tolerance (not passed to the filter)
uint32 out_of_order      # older than the previous reading of the same sensor (not passed)
uint32 annulled          # arrived while the sensor was annulled or removed (not used)
PeerCounters[] peers
