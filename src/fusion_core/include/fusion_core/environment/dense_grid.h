// Dense storage of one value per cell over a rectangle of cells that grows as the robot explores.
// The stored rectangle is always a union of square chunks aligned to global cell coordinates
// (multiples of chunk_cells), so growing keeps every cell's index and value; new cells take the
// fill value. Row-major (x fastest) contiguous array: the map hot paths index it directly.
#pragma once

#include "fusion_core/environment/grid_geometry.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace fusion_core::environment {

template <typename T>
class DenseGrid {
 public:
  // chunk_cells > 0: growth granularity (cells per chunk side). fill: value of unseen cells.
  explicit DenseGrid(int chunk_cells = 64, T fill = T{}) : chunk_(chunk_cells), fill_(fill) {
    if (chunk_cells <= 0) throw std::invalid_argument("DenseGrid: chunk_cells must be positive");
  }

  // Stored cells (empty box when nothing is stored yet).
  const CellBox& bounds() const { return bounds_; }
  int chunkCells() const { return chunk_; }
  const T& fill() const { return fill_; }
  bool contains(CellIndex c) const { return bounds_.contains(c); }

  // Grows (never shrinks) the stored rectangle to cover `box`, rounded out to whole chunks.
  // Returns true if it reallocated.
  bool growToInclude(const CellBox& box) {
    if (box.empty()) return false;
    if (!bounds_.empty() && bounds_.contains(box.min) && bounds_.contains(box.max)) return false;
    CellBox wanted = bounds_;
    wanted.include(box);
    wanted.min = {floorChunk(wanted.min.x), floorChunk(wanted.min.y)};
    wanted.max = {floorChunk(wanted.max.x) + chunk_ - 1, floorChunk(wanted.max.y) + chunk_ - 1};
    resizeTo(wanted);
    return true;
  }
  bool growToInclude(CellIndex c) { return growToInclude(CellBox::of(c, c)); }

  // Unchecked access to a stored cell.
  T& operator[](CellIndex c) { return data_[offset(c)]; }
  const T& operator[](CellIndex c) const { return data_[offset(c)]; }
  // Value of any cell: the fill value outside the stored rectangle.
  const T& get(CellIndex c) const { return contains(c) ? data_[offset(c)] : fill_; }
  // Pointer to a stored cell, nullptr outside.
  T* find(CellIndex c) { return contains(c) ? &data_[offset(c)] : nullptr; }
  const T* find(CellIndex c) const { return contains(c) ? &data_[offset(c)] : nullptr; }

  // Row access for tight loops: pointer to cell (bounds.min.x, y); stride() values per row.
  T* row(std::int32_t y) { return data_.data() + rowOffset(y); }
  const T* row(std::int32_t y) const { return data_.data() + rowOffset(y); }
  std::size_t offset(CellIndex c) const {
    return rowOffset(c.y) + static_cast<std::size_t>(c.x - bounds_.min.x);
  }
  std::int64_t stride() const { return bounds_.width(); }

  std::vector<T>& values() { return data_; }
  const std::vector<T>& values() const { return data_; }
  std::size_t memoryBytes() const { return data_.capacity() * sizeof(T); }

 private:
  std::int32_t floorChunk(std::int32_t v) const {
    const std::int64_t q =
        (std::int64_t{v} >= 0) ? v / chunk_ : -((-std::int64_t{v} + chunk_ - 1) / chunk_);
    return static_cast<std::int32_t>(q * chunk_);
  }
  std::size_t rowOffset(std::int32_t y) const {
    return static_cast<std::size_t>(y - bounds_.min.y) * static_cast<std::size_t>(bounds_.width());
  }
  void resizeTo(const CellBox& wanted) {
    std::vector<T> grown(static_cast<std::size_t>(wanted.cellCount()), fill_);
    if (!bounds_.empty()) {
      const std::size_t new_stride = static_cast<std::size_t>(wanted.width());
      const std::size_t old_stride = static_cast<std::size_t>(bounds_.width());
      for (std::int32_t y = bounds_.min.y; y <= bounds_.max.y; ++y) {
        const T* from = data_.data() + static_cast<std::size_t>(y - bounds_.min.y) * old_stride;
        T* to = grown.data() + static_cast<std::size_t>(y - wanted.min.y) * new_stride +
                static_cast<std::size_t>(bounds_.min.x - wanted.min.x);
        std::copy(from, from + old_stride, to);
      }
    }
    data_.swap(grown);
    bounds_ = wanted;
  }

  int chunk_;
  T fill_;
  CellBox bounds_;
  std::vector<T> data_;
};

}  // namespace fusion_core::environment
