// The kernel table of a neighbour list (sph/pair_kernel.hpp): read back, it is the kernel
// evaluated pair by pair, to the bit; it is not used for other points, another smoothing length
// or after the list is searched again.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "runout/sph/kernel.hpp"
#include "runout/sph/neighbour_search.hpp"
#include "runout/sph/pair_kernel.hpp"

using runout::sph::CubicSplineKernel;
using runout::sph::NeighbourList;
using runout::sph::PairKernel;
using runout::sph::Vec2;

namespace {

std::vector<Vec2> scattered_points() {
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> u(0.0, 0.1);
  std::vector<Vec2> points(800);
  for (auto& p : points) p = {u(generator), u(generator)};
  points.push_back(points[5]);  // a pair at r = 0: zero gradient
  return points;
}

}  // namespace

TEST(PairKernel, TableEqualsTheKernelToTheBit) {
  const std::vector<Vec2> points = scattered_points();
  const CubicSplineKernel kernel(0.004);
  NeighbourList list =
      runout::sph::find_neighbours(points, 0, points.size(), kernel.support_radius());
  runout::sph::evaluate_pair_kernel(points, kernel, list);
  const PairKernel pair(list, points, kernel);
  ASSERT_TRUE(pair.tabled());
  std::size_t inner = 0, outer = 0;
  for (std::size_t a = 0; a < points.size(); ++a)
    for (std::size_t k = list.begin(a); k < list.end(a); ++k) {
      const std::size_t b = list.indices[k];
      const Vec2 x_ab = points[a] - points[b];
      const double r = norm(x_ab);
      (r < kernel.smoothing_length() ? inner : outer) += 1;
      ASSERT_EQ(pair.distance(k, a, b), r);
      ASSERT_EQ(pair.value(k, a, b), kernel.value(r));
      ASSERT_EQ(pair.slope(k, r), kernel.derivative(r));
      const Vec2 g = pair.gradient(k, a, b), expected = kernel.gradient(x_ab);
      ASSERT_EQ(g.x, expected.x) << a << " " << b;
      ASSERT_EQ(g.y, expected.y) << a << " " << b;
    }
  EXPECT_GT(inner, 100u);  // both pieces of the spline are exercised
  EXPECT_GT(outer, 100u);
}

TEST(PairKernel, TableServesOnlyItsOwnPointsKernelAndSearch) {
  const std::vector<Vec2> points = scattered_points();
  const CubicSplineKernel kernel(0.004);
  runout::sph::NeighbourSearch search;
  NeighbourList list;
  search.find(points, 0, points.size(), kernel.support_radius(), list);
  EXPECT_FALSE(PairKernel(list, points, kernel).tabled());  // not evaluated yet
  runout::sph::evaluate_pair_kernel(points, kernel, list);
  EXPECT_TRUE(PairKernel(list, points, kernel).tabled());
  const std::vector<Vec2> copy = points;  // equal values, another vector: may change apart
  EXPECT_FALSE(PairKernel(list, copy, kernel).tabled());
  EXPECT_FALSE(PairKernel(list, points, CubicSplineKernel(0.0041)).tabled());
  search.find(points, 0, points.size(), kernel.support_radius(), list);
  EXPECT_FALSE(PairKernel(list, points, kernel).tabled());  // a new search clears the table
  EXPECT_TRUE(list.distance.empty());
}
