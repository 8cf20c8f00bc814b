# No faults.
faults: []
