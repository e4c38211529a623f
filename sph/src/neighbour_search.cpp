// Cell-linked-list neighbour search (see neighbour_search.hpp).

#include "runout/sph/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <omp.h>

namespace runout::sph {

NeighbourList find_neighbours(const std::vector<Vec2>& points, std::size_t first_target,
                              std::size_t target_count, double radius) {
  NeighbourSearch search;
  NeighbourList list;
  search.find(points, first_target, target_count, radius, list);
  return list;
}

void NeighbourSearch::find(const std::vector<Vec2>& points, std::size_t first_target,
                           std::size_t target_count, double radius, NeighbourList& list) {
  list.first_target = first_target;
  list.offsets.assign(target_count + 1, 0);
  list.indices.clear();
  list.kernel_points = nullptr;  // a new list: any kernel table is stale
  list.distance.clear();
  list.kernel_value.clear();
  list.kernel_slope.clear();
  if (points.empty() || target_count == 0) return;
  if (points.size() >= (std::size_t{1} << 32))
    throw std::runtime_error("neighbour search: more than 2^32 points");

  double xmin = std::numeric_limits<double>::max(), ymin = xmin;
  double xmax = -xmin, ymax = -xmin;
  for (const Vec2& p : points) {
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  if (!std::isfinite(xmin + xmax + ymin + ymax))
    throw std::runtime_error("neighbour search: non-finite particle position");
  const double cell = radius;
  const long nx = static_cast<long>((xmax - xmin) / cell) + 1;
  const long ny = static_cast<long>((ymax - ymin) / cell) + 1;
  if (static_cast<double>(nx) * static_cast<double>(ny) > 5e7)
    throw std::runtime_error("neighbour search: particles spread over too large a domain");
  const std::size_t cell_count = static_cast<std::size_t>(nx * ny);

  auto cell_of = [&](const Vec2& p, long& cx, long& cy) {
    cx = std::min(nx - 1, static_cast<long>((p.x - xmin) / cell));
    cy = std::min(ny - 1, static_cast<long>((p.y - ymin) / cell));
  };

  // Counting sort of points by cell; within a cell, ascending point index.
  std::vector<std::size_t>& cell_start = cell_start_;
  std::vector<std::size_t>& point_cell = point_cell_;
  cell_start.assign(cell_count + 1, 0);
  point_cell.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    long cx, cy;
    cell_of(points[i], cx, cy);
    point_cell[i] = static_cast<std::size_t>(cy * nx + cx);
    ++cell_start[point_cell[i] + 1];
  }
  for (std::size_t c = 0; c < cell_count; ++c) cell_start[c + 1] += cell_start[c];
  // The points' indices and coordinates in cell order: a target's candidates are then read from
  // nine contiguous runs of memory.
  std::vector<std::uint32_t>& sorted = sorted_;
  std::vector<Vec2>& sorted_position = sorted_position_;
  sorted.resize(points.size());
  sorted_position.resize(points.size());
  {
    std::vector<std::size_t>& fill = fill_;
    fill.assign(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::size_t k = fill[point_cell[i]]++;
      sorted[k] = static_cast<std::uint32_t>(i);
      sorted_position[k] = points[i];
    }
  }

  const double radius2 = radius * radius;
  // The neighbours of `target` in ascending index, in out[0, count); returns count. `out` only
  // grows, to hold every candidate: each is stored and the count advances only for an accepted
  // one, branch-free, for acceptance (about a third of the candidates) follows no pattern a
  // branch predictor could learn (doc/decisions/0033-inner-loops-same-values-fewer-cycles.md).
  auto gather = [&](std::size_t target, std::vector<std::uint32_t>& out) {
    const Vec2 p = points[target];
    long cx, cy;
    cell_of(p, cx, cy);
    std::size_t count = 0;
    // The cells (cx-1 .. cx+1, jy) of one row are consecutive, so are their points.
    const long row_first = std::max(0L, cx - 1), row_last = std::min(nx - 1, cx + 1);
    for (long jy = std::max(0L, cy - 1); jy <= std::min(ny - 1, cy + 1); ++jy) {
      const std::size_t first = cell_start[static_cast<std::size_t>(jy * nx + row_first)];
      const std::size_t last = cell_start[static_cast<std::size_t>(jy * nx + row_last + 1)];
      if (out.size() < count + (last - first)) out.resize(2 * (count + (last - first)));
      std::uint32_t* slot = out.data();
      for (std::size_t k = first; k < last; ++k) {
        const Vec2 d = p - sorted_position[k];
        slot[count] = sorted[k];
        count += static_cast<std::size_t>(d.x * d.x + d.y * d.y < radius2) &
                 static_cast<std::size_t>(sorted[k] != target);
      }
    }
    // Ascending index. Insertion sort: the nine runs are each ascending already (record 0033
    // measured a branch-free merge of the runs: slower).
    for (std::size_t i = 1; i < count; ++i) {
      const std::uint32_t value = out[i];
      std::size_t j = i;
      for (; j > 0 && out[j - 1] > value; --j) out[j] = out[j - 1];
      out[j] = value;
    }
    return count;
  };

  // One gather per target: each thread gathers a contiguous block of targets into its own
  // buffer (counts per target), then, once all offsets are known, copies its block into place.
  // The list is the same for any number of threads (ascending index within each target).
  const long n = static_cast<long>(target_count);
  std::vector<std::vector<std::uint32_t>>& blocks = blocks_;
#pragma omp parallel
  {
#pragma omp single
    blocks.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<std::uint32_t>& block = blocks[static_cast<std::size_t>(omp_get_thread_num())];
    block.clear();
    block.reserve(static_cast<std::size_t>(n / omp_get_num_threads() + 1) * 32);
    std::vector<std::uint32_t> buffer;
    long block_first = -1;
#pragma omp for schedule(static)
    for (long t = 0; t < n; ++t) {
      if (block_first < 0) block_first = t;
      const std::size_t count = gather(first_target + static_cast<std::size_t>(t), buffer);
      list.offsets[static_cast<std::size_t>(t) + 1] = count;
      block.insert(block.end(), buffer.begin(), buffer.begin() + static_cast<long>(count));
    }
#pragma omp single
    {
      for (std::size_t t = 0; t < target_count; ++t) list.offsets[t + 1] += list.offsets[t];
      list.indices.resize(list.offsets[target_count]);
    }
    if (block_first >= 0)
      std::copy(block.begin(), block.end(),
                list.indices.begin() +
                    static_cast<long>(list.offsets[static_cast<std::size_t>(block_first)]));
  }
}

}  // namespace runout::sph
