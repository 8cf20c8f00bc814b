# The navigator's setpoint for motor control (thesis 5.3.4 -> 5.3.2): the pose to head for,
# in header.frame_id (the map frame), and the speed limit on the way there. Motor control's
# watchdog stops the robot when these stop arriving.
Header header
geometry_msgs/Pose2D pose   # m, m, rad
float64 speed_limit         # m/s, >= 0 (0: stand still, e.g. before an obstacle)
string mode                 # the navigator's mode (following, slowing down, ...), for logs
