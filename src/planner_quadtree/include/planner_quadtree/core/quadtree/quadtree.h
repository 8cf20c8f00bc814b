#pragma once
// The planner's environment representation (thesis 5.3.3.1): square cells labelled Empty,
// Full or Mixed. Only Mixed cells have four children; a Mixed cell splits until it is no longer
// Mixed or reaches the minimum size (Mixed leaves are allowed). The tree is a function of the
// grid, the configuration and the refined areas only, so an incremental update, which
// re-derives just the nodes over the changed cells, gives the same tree as a rebuild; equal
// siblings merge because a parent whose cells became uniform drops its children.

#include "planner_quadtree/core/map/occupancy_grid.h"
#include "planner_quadtree/core/quadtree/count_pyramid.h"

#include <cstdint>
#include <string>
#include <vector>

namespace planner_quadtree {

enum class CellLabel : std::uint8_t { Empty, Full, Mixed };

inline bool isBlocked(CellLabel l) { return l != CellLabel::Empty; }

struct QuadtreeNode {
  int x = 0, y = 0;        // lower-left cell of the node
  std::uint8_t level = 0;  // side = 2^level cells
  CellLabel label = CellLabel::Empty;
  std::int32_t child = -1;  // first of four children (SW, SE, NW, NE), -1 for a leaf
  int size() const { return 1 << level; }
  bool isLeaf() const { return child < 0; }
  CellRect rect() const { return {x, y, x + size(), y + size()}; }
};

struct QuadtreeConfig {
  OccupancyThresholds thresholds;
  double min_cell_size = 0.1;      // m, smallest cell of the plain tree (rounded to 2^k cells)
  double refined_cell_size = 0.1;  // m, smallest cell inside refined areas
};

std::string validateQuadtreeConfig(const QuadtreeConfig& c);

class Quadtree {
 public:
  // Returns an empty string, or why the grid or the configuration was refused (the tree is
  // then empty).
  std::string build(const OccupancyGrid& grid, const QuadtreeConfig& config);
  // The grid must have the geometry of the built one; only cells in `changed` are re-read.
  std::string update(const OccupancyGrid& grid, const CellRect& changed);
  // Splits Mixed leaves over `rect` down to the refined size (lazy refinement, 5.3.3.1).
  // Returns the number of leaves that were split.
  int refine(const CellRect& rect);
  void clearRefinements();

  bool empty() const { return nodes_.empty(); }
  const QuadtreeNode& node(int i) const { return nodes_[i]; }
  int root() const { return 0; }
  // Leaf containing cell (cx, cy) of the padded square, or -1 outside it.
  int leafAt(int cx, int cy) const;
  // Leaf containing a map-frame point, or -1 outside the tree.
  int leafAtPoint(const Vec2& p) const;
  // Blocked when outside the tree (padding inside the tree is Full already).
  bool blockedAt(int cx, int cy) const {
    const int l = leafAt(cx, cy);
    return l < 0 || isBlocked(nodes_[l].label);
  }
  std::vector<QuadtreeNode> leaves() const;
  std::size_t leafCount() const;
  // Calls f(const QuadtreeNode&) for each leaf overlapping rect.
  template <class F>
  void forEachLeafIn(const CellRect& rect, F&& f) const {
    if (!empty()) visitLeaves(0, rect, f);
  }

  const OccupancyGrid& gridGeometry() const { return geometry_; }  // values left empty
  double resolution() const { return geometry_.resolution; }
  Vec2 origin() const { return {geometry_.origin_x, geometry_.origin_y}; }
  int side() const { return pyramid_.side(); }
  Vec2 cornerOf(int cx, int cy) const { return geometry_.toWorld(cx, cy); }
  const QuadtreeConfig& config() const { return config_; }
  CellClass cellClass(int x, int y) const {
    return classes_[static_cast<std::size_t>(y) * geometry_.width + x];
  }

 private:
  template <class F>
  void visitLeaves(int i, const CellRect& rect, F& f) const {
    const QuadtreeNode& n = nodes_[i];
    if (!n.rect().intersects(rect)) return;
    if (n.isLeaf()) {
      f(n);
      return;
    }
    for (int k = 0; k < 4; ++k) visitLeaves(n.child + k, rect, f);
  }
  CellLabel labelOf(const QuadtreeNode& n) const;
  bool splits(const QuadtreeNode& n) const;
  void derive(int i);                          // (re)builds node i's subtree from scratch
  void rederive(int i, const CellRect& rect);  // only the nodes over rect
  void makeLeaf(int i);
  void release(int first_child);
  int allocateChildren();

  QuadtreeConfig config_;
  OccupancyGrid geometry_;
  std::vector<CellClass> classes_;
  CountPyramid pyramid_;
  std::vector<QuadtreeNode> nodes_;
  std::vector<std::int32_t> free_blocks_;
  std::vector<CellRect> refined_;
  int min_level_ = 0, refined_level_ = 0;
};

}  // namespace planner_quadtree
