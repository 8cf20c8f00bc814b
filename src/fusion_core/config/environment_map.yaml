# Parameters of the environment maps: the per-cell Bayesian network of thesis chapter 4 stored as
# a sensor-node local map per environment sensor and a fusion-node global map
# (fusion_core/environment, loader: src/environment/environment_map_config.cpp).
# Defaults reproduce the thesis robot (Ch. 6, App. C). Values the thesis leaves open are marked
# OPEN with the reason of the choice. Units: SI, angles in DEGREES in this file (radians in code).

grid:
  resolution: 0.10          # m, cell side (thesis Ch. 6 and 4.7.2: 10 cm cells)
  # World position of the corner of cell (0, 0). Cell indices are global and never move: the
  # stored area grows around them. Keep it a multiple of the resolution so that cell centres
  # fall in distinct OctoMap voxels.
  origin: [0.0, 0.0]
  # OPEN: the stored rectangle grows in square chunks of this many cells (64 = 6.4 m at 10 cm);
  # larger chunks copy less often, smaller waste less memory at the edges.
  growth_chunk_cells: 64

fusion:
  # Prior P(occ) of cells with no a-priori map (principle of indifference, thesis 4.2.2).
  default_prior: 0.5
  # A cell is occupied when its belief >= this (thesis 4.7.2 / Ch. 6: 0.64, experimental).
  occupied_threshold: 0.64
  # OPEN: the thesis defines no free threshold; symmetric to the occupied one.
  free_threshold: 0.36
  # tau0 (s) of the prior forgetting, M_x of (4.25) applied for the elapsed time. 0 = off.
  # OPEN: the thesis's examples switch it on and off; off keeps an a-priori map.
  prior_forgetting_time_constant: 0.0
  # int8 export for nav_msgs/OccupancyGrid: probability (round(100 * belief), -1 unknown) or
  # trinary (100 >= occupied_threshold, 0 <= free_threshold, -1 otherwise).
  export_mode: probability

# Environment sensors. Each kind: how a range becomes per-cell likelihoods (range_evidence.h)
# and its local map. The reliability (CPT) per distance/angle is the sensor model's
# (sensor_model.h), not set here.
sonar:
  field_of_view: 25.0       # deg, full cone aperture (thesis-era sonar; brief: 25 deg cone)
  min_range: 0.30           # m (App. C: 30 cm to 5 m)
  max_range: 5.0            # m
  # Likelihood (lambda(+s), lambda(-s)) of the echo arc (thesis 4.5.3 affirmative reading).
  occupied_likelihood: [0.7, 0.2]
  # OPEN: likelihood of the free space before the echo; the thesis's negative reading (4.5.3).
  free_likelihood: [0.2, 0.7]
  # OPEN: radial thickness (m) of the echo arc; one cell.
  arc_thickness: 0.10
  # OPEN: a reading without echo (+inf or max_range) clears its cone up to max_range; false =
  # ignore it (Polaroid sonars also report max range on specular surfaces).
  no_echo_is_free: true
  # |ln Lambda(+)/Lambda(-)| bound of the accumulated evidence; ln 19 = [0.05, 0.95]
  # (digest 7.4: matches the reaction times of Figs 4-28/4-29).
  evidence_bound: 2.944439
  # tau0 (s) of this sensor's information forgetting (4.25, 4.6.1.2). OPEN: Table 6-2's
  # "T update/forget = 10 s" for the ultrasonic ring, read as tau0. 0 = off.
  forgetting_time_constant: 10.0

vision:
  field_of_view: 45.0       # deg, per camera (thesis 4.7.3)
  min_range: 0.30           # m. OPEN: not in the thesis
  max_range: 10.0           # m. OPEN: vision is the better sensor beyond ~5 m (Fig 4-12)
  occupied_likelihood: [0.7, 0.2]
  free_likelihood: [0.2, 0.7]
  arc_thickness: 0.10
  no_echo_is_free: false    # OPEN: no depth at a pixel is no evidence for a camera
  evidence_bound: 2.944439
  # OPEN: Table 6-2's 20 s of the (vision-like) ultrasonic turrets.
  forgetting_time_constant: 20.0

# A-priori map (map_server YAML + PGM) read into the priors (thesis 10.1: a map as a-priori
# information; Fig 4-25 uses a prior of 0.8 for occupied cells).
prior_map:
  occupied: 0.8
  free: 0.2
  unknown: null             # null: unknown pixels give no prior (the cell stays unknown)

# OctoMap output (octomap_msgs/Octomap, .bt): one layer of voxels.
octomap:
  z: 0.0                    # m, height of the voxel centres. OPEN: the map is planar
  include_free: true        # insert free / uncertain known cells too
