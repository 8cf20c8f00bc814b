# Parameters of fusion_nodes/BestEstimateSelector (src/nodelets/best_estimate_selector_nodelet.cpp),
# the thesis's "distri" (3.5.3). It does no fusion: it forwards the selected node's estimate.
# Topics: in  estimates       (fusion_msgs/NodeEstimate), from every state-fusion node
#         out best_estimate   (fusion_msgs/NodeEstimate), the selected node's estimate
#         out pose            (geometry_msgs/PoseWithCovarianceStamped), for rviz and planners
#         out odometry        (nav_msgs/Odometry), the same pose; twist unknown (variance 1e6)
#         out initialpose     (geometry_msgs/PoseWithCovarianceStamped), from ~set_pose
#         out reset           (std_msgs/Empty), from ~reset
#         tf  map -> odom (publish_map_tf), odom -> base_link (publish_odom_tf)
# Services: ~set_pose (fusion_msgs/SetPose), ~reset (std_srvs/Trigger).

# s. An estimate older than the newest one received by more than max_age is no longer a
# candidate, so a node that stopped sending cannot stay selected. Default 1.0.
max_age: 1.0

# Hz. Output rate of pose, odometry, best_estimate and tf (only when the selected estimate is
# new). Default 20; the thesis's robot got its estimate every 0.5 s (Ch. 6): rate 2.0.
rate: 20.0

# Selection rule: min_det (the thesis's choice, smallest covariance determinant) or
# bhattacharyya (closest to the mixture of all estimates). Default min_det.
rule: min_det

# Frames (REP-105). frame_id: the world frame of the estimates and of pose (default map);
# odom_frame (default odom), base_frame (default base_link).
frame_id: map
odom_frame: odom
base_frame: base_link

# Publish map -> odom = (fused map -> base_link) * (odom -> base_link)^-1, the odometry's
# odom -> base_link taken from tf at the estimate's stamp. Default true; set false when no
# absolute sensor (beacons, a map pose) is fused and map is meaningless.
publish_map_tf: true

# Publish the fused estimate itself as odom -> base_link (and map -> odom as identity if
# publish_map_tf), for a robot whose driver publishes no odom -> base_link. Default false:
# the driver's (or the simulator's) wheel odometry publishes it.
publish_odom_tf: false
