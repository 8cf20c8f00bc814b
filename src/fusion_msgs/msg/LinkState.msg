# The network link of one logical sensor's fusion node.
string name              # logical sensor: odometry, compass, beacons, ...
bool incoming_up         # the node receives its peers' messages
bool outgoing_up         # the node's messages reach its peers
