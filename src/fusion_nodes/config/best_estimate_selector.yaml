# Parameters of fusion_nodes/BestEstimateSelector (src/nodelets/best_estimate_selector_nodelet.cpp).
# Topics: in  estimates       (fusion_msgs/NodeEstimate), from every state-fusion node
#         out best_estimate   (fusion_msgs/NodeEstimate), the selected node's estimate
#         out pose            (geometry_msgs/PoseWithCovarianceStamped), for rviz and planners

# An estimate older than the newest one received by more than max_age seconds is no longer a
# candidate. The thesis's nodes report every 0.5 s (Ch. 6), so 1.0 s tolerates one lost report.
max_age: 1.0

# Frame of the published pose (REP-105 world frame).
frame_id: map
