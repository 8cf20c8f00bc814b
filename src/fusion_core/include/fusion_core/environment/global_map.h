// The fusion node's global map (thesis 4.5.1 "fusion node", Ch. 5 fusionbayes): the cell-state
// node of each cell's Bayesian network. Per cell it keeps the prior P(occ) (a-priori map or the
// default 0.5; forgettable, 4.6.1.1) and, per sensor, the last lambda message received (as the
// log ratio of map_patch.h). Belief (A.12/A.20): logit Bel = logit prior + sum_k message_k.
// Sensors join and leave at run time by name (robustness, thesis Case I / Fig 5-37c). Changes are
// tracked as a bounding box for map_msgs/OccupancyGridUpdate; exports are OccupancyRasters.
#pragma once

#include "fusion_core/environment/dense_grid.h"
#include "fusion_core/environment/forgetting.h"
#include "fusion_core/environment/map_patch.h"
#include "fusion_core/environment/occupancy_raster.h"

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fusion_core::environment {

// Unknown cells (no prior, no message) are -1 in every mode. kTrinary and kScale are map_server's
// modes applied to the belief with occupied_threshold / free_threshold (mapServerValue in
// map_server_io.h): what costmap_2d's static layer and amcl read (only 100 is an obstacle).
enum class OccupancyExportMode {
  kProbability,  // 100 * belief in percent, rounded toward 50 (see occupancyValue)
  kTrinary,      // 100 if belief > occupied_threshold, 0 if < free_threshold, else -1
  kScale,        // as kTrinary, but 99 (b - free) / (occupied - free) between the thresholds
};

struct GlobalMapParams {
  double default_prior = 0.5;        // P(occ) of cells without a-priori knowledge (indifference)
  double occupied_threshold = 0.64;  // thesis 4.7.2 / Ch. 6
  double free_threshold = 0.36;      // OPEN: symmetric to the occupied threshold
  // Forgetting of the a-priori information (forgetting.h; time constant inf = off).
  ForgettingFactor prior_forgetting;
  int growth_chunk_cells = 64;
  // Cells with |index| > max_extent_cells are refused (patches clipped, priors skipped).
  std::int32_t max_extent_cells = 10000;
  OccupancyExportMode export_mode = OccupancyExportMode::kProbability;

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

// How an a-priori map's pixels become priors (thesis 10.1: a map used as a-priori information).
struct PriorProbabilities {
  double occupied = 0.8;  // Fig 4-25's prior 0.8
  double free = 0.2;
  std::optional<double> unknown;  // nullopt: unknown pixels give no prior

  void validate(const std::string& where = "") const;  // throws std::invalid_argument
};

struct MapChanges {
  CellBox box;           // cells whose belief may have changed since the last takeChanges()
  bool resized = false;  // the stored bounds grew: republish the whole grid
};

class GlobalMap {
 public:
  GlobalMap(const GridGeometry& geometry, const GlobalMapParams& params);

  const GridGeometry& geometry() const { return geometry_; }
  const GlobalMapParams& params() const { return params_; }

  // Sensors by name. add: false if present. remove: false if absent; its cells are marked
  // changed (their belief loses that sensor's evidence).
  bool addSensor(const std::string& name);
  bool removeSensor(const std::string& name);
  bool hasSensor(const std::string& name) const;
  std::vector<std::string> sensorNames() const;

  // Replaces the sensor's last message on every cell of the patch that has one (non-NaN, finite).
  // Returns false (and changes nothing) for an unknown sensor or an inconsistent patch.
  bool applyPatch(const std::string& sensor, const MapPatch& patch);
  bool setMessage(const std::string& sensor, CellIndex cell, float message_log_ratio);

  // Priors. setPrior throws std::invalid_argument outside (0, 1).
  void setPrior(CellIndex cell, double p_occupied);
  void clearPrior(CellIndex cell);
  // Samples an a-priori map (any resolution/origin: each cell takes the pixel under its centre;
  // 100 = occupied, 0 = free, -1 = unknown, other values = their probability) into the priors.
  // Returns the number of cells given a prior.
  std::size_t setPrior(const OccupancyRaster& apriori, const PriorProbabilities& probabilities);
  // Prior forgetting over elapsed seconds: pi <- M_x^n pi, n = elapsed / period (4.25), toward
  // 0.5. Marks the cells with a prior changed.
  void forgetPrior(double elapsed_seconds);

  bool hasPrior(CellIndex cell) const;
  double prior(CellIndex cell) const;   // default_prior if none
  double belief(CellIndex cell) const;  // P(occupied | all evidence)
  // A cell is known when it has a prior or a message from any sensor.
  bool known(CellIndex cell) const;
  // logit P(occupied) from everything but `sensor`: the prior (or default) plus the other
  // sensors' messages, i.e. the pi message the cell sends to that sensor's node (A.17). NaN
  // when nothing but that sensor informs the cell (no prior, no other message) or the sensor or
  // cell is unknown. Used to judge each sensor against the others (sensor_agreement.h).
  float othersLogit(const std::string& sensor, CellIndex cell) const;
  // The sensor's last message on the cell (log ratio); NaN if none, or unknown sensor / cell.
  float message(const std::string& sensor, CellIndex cell) const;

  const CellBox& changedBox() const { return changed_; }
  MapChanges takeChanges();

  // Stored cells (all layers share them).
  const CellBox& bounds() const { return bounds_; }
  // Known cells' bounding box.
  const CellBox& knownBox() const { return known_; }
  // int8 export of bounds() / of a box (clipped to bounds) in params().export_mode or in the
  // given mode; see OccupancyExportMode.
  OccupancyRaster exportOccupancy() const;
  OccupancyRaster exportOccupancy(const CellBox& box) const;
  OccupancyRaster exportOccupancy(const CellBox& box, OccupancyExportMode mode) const;
  void exportOccupancy(const CellBox& box, OccupancyRaster& out) const;  // reuses out.data
  void exportOccupancy(const CellBox& box, OccupancyRaster& out, OccupancyExportMode mode) const;

  std::size_t memoryBytes() const;
  void reserve(const CellBox& box);

 private:
  struct Sensor {
    std::string name;
    DenseGrid<float> message;  // log ratio, NaN = none
    CellBox observed;
  };
  Sensor* findSensor(const std::string& name);
  const Sensor* findSensor(const std::string& name) const;
  void growFor(const CellBox& box);
  float logitBelief(std::size_t offset) const;
  std::int8_t occupancyValue(std::size_t offset, OccupancyExportMode mode) const;

  GridGeometry geometry_;
  GlobalMapParams params_;
  float default_prior_logit_;
  CellBox bounds_;
  DenseGrid<float> prior_logit_;  // NaN = no prior
  std::vector<std::unique_ptr<Sensor>> sensors_;
  CellBox changed_;
  CellBox known_;
  CellBox prior_box_;  // cells that have had a prior
  CellBox limit_;
  bool resized_ = false;
};

}  // namespace fusion_core::environment
