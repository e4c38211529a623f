// Two-level aggregation CG (sph/aggregation_cg.hpp) on the model problem of the ISPH systems: the
// 5-point Dirichlet Laplacian of an m x m grid, with and without the identity of the implicit
// viscous matrix (I + dt L), against a sparse direct solution.

#include <gtest/gtest.h>

#include <omp.h>
#include <Eigen/SparseCholesky>
#include <random>
#include <vector>

#include "runout/sph/aggregation_cg.hpp"

using runout::sph::CgPreconditioner;
using runout::sph::RowMajorSparse;

namespace {

// stiffness * (5-point Laplacian, Dirichlet on the boundary) + shift * I on an m x m grid: SPD.
RowMajorSparse grid_matrix(int m, double stiffness, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [m](int i, int j) { return i * m + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      t.emplace_back(id(i, j), id(i, j), 4.0 * stiffness + shift);
      if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -stiffness);
      if (i < m - 1) t.emplace_back(id(i, j), id(i + 1, j), -stiffness);
      if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -stiffness);
      if (j < m - 1) t.emplace_back(id(i, j), id(i, j + 1), -stiffness);
    }
  RowMajorSparse a(m * m, m * m);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

Eigen::MatrixXd random_rhs(long n, long columns) {
  std::mt19937 generator(7);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd b(n, columns);
  for (long i = 0; i < b.size(); ++i) b.data()[i] = normal(generator);
  return b;
}

}  // namespace

TEST(AggregationCg, ReachesTheToleranceAndTheDirectSolution) {
  const double rtol = 1e-10;
  for (const double shift : {0.0, 1.0}) {
    const RowMajorSparse a = grid_matrix(40, 1e3, shift);
    const Eigen::MatrixXd b = random_rhs(a.rows(), 2);
    const Eigen::SparseMatrix<double> column_major = a;
    const Eigen::MatrixXd exact =
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(column_major).solve(b);
    for (const auto preconditioner :
         {CgPreconditioner::jacobi, CgPreconditioner::two_level_aggregation}) {
      Eigen::MatrixXd x = Eigen::MatrixXd::Zero(a.rows(), 2);
      const auto report = runout::sph::solve_spd(a, b, x, rtol, 10000, preconditioner);
      ASSERT_TRUE(report.success);
      for (long c = 0; c < 2; ++c) {
        // The stopping rule, recomputed here: ||b - A x|| <= rtol ||b||.
        EXPECT_LE((b.col(c) - a * x.col(c)).norm(), rtol * b.col(c).norm() * (1.0 + 1e-6));
        // ||x - x*|| / ||x*|| <= cond(A) rtol, cond = (1 + cos(pi/41))/(1 - cos(pi/41)) = 681 at
        // shift 0 (Dirichlet Laplacian eigenvalues 4 - 2cos(i pi/41) - 2cos(j pi/41)), less with it.
        EXPECT_LT((x.col(c) - exact.col(c)).norm(), 1e3 * rtol * exact.col(c).norm());
      }
    }
  }
}

TEST(AggregationCg, CoarseSpaceRemovesTheGridDependenceOfJacobi) {
  // Jacobi-preconditioned CG needs O(m) iterations on the m x m Laplacian (cond ~ m^2, the
  // iteration count ~ sqrt(cond); Saad 2003 §6.11.3); with the aggregation coarse space the count
  // is bounded by the aggregate size, not the grid: it must be well below Jacobi's at m = 80 and
  // must grow more slowly from m = 40 to m = 80.
  long jacobi[2], two_level[2];
  int k = 0;
  for (const int m : {40, 80}) {
    const RowMajorSparse a = grid_matrix(m, 1.0, 0.0);
    const Eigen::MatrixXd b = random_rhs(a.rows(), 1);
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(a.rows(), 1);
    jacobi[k] = runout::sph::solve_spd(a, b, x, 1e-8, 10000, CgPreconditioner::jacobi).iterations;
    x.setZero();
    const auto report =
        runout::sph::solve_spd(a, b, x, 1e-8, 10000, CgPreconditioner::two_level_aggregation);
    ASSERT_TRUE(report.success);
    EXPECT_GT(report.coarse_size, 0);
    two_level[k++] = report.iterations;
  }
  EXPECT_LT(2 * two_level[1], jacobi[1]);
  EXPECT_LT(static_cast<double>(two_level[1]) / static_cast<double>(two_level[0]),
            static_cast<double>(jacobi[1]) / static_cast<double>(jacobi[0]));
}

TEST(AggregationCg, ColumnsAreIndependentAndThreadCountFree) {
  // Two right-hand sides in one call give the solutions of two separate calls, and the result
  // does not depend on the number of OpenMP threads (row sums in a fixed order; the coarse
  // matrix's rows summed per thread and appended in row order). 2500 rows: the parallel paths.
  const RowMajorSparse a = grid_matrix(50, 50.0, 1.0);
  Eigen::MatrixXd b = random_rhs(a.rows(), 2);
  b.col(1).setZero();  // A x = 0 has the solution 0
  const int saved = omp_get_max_threads();
  Eigen::MatrixXd together[3];
  for (int threads = 1; threads <= 3; ++threads) {
    omp_set_num_threads(threads);
    together[threads - 1] = Eigen::MatrixXd::Ones(a.rows(), 2);
    ASSERT_TRUE(runout::sph::solve_spd(a, b, together[threads - 1], 1e-9, 10000).success);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(together[0], together[1]);
  EXPECT_EQ(together[0], together[2]);
  Eigen::MatrixXd single = Eigen::MatrixXd::Ones(a.rows(), 1);
  ASSERT_TRUE(runout::sph::solve_spd(a, b.leftCols(1), single, 1e-9, 10000).success);
  EXPECT_EQ(single.col(0), together[0].col(0));
  EXPECT_EQ(together[0].col(1).norm(), 0.0);
}
