// Cell-linked-list neighbour search (sph/neighbour_search.hpp) against a brute-force search.

#include <gtest/gtest.h>

#include <omp.h>
#include <random>
#include <string>
#include <vector>

#include "runout/sph/neighbour_search.hpp"

using runout::sph::Vec2;

namespace {

// The neighbours of every target by brute force: ascending index, self excluded.
void expect_brute_force(const std::vector<Vec2>& points, const runout::sph::NeighbourList& list,
                        std::size_t first, std::size_t count, double radius) {
  for (std::size_t t = first; t < first + count; ++t) {
    std::vector<std::size_t> expected;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (j == t) continue;
      const Vec2 d = points[t] - points[j];
      if (d.x * d.x + d.y * d.y < radius * radius) expected.push_back(j);
    }
    const std::vector<std::size_t> found(list.indices.begin() + static_cast<long>(list.begin(t)),
                                         list.indices.begin() + static_cast<long>(list.end(t)));
    ASSERT_EQ(found, expected) << "target " << t;
  }
}

}  // namespace

TEST(NeighbourSearch, MatchesBruteForce) {
  std::mt19937 generator(42);
  std::uniform_real_distribution<double> u(-0.3, 0.7);
  std::vector<Vec2> points(1500);
  for (auto& p : points) p = {u(generator), 0.4 * u(generator)};
  const double radius = 0.05;
  const std::size_t first = 100, count = 900;
  const int saved = omp_get_max_threads();
  for (int threads = 1; threads <= 3; ++threads) {  // one gather per target, blocks per thread
    omp_set_num_threads(threads);
    SCOPED_TRACE(std::to_string(threads) + " threads");
    expect_brute_force(points, runout::sph::find_neighbours(points, first, count, radius), first,
                       count, radius);
  }
  omp_set_num_threads(saved);
}

// The gather keeps its candidate buffer from one target and one call to the next and grows it
// when a block of cells holds more candidates than any before: a sparse cloud first, then a
// cluster of 600 points in one cell (every one a neighbour of every other, with duplicates at
// the same position), searched again by the same NeighbourSearch.
TEST(NeighbourSearch, ReusedSearchGrowsItsBuffersForADenseCluster) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double radius = 0.05;
  std::vector<Vec2> points(300);
  for (auto& p : points) p = {u(generator), u(generator)};
  runout::sph::NeighbourSearch search;
  runout::sph::NeighbourList list;
  search.find(points, 0, points.size(), radius, list);
  expect_brute_force(points, list, 0, points.size(), radius);
  for (int i = 0; i < 600; ++i)
    points.push_back({0.5 + 0.01 * u(generator), 0.5 + (i % 3 == 0 ? 0.0 : 0.01 * u(generator))});
  search.find(points, 0, points.size(), radius, list);
  expect_brute_force(points, list, 0, points.size(), radius);
  EXPECT_GE(list.end(points.size() - 1) - list.begin(points.size() - 1), 599u);
}

// The SPH configuration: a lattice of spacing dx with the support radius 2.6 dx (h = 1.3 dx), far
// from the origin (x ~ 1e3 m, so that (x - xmin) / cell rounds), slightly disturbed: pairs at
// distances just under the radius straddle the cell rows and columns.
TEST(NeighbourSearch, MatchesBruteForceOnAFarLattice) {
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> jitter(-1e-9, 1e-9);
  const double dx = 1e-3, radius = 2.6 * dx;
  std::vector<Vec2> points;
  for (int j = 0; j < 30; ++j)
    for (int i = 0; i < 40; ++i)
      points.push_back({1e3 + i * dx + jitter(generator), 2e2 + j * dx + jitter(generator)});
  const runout::sph::NeighbourList list =
      runout::sph::find_neighbours(points, 0, points.size(), radius);
  expect_brute_force(points, list, 0, points.size(), radius);
}
