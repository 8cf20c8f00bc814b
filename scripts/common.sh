# Sourced by the scripts: the environment every build and run uses.
# ROS's Python modules live in Debian's /usr/bin/python3; a pyenv or virtualenv python3
# earlier in PATH would break catkin, pluginlib's ament hooks and rospy.
export PATH="/usr/bin:$PATH"
export PYTHONNOUSERSITE=1
unset PYTHONPATH VIRTUAL_ENV
export FUSION_JOBS="${FUSION_JOBS:-$(nproc)}"
# Never talk to a ROS master on another machine by accident.
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
