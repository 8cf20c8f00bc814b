#pragma once
// A grid of cell states: the true world or the a-priori map, as read from map_server files.

#include <cstdint>
#include <vector>

#include "robot_sim/grid/grid_geometry.h"

namespace robot_sim {

enum class CellState : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  explicit OccupancyGrid(const GridGeometry& geometry, CellState fill = CellState::kFree)
      : geometry_(geometry), cells_(geometry.size(), fill) {}

  const GridGeometry& geometry() const { return geometry_; }
  CellState at(const CellIndex& c) const { return cells_[geometry_.linear(c)]; }
  void set(const CellIndex& c, CellState s) { cells_[geometry_.linear(c)] = s; }
  // Cells outside the grid count as free: rays leave the world there.
  bool occupied(const CellIndex& c) const {
    return geometry_.contains(c) && at(c) == CellState::kOccupied;
  }
  const std::vector<CellState>& cells() const { return cells_; }
  std::size_t count(CellState s) const;

 private:
  GridGeometry geometry_;
  std::vector<CellState> cells_;
};

}  // namespace robot_sim
