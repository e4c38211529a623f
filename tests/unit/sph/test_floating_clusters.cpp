// Floating clusters of the PPE (sph/floating_clusters.hpp): the components of the coupling
// graph without an anchored row, for any number of threads.

#include <gtest/gtest.h>
#include <omp.h>

#include <random>
#include <vector>

#include "runout/sph/floating_clusters.hpp"

using runout::sph::floating_rows;
using runout::sph::SparseRows;

namespace {

// Rows of a symmetric coupling graph: every row holds its diagonal and its neighbours.
SparseRows rows_of(const std::vector<std::vector<int>>& neighbours) {
  std::vector<std::size_t> capacity;
  for (const auto& list : neighbours) capacity.push_back(list.size() + 1);
  SparseRows rows(capacity);
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    for (int j : neighbours[i]) rows.add(i, j, -1.0);
    rows.add(i, static_cast<int>(i), 1.0);
  }
  return rows;
}

// The same set by breadth-first search from the anchored rows (the reference).
std::vector<char> unreached(const std::vector<std::vector<int>>& neighbours,
                            const std::vector<char>& anchored) {
  std::vector<char> reached(anchored);
  std::vector<int> queue;
  for (std::size_t i = 0; i < anchored.size(); ++i)
    if (anchored[i]) queue.push_back(static_cast<int>(i));
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (int j : neighbours[static_cast<std::size_t>(queue[head])])
      if (!reached[static_cast<std::size_t>(j)]) {
        reached[static_cast<std::size_t>(j)] = 1;
        queue.push_back(j);
      }
  std::vector<char> floating(anchored.size());
  for (std::size_t i = 0; i < anchored.size(); ++i) floating[i] = reached[i] ? 0 : 1;
  return floating;
}

class ThreadCount {  // sets the team size for one scope (no dynamic adjustment)
 public:
  explicit ThreadCount(int threads)
      : saved_(omp_get_max_threads()), saved_dynamic_(omp_get_dynamic()) {
    omp_set_dynamic(0);
    omp_set_num_threads(threads);
  }
  ~ThreadCount() {
    omp_set_num_threads(saved_);
    omp_set_dynamic(saved_dynamic_);
  }

 private:
  int saved_;
  int saved_dynamic_;
};

}  // namespace

TEST(FloatingClusters, ComponentsWithoutAnAnchorAcrossThreadBlocks) {
  // Eight rows; with two threads the blocks are rows 0-3 and 4-7, with three 0-1, 2-4, 5-7.
  // {0, 6}: anchored at 6, in another block than 0. {1, 2, 3, 4}: a chain across the blocks,
  // no anchor. {5}: alone, no anchor. {7}: alone, anchored.
  const std::vector<std::vector<int>> neighbours = {{6}, {2}, {1, 3}, {2, 4}, {3}, {}, {0}, {}};
  const std::vector<char> anchored = {0, 0, 0, 0, 0, 0, 1, 1};
  const std::vector<char> expected = {0, 1, 1, 1, 1, 1, 0, 0};
  const SparseRows rows = rows_of(neighbours);
  for (int threads : {1, 2, 3}) {
    const ThreadCount team(threads);
    EXPECT_EQ(floating_rows(rows, anchored), expected) << threads << " threads";
  }
}

TEST(FloatingClusters, AgreesWithASearchFromTheAnchors) {
  // Random geometric graphs (points in the unit square, coupled within a radius), some
  // sparse enough to fall apart into many clusters, with a few anchored rows.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double radius : {0.025, 0.035, 0.045}) {
    const int n = 600;
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) x[i] = unit(random), y[i] = unit(random);
    std::vector<std::vector<int>> neighbours(n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j &&
            (x[i] - x[j]) * (x[i] - x[j]) + (y[i] - y[j]) * (y[i] - y[j]) < radius * radius)
          neighbours[static_cast<std::size_t>(i)].push_back(j);
    std::vector<char> anchored(n, 0);
    for (int i = 0; i < n; ++i) anchored[static_cast<std::size_t>(i)] = unit(random) < 0.02;
    const std::vector<char> expected = unreached(neighbours, anchored);
    int floating_count = 0;
    for (char f : expected) floating_count += f;
    // The case is not trivial: some rows float and some do not.
    EXPECT_GT(floating_count, 0) << "radius " << radius;
    EXPECT_LT(floating_count, n) << "radius " << radius;
    const SparseRows rows = rows_of(neighbours);
    for (int threads : {1, 2, 3}) {
      const ThreadCount team(threads);
      EXPECT_EQ(floating_rows(rows, anchored), expected)
          << "radius " << radius << ", " << threads << " threads";
    }
  }
}

TEST(FloatingClusters, ACouplingJoinsBothRowsWhereThePatternIsNotSymmetric) {
  // Row 1 couples to the anchored row 0, which does not couple back: they are one component,
  // at any number of threads (with one thread the coupling points into an earlier component of
  // the same block). Rows 2, 3, 4 (4 and 2 coupling one way to 3) have no anchor.
  const std::vector<std::vector<int>> neighbours = {{}, {0}, {3}, {}, {3}, {}};
  const std::vector<char> anchored = {1, 0, 0, 0, 0, 1};
  const std::vector<char> expected = {0, 0, 1, 1, 1, 0};
  const SparseRows rows = rows_of(neighbours);
  for (int threads : {1, 2, 3}) {
    const ThreadCount team(threads);
    EXPECT_EQ(floating_rows(rows, anchored), expected) << threads << " threads";
  }
}
