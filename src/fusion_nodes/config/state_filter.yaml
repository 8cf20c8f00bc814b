# fusion_core's filter options for the ROS state-fusion nodes (launch/state_fusion.launch,
# parameter filter_config of every node), in the format of fusion_core's config/state_fusion.yaml
# (which documents every key; only process, validation and timing are read here: the model,
# R and Q of each node are in state_fusion_nodes.yaml). Units: SI, radians.

process:
  compass_time_constant: 4.0       # s, tau of the compass's first-order lag (3.81); the simulator's
  compass_discretisation: exact    # the lag integrated exactly, as the simulator does
  bias_model: random_walk          # odometer biases x_e, y_e: random walk (3.82)
  # dt: W is a noise density (P += dt W per prediction), so the covariance does not depend on
  # how often a node predicts (every control input, every peer's datum). dt_squared is the
  # thesis's appendix-D form, meant for its fixed 0.1 s cycle.
  noise_scaling: dt

validation:
  internal_confidence: 0.99        # chi-square gate of a node's own readings (3.27)
  external_confidence: 0.99        # gate of its peers' contributions
  external_method: new             # the thesis's test (3.56-3.58)
  rao_untestable: accept

timing:
  epsilon: 0.01                    # s, data within epsilon of the last update are assimilated with it
  accept_delay: 0.02               # s, t_accept for polled readings
  late_reading_stamp: request
  listen_window: 0.05              # s, a node's cycle: assimilate its peers' data, publish its estimate
