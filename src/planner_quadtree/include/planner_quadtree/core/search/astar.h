#pragma once
// A* over the roadmap with the Euclidean heuristic (admissible: edge costs are Euclidean
// lengths), and the choice between it and Dijkstra (the thesis's search, 5.3.3.2).

#include "planner_quadtree/core/map/occupancy_grid.h"
#include "planner_quadtree/core/search/dijkstra.h"

#include <string>
#include <vector>

namespace planner_quadtree {

enum class SearchAlgorithm { Dijkstra, AStar };

// "dijkstra" or "astar"; false for anything else.
bool parseSearchAlgorithm(const std::string& name, SearchAlgorithm& out);

// positions[i] is node i's map-frame position.
ShortestPath astar(const WeightedGraph& graph, const std::vector<Vec2>& positions,
                   std::size_t source, std::size_t target);

ShortestPath shortestPath(SearchAlgorithm algorithm, const WeightedGraph& graph,
                          const std::vector<Vec2>& positions, std::size_t source,
                          std::size_t target);

}  // namespace planner_quadtree
