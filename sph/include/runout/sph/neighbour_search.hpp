#pragma once
// Cell-linked-list neighbour search (Monaghan 1992 §9; Hockney & Eastwood 1988): points are
// sorted into square cells of side >= the search radius, and each target gathers the points of
// its 3x3 block of cells. Rebuilt every step. The result is a compressed list per target (CSR),
// in ascending point index, so every later sum over neighbours is a gather in a fixed order and
// results do not depend on the number of OpenMP threads.

#include <cstddef>
#include <vector>

#include "runout/sph/vec2.hpp"

namespace runout::sph {

struct NeighbourList {
  // Neighbours of target t (a point index in [first_target, first_target + target_count)):
  // indices[offsets[t - first_target] .. offsets[t - first_target + 1]), the target itself excluded.
  std::size_t first_target = 0;
  std::vector<std::size_t> offsets;
  std::vector<std::size_t> indices;

  std::size_t begin(std::size_t target) const { return offsets[target - first_target]; }
  std::size_t end(std::size_t target) const { return offsets[target - first_target + 1]; }
  std::size_t pair_count() const { return indices.size(); }
};

// All points within `radius` (strictly less) of each target among `points`. Targets are the
// points [first_target, first_target + target_count). OpenMP over targets.
NeighbourList find_neighbours(const std::vector<Vec2>& points, std::size_t first_target,
                              std::size_t target_count, double radius);

}  // namespace runout::sph
