#include "planner_quadtree/core/quadtree/quadtree.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace planner_quadtree {
namespace {

// Smallest k with 2^k cells >= size / resolution.
int levelFor(double size, double resolution) {
  const double cells = size / resolution;
  int k = 0;
  while ((1 << k) < cells - 1e-9) ++k;
  return k;
}

}  // namespace

std::string validateQuadtreeConfig(const QuadtreeConfig& c) {
  const std::string t = validateThresholds(c.thresholds);
  if (!t.empty()) return t;
  if (!(c.min_cell_size > 0.0 && std::isfinite(c.min_cell_size))) {
    return "min_cell_size must be a positive number";
  }
  if (!(c.refined_cell_size > 0.0 && c.refined_cell_size <= c.min_cell_size)) {
    return "refined_cell_size must be positive and at most min_cell_size";
  }
  return {};
}

std::string Quadtree::build(const OccupancyGrid& grid, const QuadtreeConfig& config) {
  nodes_.clear();
  free_blocks_.clear();
  refined_.clear();
  std::string why = validateGrid(grid);
  if (why.empty()) why = validateQuadtreeConfig(config);
  if (!why.empty()) return why;
  config_ = config;
  geometry_ = grid;
  geometry_.values.clear();
  min_level_ = levelFor(config.min_cell_size, grid.resolution);
  refined_level_ = levelFor(config.refined_cell_size, grid.resolution);
  classes_.resize(grid.values.size());
  for (std::size_t i = 0; i < grid.values.size(); ++i) {
    classes_[i] = classify(grid.values[i], grid.encoding, config.thresholds);
  }
  pyramid_.build(classes_, grid.width, grid.height);
  QuadtreeNode root;
  root.level = static_cast<std::uint8_t>(pyramid_.top());
  nodes_.push_back(root);
  derive(0);
  return {};
}

std::string Quadtree::update(const OccupancyGrid& grid, const CellRect& changed) {
  if (empty()) return "the quadtree was never built";
  if (grid.width != geometry_.width || grid.height != geometry_.height ||
      grid.resolution != geometry_.resolution || grid.origin_x != geometry_.origin_x ||
      grid.origin_y != geometry_.origin_y || grid.encoding != geometry_.encoding ||
      grid.values.size() != classes_.size()) {
    return "the grid's geometry changed: rebuild the quadtree";
  }
  const CellRect r = changed.intersection(grid.bounds());
  if (r.empty()) return {};
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      if (!isValidValue(grid.at(x, y), grid.encoding)) {
        return "value out of range in the changed cells";
      }
    }
  }
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * grid.width + x;
      const CellClass now = classify(grid.values[i], grid.encoding, config_.thresholds);
      pyramid_.change(x, y, classes_[i], now);
      classes_[i] = now;
    }
  }
  rederive(0, r);
  return {};
}

int Quadtree::refine(const CellRect& rect) {
  if (empty() || rect.empty() || refined_level_ >= min_level_) return 0;
  const std::size_t before = leafCount();
  refined_.push_back(rect);
  rederive(0, rect);
  const int split = static_cast<int>((leafCount() - before) / 3);
  if (split == 0) refined_.pop_back();  // nothing Mixed there: keep the list short
  return split;
}

void Quadtree::clearRefinements() {
  const std::vector<CellRect> old = std::move(refined_);
  refined_.clear();
  for (const CellRect& r : old) rederive(0, r);
}

CellLabel Quadtree::labelOf(const QuadtreeNode& n) const {
  const BlockCounts& c = pyramid_.at(n.level, n.x >> n.level, n.y >> n.level);
  const std::uint32_t area = 1u << (2 * n.level);
  if (c.occupied == 0 && c.unknown == 0) return CellLabel::Empty;
  const std::uint32_t full =
      c.occupied + (config_.thresholds.unknown_as == UnknownAs::Full ? c.unknown : 0u);
  return full == area ? CellLabel::Full : CellLabel::Mixed;
}

bool Quadtree::splits(const QuadtreeNode& n) const {
  if (n.level == 0 || n.label != CellLabel::Mixed) return false;
  const BlockCounts& c = pyramid_.at(n.level, n.x >> n.level, n.y >> n.level);
  if (c.unknown == (1u << (2 * n.level))) return false;  // all unknown: splitting tells nothing
  if (n.level > min_level_) return true;
  if (n.level <= refined_level_) return false;
  const CellRect r = n.rect();
  return std::any_of(refined_.begin(), refined_.end(),
                     [&](const CellRect& a) { return a.intersects(r); });
}

int Quadtree::allocateChildren() {
  if (!free_blocks_.empty()) {
    const int first = free_blocks_.back();
    free_blocks_.pop_back();
    return first;
  }
  const int first = static_cast<int>(nodes_.size());
  nodes_.resize(nodes_.size() + 4);
  return first;
}

void Quadtree::release(int first_child) {
  for (int k = 0; k < 4; ++k) {
    if (!nodes_[first_child + k].isLeaf()) release(nodes_[first_child + k].child);
  }
  free_blocks_.push_back(first_child);
}

void Quadtree::makeLeaf(int i) {
  if (!nodes_[i].isLeaf()) {
    release(nodes_[i].child);
    nodes_[i].child = -1;
  }
}

void Quadtree::derive(int i) {
  nodes_[i].label = labelOf(nodes_[i]);
  if (!splits(nodes_[i])) {
    makeLeaf(i);
    return;
  }
  if (nodes_[i].isLeaf()) {
    const int first = allocateChildren();  // may reallocate nodes_
    nodes_[i].child = first;
  }
  const QuadtreeNode n = nodes_[i];
  const int half = n.size() / 2;
  for (int k = 0; k < 4; ++k) {
    QuadtreeNode& c = nodes_[n.child + k];
    c.x = n.x + (k % 2) * half;
    c.y = n.y + (k / 2) * half;
    c.level = static_cast<std::uint8_t>(n.level - 1);
    c.child = -1;
  }
  for (int k = 0; k < 4; ++k) derive(n.child + k);
}

void Quadtree::rederive(int i, const CellRect& rect) {
  if (!nodes_[i].rect().intersects(rect)) return;
  if (nodes_[i].isLeaf()) {
    derive(i);
    return;
  }
  nodes_[i].label = labelOf(nodes_[i]);
  if (!splits(nodes_[i])) {
    makeLeaf(i);
    return;
  }
  const int first = nodes_[i].child;
  for (int k = 0; k < 4; ++k) rederive(first + k, rect);
}

int Quadtree::leafAt(int cx, int cy) const {
  if (empty() || cx < 0 || cy < 0 || cx >= side() || cy >= side()) return -1;
  int i = 0;
  while (!nodes_[i].isLeaf()) {
    const QuadtreeNode& n = nodes_[i];
    const int half = n.size() / 2;
    i = n.child + (cx >= n.x + half ? 1 : 0) + (cy >= n.y + half ? 2 : 0);
  }
  return i;
}

int Quadtree::leafAtPoint(const Vec2& p) const {
  const double cx = std::floor((p.x() - geometry_.origin_x) / geometry_.resolution);
  const double cy = std::floor((p.y() - geometry_.origin_y) / geometry_.resolution);
  if (!(cx >= 0 && cy >= 0 && cx < side() && cy < side())) return -1;
  return leafAt(static_cast<int>(cx), static_cast<int>(cy));
}

std::vector<QuadtreeNode> Quadtree::leaves() const {
  std::vector<QuadtreeNode> out;
  forEachLeafIn({0, 0, side(), side()}, [&](const QuadtreeNode& n) { out.push_back(n); });
  return out;
}

std::size_t Quadtree::leafCount() const {
  std::size_t count = 0;
  forEachLeafIn({0, 0, side(), side()}, [&](const QuadtreeNode&) { ++count; });
  return count;
}

}  // namespace planner_quadtree
