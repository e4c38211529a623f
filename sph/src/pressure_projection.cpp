// Pressure projection (see pressure_projection.hpp).

#include "runout/sph/pressure_projection.hpp"

#include "runout/sph/aggregation_cg.hpp"
#include "runout/sph/floating_clusters.hpp"
#include "runout/sph/pair_kernel.hpp"
#include "runout/sph/sparse_rows.hpp"
#include "runout/sph/stress.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace runout::sph {

namespace {
// The tilt of the back wall [rad] below which its corner with the bed gets the point image
// (make_mirrors): 30 deg, where the two single images begin to overlap.
constexpr double kPointImageBelow = 0.5235987755982988;
}  // namespace

MirrorSet make_mirrors(const std::vector<Vec2>& fluid, const WallPlanes& planes, double radius) {
  MirrorSet mirrors;
  const bool tilted = planes.left_tilt != 0.0;
  const Vec2 left_normal = planes.left_normal(), left_tangent = planes.left_tangent();
  const Vec2 foot{planes.left_x, 0.0};
  // Reflection across the back wall: x - 2 d n, d the signed distance (scene.hpp).
  auto across_left = [&](Vec2 q) {
    return tilted ? q - (2.0 * planes.left_distance(q)) * left_normal
                  : Vec2{2.0 * planes.left_x - q.x, q.y};
  };
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    const Vec2 p = fluid[a];
    const bool near_bed = planes.has_bed && p.y < radius && p.x >= planes.bed_x_min - radius &&
                          p.x <= planes.bed_x_max + radius;
    const bool near_left =
        planes.has_left &&
        (tilted ? planes.left_distance(p) < radius && dot(p - foot, left_tangent) > -radius
                : p.x - planes.left_x < radius && p.y > -radius);
    const bool near_right = planes.has_right && planes.right_x - p.x < radius && p.y > -radius;
    const double bed_y = -p.y;
    const double right_x = 2.0 * planes.right_x - p.x;
    auto add = [&](Vec2 q) {
      mirrors.position.push_back(q);
      mirrors.parent.push_back(a);
    };
    if (near_bed) add({p.x, bed_y});
    if (near_left) add(across_left(p));
    if (near_right) add({right_x, p.y});
    // The corner images: across both planes, the point reflection of a right-angled corner. At
    // the oblique corner of a tilted back wall (interior angle 90 + theta) the double reflection
    // is a rotation, not an involution, and would make the PPE matrix non-symmetric (measured:
    // CG diverged at the first step of Group D at 40 deg). The two single images cover its
    // outside but for a wedge of 90 - 3 theta (theta < 30 deg); below 30 deg the point
    // reflection through the corner fills that wedge (an involution: the matrix stays
    // symmetric), overlapping each single image by 2 theta, and it is the right-angled corner's
    // image in the limit theta -> 0 (doc/numerics.md §1.8). From 30 deg on the single images
    // already overlap, by 3 theta - 90, and there is none.
    if (near_bed && near_left && !tilted) add(across_left({p.x, bed_y}));
    if (near_bed && near_left && tilted && planes.left_tilt < kPointImageBelow) add(2.0 * foot - p);
    if (near_bed && near_right) add({right_x, bed_y});
  }
  return mirrors;
}

void add_periodic_mirrors(MirrorSet& mirrors, const std::vector<Vec2>& fluid,
                          const WallPlanes& planes, double length, double radius) {
  mirrors.shift.resize(mirrors.position.size(), 0.0);
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    const Vec2 p = fluid[a];
    const bool near_bed = planes.has_bed && p.y < radius;
    for (const double shift : {length, -length}) {
      const bool near_end = shift > 0.0 ? p.x < radius : p.x > length - radius;
      if (!near_end) continue;
      mirrors.position.push_back({p.x + shift, p.y});
      mirrors.parent.push_back(a);
      mirrors.shift.push_back(shift);
      if (near_bed) {
        mirrors.position.push_back({p.x + shift, -p.y});
        mirrors.parent.push_back(a);
        mirrors.shift.push_back(shift);
      }
    }
  }
}

void wall_gravity_compression(const PointCloud& cloud, const Metric& metric, Vec2 displacement,
                              const CubicSplineKernel& kernel, std::vector<double>& compression) {
  const std::vector<Vec2>& points = cloud.position;
  const NeighbourList& neighbours = cloud.neighbours;
  const IndexRange walls = cloud.walls();
  const bool axisymmetric = metric.axisymmetric;
  compression.assign(cloud.particle_count, 0.0);
  const long n = static_cast<long>(cloud.particle_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    double sum = 0.0;
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t w = neighbours.indices[k];
      if (!walls.contains(w)) continue;
      const double mass_w = axisymmetric ? cloud.ring_mass[w] : metric.mass;
      sum += mass_w * dot(pair.gradient(k, a, w), displacement);
    }
    compression[a] = axisymmetric ? sum / points[a].x : sum;
  }
}

double mixed_relaxation_fraction(double rate, double speed, double dt, double smoothing_length) {
  return std::min(1.0, rate * speed * dt / smoothing_length);
}

namespace {

// The unknowns of the PPE: one per particle off the free surface (-1: p = 0).
long number_unknowns(const std::vector<char>& surface, std::size_t n, std::vector<long>& unknown) {
  unknown.assign(n, -1);
  long unknowns = 0;
  for (std::size_t a = 0; a < n; ++a)
    if (!surface[a]) unknown[a] = unknowns++;
  return unknowns;
}

// The target-density part of the right-hand side of row a: -(target - rho*)/(rho_0 dt^2), the
// target rho_0 (density-invariant) or the mixed target rho^n + alpha (rho_0 - rho^n); with the
// compression-only source a kernel-sum deficit (near the free surface, a dilating granular
// layer) does not pull particles together. Divergence-free: -div(v*)_a / dt.
double source_term(const PpeFields& fields, const PpeParameters& in, std::size_t a) {
  if (in.source == PpeSourceKind::divergence_free) return -fields.divergence[a] / in.dt;
  const double target =
      in.source == PpeSourceKind::mixed
          ? fields.previous_density[a] +
                in.relaxation * (in.reference_density - fields.previous_density[a])
          : in.reference_density;
  const double rho_source = fields.source_density[a];
  const double excess = in.source == PpeSourceKind::compression_only
                            ? std::min(0.0, target - rho_source)
                            : target - rho_source;
  return -excess / (in.reference_density * (in.dt * in.dt));
}

// Rows of -A: diagonal -sum_b c_ab > 0, off-diagonal +c_ab < 0 into the column of b (or of the
// parent of a mirror); free-surface columns drop out (p = 0).
void assemble_rows(const PointCloud& cloud, const Metric& metric, const CubicSplineKernel& kernel,
                   const PpeFields& fields, const PpeParameters& in,
                   const std::vector<double>& pressure, PpeWorkspace& system) {
  const auto& points = cloud.position;
  const auto& list = cloud.neighbours;
  const auto& rho = fields.density;
  const std::vector<long>& unknown = system.unknown;
  const std::size_t n = cloud.particle_count;
  const std::size_t mirrors_begin = cloud.mirrors().begin;
  const bool axisymmetric = metric.axisymmetric;
  std::vector<std::size_t>& capacity = system.capacity;
  capacity.resize(static_cast<std::size_t>(system.unknowns));
  for (std::size_t a = 0; a < n; ++a)
    if (unknown[a] >= 0)
      capacity[static_cast<std::size_t>(unknown[a])] = list.end(a) - list.begin(a) + 1;
  system.rows.reset(capacity);  // one per unknown
  SparseRows& rows = system.rows;
  system.anchored.assign(n, 0);
  system.rhs.resize(system.unknowns);
  system.guess.resize(system.unknowns);
  const long nl = static_cast<long>(n);
  const PairKernel pair(list, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < nl; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    const long row_index = unknown[a];
    if (row_index < 0) continue;
    const std::size_t row = static_cast<std::size_t>(row_index);
    double diagonal = 0.0, mirror_source = 0.0;
    for (std::size_t k = list.begin(a); k < list.end(a); ++k) {
      const std::size_t j = list.indices[k];
      if (j >= n && j < mirrors_begin) continue;  // ghosts and wall dummies are not in the PPE
      const std::size_t b = j < n ? j : cloud.mirror_parent[j - mirrors_begin];
      // Own mirror: its coupling c (p_a - p_a) cancels, but not its hydrostatic offset below
      // (kept only with PpeParameters::own_mirror_offset, see the header).
      const bool own_mirror = b == a;
      if (own_mirror && !in.own_mirror_offset) continue;
      const double r = pair.distance(k, a, j);
      if (r <= 0.0) continue;
      const double f = r * pair.slope(k, r);  // F_ab
      const double sum_rho = rho[a] + rho[b];
      // Axisymmetric: mu_b w_ab in place of m (see the header).
      const double mass_b =
          axisymmetric ? cloud.planar_mass[b] * (points[a].x + points[j].x) / (2.0 * points[a].x)
                       : metric.mass;
      const double c = 8.0 * mass_b * f / (sum_rho * sum_rho * (r * r + in.epsilon2));
      if (!own_mirror) {
        diagonal -= c;
        if (unknown[b] >= 0) rows.add(row, static_cast<int>(unknown[b]), c);
        else if (c != 0.0) system.anchored[a] = 1;  // coupled to a p = 0 particle
      }
      // Mirror pressure p_b + rho_0 g.(x_j - x_b): the known part goes to the right-hand side.
      if (j >= mirrors_begin && in.hydrostatic_mirrors)
        mirror_source +=
            c * in.reference_density *
            dot(in.gravity, points[j] - cloud.mirror_shift_of(j - mirrors_begin) - points[b]);
    }
    if (!(diagonal > 0.0)) {
      // No fluid partner (a particle alone among dummies): the row cannot carry a pressure; p = 0.
      rows.clear(row);
      rows.add(row, static_cast<int>(row_index), 1.0);
      system.rhs[row_index] = 0.0;
      system.guess[row_index] = 0.0;
      continue;
    }
    rows.add(row, static_cast<int>(row_index), diagonal);
    system.rhs[row_index] = source_term(fields, in, a) - mirror_source;
    system.guess[row_index] = pressure[a];
  }
}

// A cluster of unknowns with no path to a p = 0 particle (e.g. a few particles squeezed against
// a wall, all flagged interior) makes the Neumann problem singular: such clusters get p = 0
// (floating_clusters.hpp). Returns their number of unknowns.
std::size_t pin_floating_clusters(std::size_t n, PpeWorkspace& system) {
  const std::vector<long>& unknown = system.unknown;
  std::vector<char>& anchored = system.anchored_row;
  anchored.resize(static_cast<std::size_t>(system.unknowns));
  for (std::size_t a = 0; a < n; ++a)
    if (unknown[a] >= 0) anchored[static_cast<std::size_t>(unknown[a])] = system.anchored[a];
  const std::vector<char> floating = floating_rows(system.rows, anchored);
  // Every coupling joins its two rows into one component, so a floating row couples only to
  // floating rows and no other row refers to a pressure set here.
  std::size_t count = 0;
  for (long r = 0; r < system.unknowns; ++r) {
    if (!floating[static_cast<std::size_t>(r)]) continue;
    system.rows.clear(static_cast<std::size_t>(r));
    system.rows.add(static_cast<std::size_t>(r), static_cast<int>(r), 1.0);
    system.rhs[r] = 0.0;
    system.guess[r] = 0.0;
    ++count;
  }
  return count;
}

}  // namespace

PpeReport solve_pressure_poisson(const PointCloud& cloud, const Metric& metric,
                                 const CubicSplineKernel& kernel, const PpeFields& fields,
                                 const PpeParameters& in, std::vector<double>& pressure) {
  PpeWorkspace workspace;
  return solve_pressure_poisson(cloud, metric, kernel, fields, in, pressure, workspace);
}

PpeReport solve_pressure_poisson(const PointCloud& cloud, const Metric& metric,
                                 const CubicSplineKernel& kernel, const PpeFields& fields,
                                 const PpeParameters& in, std::vector<double>& pressure,
                                 PpeWorkspace& system) {
  using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  const std::size_t n = cloud.particle_count;
  system.unknowns = number_unknowns(fields.free_surface, n, system.unknown);
  PpeReport report;
  report.unknowns = static_cast<std::size_t>(system.unknowns);
  for (std::size_t a = 0; a < n; ++a)
    if (fields.free_surface[a]) pressure[a] = 0.0;
  if (system.unknowns == 0) return report;

  const auto start = std::chrono::steady_clock::now();
  assemble_rows(cloud, metric, kernel, fields, in, pressure, system);
  report.floating = pin_floating_clusters(n, system);
  const SpMat matrix = system.rows.compress();
  const Eigen::VectorXd& rhs = system.rhs;
  const Eigen::VectorXd& guess = system.guess;
  for (long i = 0; i < system.unknowns; ++i)
    if (!std::isfinite(rhs[i]) || !std::isfinite(guess[i])) {
      report.success = false;
      report.error = std::numeric_limits<double>::quiet_NaN();
      report.non_finite_row = static_cast<long>(i);
      return report;
    }
  const auto assembled = std::chrono::steady_clock::now();
  Eigen::VectorXd solution;
  if (metric.axisymmetric) {
    // Axisymmetric, non-symmetric: two-level BiCGSTAB (aggregation_cg.hpp), warm-started.
    solution = guess;
    const CgReport bicgstab = solve_general(matrix, rhs, solution, in.rtol, in.max_iterations);
    report.iterations = bicgstab.iterations;
    report.error = bicgstab.error;
    report.success = bicgstab.success;
  } else {
    // Two-level aggregation CG (aggregation_cg.hpp), warm-started from the previous pressure.
    Eigen::MatrixXd x = guess;
    const CgReport cg = solve_spd(matrix, rhs, x, in.rtol, in.max_iterations);
    solution = x.col(0);
    report.iterations = cg.iterations;
    report.error = cg.error;
    report.success = cg.success;
  }
  const auto solved = std::chrono::steady_clock::now();
  report.assembly_seconds = std::chrono::duration<double>(assembled - start).count();
  report.solve_seconds = std::chrono::duration<double>(solved - assembled).count();
  for (std::size_t a = 0; a < n; ++a)
    if (system.unknown[a] >= 0) pressure[a] = solution[system.unknown[a]];
  return report;
}

std::vector<double> wall_pressure(const std::vector<Vec2>& points,
                                  const NeighbourList& wall_neighbours, std::size_t fluid_count,
                                  std::size_t wall_count, const std::vector<double>& pressure,
                                  const std::vector<double>& density, Vec2 gravity,
                                  const CubicSplineKernel& kernel) {
  std::vector<double> result(wall_count, 0.0);
  const long nw = static_cast<long>(wall_count);
#pragma omp parallel for schedule(static)
  for (long iw = 0; iw < nw; ++iw) {
    const std::size_t w = fluid_count + static_cast<std::size_t>(iw);
    double weight = 0.0, sum = 0.0;
    for (std::size_t k = wall_neighbours.begin(w); k < wall_neighbours.end(w); ++k) {
      const std::size_t f = wall_neighbours.indices[k];
      if (f >= fluid_count) continue;
      const Vec2 x_wf = points[w] - points[f];
      const double wk = kernel.value(norm(x_wf));
      weight += wk;
      sum += (pressure[f] + dot(gravity, x_wf) * density[f]) * wk;
    }
    // Clipped at 0: a negative wall pressure (dummies above the fluid level) would pull the
    // surface particles into the wall.
    if (weight > 0.0) result[static_cast<std::size_t>(iw)] = std::max(0.0, sum / weight);
  }
  return result;
}

void pressure_acceleration(const PointCloud& cloud, const Metric& metric,
                           const std::vector<double>& planar_mass,
                           const std::vector<double>& density, const std::vector<double>& pressure,
                           const CubicSplineKernel& kernel, std::vector<Vec2>& acceleration) {
  const std::vector<Vec2>& points = cloud.position;
  const NeighbourList& neighbours = cloud.neighbours;
  const std::size_t real_count = cloud.summed_count();
  const bool axisymmetric = metric.axisymmetric;
  acceleration.resize(cloud.particle_count);
  const long n = static_cast<long>(cloud.particle_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    const double pa = pressure[a] / (density[a] * density[a]);
    Vec2 sum{};
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= real_count) continue;
      const double pb = pressure[b] / (density[b] * density[b]);
      const double mass_b = axisymmetric ? planar_mass[b] : 1.0;
      sum += (mass_b * (pb + pa)) * pair.gradient(k, a, b);
    }
    acceleration[a] = (axisymmetric ? -1.0 : -metric.mass) * sum;
  }
}

std::vector<Tensor2> mirrored_gradient_correction(const std::vector<Vec2>& points,
                                                  const NeighbourList& neighbours,
                                                  std::size_t fluid_count, std::size_t real_count,
                                                  const std::vector<double>& volume,
                                                  const CubicSplineKernel& kernel) {
  // The dummies are replaced by the mirrors; a near-singular neighbourhood (|det| < 0.1) keeps
  // the plain gradient.
  return bonet_lok_correction(points, neighbours, fluid_count, real_count, volume, kernel,
                              CorrectionNeighbours::fluid_and_mirrors, 0.1);
}

std::vector<Vec2> mirrored_pressure_acceleration(
    const std::vector<Vec2>& points, const NeighbourList& neighbours, std::size_t fluid_count,
    std::size_t real_count, const std::vector<double>& volume, const std::vector<double>& density,
    const std::vector<double>& pressure, const std::vector<Tensor2>& correction,
    const CubicSplineKernel& kernel) {
  std::vector<Vec2> acceleration(fluid_count);
  const long n = static_cast<long>(fluid_count);
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < n; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    Vec2 sum{};
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      if (b >= fluid_count && b < real_count) continue;  // dummies: replaced by the mirrors
      sum += (volume[b] * (pressure[b] - pressure[a])) * pair.gradient(k, a, b);
    }
    acceleration[a] = (-1.0 / density[a]) * (correction[a] * sum);
  }
  return acceleration;
}

}  // namespace runout::sph
