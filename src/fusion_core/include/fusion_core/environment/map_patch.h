// The message a sensor node (LocalMap) sends to the fusion node (GlobalMap) for the cells it
// changed (thesis Ch. 5 "datos_celda": per-cell lambda messages). Since only the ratio of the
// lambda message matters (A.12: alpha renormalises), each cell carries one float: the log ratio
// ln(lambda_k(occ)/lambda_k(free)) of message() in cell_belief.h. The patch is dense over a box
// (row-major, x fastest); NaN = the sensor has no message for that cell (never observed it).
// Replacing a cell's message by the same value is harmless, so a patch may cover unchanged cells.
#pragma once

#include "fusion_core/environment/grid_geometry.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace fusion_core::environment {

struct MapPatch {
  CellBox box;
  std::vector<float> message_log_ratio;  // box.cellCount() values, NaN = none

  static constexpr float kNoMessage = std::numeric_limits<float>::quiet_NaN();

  bool empty() const { return box.empty(); }
  // Value of a cell of the box.
  float at(CellIndex c) const {
    return message_log_ratio[static_cast<std::size_t>(c.y - box.min.y) *
                                 static_cast<std::size_t>(box.width()) +
                             static_cast<std::size_t>(c.x - box.min.x)];
  }
  // Shape and contents agree (values.size() == box.cellCount()).
  bool consistent() const {
    return static_cast<std::size_t>(box.cellCount()) == message_log_ratio.size();
  }
};

}  // namespace fusion_core::environment
