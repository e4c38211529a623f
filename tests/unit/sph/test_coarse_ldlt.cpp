// The coarse levels' LDL^T solve (sph/coarse_ldlt.hpp) against Eigen's SimplicialLDLT::solve,
// which it replaces: the same factor, the same operations in the same order, so the same bits.

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "runout/sph/coarse_ldlt.hpp"

namespace {

// An SPD matrix with the structure of a coupled coarse level: a 2-D grid of nodes (nx x ny), four
// unknowns per node, every pair of unknowns of neighbouring nodes coupled by a random negative
// weight, the diagonal the sum of the couplings' magnitudes plus a random positive shift (strictly
// diagonally dominant, so SPD by Gershgorin), and the unknowns numbered in a shuffled order so
// that the fill-reducing ordering has work to do.
Eigen::SparseMatrix<double> grid_matrix(int nx, int ny, unsigned seed) {
  const int modes = 4, n = nx * ny * modes;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> weight(0.1, 1.0);
  std::vector<int> label(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) label[static_cast<std::size_t>(i)] = i;
  std::shuffle(label.begin(), label.end(), random);
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0);
  auto unknown = [&](int x, int y, int m) {
    return label[static_cast<std::size_t>((y * nx + x) * modes + m)];
  };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x)
      for (int dy = 0; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dy == 0 && dx <= 0) || x + dx < 0 || x + dx >= nx || y + dy >= ny) continue;
          for (int m = 0; m < modes; ++m)
            for (int mp = 0; mp < modes; ++mp) {
              const int i = unknown(x, y, m), j = unknown(x + dx, y + dy, mp);
              const double w = weight(random);
              entries.emplace_back(i, j, -w);
              entries.emplace_back(j, i, -w);
              diagonal[static_cast<std::size_t>(i)] += w;
              diagonal[static_cast<std::size_t>(j)] += w;
            }
        }
  for (int i = 0; i < n; ++i)
    entries.emplace_back(i, i, diagonal[static_cast<std::size_t>(i)] + weight(random));
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  return matrix;
}

}  // namespace

TEST(CoarseLdlt, SolvesAsEigenDoesToTheBit) {
  for (const auto& [nx, ny, seed] : {std::tuple{3, 2, 1u}, std::tuple{17, 11, 2u}}) {
    const Eigen::SparseMatrix<double> matrix = grid_matrix(nx, ny, seed);
    runout::sph::CoarseLdlt ours;
    ours.compute(matrix);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> eigen(matrix);
    ASSERT_EQ(ours.info(), Eigen::Success);
    ASSERT_EQ(eigen.info(), Eigen::Success);
    EXPECT_GT(ours.diagonal().minCoeff(), 0.0);  // SPD: D > 0
    std::mt19937 random(seed + 10);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    Eigen::MatrixXd b(matrix.rows(), 2);
    for (long i = 0; i < b.size(); ++i) b.data()[i] = value(random);
    Eigen::MatrixXd x;
    ours.solve(b, x);
    const Eigen::MatrixXd expected = eigen.solve(b);
    Eigen::VectorXd x0;
    ours.solve(Eigen::VectorXd(b.col(0)), x0);
    for (long i = 0; i < matrix.rows(); ++i) {
      EXPECT_EQ(x(i, 0), expected(i, 0)) << "row " << i;
      EXPECT_EQ(x(i, 1), expected(i, 1)) << "row " << i;
      EXPECT_EQ(x0[i], expected(i, 0)) << "row " << i;
    }
    // And it solves the system: the residual is at round-off (the matrix is well conditioned,
    // diagonally dominant).
    EXPECT_LT((matrix * x - b).norm(), 1e-12 * b.norm());
  }
}
