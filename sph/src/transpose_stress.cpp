// The transpose half of the deviatoric stress (see transpose_stress.hpp).

#include "runout/sph/transpose_stress.hpp"

#include <omp.h>

#include <algorithm>

#include "runout/sph/double_pair.hpp"
#include "runout/sph/pair_kernel.hpp"
#include "runout/sph/predictor.hpp"

namespace runout::sph {

TransposeStress::TransposeStress(const std::vector<Vec2>& points, const NeighbourList& neighbours,
                                 const GhostLayout& layout, std::size_t real_count,
                                 const std::vector<double>& planar_mass,
                                 const std::vector<double>& density,
                                 const std::vector<double>& viscosity,
                                 const CubicSplineKernel& kernel)
    : neighbours_(neighbours),
      viscosity_(viscosity),
      fluid_count_(layout.fluid_count),
      ghost_end_(layout.fluid_count + layout.ghost_count),
      ghost_parent_(layout.ghost_parent),
      reflected_(layout.reflected) {
  const std::size_t n = fluid_count_;
  const std::size_t pairs = n ? neighbours.end(n - 1) : 0;
  pair_weight_.resize(pairs);
  inverse_density2_.resize(ghost_end_);
  for (std::size_t b = 0; b < ghost_end_; ++b)
    inverse_density2_[b] = 1.0 / (density[b] * density[b]);
  inverse_density_.resize(n);
  for (std::size_t a = 0; a < n; ++a) inverse_density_[a] = 1.0 / density[a];
  const long nl = static_cast<long>(n);
  // Per pair: mu_b grad_a W_ab, the weight of the divergence and, divided by rho_a, of the
  // gradient (one array for both passes: it is what they stream); points beyond real_count (none
  // in the step's lists) and the target itself weigh nothing.
  const PairKernel pair(neighbours, points, kernel);
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < nl; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    for (std::size_t k = neighbours.begin(a); k < neighbours.end(a); ++k) {
      const std::size_t b = neighbours.indices[k];
      const Vec2 g = b < real_count && b != a ? pair.gradient(k, a, b) : Vec2{};
      const double mass = b < real_count ? planar_mass[b] : 0.0;
      pair_weight_[k] = mass * g;
    }
  }
  adjoint_form_ = !layout.axisymmetric && layout.ghost_count == 0 &&
                  std::all_of(planar_mass.begin(), planar_mass.begin() + static_cast<long>(n),
                              [&](double m) { return m == planar_mass[0]; });
  point_velocity_.assign(real_count, Vec2{});
  point_stress_.assign(2 * real_count, broadcast(0.0));  // dummies keep S = 0
  if (layout.axisymmetric) {
    extra_.resize(n);
    point_radial_rate_.assign(real_count, 0.0);  // dummies keep phi = 0
    radius_.resize(n);
    for (std::size_t a = 0; a < n; ++a) radius_[a] = points[a].x;
  }
}

void TransposeStress::apply(const Eigen::MatrixXd& velocity, Eigen::MatrixXd& acceleration) const {
  const std::size_t n = fluid_count_;
  const long nl = static_cast<long>(n);
  const double* vx = velocity.data();
  const double* vy = vx + velocity.rows();
  // Velocities of every point: fluid, ghosts (the parent's, v_x mirrored across the axis);
  // the dummies stay at 0. Axisymmetric: also phi = v_r / r, even across the axis (a ghost has
  // the parent's phi), 0 on the dummies.
  for (std::size_t a = 0; a < n; ++a) point_velocity_[a] = {vx[a], vy[a]};
  for (std::size_t g = n; g < ghost_end_; ++g) {
    const std::size_t p = (*ghost_parent_)[g - n];
    point_velocity_[g] = {reflected_ ? -vx[p] : vx[p], vy[p]};
  }
  const bool axisymmetric = !radius_.empty();
  if (axisymmetric) {
    for (std::size_t a = 0; a < n; ++a) point_radial_rate_[a] = vx[a] / radius_[a];
    for (std::size_t g = n; g < ghost_end_; ++g)
      point_radial_rate_[g] = point_radial_rate_[(*ghost_parent_)[g - n]];
  }
  // Pass 1: S_T = eta (grad v)^T - q I per fluid particle, q the bulk part (header), stored as
  // S_T / rho^2, and the axisymmetric extra terms of eta (grad v)^T, eta grad phi.
  // The rows (g_xx, g_xy) and (g_yx, g_yy) of the gradient are summed as pairs (double_pair.hpp).
  DoublePair* stress = point_stress_.data();
#pragma omp parallel for schedule(static)
  for (long ic = 0; ic < nl; ++ic) {
    const std::size_t c = static_cast<std::size_t>(ic);
    const Vec2 vc = point_velocity_[c];
    const double phi = axisymmetric ? point_radial_rate_[c] : 0.0;
    DoublePair gx = broadcast(0.0),
               gy = broadcast(0.0);  // (g_xx, g_xy), (g_yx, g_yy); g_ij = d_j v_i
    Vec2 phi_gradient{};
    for (std::size_t k = neighbours_.begin(c); k < neighbours_.end(c); ++k) {
      const std::size_t d = neighbours_.indices[k];
      const Vec2 dv = point_velocity_[d] - vc;
      const DoublePair w = load_pair(&pair_weight_[k].x);
      gx += broadcast(dv.x) * w;
      gy += broadcast(dv.y) * w;
      if (axisymmetric) phi_gradient += (point_radial_rate_[d] - phi) * pair_weight_[k];
    }
    // The volume mu_b / rho_c of the gradient: 1 / rho_c taken out of the sum.
    const double inverse_density = inverse_density_[c];
    const double gxx = inverse_density * gx[0], gxy = inverse_density * gx[1],
                 gyx = inverse_density * gy[0], gyy = inverse_density * gy[1];
    phi_gradient = inverse_density * phi_gradient;
    const double eta = viscosity_[c];
    // q = eta div v, with the hoop rate v_r / r = phi in the axisymmetric divergence (header).
    const double bulk = eta * (gxx + gyy + phi);
    if (axisymmetric) extra_[c] = eta * phi_gradient;
    // S_T / rho^2 = (xx, xy; yx, yy) = (eta g_xx - q, eta g_yx; eta g_xy, eta g_yy - q) / rho^2,
    // stored by columns: (xx, yx), then (xy, yy).
    const double inverse_density2 = inverse_density2_[c];
    stress[2 * c] = pair_of(inverse_density2 * (eta * gxx - bulk), inverse_density2 * (eta * gxy));
    stress[2 * c + 1] =
        pair_of(inverse_density2 * (eta * gyx), inverse_density2 * (eta * gyy - bulk));
  }
  // Ghosts: the parent's S / rho^2, R S R for an axis ghost (R = diag(-1, 1): xy and yx change
  // sign).
  // By columns: (xx, yx) -> (xx, -yx) and (xy, yy) -> (-xy, yy).
  const DoublePair column_x_sign = reflected_ ? pair_of(1.0, -1.0) : broadcast(1.0);
  const DoublePair column_y_sign = reflected_ ? pair_of(-1.0, 1.0) : broadcast(1.0);
  for (std::size_t g = n; g < ghost_end_; ++g) {
    const std::size_t p = (*ghost_parent_)[g - n];
    stress[2 * g] = stress[2 * p] * column_x_sign;
    stress[2 * g + 1] = stress[2 * p + 1] * column_y_sign;
  }
  double* ax = acceleration.data();
  double* ay = ax + acceleration.rows();
  // Pass 2: (T v)_a = sum_b mu_b (S_a/rho_a^2 + S_b/rho_b^2) . grad_a W_ab (+ axisymmetric terms):
  // (x, y) += (column x of S_a + S_b) w_x + (column y) w_y, both components at once.
#pragma omp parallel for schedule(static)
  for (long ia = 0; ia < nl; ++ia) {
    const std::size_t a = static_cast<std::size_t>(ia);
    const DoublePair column_x = stress[2 * a], column_y = stress[2 * a + 1];
    DoublePair sum = broadcast(0.0);
    for (std::size_t k = neighbours_.begin(a); k < neighbours_.end(a); ++k) {
      const std::size_t b = neighbours_.indices[k];
      const Vec2 w = pair_weight_[k];
      sum += (column_x + stress[2 * b]) * broadcast(w.x) +
             (column_y + stress[2 * b + 1]) * broadcast(w.y);
    }
    double sx = sum[0], sy = sum[1];
    if (!radius_.empty()) {
      sx += inverse_density_[a] * extra_[a].x;
      sy += inverse_density_[a] * extra_[a].y;
    }
    ax[a] = sx;
    ay[a] = sy;
  }
}

namespace {

// The entry of aggregate `j` in a short list, appended (zero) if absent.
template <class Entry>
Entry& entry_of(std::vector<Entry>& list, int j) {
  for (Entry& e : list)
    if (e.aggregate == j) return e;
  list.push_back(Entry{});
  list.back().aggregate = j;
  return list.back();
}

Vec2 basis_value(const CoarseBasis& basis, std::size_t i, int m) {
  return {basis.value[i][2 * m], basis.value[i][2 * m + 1]};
}

}  // namespace

// Pass 1 of apply for the basis functions reaching particle c: their gradients, S_T / rho^2 and
// extra terms, into `stresses` (cleared; its capacity is reused).
void TransposeStress::coarse_stress(std::size_t c, const CoarseBasis& basis,
                                    std::vector<CoarseStress>& stresses) const {
  const bool axisymmetric = !radius_.empty();
  stresses.clear();
  // g_ij = d_j v_i as in apply (xx, xy = d_y v_x, yx = d_x v_y, yy) and grad phi, in `extra`.
  auto add = [&](std::size_t node, Vec2 w, double sign, double inverse_radius) {
    const int j = basis.aggregate[node];
    CoarseStress& e = entry_of(stresses, j);
    for (int m = 0; m < basis.modes(j); ++m) {
      const Vec2 v = basis_value(basis, node, m);
      e.gradient[m] =
          e.gradient[m] + Tensor2{sign * v.x * w.x, sign * v.x * w.y, v.y * w.x, v.y * w.y};
      if (axisymmetric) e.extra[m] += (v.x * inverse_radius) * w;
    }
  };
  Vec2 weight_sum{};
  const double inverse_density = inverse_density_[c];  // the gradient's volume mu_b / rho_c
  for (std::size_t k = neighbours_.begin(c); k < neighbours_.end(c); ++k) {
    const Vec2 w = inverse_density * pair_weight_[k];
    weight_sum += w;
    const std::size_t d = neighbours_.indices[k];
    if (d >= ghost_end_) continue;  // dummies: v = 0, phi = 0
    const bool ghost = d >= fluid_count_;
    const std::size_t parent = ghost ? (*ghost_parent_)[d - fluid_count_] : d;
    add(parent, w, ghost && reflected_ ? -1.0 : 1.0, axisymmetric ? 1.0 / radius_[parent] : 0.0);
  }
  // The -v_c (and -phi_c) of every difference.
  add(c, -1.0 * weight_sum, 1.0, axisymmetric ? 1.0 / radius_[c] : 0.0);
  const double eta = viscosity_[c];
  const int own = basis.aggregate[c];
  for (CoarseStress& e : stresses)
    for (int m = 0; m < basis.modes(e.aggregate); ++m) {
      const double phi =
          axisymmetric && e.aggregate == own ? basis_value(basis, c, m).x / radius_[c] : 0.0;
      const Tensor2& g = e.gradient[m];
      const double bulk = eta * (g.xx + g.yy + phi);
      e.stress[m] = inverse_density2_[c] *
                    Tensor2{eta * g.xx - bulk, eta * g.yx, eta * g.xy, eta * g.yy - bulk};
      e.extra[m] = eta * e.extra[m];
    }
}

void TransposeStress::coarse_image(const CoarseBasis& basis, double scale,
                                   CoarseBlocks& blocks) const {
  if (adjoint_form_) {
    adjoint_image(basis, scale, blocks);
    return;
  }
  const std::size_t n = fluid_count_;
  const long nl = static_cast<long>(n);
  std::vector<std::vector<CoarseStress>> stress(n);
#pragma omp parallel for schedule(static)
  for (long ic = 0; ic < nl; ++ic)
    coarse_stress(static_cast<std::size_t>(ic), basis, stress[static_cast<std::size_t>(ic)]);
  divergence_image(basis, stress, scale, blocks);
}

// With equal fluid masses the swap of a and b in pass 2 (mu_b (S_a + S_b) . grad_a W_ab, the
// dummies' S = 0 and their v = 0 alike on both sides) gives, for any u and v,
//   sum_a u_a . (T v)_a = -sum_c rho_c (S_T(v)_c / rho_c^2) : g(u)_c,
// the pairing of pass 1's gradient g(u) with the stress of v (the header's adjointness): the
// block (I, J) is summed over the particles c that both reach, without pass 2.
// In parallel, owner computes: every thread owns a contiguous range of block rows I and visits
// the particles in ascending order, skipping those that reach none of its rows (a particle on the
// border of two ranges is computed by both). Each block receives its terms in the order of the
// serial loop, so the sums do not depend on the number of threads.
void TransposeStress::adjoint_image(const CoarseBasis& basis, double scale,
                                    CoarseBlocks& blocks) const {
  const long rows = basis.aggregates();
#pragma omp parallel
  {
    const long threads = omp_get_num_threads(), thread = omp_get_thread_num();
    const int row_begin = static_cast<int>(rows * thread / threads);
    const int row_end = static_cast<int>(rows * (thread + 1) / threads);
    auto owned = [&](int i) { return i >= row_begin && i < row_end; };
    // The aggregates that coarse_stress(c) lists: c's own and those of its fluid neighbours
    // (the adjoint form has no ghosts; dummies carry no basis function).
    auto reaches_owned_row = [&](std::size_t c) {
      if (owned(basis.aggregate[c])) return true;
      for (std::size_t k = neighbours_.begin(c); k < neighbours_.end(c); ++k) {
        const std::size_t d = neighbours_.indices[k];
        if (d < fluid_count_ && owned(basis.aggregate[d])) return true;
      }
      return false;
    };
    std::vector<CoarseStress> stress;  // of one particle at a time: no per-particle storage
    for (std::size_t c = 0; c < fluid_count_; ++c) {
      if (!reaches_owned_row(c)) continue;
      coarse_stress(c, basis, stress);
      const double weight = -scale / inverse_density_[c];
      for (const CoarseStress& test : stress) {
        const int i = test.aggregate;
        if (!owned(i)) continue;
        for (const CoarseStress& trial : stress) {
          std::array<double, 16>& block = coarse_block(blocks, i, trial.aggregate);
          for (int m = 0; m < basis.modes(i); ++m) {
            const Tensor2& g = test.gradient[m];
            for (int mp = 0; mp < basis.modes(trial.aggregate); ++mp) {
              const Tensor2& t = trial.stress[mp];
              block[4 * m + mp] += weight * (g.xx * t.xx + g.xy * t.xy + g.yx * t.yx + g.yy * t.yy);
            }
          }
        }
      }
    }
  }
}

void TransposeStress::divergence_image(const CoarseBasis& basis,
                                       const std::vector<std::vector<CoarseStress>>& stress,
                                       double scale, CoarseBlocks& blocks) const {
  const std::size_t n = fluid_count_;
  const int nc = basis.aggregates();
  const std::vector<std::size_t>& first = basis.member_first;
  const std::vector<std::size_t>& member = basis.member;
  // Pass 2 per aggregate I and member a: (T phi_J,m')_a for every basis function reaching a,
  // projected on the basis functions phi_I,m of a into the 4 x 4 block (I, J).
  struct Image {
    int aggregate;
    std::array<Vec2, 4> value;  // (T phi_J,m')_a
  };
#pragma omp parallel for schedule(static)
  for (int i = 0; i < nc; ++i) {
    std::vector<Image> image;
    for (std::size_t k = first[i]; k < first[i + 1]; ++k) {
      const std::size_t a = member[k];
      image.clear();
      auto add = [&](const CoarseStress& e, Vec2 w, bool mirror, bool self) {
        Image& t = entry_of(image, e.aggregate);
        for (int m = 0; m < basis.modes(e.aggregate); ++m) {
          const Tensor2& s = e.stress[m];
          const double sxy = mirror ? -s.xy : s.xy, syx = mirror ? -s.yx : s.yx;
          t.value[m] += Vec2{s.xx * w.x + sxy * w.y, syx * w.x + s.yy * w.y};
          if (self && !radius_.empty()) t.value[m] += inverse_density_[a] * e.extra[m];
        }
      };
      Vec2 weight_sum{};
      for (std::size_t kb = neighbours_.begin(a); kb < neighbours_.end(a); ++kb) {
        const Vec2 w = pair_weight_[kb];
        weight_sum += w;
        const std::size_t b = neighbours_.indices[kb];
        if (b >= ghost_end_) continue;  // dummies: S = 0
        const bool ghost = b >= n;
        const std::size_t parent = ghost ? (*ghost_parent_)[b - n] : b;
        for (const CoarseStress& e : stress[parent]) add(e, w, ghost && reflected_, false);
      }
      for (const CoarseStress& e : stress[a]) add(e, weight_sum, false, true);
      for (const Image& t : image) {
        std::array<double, 16>& block = coarse_block(blocks, i, t.aggregate);
        for (int m = 0; m < basis.modes(i); ++m) {
          const Vec2 phi = scale * basis_value(basis, a, m);
          for (int mp = 0; mp < basis.modes(t.aggregate); ++mp)
            block[4 * m + mp] += phi.x * t.value[mp].x + phi.y * t.value[mp].y;
        }
      }
    }
  }
}

}  // namespace runout::sph
