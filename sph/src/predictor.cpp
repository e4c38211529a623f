// The shear-stress part of the momentum equation (see predictor.hpp).

#include "runout/sph/predictor.hpp"

#include <Eigen/SparseCore>
#include <algorithm>

#include "runout/sph/aggregation_cg.hpp"
#include "runout/sph/pair_kernel.hpp"
#include "runout/sph/sparse_rows.hpp"
#include "runout/sph/transpose_stress.hpp"

namespace runout::sph {

std::vector<Vec2> stress_acceleration(const std::vector<Vec2>& points,
                                      const NeighbourList& neighbours, std::size_t fluid_count,
                                      std::size_t real_count, double mass,
                                      const std::vector<double>& density,
                                      const std::vector<Tensor2>& stress,
                                      const CubicSplineKernel& kernel,
                                      const std::vector<Tensor2>& correction) {
  std::vector<Vec2> acceleration(fluid_count);
  const bool corrected = !correction.empty();
  const long n = static_cast<long>(fluid_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    const Tensor2 ta = (1.0 / (density[a] * density[a])) * stress[a];
    Vec2 sum{};
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      Vec2 g = pair.gradient(k, a, b);
      if (corrected) {
        const Tensor2& lb = b < fluid_count ? correction[b] : correction[a];
        g = 0.5 * ((correction[a] + lb) * g);
      }
      Tensor2 t = ta;
      if (b < fluid_count) t = t + (1.0 / (density[b] * density[b])) * stress[b];
      sum += t * g;
    }
    acceleration[a] = mass * sum;
  }
  return acceleration;
}

namespace {

using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// Rows of both components of (I - dt L_eta [+ dt H]), gathered per particle: component 0 is
// v_x = v_r (ghost coupling with the sign of the copy, hoop term on the diagonal; in rows_r only
// when `separate_r`), component 1 is v_y = v_z (rows_z).
void assemble_viscous_rows(const std::vector<Vec2>& points, const NeighbourList& neighbours,
                           const GhostLayout& layout, std::size_t real_count,
                           const std::vector<double>& planar_mass,
                           const std::vector<double>& density, const std::vector<double>& viscosity,
                           const CubicSplineKernel& kernel, double epsilon2, double dt,
                           bool separate_r, SparseRows& rows_z, SparseRows& rows_r) {
  const std::size_t n = layout.fluid_count;
  const std::size_t ghost_end = n + layout.ghost_count;
  const double ghost_sign_x = layout.reflected ? -1.0 : 1.0;
  const long nl = static_cast<long>(n);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < nl; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    const double r_a = points[a].x;
    double diagonal = 1.0;
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      const double r = pair.distance(k, a, b);
      if (r <= 0.0) continue;
      const double f = r * pair.slope(k, r);  // F_ab < 0
      const bool is_fluid = b < n;
      const bool is_ghost = b >= n && b < ghost_end;
      const double eta_b = is_fluid   ? viscosity[b]
                           : is_ghost ? viscosity[(*layout.ghost_parent)[b - n]]
                                      : viscosity[a];  // dummies: eta_b = eta_a (planar step)
      const double weight =
          layout.axisymmetric ? (r_a + points[b].x) / (2.0 * r_a) : 1.0;  // w_ab, signed r_b
      const double c = planar_mass[b] * weight * (viscosity[a] + eta_b) /
                       (density[a] * density[b]) * f / (r * r + epsilon2);
      diagonal -= dt * c;
      if (c == 0.0 || !(is_fluid || is_ghost)) continue;  // dummies: v_b = 0
      const int column = static_cast<int>(is_fluid ? b : (*layout.ghost_parent)[b - n]);
      const double sign_r = is_fluid ? 1.0 : ghost_sign_x;
      if (separate_r) rows_r.add(a, column, sign_r * dt * c);
      rows_z.add(a, column, dt * c);
    }
    // Hoop term of the r component: + dt eta_a v_r / (rho_a r_a^2) on the left-hand side.
    const double hoop = layout.axisymmetric ? dt * viscosity[a] / (density[a] * r_a * r_a) : 0.0;
    if (separate_r) rows_r.add(a, static_cast<int>(a), diagonal + hoop);
    rows_z.add(a, static_cast<int>(a), diagonal);
  }
}

// The right-hand side v^dagger and the initial guess (`initial_guess` or 0) as n x 2 matrices.
void pack_velocities(const std::vector<Vec2>& velocity, const std::vector<Vec2>* initial_guess,
                     std::size_t n, Eigen::MatrixXd& rhs, Eigen::MatrixXd& solution) {
  rhs.resize(static_cast<long>(n), 2);
  for (std::size_t a = 0; a < n; ++a) {
    rhs(static_cast<long>(a), 0) = velocity[a].x;
    rhs(static_cast<long>(a), 1) = velocity[a].y;
  }
  solution = Eigen::MatrixXd::Zero(static_cast<long>(n), 2);
  if (initial_guess)
    for (std::size_t a = 0; a < n; ++a) {
      solution(static_cast<long>(a), 0) = (*initial_guess)[a].x;
      solution(static_cast<long>(a), 1) = (*initial_guess)[a].y;
    }
}

LinearSolveReport unpack(const CgReport& solve, const Eigen::MatrixXd& solution, std::size_t n,
                         std::vector<Vec2>& velocity) {
  LinearSolveReport report;
  report.iterations = solve.iterations;
  report.error = solve.error;
  report.success = solve.success;
  for (std::size_t a = 0; a < n; ++a)
    velocity[a] = {solution(static_cast<long>(a), 0), solution(static_cast<long>(a), 1)};
  return report;
}

// Each component on its own: two-level preconditioned BiCGSTAB (aggregation_cg.hpp).
LinearSolveReport solve_per_component(SparseRows& rows_r, SparseRows& rows_z, double rtol,
                                      long max_iterations, const std::vector<Vec2>* initial_guess,
                                      std::vector<Vec2>& velocity, std::size_t n) {
  LinearSolveReport report;
  for (int component = 0; component < 2; ++component) {
    const SpMat matrix = component == 0 ? rows_r.compress() : rows_z.compress();
    Eigen::VectorXd rhs(static_cast<long>(n));
    for (std::size_t a = 0; a < n; ++a)
      rhs[static_cast<long>(a)] = component == 0 ? velocity[a].x : velocity[a].y;
    Eigen::VectorXd solution = Eigen::VectorXd::Zero(static_cast<long>(n));
    if (initial_guess)
      for (std::size_t a = 0; a < n; ++a)
        solution[static_cast<long>(a)] =
            component == 0 ? (*initial_guess)[a].x : (*initial_guess)[a].y;
    const CgReport solve = solve_general(matrix, rhs, solution, rtol, max_iterations);
    report.iterations += solve.iterations;
    report.error = std::max(report.error, solve.error);
    if (!solve.success) report.success = false;
    for (std::size_t a = 0; a < n; ++a) {
      if (component == 0) velocity[a].x = solution[static_cast<long>(a)];
      else velocity[a].y = solution[static_cast<long>(a)];
    }
  }
  return report;
}

}  // namespace

LinearSolveReport ghosted_viscous_step(
    const std::vector<Vec2>& points, const NeighbourList& neighbours, const GhostLayout& layout,
    std::size_t real_count, const std::vector<double>& planar_mass,
    const std::vector<double>& density, const std::vector<double>& viscosity,
    const CubicSplineKernel& kernel, double epsilon2, double dt, double rtol, long max_iterations,
    std::vector<Vec2>& velocity, const std::vector<Vec2>* initial_guess, ViscousStressForm form,
    std::shared_ptr<const CoupledCoarseLevel>* kept_coarse, CoarseCorrection coarse_correction) {
  const std::size_t n = layout.fluid_count;
  if (n == 0) return LinearSolveReport{};
  std::vector<std::size_t> capacity(n);
  for (std::size_t a = 0; a < n; ++a) capacity[a] = neighbours.end(a) - neighbours.begin(a) + 1;
  // The r (x) component has its own matrix only where ghosts reflect v_x or a hoop term enters.
  const bool separate_r = layout.reflected || layout.axisymmetric;
  SparseRows rows_z(capacity), rows_r(separate_r ? capacity : std::vector<std::size_t>{});
  assemble_viscous_rows(points, neighbours, layout, real_count, planar_mass, density, viscosity,
                        kernel, epsilon2, dt, separate_r, rows_z, rows_r);
  // Initial guess: `initial_guess` (the solver's extrapolation from v^n, v^{n-1}) or 0 (predictor.hpp).
  if (form == ViscousStressForm::deviatoric) {
    // Both components at once: the transpose half of the stress couples them.
    const TransposeStress transpose(points, neighbours, layout, real_count, planar_mass, density,
                                    viscosity, kernel);
    const SpMat matrix_z = rows_z.compress();
    const SpMat matrix_r = separate_r ? rows_r.compress() : SpMat();
    Eigen::MatrixXd rhs, solution, acceleration(static_cast<long>(n), 2);
    pack_velocities(velocity, initial_guess, n, rhs, solution);
    // (I - dt L_eta [+ dt H]) v - dt T v = v^dagger.
    const BlockOperator coupling = [&](const Eigen::MatrixXd& x, Eigen::MatrixXd& product) {
      transpose.apply(x, acceleration);
      product -= dt * acceleration;
    };
    // Coupled preconditioner: its coarse space holds the rotation and dilatation of every
    // aggregate, with T's coarse image (aggregation_cg.hpp).
    Eigen::MatrixXd positions(static_cast<long>(n), 2);
    for (std::size_t a = 0; a < n; ++a)
      positions.row(static_cast<long>(a)) << points[a].x, points[a].y;
    CoupledCoarseSpace space;
    space.positions = &positions;
    space.coupling = [&](const CoarseBasis& basis, CoarseBlocks& blocks) {
      transpose.coarse_image(basis, -dt, blocks);
    };
    space.kept = kept_coarse;
    space.correction = coarse_correction;
    const CgReport solve = solve_block(separate_r ? &matrix_r : nullptr, matrix_z, coupling,
                                       !separate_r, rhs, solution, rtol, max_iterations, &space);
    LinearSolveReport report = unpack(solve, solution, n, velocity);
    report.coarse_built = solve.coarse_built;
    return report;
  }
  if (!separate_r) {
    // One SPD matrix for both components: one two-level CG with two right-hand sides sharing
    // the preconditioner and every sparse product (aggregation_cg.hpp).
    const SpMat matrix = rows_z.compress();  // repeated columns (own ghost) summed
    Eigen::MatrixXd rhs, solution;
    pack_velocities(velocity, initial_guess, n, rhs, solution);
    return unpack(solve_spd(matrix, rhs, solution, rtol, max_iterations), solution, n, velocity);
  }
  return solve_per_component(rows_r, rows_z, rtol, max_iterations, initial_guess, velocity, n);
}

}  // namespace runout::sph
