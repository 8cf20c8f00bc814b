#include "fusion_core/environment/global_map.h"

#include "fusion_core/environment/map_server_io.h"
#include "fusion_core/environment/window_iterator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fusion_core::environment {

namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();

float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

void checkOpenProbability(double p, const std::string& name) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument(name + " must be in (0, 1), got " + std::to_string(p));
  }
}

}  // namespace

void GlobalMapParams::validate(const std::string& where) const {
  checkOpenProbability(default_prior, where + "default_prior");
  checkOpenProbability(occupied_threshold, where + "occupied_threshold");
  checkOpenProbability(free_threshold, where + "free_threshold");
  if (!(free_threshold < occupied_threshold)) {
    throw std::invalid_argument(where + "free_threshold must be below occupied_threshold");
  }
  if (!(prior_forgetting.time_constant > 0.0) || !(prior_forgetting.period > 0.0) ||
      !std::isfinite(prior_forgetting.period)) {
    throw std::invalid_argument(where +
                                "prior_forgetting needs time_constant > 0 and a finite period > 0");
  }
  if (growth_chunk_cells <= 0 || growth_chunk_cells > 4096) {
    throw std::invalid_argument(where + "growth_chunk_cells must be in [1, 4096]");
  }
  if (max_extent_cells <= 0 || max_extent_cells > 1000000000) {
    throw std::invalid_argument(where + "max_extent_cells must be in [1, 1e9]");
  }
}

void PriorProbabilities::validate(const std::string& where) const {
  checkOpenProbability(occupied, where + "occupied");
  checkOpenProbability(free, where + "free");
  if (unknown) checkOpenProbability(*unknown, where + "unknown");
}

GlobalMap::GlobalMap(const GridGeometry& geometry, const GlobalMapParams& params)
    : geometry_(geometry), params_(params), prior_logit_(params.growth_chunk_cells, kNone) {
  params_.validate("global map: ");
  default_prior_logit_ = logit(params_.default_prior);
  limit_ = extentBox(params_.max_extent_cells);
}

GlobalMap::Sensor* GlobalMap::findSensor(const std::string& name) {
  for (auto& s : sensors_) {
    if (s->name == name) return s.get();
  }
  return nullptr;
}

const GlobalMap::Sensor* GlobalMap::findSensor(const std::string& name) const {
  for (const auto& s : sensors_) {
    if (s->name == name) return s.get();
  }
  return nullptr;
}

bool GlobalMap::addSensor(const std::string& name) {
  if (findSensor(name)) return false;
  auto sensor = std::make_unique<Sensor>(
      Sensor{name, DenseGrid<float>(params_.growth_chunk_cells, kNone), CellBox{}});
  sensor->message.growToInclude(bounds_);
  sensors_.push_back(std::move(sensor));
  return true;
}

bool GlobalMap::removeSensor(const std::string& name) {
  auto it = std::find_if(sensors_.begin(), sensors_.end(),
                         [&](const std::unique_ptr<Sensor>& s) { return s->name == name; });
  if (it == sensors_.end()) return false;
  changed_.include((*it)->observed);
  sensors_.erase(it);
  // Cells only that sensor knew become unknown again: recompute the known box lazily as the
  // union of the remaining layers' boxes (a bound, not exact).
  known_ = prior_box_;
  for (const auto& s : sensors_) known_.include(s->observed);
  return true;
}

bool GlobalMap::hasSensor(const std::string& name) const { return findSensor(name) != nullptr; }

std::vector<std::string> GlobalMap::sensorNames() const {
  std::vector<std::string> names;
  names.reserve(sensors_.size());
  for (const auto& s : sensors_) names.push_back(s->name);
  return names;
}

void GlobalMap::growFor(const CellBox& box) {
  if (box.empty()) return;
  if (!bounds_.empty() && bounds_.contains(box.min) && bounds_.contains(box.max)) return;
  prior_logit_.growToInclude(box);
  bounds_ = prior_logit_.bounds();
  for (auto& s : sensors_) s->message.growToInclude(bounds_);
  resized_ = true;
}

void GlobalMap::reserve(const CellBox& box) { growFor(box); }

bool GlobalMap::applyPatch(const std::string& sensor_name, const MapPatch& patch) {
  Sensor* sensor = findSensor(sensor_name);
  if (!sensor || !patch.consistent()) return false;
  if (patch.empty()) return true;
  if (!limit_.contains(patch.box.min) || !limit_.contains(patch.box.max)) return false;
  growFor(patch.box);
  const std::size_t width = static_cast<std::size_t>(patch.box.width());
  CellBox touched;
  for (std::int32_t y = patch.box.min.y; y <= patch.box.max.y; ++y) {
    const float* in = patch.message_log_ratio.data() + (y - patch.box.min.y) * width;
    float* out = sensor->message.row(y) + (patch.box.min.x - bounds_.min.x);
    std::int32_t first = -1, last = -1;
    for (std::size_t x = 0; x < width; ++x) {
      const float v = in[x];
      if (!std::isfinite(v)) continue;
      out[x] = v;
      if (first < 0) first = static_cast<std::int32_t>(x);
      last = static_cast<std::int32_t>(x);
    }
    if (first >= 0) {
      touched.include(CellIndex{patch.box.min.x + first, y});
      touched.include(CellIndex{patch.box.min.x + last, y});
    }
  }
  sensor->observed.include(touched);
  changed_.include(touched);
  known_.include(touched);
  return true;
}

bool GlobalMap::setMessage(const std::string& sensor_name, CellIndex cell,
                           float message_log_ratio) {
  Sensor* sensor = findSensor(sensor_name);
  if (!sensor || !std::isfinite(message_log_ratio) || !limit_.contains(cell)) return false;
  growFor(CellBox::of(cell, cell));
  sensor->message[cell] = message_log_ratio;
  sensor->observed.include(cell);
  changed_.include(cell);
  known_.include(cell);
  return true;
}

void GlobalMap::setPrior(CellIndex cell, double p_occupied) {
  checkOpenProbability(p_occupied, "prior");
  if (!limit_.contains(cell)) throw std::invalid_argument("prior: cell outside the map's extent");
  growFor(CellBox::of(cell, cell));
  prior_logit_[cell] = logit(p_occupied);
  prior_box_.include(cell);
  changed_.include(cell);
  known_.include(cell);
}

void GlobalMap::clearPrior(CellIndex cell) {
  float* p = prior_logit_.find(cell);
  if (!p || std::isnan(*p)) return;
  *p = kNone;
  changed_.include(cell);
}

std::size_t GlobalMap::setPrior(const OccupancyRaster& apriori,
                                const PriorProbabilities& probabilities) {
  probabilities.validate("prior probabilities: ");
  if (apriori.width <= 0 || apriori.height <= 0 || !(apriori.resolution > 0.0) ||
      apriori.data.size() !=
          static_cast<std::size_t>(apriori.width) * static_cast<std::size_t>(apriori.height)) {
    throw std::invalid_argument("a-priori map: inconsistent raster");
  }
  const double max_x = apriori.origin_x + apriori.width * apriori.resolution;
  const double max_y = apriori.origin_y + apriori.height * apriori.resolution;
  // Cells whose centre lies on the raster.
  const CellBox box =
      geometry_.boxOf(apriori.origin_x, apriori.origin_y, max_x, max_y).intersection(limit_);
  if (box.empty()) return 0;
  growFor(box);
  const float occupied = logit(probabilities.occupied);
  const float free = logit(probabilities.free);
  const float unknown = probabilities.unknown ? logit(*probabilities.unknown) : kNone;
  std::size_t count = 0;
  for (WindowIterator it(box); !it.isPastEnd(); ++it) {
    const CellIndex c = *it;
    const double column =
        std::floor((geometry_.centerX(c.x) - apriori.origin_x) / apriori.resolution);
    const double row = std::floor((geometry_.centerY(c.y) - apriori.origin_y) / apriori.resolution);
    if (column < 0 || row < 0 || column >= apriori.width || row >= apriori.height) continue;
    const std::int8_t v =
        apriori.at(static_cast<std::int32_t>(column), static_cast<std::int32_t>(row));
    float value;
    if (v == 100) {
      value = occupied;
    } else if (v == 0) {
      value = free;
    } else if (v < 0 || v > 100) {
      value = unknown;
    } else {
      value = logit(v / 100.0);
    }
    prior_logit_[c] = value;
    if (std::isnan(value)) continue;
    prior_box_.include(c);
    known_.include(c);
    ++count;
  }
  changed_.include(box);
  return count;
}

void GlobalMap::forgetPrior(double elapsed_seconds) {
  if (!params_.prior_forgetting.enabled() || !(elapsed_seconds > 0.0) || prior_box_.empty()) {
    return;
  }
  const ForgettingMatrix m = params_.prior_forgetting.perPeriod().repeated(
      elapsed_seconds / params_.prior_forgetting.period);
  // pi <- M_x pi on P(occ); the prior is stored as its logit, for which this is the same map as
  // the evidence's: tanh(l'/2) = (2s - 1) tanh(l/2).
  for (WindowIterator it(prior_box_); !it.isPastEnd(); ++it) {
    float& l = prior_logit_[*it];
    if (!std::isnan(l)) l = forgetEvidence(l, m);
  }
  changed_.include(prior_box_);
}

bool GlobalMap::hasPrior(CellIndex cell) const { return !std::isnan(prior_logit_.get(cell)); }

double GlobalMap::prior(CellIndex cell) const {
  const float l = prior_logit_.get(cell);
  return std::isnan(l) ? params_.default_prior : 1.0 / (1.0 + std::exp(-static_cast<double>(l)));
}

float GlobalMap::logitBelief(std::size_t offset) const {
  const float p = prior_logit_.values()[offset];
  float l = std::isnan(p) ? default_prior_logit_ : p;
  for (const auto& s : sensors_) {
    const float m = s->message.values()[offset];
    if (!std::isnan(m)) l += m;
  }
  return l;
}

double GlobalMap::belief(CellIndex cell) const {
  if (!bounds_.contains(cell)) return params_.default_prior;
  return 1.0 / (1.0 + std::exp(-static_cast<double>(logitBelief(prior_logit_.offset(cell)))));
}

bool GlobalMap::known(CellIndex cell) const {
  if (!bounds_.contains(cell)) return false;
  const std::size_t offset = prior_logit_.offset(cell);
  if (!std::isnan(prior_logit_.values()[offset])) return true;
  for (const auto& s : sensors_) {
    if (!std::isnan(s->message.values()[offset])) return true;
  }
  return false;
}

float GlobalMap::othersLogit(const std::string& sensor_name, CellIndex cell) const {
  const Sensor* sensor = findSensor(sensor_name);
  if (!sensor || !bounds_.contains(cell)) return kNone;
  const std::size_t offset = prior_logit_.offset(cell);
  const float p = prior_logit_.values()[offset];
  bool informed = !std::isnan(p);
  float l = informed ? p : default_prior_logit_;
  for (const auto& s : sensors_) {
    if (s.get() == sensor) continue;
    const float m = s->message.values()[offset];
    if (std::isnan(m)) continue;
    l += m;
    informed = true;
  }
  return informed ? l : kNone;
}

float GlobalMap::message(const std::string& sensor_name, CellIndex cell) const {
  const Sensor* sensor = findSensor(sensor_name);
  if (!sensor || !bounds_.contains(cell)) return kNone;
  return sensor->message.values()[prior_logit_.offset(cell)];
}

MapChanges GlobalMap::takeChanges() {
  MapChanges changes{changed_.intersection(bounds_), resized_};
  changed_ = CellBox{};
  resized_ = false;
  return changes;
}

std::int8_t GlobalMap::occupancyValue(std::size_t offset, OccupancyExportMode mode) const {
  bool is_known = !std::isnan(prior_logit_.values()[offset]);
  for (const auto& s : sensors_) is_known = is_known || !std::isnan(s->message.values()[offset]);
  if (!is_known) return OccupancyRaster::kUnknown;
  const double b = 1.0 / (1.0 + std::exp(-static_cast<double>(logitBelief(offset))));
  if (mode != OccupancyExportMode::kProbability) {
    MapServerInterpretation how;
    how.mode =
        mode == OccupancyExportMode::kScale ? MapServerMode::kScale : MapServerMode::kTrinary;
    how.occupied_thresh = params_.occupied_threshold;
    how.free_thresh = params_.free_threshold;
    return mapServerValue(b, how);
  }
  // Percent rounded toward 50: a whole-percent threshold (64, 36) then classifies the value
  // exactly as the belief (b >= 0.64 <=> value >= 64), so a map_saver PGM and the OctoMap agree.
  const double percent = 100.0 * b;
  const double rounded = b >= 0.5 ? std::floor(percent + 1e-5) : std::ceil(percent - 1e-5);
  return static_cast<std::int8_t>(std::clamp(rounded, 0.0, 100.0));
}

OccupancyRaster GlobalMap::exportOccupancy() const { return exportOccupancy(bounds_); }

OccupancyRaster GlobalMap::exportOccupancy(const CellBox& box) const {
  return exportOccupancy(box, params_.export_mode);
}

OccupancyRaster GlobalMap::exportOccupancy(const CellBox& box, OccupancyExportMode mode) const {
  OccupancyRaster out;
  exportOccupancy(box, out, mode);
  return out;
}

void GlobalMap::exportOccupancy(const CellBox& requested, OccupancyRaster& out) const {
  exportOccupancy(requested, out, params_.export_mode);
}

void GlobalMap::exportOccupancy(const CellBox& requested, OccupancyRaster& out,
                                OccupancyExportMode mode) const {
  const CellBox box = requested.intersection(bounds_);
  out.resolution = geometry_.resolution();
  if (box.empty()) {
    out.width = out.height = 0;
    out.first_cell = requested.empty() ? CellIndex{} : requested.min;
    out.origin_x = geometry_.cornerX(out.first_cell.x);
    out.origin_y = geometry_.cornerY(out.first_cell.y);
    out.data.clear();
    return;
  }
  out.width = static_cast<std::int32_t>(box.width());
  out.height = static_cast<std::int32_t>(box.height());
  out.first_cell = box.min;
  out.origin_x = geometry_.cornerX(box.min.x);
  out.origin_y = geometry_.cornerY(box.min.y);
  out.data.resize(static_cast<std::size_t>(box.cellCount()));
  std::size_t i = 0;
  for (WindowIterator it(box); !it.isPastEnd(); ++it) {
    out.data[i++] = occupancyValue(prior_logit_.offset(*it), mode);
  }
}

std::size_t GlobalMap::memoryBytes() const {
  std::size_t bytes = prior_logit_.memoryBytes();
  for (const auto& s : sensors_) bytes += s->message.memoryBytes() + sizeof(Sensor);
  return bytes;
}

}  // namespace fusion_core::environment
