// Floating clusters, block by block on the threads (see floating_clusters.hpp).

#include "runout/sph/floating_clusters.hpp"

#include <omp.h>

#include <algorithm>
#include <utility>

namespace runout::sph {

namespace {

// The root of i, halving the path on the way (every node visited then points to its
// grandparent). Only for nodes whose paths no other thread writes.
int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    int& up = parent[static_cast<std::size_t>(i)];
    up = parent[static_cast<std::size_t>(up)];
    i = up;
  }
  return i;
}

// The root of i without writing: for the labelling, while other threads read the same trees.
int read_root(const std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)];
  return i;
}

// Joins the trees of i and j under the smaller root.
void unite(std::vector<int>& parent, int i, int j) {
  const int a = find_root(parent, i), b = find_root(parent, j);
  if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
}

}  // namespace

std::vector<char> floating_rows(const SparseRows& rows, const std::vector<char>& anchored) {
  const int n = static_cast<int>(anchored.size());
  std::vector<int> parent(static_cast<std::size_t>(n)), root(static_cast<std::size_t>(n));
  std::vector<char> anchored_root(static_cast<std::size_t>(n), 0),
      floating(static_cast<std::size_t>(n));
  std::vector<std::vector<std::pair<int, int>>> between_blocks;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), thread = omp_get_thread_num();
#pragma omp single
    between_blocks.resize(static_cast<std::size_t>(threads));
    // Rows [first, last) are this thread's block: the trees inside it are its own to write.
    const int first = static_cast<int>(static_cast<long>(n) * thread / threads);
    const int last = static_cast<int>(static_cast<long>(n) * (thread + 1) / threads);
    std::vector<std::pair<int, int>>& crossing = between_blocks[static_cast<std::size_t>(thread)];
    // The components inside the block, by depth-first search over the block's own couplings:
    // every row of one gets the first row the scan met as its parent (a tree of depth one).
    // Couplings to rows of other blocks (and, for a pattern that is not symmetric, to rows of an
    // earlier component of the block) are kept for the single thread below.
    std::vector<int> stack;
    for (int i = first; i < last; ++i) parent[static_cast<std::size_t>(i)] = -1;
    for (int seed = first; seed < last; ++seed) {
      if (parent[static_cast<std::size_t>(seed)] >= 0) continue;
      parent[static_cast<std::size_t>(seed)] = seed;
      stack.push_back(seed);
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        for (std::size_t k = 0; k < rows.size(static_cast<std::size_t>(i)); ++k) {
          const int j = rows.column(static_cast<std::size_t>(i), k);
          if (j < first || j >= last) {
            crossing.emplace_back(i, j);
          } else if (parent[static_cast<std::size_t>(j)] < 0) {
            parent[static_cast<std::size_t>(j)] = seed;
            stack.push_back(j);
          } else if (parent[static_cast<std::size_t>(j)] != seed) {
            // Only where the pattern is not symmetric (j belongs to an earlier seed's search,
            // which did not reach i): kept for the join, so that every coupling joins its two
            // rows wherever the blocks fall.
            crossing.emplace_back(i, j);
          }
        }
      }
    }
#pragma omp barrier
#pragma omp single
    for (const auto& edges : between_blocks)
      for (const auto& [i, j] : edges) unite(parent, i, j);
    // (the barrier at the end of single: every tree is final)
    for (int i = first; i < last; ++i) {
      root[static_cast<std::size_t>(i)] = read_root(parent, i);
      if (anchored[static_cast<std::size_t>(i)]) {
#pragma omp atomic write
        anchored_root[static_cast<std::size_t>(root[static_cast<std::size_t>(i)])] = 1;
      }
    }
#pragma omp barrier
    // (after the barrier every flag is written: plain reads)
    for (int i = first; i < last; ++i)
      floating[static_cast<std::size_t>(i)] =
          anchored_root[static_cast<std::size_t>(root[static_cast<std::size_t>(i)])] ? 0 : 1;
  }
  return floating;
}

}  // namespace runout::sph
