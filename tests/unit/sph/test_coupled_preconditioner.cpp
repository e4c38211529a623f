// The coupled two-level preconditioner of the deviatoric viscous step (sph/aggregation_cg.hpp,
// solve_block with a CoupledCoarseSpace) on a lattice block over a dummy bed: the coarse image of
// T computed by TransposeStress::coarse_image against probing, the zero self-coupling of T that
// lets the fine level be the Morris diagonal, the iterations saved on a stiff system, the
// multiplicative cycle's symmetry and definiteness (coarse_correction.hpp), and a kept level.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "runout/sph/aggregation_cg.hpp"
#include "runout/sph/ghost_particles.hpp"
#include "runout/sph/neighbour_search.hpp"
#include "runout/sph/predictor.hpp"
#include "runout/sph/scene.hpp"
#include "runout/sph/transpose_stress.hpp"

using namespace runout::sph;

namespace {

constexpr double kDensity = 1000.0;  // rho_0 [kg/m^3]
constexpr double kDx = 0.01;

// A lattice block [0, width) x [0, height) over three dummy layers (planar), or with axis ghosts
// and no bed (axisymmetric): points = [fluid | ghosts | dummies], masses rho_0 dx^2.
struct Block {
  std::vector<Vec2> points;
  std::size_t fluid_count = 0;
  GhostSet ghosts;
  NeighbourList neighbours;
  std::vector<double> mass, density, viscosity;
  GhostLayout layout;
};

Block make_block(const CubicSplineKernel& kernel, int columns, int rows, bool axisymmetric,
                 double eta_min, double eta_max) {
  Block b;
  add_lattice_block(b.points, 0.0, columns * kDx, 0.0, rows * kDx, kDx);
  b.fluid_count = b.points.size();
  b.layout.fluid_count = b.fluid_count;
  if (axisymmetric) {
    b.ghosts = make_axis_ghosts(b.points, kernel.support_radius());
    b.points.insert(b.points.end(), b.ghosts.position.begin(), b.ghosts.position.end());
    b.layout.ghost_count = b.ghosts.parent.size();
    b.layout.ghost_parent = &b.ghosts.parent;
    b.layout.reflected = b.layout.axisymmetric = true;
  } else {
    add_lattice_block(b.points, -3.0 * kDx, (columns + 3) * kDx, -3.0 * kDx, 0.0, kDx);
  }
  b.neighbours = find_neighbours(b.points, 0, b.fluid_count, kernel.support_radius());
  b.mass.assign(b.points.size(), kDensity * kDx * kDx);
  b.density.assign(b.points.size(), kDensity);
  // A stiff lower part under a soft top (log-uniform random within each), as a column at rest
  // under a flowing layer.
  std::mt19937_64 generator(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  b.viscosity.resize(b.fluid_count);
  for (std::size_t a = 0; a < b.fluid_count; ++a) {
    const double top = b.points[a].y > 0.6 * rows * kDx ? 1.0 : 0.0;
    const double eta = top ? eta_min : eta_max;
    b.viscosity[a] = eta * std::pow(10.0, uniform(generator) - 0.5);
  }
  return b;
}

// I - dt L_eta of the planar Morris operator (predictor.hpp; dummies: v = 0, eta_b = eta_a).
RowMajorSparse morris_matrix(const Block& b, const CubicSplineKernel& kernel, double dt) {
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t a = 0; a < b.fluid_count; ++a) {
    double diagonal = 1.0;
    for (std::size_t k = b.neighbours.begin(a); k < b.neighbours.end(a); ++k) {
      const std::size_t j = b.neighbours.indices[k];
      const double r = norm(b.points[a] - b.points[j]);
      const double eta_j = j < b.fluid_count ? b.viscosity[j] : b.viscosity[a];
      const double c =
          b.mass[j] * (b.viscosity[a] + eta_j) / (kDensity * kDensity) * kernel.derivative(r) / r;
      diagonal -= dt * c;
      if (j < b.fluid_count) entries.emplace_back(a, j, dt * c);
    }
    entries.emplace_back(a, a, diagonal);
  }
  const long n = static_cast<long>(b.fluid_count);
  RowMajorSparse matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  return matrix;
}

Eigen::MatrixXd positions_of(const Block& b) {
  Eigen::MatrixXd x(static_cast<long>(b.fluid_count), 2);
  for (std::size_t a = 0; a < b.fluid_count; ++a)
    x.row(static_cast<long>(a)) << b.points[a].x, b.points[a].y;
  return x;
}

BlockOperator apply_of(const TransposeStress& t) {
  return [&t](const Eigen::MatrixXd& x, Eigen::MatrixXd& product) {
    Eigen::MatrixXd tx(x.rows(), 2);
    t.apply(x, tx);
    product += tx;
  };
}

// The stiff system's block: a stiff base under a soft top, dt eta / (rho dx^2) from 1 to 10^3
// at dt = kStiffDt, the granular column's regime.
constexpr double kStiffDt = 1.0;  // [s]
Block stiff_block(const CubicSplineKernel& kernel, int columns, int rows) {
  const double eta_soft = kDensity * kDx * kDx / kStiffDt;
  return make_block(kernel, columns, rows, false, eta_soft, 1e3 * eta_soft);
}

// The viscous system of a block: K = (I - dt L) - dt T, its coupling and its coarse space on
// `positions` (n x 2, kept alive by the caller).
struct System {
  TransposeStress t;
  RowMajorSparse a;
  BlockOperator coupling;
  CoupledCoarseSpace space;
};

std::unique_ptr<System> system_of(const Block& b, const CubicSplineKernel& kernel, double dt,
                                  const Eigen::MatrixXd& positions) {
  auto s = std::make_unique<System>(
      System{TransposeStress(b.points, b.neighbours, b.layout, b.points.size(), b.mass, b.density,
                             b.viscosity, kernel),
             morris_matrix(b, kernel, dt),
             {},
             {}});
  System* p = s.get();
  p->coupling = [p, dt](const Eigen::MatrixXd& v, Eigen::MatrixXd& product) {
    Eigen::MatrixXd tv(v.rows(), 2);
    p->t.apply(v, tv);
    product -= dt * tv;
  };
  p->space.positions = &positions;
  p->space.coupling = [p, dt](const CoarseBasis& basis, CoarseBlocks& blocks) {
    p->t.coarse_image(basis, -dt, blocks);
  };
  return s;
}

// A copy of `b` whose eta differs by a random factor in [1/2, 2] at every particle: an earlier
// step's system, more different than a step makes it (positions and neighbours stay).
Block with_scattered_eta(const Block& b, std::mt19937_64& generator) {
  Block scattered = b;
  std::uniform_real_distribution<double> exponent(-1.0, 1.0);
  for (double& eta : scattered.viscosity) eta *= std::pow(2.0, exponent(generator));
  return scattered;
}

}  // namespace

TEST(CoupledPreconditioner, CoarseImageOfTEqualsProbing) {
  // P2^T T P2 from the two passes on the basis functions (coarse_image) must equal T applied to
  // every basis function and restricted (probing), entry by entry to rounding: planar with a
  // dummy bed, and axisymmetric with reflected axis ghosts and the extra terms of phi = v_r / r.
  const CubicSplineKernel kernel(1.3 * kDx);
  for (const bool axisymmetric : {false, true}) {
    const Block b = make_block(kernel, 14, 10, axisymmetric, 1.0, 50.0);
    const TransposeStress t(b.points, b.neighbours, b.layout, b.points.size(), b.mass, b.density,
                            b.viscosity, kernel);
    const Eigen::MatrixXd x = positions_of(b);
    const CoarseBasis basis = coupled_coarse_basis(morris_matrix(b, kernel, 1e-3), &x);
    ASSERT_GT(basis.columns(), 3L * basis.aggregates());  // rotations and dilatations present
    CoarseBlocks direct_blocks(static_cast<std::size_t>(basis.aggregates())),
        probed_blocks(direct_blocks);
    t.coarse_image(basis, 1.0, direct_blocks);
    probed_coarse_coupling(apply_of(t), static_cast<long>(b.fluid_count))(basis, probed_blocks);
    const Eigen::MatrixXd direct = Eigen::MatrixXd(coarse_matrix(basis, direct_blocks));
    const Eigen::MatrixXd probed = Eigen::MatrixXd(coarse_matrix(basis, probed_blocks));
    ASSERT_GT(probed.norm(), 0.0);
    EXPECT_LT((direct - probed).norm(), 1e-12 * probed.norm()) << "axisymmetric " << axisymmetric;
  }
}

TEST(CoupledPreconditioner, PlanarTHasNoSelfCoupling) {
  // (T e)_a = 0 at a for a unit velocity e at particle a alone, both components: every pair's
  // contribution is (r_y r_x - r_x r_y) = 0, which is why the fine level of the coupled
  // preconditioner is the diagonal of the Morris blocks alone.
  const CubicSplineKernel kernel(1.3 * kDx);
  const Block b = make_block(kernel, 10, 8, false, 1.0, 50.0);
  const TransposeStress t(b.points, b.neighbours, b.layout, b.points.size(), b.mass, b.density,
                          b.viscosity, kernel);
  const long n = static_cast<long>(b.fluid_count);
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n, 2), te(n, 2);
  double scale = 0.0;
  for (long a = 0; a < n; a += 7)
    for (int c = 0; c < 2; ++c) {
      e.setZero();
      e(a, c) = 1.0;
      t.apply(e, te);
      scale = std::max(scale, te.cwiseAbs().maxCoeff());
      EXPECT_NEAR(te(a, 0), 0.0, 1e-12 * scale);
      EXPECT_NEAR(te(a, 1), 0.0, 1e-12 * scale);
    }
  EXPECT_GT(scale, 0.0);
}

TEST(CoupledPreconditioner, StiffDeviatoricSystemNeedsFewerIterations) {
  // (I - dt L - dt T) X = B with dt eta / (rho dx^2) from 1 to 10^3 (a stiff base under a soft top,
  // the granular column's regime): the near-null space of the stiff part holds the rotation and
  // dilatation of each aggregate, which the per-component constants of the old coarse space miss
  // and the coupled coarse space contains. Both must reach the tolerance; the coupled one in at
  // most 2/3 of the block-CG iterations (measured 54 against 96 when written; on Group A at 1 mm,
  // 34 against 91, doc/numerics.md §1.11), and to the same solution within the tolerance.
  const CubicSplineKernel kernel(1.3 * kDx);
  const double dt = kStiffDt;
  const Block b = stiff_block(kernel, 50, 30);
  const TransposeStress t(b.points, b.neighbours, b.layout, b.points.size(), b.mass, b.density,
                          b.viscosity, kernel);
  const RowMajorSparse a = morris_matrix(b, kernel, dt);
  const BlockOperator coupling = [&](const Eigen::MatrixXd& x, Eigen::MatrixXd& product) {
    Eigen::MatrixXd tx(x.rows(), 2);
    t.apply(x, tx);
    product -= dt * tx;
  };
  const long n = a.rows();
  std::mt19937_64 generator(3);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd rhs(n, 2);
  for (long i = 0; i < rhs.size(); ++i) rhs.data()[i] = normal(generator);
  const Eigen::MatrixXd x = positions_of(b);
  CoupledCoarseSpace space;
  space.positions = &x;
  space.coupling = [&](const CoarseBasis& basis, CoarseBlocks& blocks) {
    t.coarse_image(basis, -dt, blocks);
  };
  space.correction = CoarseCorrection::additive;  // the coarse space alone makes the difference
  const double rtol = 1e-8;
  Eigen::MatrixXd old_solution = Eigen::MatrixXd::Zero(n, 2), new_solution = old_solution;
  const CgReport old_report =
      solve_block(nullptr, a, coupling, true, rhs, old_solution, rtol, 5000);
  const CgReport new_report =
      solve_block(nullptr, a, coupling, true, rhs, new_solution, rtol, 5000, &space);
  ASSERT_TRUE(old_report.success);
  ASSERT_TRUE(new_report.success);
  EXPECT_FALSE(new_report.fallback);
  Eigen::MatrixXd residual(n, 2);
  residual = a * new_solution;
  coupling(new_solution, residual);
  EXPECT_LE((rhs - residual).norm(), rtol * rhs.norm() * (1.0 + 1e-6));
  EXPECT_LE(3 * new_report.iterations, 2 * old_report.iterations)
      << "coupled " << new_report.iterations << ", per component " << old_report.iterations;
  std::printf("block-CG iterations: per-component coarse space %ld, coupled %ld\n",
              old_report.iterations, new_report.iterations);
}

TEST(CoupledPreconditioner, AKeptCoarseLevelPreconditionsTheNextSystem) {
  // The viscous step keeps the coarse level over a few steps (CoupledCoarseSpace::kept,
  // doc/decisions/0036-viscous-coarse-level-kept-over-steps.md): M^-1 = D2^-1 + Q (additive) or
  // the multiplicative cycle (coarse_correction.hpp), with D2 and A_d of the current system and
  // Q = P2 A2_c^-1 P2^T of an earlier one, is still SPD, so CG reaches the tolerance on the
  // current system. Here the earlier system's eta differs from the current one
  // by a random factor in [1/2, 2] at every particle (more than a step changes it; positions and
  // neighbours stay). The viscous part of K then lies within a factor 2 of the current one either
  // way, so the kept coarse operator is spectrally within a factor 2 of the fresh one, and so is
  // Q; both forms of M^-1 are a fixed SPD part plus a congruence of Q, so M^-1 is within a
  // factor 2 of the fresh one, the condition number of M K grows by at most 4 and the CG
  // iterations by at most about 2.
  const CubicSplineKernel kernel(1.3 * kDx);
  const double dt = kStiffDt;
  const Block now = stiff_block(kernel, 40, 24);
  std::mt19937_64 generator(9);
  const Block before = with_scattered_eta(now, generator);
  const Eigen::MatrixXd x = positions_of(now);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd rhs(now.fluid_count, 2);
  for (long i = 0; i < rhs.size(); ++i) rhs.data()[i] = normal(generator);
  const double rtol = 1e-8;
  for (const CoarseCorrection correction :
       {CoarseCorrection::additive, CoarseCorrection::multiplicative}) {
    SCOPED_TRACE(correction == CoarseCorrection::additive ? "additive" : "multiplicative");
    const auto old_system = system_of(before, kernel, dt, x),
               new_system = system_of(now, kernel, dt, x);
    old_system->space.correction = new_system->space.correction = correction;
    const long n = new_system->a.rows();

    std::shared_ptr<const CoupledCoarseLevel> kept;
    old_system->space.kept = &kept;
    Eigen::MatrixXd old_solution = Eigen::MatrixXd::Zero(n, 2);
    const CgReport first = solve_block(nullptr, old_system->a, old_system->coupling, true, rhs,
                                       old_solution, rtol, 5000, &old_system->space);
    ASSERT_TRUE(first.success);
    EXPECT_TRUE(first.coarse_built);
    ASSERT_TRUE(kept);
    const CoupledCoarseLevel* built = kept.get();

    Eigen::MatrixXd fresh = Eigen::MatrixXd::Zero(n, 2), reused = fresh;
    const CgReport fresh_report = solve_block(nullptr, new_system->a, new_system->coupling, true,
                                              rhs, fresh, rtol, 5000, &new_system->space);
    new_system->space.kept = &kept;
    const CgReport reused_report = solve_block(nullptr, new_system->a, new_system->coupling, true,
                                               rhs, reused, rtol, 5000, &new_system->space);
    ASSERT_TRUE(fresh_report.success);
    EXPECT_TRUE(fresh_report.coarse_built);
    ASSERT_TRUE(reused_report.success);
    EXPECT_FALSE(reused_report.coarse_built);
    EXPECT_EQ(kept.get(), built);  // kept, not replaced
    Eigen::MatrixXd residual = new_system->a * reused;
    new_system->coupling(reused, residual);
    EXPECT_LE((rhs - residual).norm(), rtol * rhs.norm() * (1.0 + 1e-6));
    EXPECT_LE(reused_report.iterations, 2 * fresh_report.iterations)
        << "kept " << reused_report.iterations << ", fresh " << fresh_report.iterations;
    std::printf("block-CG iterations: fresh coarse level %ld, kept from the other eta %ld\n",
                fresh_report.iterations, reused_report.iterations);

    // A system of another size builds its own level and keeps that.
    const Block smaller = stiff_block(kernel, 20, 12);
    const Eigen::MatrixXd small_x = positions_of(smaller);
    const auto small_system = system_of(smaller, kernel, dt, small_x);
    small_system->space.correction = correction;
    small_system->space.kept = &kept;
    Eigen::MatrixXd small_rhs = Eigen::MatrixXd::Ones(small_system->a.rows(), 2);
    Eigen::MatrixXd small_solution = Eigen::MatrixXd::Zero(small_system->a.rows(), 2);
    const CgReport small_report =
        solve_block(nullptr, small_system->a, small_system->coupling, true, small_rhs,
                    small_solution, rtol, 5000, &small_system->space);
    EXPECT_TRUE(small_report.success);
    EXPECT_TRUE(small_report.coarse_built);
    EXPECT_NE(kept.get(), built);

    // A non-symmetric solve (BiCGSTAB, LU coarse factor) does not take a symmetric kept level.
    const CoupledCoarseLevel* symmetric_level = kept.get();
    small_solution.setZero();
    const CgReport general_report =
        solve_block(nullptr, small_system->a, small_system->coupling, false, small_rhs,
                    small_solution, rtol, 5000, &small_system->space);
    EXPECT_TRUE(general_report.success);
    EXPECT_TRUE(general_report.coarse_built);
    EXPECT_NE(kept.get(), symmetric_level);
  }
}

TEST(CoupledPreconditioner, TheMultiplicativeCycleIsSymmetricPositiveDefinite) {
  // The multiplicative cycle (coarse_correction.hpp) is symmetric and positive definite for any
  // coupling C and any positive semi-definite Q, so long as A_d is symmetric and 2 D2 - A_d
  // positive definite (the Morris matrix: strictly diagonally dominant, positive diagonal). Here
  // Q is kept from a system whose eta differs by a random factor in [1/2, 2] (not the current
  // system's, as in a step that reuses the level) and M^-1 is formed column by column: it must be
  // symmetric to rounding and its smallest eigenvalue positive. (The cycle without its second
  // sweep, z = z2, fails the first check: measured asymmetry 0.07 of the norm.)
  const CubicSplineKernel kernel(1.3 * kDx);
  const double dt = kStiffDt;
  const Block now = stiff_block(kernel, 14, 10);
  std::mt19937_64 generator(11);
  const Block before = with_scattered_eta(now, generator);
  const Eigen::MatrixXd positions = positions_of(now);
  const auto current = system_of(now, kernel, dt, positions);
  const auto earlier = system_of(before, kernel, dt, positions);
  const long n = current->a.rows();
  std::shared_ptr<const CoupledCoarseLevel> kept;
  earlier->space.kept = &kept;
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n, 2), image;
  apply_block_preconditioner(nullptr, earlier->a, earlier->coupling, true, earlier->space, unit,
                             image);
  ASSERT_TRUE(kept);
  const CoupledCoarseLevel* level = kept.get();
  current->space.kept = &kept;
  ASSERT_EQ(current->space.correction, CoarseCorrection::multiplicative);  // the default
  Eigen::MatrixXd inverse(2 * n, 2 * n);  // M^-1 on [x components; y components]
  for (long column = 0; column < 2 * n; ++column) {
    unit.setZero();
    unit(column % n, column / n) = 1.0;
    apply_block_preconditioner(nullptr, current->a, current->coupling, true, current->space, unit,
                               image);
    inverse.col(column) << image.col(0), image.col(1);
  }
  EXPECT_EQ(kept.get(), level);  // the earlier system's Q, not rebuilt
  const double scale = inverse.norm();
  ASSERT_GT(scale, 0.0);
  EXPECT_LT((inverse - inverse.transpose()).norm(), 1e-12 * scale);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (inverse + inverse.transpose()),
                                                             Eigen::EigenvaluesOnly);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0) << "largest " << eigen.eigenvalues().maxCoeff();
}

TEST(CoupledPreconditioner, TheMultiplicativeCycleSavesIterations) {
  // The cycle smooths with A_d between the coarse corrections, so the Krylov method needs fewer
  // iterations than with the additive form, on the stiff system with fresh levels: measured 35
  // against 53 CG iterations and 14 against 24 BiCGSTAB iterations when written (Group A a = 0.6
  // at 1 mm, 30 764 against 55 843 over a run to rest,
  // doc/decisions/0037-viscous-multiplicative-coarse-correction.md); asserted at most 3/4. Both
  // reach the tolerance, and their solutions agree within 2 rtol ||B||, which ||K^-1|| <= 1 would
  // give (K is I plus dt times a dissipative operator; checked here, not proven for the discrete
  // coupled K).
  // The same for the non-symmetric path (BiCGSTAB) with a separate x matrix, A_x = A_z plus a
  // positive diagonal like the axisymmetric hoop term, which the cycle sweeps per component.
  const CubicSplineKernel kernel(1.3 * kDx);
  const double dt = kStiffDt;
  const Block now = stiff_block(kernel, 50, 30);
  const Eigen::MatrixXd positions = positions_of(now);
  const auto system = system_of(now, kernel, dt, positions);
  const RowMajorSparse& a = system->a;
  RowMajorSparse a_x = a;
  for (long i = 0; i < a.rows(); ++i) a_x.coeffRef(i, i) *= 1.5;
  const long n = a.rows();
  std::mt19937_64 generator(13);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd rhs(n, 2);
  for (long i = 0; i < rhs.size(); ++i) rhs.data()[i] = normal(generator);
  const double rtol = 1e-8;
  for (const bool symmetric : {true, false}) {
    SCOPED_TRACE(symmetric ? "CG, shared matrix" : "BiCGSTAB, separate x matrix");
    const RowMajorSparse* matrix_x = symmetric ? nullptr : &a_x;
    const RowMajorSparse& matrix_for_x = symmetric ? a : a_x;
    Eigen::MatrixXd solution[2];
    long iterations[2] = {0, 0};
    for (const CoarseCorrection correction :
         {CoarseCorrection::additive, CoarseCorrection::multiplicative}) {
      const int k = correction == CoarseCorrection::multiplicative ? 1 : 0;
      system->space.correction = correction;
      solution[k] = Eigen::MatrixXd::Zero(n, 2);
      const CgReport report = solve_block(matrix_x, a, system->coupling, symmetric, rhs,
                                          solution[k], rtol, 5000, &system->space);
      ASSERT_TRUE(report.success) << "correction " << k;
      EXPECT_FALSE(report.fallback);
      iterations[k] = report.iterations;
      Eigen::MatrixXd residual(n, 2);
      residual.col(0) = matrix_for_x * solution[k].col(0);
      residual.col(1) = a * solution[k].col(1);
      system->coupling(solution[k], residual);
      EXPECT_LE((rhs - residual).norm(), rtol * rhs.norm() * (1.0 + 1e-6)) << "correction " << k;
    }
    EXPECT_LE((solution[1] - solution[0]).norm(), 2.0 * rtol * rhs.norm() * (1.0 + 1e-6));
    EXPECT_LE(4 * iterations[1], 3 * iterations[0])
        << "multiplicative " << iterations[1] << ", additive " << iterations[0];
    std::printf("%s iterations: additive %ld, multiplicative %ld\n",
                symmetric ? "block-CG" : "block-BiCGSTAB", iterations[0], iterations[1]);
  }
}
