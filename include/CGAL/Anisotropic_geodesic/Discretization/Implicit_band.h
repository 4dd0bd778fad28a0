// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_IMPLICIT_BAND_H
#define CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_IMPLICIT_BAND_H

#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Implicit_geometry.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>
#include <CGAL/Anisotropic_geodesic/internal/parallel_for.h>

#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Value and gradient of the oracle: its optional `value_and_gradient()` if it has one (the same
// values without the Hessian), else `derivatives()`.
template <class Oracle>
void value_and_gradient(const Oracle& oracle, const typename Oracle::Vector& x, typename Oracle::FT& f,
                        typename Oracle::Vector& gradient)
{
  if constexpr(has_member<optional_member::value_and_gradient, Oracle>) {
    oracle.value_and_gradient(x, f, gradient);
  } else {
    typename Oracle::Matrix H;
    oracle.derivatives(x, f, gradient, H);
  }
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicDomains
\brief Options of `make_implicit_band()`.
\tparam FT the number type
*/
template <class FT>
struct Implicit_band_options
{
  /// The half-width `h` of the band in cells: a node `x` is kept if `|F(x)| / |grad F(x)| <= h dx`
  /// (method notes, section 3: at least 8 cells with the default normal factor of the metric).
  FT half_width = FT(8);
  /*!
  The safety factor `L` of the brick culling. A brick (8 x 8 x 8 nodes, the storage unit of
  `Regular_grid_3`) is skipped without evaluating its nodes when it provably holds no band node:

  - If the oracle bounds `f` and `|grad f|` over a box (a member
    `bounds_on_box(lo, hi, fmin, fmax, gmax)`, as `Bspline_volume_oracle` has), the brick is
    skipped when `dist(c, [fmin, fmax]) > w gmax` over the brick's box, `c` the iso-value and
    `w = h dx`. This is exact: the culled band equals the unculled one, sharp image edges
    included, and `L` only switches the culling on (finite) or off.
  - Otherwise, from one evaluation at the brick's center `c`, with `rb` the half-diagonal of the
    brick and `|H|` the Frobenius norm of the Hessian, the brick is a candidate for culling if
    `|F(c)| > L ((w + rb) |grad F(c)| + |H(c)| (rb^2 / 2 + w rb))`. By Taylor's formula every
    node `x` of the brick then has `|F(x)| > w |grad F(x)|` when the third derivatives of `F`
    vanish (quadratic `F`: the squared forms of the sphere and the ellipsoid) and `L = 1`; the
    default 1.5 is a margin for the others (distance forms, tori). As a guard against functions
    that vary faster than their center jet says, a brick is kept anyway if `F` changes sign
    between two corners of a brick within `ceil(h / 8)` bricks of it.

  `+infinity` disables the culling (every node of the bounding grid is evaluated).
  */
  FT lipschitz = FT(1.5);
  /// \cond SKIP_IN_MANUAL
  // Deprecated: `false` runs serially whatever the `ConcurrencyTag` of `make_implicit_band()`,
  // which is the one choice of threads now (pass `CGAL::Sequential_tag`).
  bool parallel = true;
  /// \endcond
};

/*!
\ingroup PkgAnisotropicGeodesicDomains
\brief What `make_implicit_band()` did.
*/
struct Implicit_band_statistics
{
  /// The number of nodes of the bounding grid.
  std::size_t bounding_nodes = 0;
  /// The number of bricks of the bounding grid.
  std::size_t bricks = 0;
  /// The number of bricks whose nodes were evaluated (not culled at their center).
  std::size_t candidate_bricks = 0;
  /// The number of oracle evaluations (brick centers and nodes).
  std::size_t evaluations = 0;
  /// The number of band nodes.
  std::size_t band_nodes = 0;
  /// Wall-clock time of the construction, in seconds.
  double seconds = 0;
};

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief Builds the narrow band `|F(x)| / |grad F(x)| <= h dx` of the iso-surface of `oracle`
(method notes, section 3; `F` need not be a distance function) as a sparse `Regular_grid_3`.

The bounding grid has cubic cells of side `dx = L / (N - 1)`, `L` the longest side of the
oracle's bounding box, `N` nodes along that side, and `floor(side / dx) + 1` nodes along the
others, centered in the box (so that every node lies in it). Only the bricks that hold a band
node are stored, so memory is proportional to the band, not to `N^3`: bricks far from the
surface are culled from one evaluation (value, gradient, Hessian) at their center
(`Implicit_band_options::lipschitz`),
and only the nodes of the remaining bricks are evaluated; an oracle that bounds `f` over a box
(`Bspline_volume_oracle`) makes the culling exact (see `Implicit_band_options::lipschitz`).
Time: `O(N^3 / 512)` evaluations (or box bounds) for the culling plus one per node of the
candidate bricks, and a cheap look-up per node of the bounding grid.

With a parallel `ConcurrencyTag` the nodes of the candidate bricks are evaluated, and the bricks
culled with the oracle's `bounds_on_box()` if it has one, on TBB threads (the oracle is then
called from several threads at once); the band is the same either way.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
(the default: parallel when TBB is linked)
\tparam Oracle a model of `ImplicitSurfaceOracle_3`
\param oracle the implicit surface
\param N the number of nodes along the longest axis of the bounding box, at least 3
\param options the band half-width and the culling factor
\param stats if not null, receives what was done
\throws Invalid_input naming `N`, `h` or the culling factor if invalid, the bounding box if it is
degenerate, not finite or longer than 1e60 or shorter than 1e-60, or if the band is empty (the iso-surface does not cross the box, or
the grid is too coarse to have a node within `h dx` of it).
\throws Resource_limit as `Regular_grid` if the band's box or nodes exceed the limits.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class Oracle>
Regular_grid_3<typename Oracle::Traits>
make_implicit_band(const Oracle& oracle, int N,
                   const Implicit_band_options<typename Oracle::FT>& options = Implicit_band_options<typename Oracle::FT>(),
                   Implicit_band_statistics* stats = nullptr)
{
  typedef typename Oracle::FT FT;
  typedef typename Oracle::Vector Vector;
  typedef typename Oracle::Matrix Matrix;
  typedef Regular_grid_3<typename Oracle::Traits> Grid;
  typedef typename Grid::Grid_index Grid_index;
  using std::sqrt;
  const auto t0 = std::chrono::steady_clock::now();

  if(N < 3)
    throw Invalid_input("make_implicit_band: N = " + std::to_string(N) + " nodes along the longest axis; at least 3 are needed");
  const double hw = CGAL::to_double(options.half_width), lip = CGAL::to_double(options.lipschitz);
  if(!std::isfinite(hw) || !(hw > 0)) {
    throw Invalid_input(internal::precise_error_message("make_implicit_band: band half-width h = ", hw,
        " cells must be finite and positive"));
  }
  if(!(lip >= 0)) {
    throw Invalid_input(internal::error_message("make_implicit_band: culling factor ", lip,
        " must be >= 0 (or +infinity)"));
  }
  const std::pair<Vector, Vector> box = oracle.bounding_box();
  FT L(0);
  for(int a = 0; a < 3; ++a) {
    const FT side = box.second[a] - box.first[a];
    if(!std::isfinite(CGAL::to_double(box.first[a])) || !std::isfinite(CGAL::to_double(box.second[a])) ||
       !(side > FT(0))) {
      throw Invalid_input(internal::precise_error_message("make_implicit_band: the bounding box of the oracle is [",
                              CGAL::to_double(box.first[a]), ", ", CGAL::to_double(box.second[a]), "] along axis ", a,
                              "; it must be finite and non-empty"));
    }
    L = (std::max)(L, side);
  }
  // The band test |F| / |grad F| and the local updates square lengths: a box of 1e300 (voxel
  // spacings of 1e300) overflowed them into "the iso-surface does not cross the bounding box".
  if(!(CGAL::to_double(L) >= 1e-60 && CGAL::to_double(L) <= 1e60)) {
    std::ostringstream s;
    s << "make_implicit_band: the bounding box of the oracle is " << CGAL::to_double(L)
      << " long, outside the supported range [1e-60, 1e60] (its squared products would overflow or underflow); "
         "rescale the coordinates (for a volume image, its voxel spacing)";
    throw Invalid_input(s.str());
  }
  const FT dx = L / FT(N - 1);
  Grid_index sizes;
  Vector origin;
  for(int a = 0; a < 3; ++a) {
    const FT side = box.second[a] - box.first[a];
    // The 1e-9 absorbs the rounding of side / dx on the longest axis (exactly N - 1 there).
    sizes[a] = (std::max)(2, int(std::floor(CGAL::to_double(side / dx) + 1e-9)) + 1);
    origin[a] = box.first[a] + (side - FT(sizes[a] - 1) * dx) / FT(2);
  }
  const FT width = options.half_width * dx;
  const FT iso = oracle.iso_value();

  // Brick culling, from one evaluation at each brick's center (clamped into the box).
  const int B = Grid::block_side;
  std::array<int, 3> nb;
  std::size_t total = 1;
  for(int a = 0; a < 3; ++a) {
    nb[a] = (sizes[a] + B - 1) / B;
    total *= std::size_t(nb[a]);
  }
  std::size_t evaluations = 0, candidates = 0;
  std::vector<std::uint8_t> candidate(total, 1);
  const bool cull = std::isfinite(lip);
  auto brick_range = [&](std::size_t b, std::array<int, 3>& i0, std::array<int, 3>& i1) {
    std::size_t r = b;
    for(int a = 0; a < 3; ++a) {
      i0[a] = int(r % std::size_t(nb[a])) * B;
      r /= std::size_t(nb[a]);
      i1[a] = (std::min)(i0[a] + B - 1, sizes[a] - 1);
    }
  };
  auto finite = [](const FT& v) { return std::isfinite(CGAL::to_double(v)); };
  // f(i) for i < n, on TBB threads with a parallel ConcurrencyTag (the bricks are independent;
  // an exception is that of the smallest brick that throws).
  auto for_each_brick = [&](std::size_t n, const auto& f) {
    if(options.parallel) internal::parallel_for<ConcurrencyTag>(n, f);
    else internal::parallel_for<CGAL::Sequential_tag>(n, f);
  };
  if(cull) {
    if constexpr(internal::has_member<internal::optional_member::bounds_on_box, Oracle>) {
      // Exact: bounds of F and |grad F| over the brick's box.
      for_each_brick(total, [&](std::size_t b) {
        std::array<int, 3> i0, i1;
        brick_range(b, i0, i1);
        Vector lo, hi;
        for(int a = 0; a < 3; ++a) {
          lo[a] = origin[a] + FT(i0[a]) * dx;
          hi[a] = origin[a] + FT(i1[a]) * dx;
        }
        FT fmin, fmax, gmax;
        oracle.bounds_on_box(lo, hi, fmin, fmax, gmax);
        const FT gap = iso < fmin ? fmin - iso : (iso > fmax ? iso - fmax : FT(0));
        const FT bound = width * gmax;
        candidate[b] = (gap > bound && finite(gap) && finite(bound)) ? 0 : 1;
      });
    } else {
      const FT rb = FT(std::sqrt(3.0) * 0.5 * (B - 1)) * dx;
      for(std::size_t b = 0; b < total; ++b) {
        std::array<int, 3> i0, i1;
        brick_range(b, i0, i1);
        Vector c;
        for(int a = 0; a < 3; ++a) c[a] = origin[a] + FT(0.5 * (i0[a] + i1[a])) * dx;
        FT f;
        Vector g;
        Matrix H;
        oracle.derivatives(c, f, g, H);
        ++evaluations;
        const FT bound = options.lipschitz * ((width + rb) * sqrt(g.squaredNorm()) +
                                              sqrt(H.squaredNorm()) * (rb * rb / FT(2) + width * rb));
        const FT e = CGAL::abs(f - iso);
        // A NaN or an infinity keeps the brick: it is evaluated node by node.
        candidate[b] = (e > bound && finite(e) && finite(bound)) ? 0 : 1;
      }
      // Guard: F at the lattice of brick corners (node i0 of each brick, and the last node); a
      // brick whose corners disagree in sign (or give NaN) holds the surface, and every brick
      // within `margin` bricks of it may hold band nodes.
      std::array<int, 3> nl;
      for(int a = 0; a < 3; ++a) nl[a] = nb[a] + 1;
      auto lattice = [&](int a, int l) { return (std::min)(l * B, sizes[a] - 1); };
      std::vector<std::int8_t> sign(std::size_t(nl[0]) * std::size_t(nl[1]) * std::size_t(nl[2]));
      for(int k = 0; k < nl[2]; ++k)
        for(int j = 0; j < nl[1]; ++j)
          for(int i = 0; i < nl[0]; ++i) {
            const Vector x(origin[0] + FT(lattice(0, i)) * dx, origin[1] + FT(lattice(1, j)) * dx,
                           origin[2] + FT(lattice(2, k)) * dx);
            const FT F = oracle.value(x) - iso;
            ++evaluations;
            sign[std::size_t(i) + std::size_t(nl[0]) * (std::size_t(j) + std::size_t(nl[1]) * std::size_t(k))] =
                std::int8_t(!finite(F) ? 0 : (F > FT(0) ? 1 : (F < FT(0) ? -1 : 0)));
          }
      const int margin = int(std::ceil(hw / double(B)));
      for(int bz = 0; bz < nb[2]; ++bz)
        for(int by = 0; by < nb[1]; ++by)
          for(int bx = 0; bx < nb[0]; ++bx) {
            bool pos = false, neg = false, zero = false;
            for(int c = 0; c < 8; ++c) {
              const std::int8_t sg = sign[std::size_t(bx + (c & 1)) +
                                          std::size_t(nl[0]) * (std::size_t(by + ((c >> 1) & 1)) +
                                                                std::size_t(nl[1]) * std::size_t(bz + (c >> 2)))];
              pos = pos || sg > 0;
              neg = neg || sg < 0;
              zero = zero || sg == 0;
            }
            if(!((pos && neg) || zero)) continue;
            for(int z = (std::max)(0, bz - margin); z <= (std::min)(nb[2] - 1, bz + margin); ++z)
              for(int y = (std::max)(0, by - margin); y <= (std::min)(nb[1] - 1, by + margin); ++y)
                for(int x = (std::max)(0, bx - margin); x <= (std::min)(nb[0] - 1, bx + margin); ++x)
                  candidate[std::size_t(x) + std::size_t(nb[0]) * (std::size_t(y) + std::size_t(nb[1]) * std::size_t(z))] = 1;
          }
    }
  }
  for(std::size_t b = 0; b < total; ++b)
    candidates += candidate[b];

  // The band rule at every node of the candidate bricks, brick by brick, one bit per node; the
  // grid then only looks the bits up.
  static_assert(Grid::block_side == 8, "make_implicit_band: 8 x 8 x 8 bricks expected");
  std::vector<std::size_t> listed;
  std::vector<std::int32_t> position(total, -1);
  for(std::size_t b = 0; b < total; ++b)
    if(candidate[b]) {
      position[b] = std::int32_t(listed.size());
      listed.push_back(b);
    }
  std::vector<std::array<std::uint64_t, 8>> bits(listed.size());
  auto evaluate_brick = [&](std::size_t i) {
    std::array<int, 3> i0, i1;
    brick_range(listed[i], i0, i1);
    std::array<std::uint64_t, 8>& out = bits[i];
    out.fill(0);
    // |F| <= width |grad F|: no division, and false for NaN.
    auto rule = [&](int l, const FT& f, const Vector& g) {
      if(CGAL::abs(f - iso) <= width * sqrt(g.squaredNorm())) out[std::size_t(l >> 6)] |= std::uint64_t(1) << (l & 63);
    };
    if constexpr(internal::has_member<internal::optional_member::values_and_gradients_on_lattice, Oracle>) {
      // The brick's nodes at once (the same values as node by node).
      FT c[3][8];
      int n[3];
      for(int a = 0; a < 3; ++a) {
        n[a] = i1[a] - i0[a] + 1;
        for(int t = 0; t < n[a]; ++t) c[a][t] = origin[a] + FT(i0[a] + t) * dx;
      }
      FT f[512];
      Vector g[512];
      oracle.values_and_gradients_on_lattice(c[0], n[0], c[1], n[1], c[2], n[2], f, g);
      for(int z = 0; z < n[2]; ++z)
        for(int y = 0; y < n[1]; ++y)
          for(int x = 0; x < n[0]; ++x) {
            const int l = x | (y << 3) | (z << 6);
            rule(l, f[l], g[l]);
          }
    } else {
      for(int z = i0[2]; z <= i1[2]; ++z)
        for(int y = i0[1]; y <= i1[1]; ++y)
          for(int x = i0[0]; x <= i1[0]; ++x) {
            const Vector p(origin[0] + FT(x) * dx, origin[1] + FT(y) * dx, origin[2] + FT(z) * dx);
            FT f;
            Vector g;
            internal::value_and_gradient(oracle, p, f, g);
            rule((x - i0[0]) | ((y - i0[1]) << 3) | ((z - i0[2]) << 6), f, g);
          }
    }
  };
  for_each_brick(listed.size(), evaluate_brick);
  for(std::size_t b : listed) {
    std::array<int, 3> i0, i1;
    brick_range(b, i0, i1);
    evaluations += std::size_t(i1[0] - i0[0] + 1) * std::size_t(i1[1] - i0[1] + 1) * std::size_t(i1[2] - i0[2] + 1);
  }

  // The node predicate of the grid, which also skips the bricks that are not candidates (most of
  // a large bounding grid) without a call per node.
  struct Keep
  {
    const std::vector<std::int32_t>& position;
    const std::vector<std::array<std::uint64_t, 8>>& bits;
    std::array<int, 3> nb;
    int B;
    std::size_t brick(const Grid_index& idx) const
    {
      return std::size_t(idx[0] / B) + std::size_t(nb[0]) * (std::size_t(idx[1] / B) + std::size_t(nb[1]) * std::size_t(idx[2] / B));
    }
    bool may_keep_brick(const Grid_index& first) const { return position[brick(first)] >= 0; }
    bool operator()(const Grid_index& idx) const
    {
      const std::int32_t p = position[brick(idx)];
      if(p < 0)
        return false;
      const int l = (idx[0] % B) | ((idx[1] % B) << 3) | ((idx[2] % B) << 6);
      return (bits[std::size_t(p)][std::size_t(l >> 6)] >> (l & 63)) & 1u;
    }
  };
  const Keep keep{position, bits, nb, B};
  const std::array<FT, 3> spacing = {dx, dx, dx};
  const std::array<bool, 3> periodic = {false, false, false};
  try {
    Grid grid(sizes, spacing, origin, periodic, keep);
    if(stats) {
      stats->bounding_nodes = std::size_t(sizes[0]) * std::size_t(sizes[1]) * std::size_t(sizes[2]);
      stats->bricks = total;
      stats->candidate_bricks = candidates;
      stats->evaluations = evaluations;
      stats->band_nodes = grid.number_of_nodes();
      stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return grid;
  } catch(const Invalid_input& e) {
    if(std::string(e.what()).find("empty") == std::string::npos)
      throw;
    throw Invalid_input(internal::precise_error_message("make_implicit_band: the band |F| / |grad F| <= ", hw,
        " cells (dx = ", CGAL::to_double(dx), ") of the grid ", sizes[0], " x ", sizes[1], " x ", sizes[2],
        " is empty: the iso-surface f = ", CGAL::to_double(iso), " does not cross the bounding box"));
  }
}

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief Projects `x` onto the iso-surface of `oracle` by Newton's iteration
`x <- x - F grad F / |grad F|^2` (method notes, section 6), used to place seeds and targets given
as 3D points exactly on the surface before they are used as point sources.

The iteration stops when the step `|F| / |grad F|` is below `1e-12 L` (`L` the bounding-box
diagonal); quadratic convergence makes that a handful of iterations near a regular surface, and
the result is then on the surface up to rounding. At most 100 iterations.

\param oracle a model of `ImplicitSurfaceOracle_3`
\param x the point
\param max_distance the largest accepted distance between `x` and its projection; a negative
value (the default) means 5% of the bounding-box diagonal
\throws Invalid_input naming `x` if a coordinate is not finite, if the gradient vanishes on the
way (e.g. `x` at the center of a sphere), if the iteration leaves the bounding box or does not
converge, or if the projection is farther than `max_distance` from `x` (the point is not near the
surface).
*/
template <class Oracle>
typename Oracle::Vector project_onto_iso_surface(const Oracle& oracle, const typename Oracle::Vector& x,
                                                 const typename Oracle::FT& max_distance = typename Oracle::FT(-1))
{
  typedef typename Oracle::FT FT;
  typedef typename Oracle::Vector Vector;
  using std::sqrt;
  for(int a = 0; a < 3; ++a)
    if(!std::isfinite(CGAL::to_double(x[a])))
      throw Invalid_input("project_onto_iso_surface: the point " + internal::point_to_string_3(x) +
                          " has a non-finite coordinate");
  if(CGAL::to_double(max_distance) != CGAL::to_double(max_distance))
    throw Invalid_input("project_onto_iso_surface: the maximum distance is NaN");
  const std::pair<Vector, Vector> box = oracle.bounding_box();
  const FT diag = sqrt((box.second - box.first).squaredNorm());
  const FT limit = max_distance < FT(0) ? FT(0.05) * diag : max_distance;
  auto inside = [&](const Vector& p) {
    for(int a = 0; a < 3; ++a)
      if(!(p[a] >= box.first[a] && p[a] <= box.second[a]))
        return false;
    return true;
  };
  if(!inside(x))
    throw Invalid_input("project_onto_iso_surface: the point " + internal::point_to_string_3(x) +
                        " is outside the bounding box of the implicit surface");
  const FT iso = oracle.iso_value();
  Vector p = x;
  bool converged = false;
  for(int it = 0; it < 100 && !converged; ++it) {
    FT f;
    Vector g;
    internal::value_and_gradient(oracle, p, f, g);
    const FT g2 = g.squaredNorm();
    if(!(g2 > FT(0)) || !std::isfinite(CGAL::to_double(g2)) || !std::isfinite(CGAL::to_double(f)))
      throw Invalid_input("project_onto_iso_surface: the gradient of the implicit function vanishes (or is not "
                          "finite) at " + internal::point_to_string_3(p) + " while projecting " +
                          internal::point_to_string_3(x));
    const FT F = f - iso;
    const Vector step = (F / g2) * g;
    p -= step;
    if(!inside(p))
      throw Invalid_input("project_onto_iso_surface: Newton's iteration from " + internal::point_to_string_3(x) +
                          " left the bounding box at " + internal::point_to_string_3(p));
    // The step is |F| / |grad F|, the first-order distance to the surface.
    converged = sqrt(step.squaredNorm()) <= FT(1e-12) * diag;
  }
  if(!converged)
    throw Invalid_input("project_onto_iso_surface: Newton's iteration from " + internal::point_to_string_3(x) +
                        " did not converge (last iterate " + internal::point_to_string_3(p) + ")");
  const FT moved = sqrt((p - x).squaredNorm());
  if(moved > limit) {
    throw Invalid_input(internal::precise_error_message("project_onto_iso_surface: the point ",
        internal::point_to_string_3(x), " is not near the surface: its projection ", internal::point_to_string_3(p),
        " is ", CGAL::to_double(moved), " away (limit ", CGAL::to_double(limit), ")"));
  }
  return p;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_IMPLICIT_BAND_H
