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
  # OPEN: m from the origin on each axis that the maps may cover; a reading reaching beyond
  # (e.g. from a bad transform) is rejected and counted instead of growing the storage.
  max_extent: 1000.0

# The per-cell network's parameters are NOT here: sensor models, reading likelihoods
# (positive/negative_reading), forgetting factors, the evidence bound, the default prior and the
# occupied threshold (0.64) are in config/environment_models.yaml (environment_models.h).

map:
  # OPEN: the thesis defines only the occupied threshold (0.64); free is symmetric to it.
  # Used by the trinary export and the map_server PGM writer.
  free_threshold: 0.36
  # int8 export of the published map (the fusion node's `map`, nav_msgs/OccupancyGrid) in
  # map_server's modes applied to the belief b: trinary (100 if b > occupied_threshold, 0 if
  # b < free_threshold, -1 otherwise: what costmap_2d's static layer and amcl read, they take
  # only 100 as an obstacle), scale (as trinary, 99 (b - free) / (occupied - free) between),
  # or probability (round(100 b); never 100 with the bounded evidence, so those consumers see
  # no obstacle). Unknown (-1) = a cell no sensor has observed and without a-priori map. The
  # probability layer is published besides it in any case (`map_probability`).
  export_mode: trinary

# Evidence geometry per kind of reading (range_evidence.h). A sonar reading (sensor_msgs/Range)
# is a cone; a vision "range scan" (depth row / LaserScan) a fan of beams. Along a beam with
# measured range r: free for distance < r - arc/2, occupied within r +- arc/2, unobserved
# beyond. Readings carry their own aperture and limits; these are the defaults.
sonar:
  field_of_view: 25.0       # deg, full cone aperture (brief; thesis-era Polaroid sonar)
  min_range: 0.30           # m (App. C: 30 cm to 5 m)
  max_range: 5.0            # m
  # OPEN: radial thickness (m) of the echo arc; one cell.
  arc_thickness: 0.10
  # OPEN: a reading without echo (+inf or exactly max_range) clears its cone up to max_range;
  # false = ignore it (a sonar also reports max range on specular surfaces). NaN, negative,
  # < min_range or > max_range readings are rejected and counted.
  no_echo_is_free: true
  # true: free space before the echo is evidence too (occupancy-grid style, thesis 4.6 option 1);
  # false: only the echo arc (thesis 4.7.2's simplest sensor, histogram-grid style, needs
  # forgetting against false echoes).
  free_space: true

vision:
  field_of_view: 45.0       # deg, per camera (thesis 4.7.3)
  min_range: 0.30           # m. OPEN: not in the thesis
  max_range: 10.0           # m. OPEN: vision is the better sensor beyond ~5 m (Fig 4-12)
  arc_thickness: 0.10
  no_echo_is_free: false    # OPEN: no depth at a pixel is no evidence for a camera
  free_space: true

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
