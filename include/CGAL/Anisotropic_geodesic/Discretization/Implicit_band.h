// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_IMPLICIT_BAND_H
#define CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_IMPLICIT_BAND_H

#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Implicit_geometry.h>

#include <CGAL/number_utils.h>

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
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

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
  `Regular_grid_3`) is skipped without evaluating its nodes if, at its center `c`, with `rb` the
  half-diagonal of the brick, `w = h dx` and `|H|` the Frobenius norm of the Hessian,
  `|F(c)| > L ((w + rb) |grad F(c)| + |H(c)| (rb^2 / 2 + w rb))`.
  By Taylor's formula every node `x` of the brick then has `|F(x)| > w |grad F(x)|` when the third
  derivatives of `F` vanish (quadratic `F`: the squared forms of the sphere and the ellipsoid) and
  `L = 1`; the default 1.5 is a margin for the others (distance forms, tori, images).
  `+infinity` disables the culling (every node of the bounding grid is evaluated).
  */
  FT lipschitz = FT(1.5);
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
and only the nodes of the remaining bricks are evaluated. Time: `O(N^3 / 512)` evaluations for
the culling plus one per node of the candidate bricks, and a cheap look-up per node of the
bounding grid.

\tparam Oracle a model of `ImplicitSurfaceOracle_3`
\param oracle the implicit surface
\param N the number of nodes along the longest axis of the bounding box, at least 3
\param options the band half-width and the culling factor
\param stats if not null, receives what was done
\throws Invalid_input naming `N`, `h` or the culling factor if invalid, the bounding box if it is
degenerate or not finite, or if the band is empty (the iso-surface does not cross the box, or
the grid is too coarse to have a node within `h dx` of it).
*/
template <class Oracle>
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
    std::ostringstream s;
    s.precision(17);
    s << "make_implicit_band: band half-width h = " << hw << " cells must be finite and positive";
    throw Invalid_input(s.str());
  }
  if(!(lip >= 0)) {
    std::ostringstream s;
    s << "make_implicit_band: culling factor " << lip << " must be >= 0 (or +infinity)";
    throw Invalid_input(s.str());
  }
  const std::pair<Vector, Vector> box = oracle.bounding_box();
  FT L(0);
  for(int a = 0; a < 3; ++a) {
    const FT side = box.second[a] - box.first[a];
    if(!std::isfinite(CGAL::to_double(box.first[a])) || !std::isfinite(CGAL::to_double(box.second[a])) ||
       !(side > FT(0))) {
      std::ostringstream s;
      s.precision(17);
      s << "make_implicit_band: the bounding box of the oracle is [" << CGAL::to_double(box.first[a]) << ", "
        << CGAL::to_double(box.second[a]) << "] along axis " << a << "; it must be finite and non-empty";
      throw Invalid_input(s.str());
    }
    L = (std::max)(L, side);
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
  if(cull) {
    const FT rb = FT(std::sqrt(3.0) * 0.5 * (B - 1)) * dx;
    for(std::size_t b = 0; b < total; ++b) {
      std::size_t r = b;
      Vector c;
      for(int a = 0; a < 3; ++a) {
        const int i0 = int(r % std::size_t(nb[a])) * B;
        r /= std::size_t(nb[a]);
        const int i1 = (std::min)(i0 + B - 1, sizes[a] - 1);
        c[a] = origin[a] + FT(0.5 * (i0 + i1)) * dx;
      }
      FT f;
      Vector g;
      Matrix H;
      oracle.derivatives(c, f, g, H);
      ++evaluations;
      const FT bound = options.lipschitz * ((width + rb) * sqrt(g.squaredNorm()) +
                                            sqrt(H.squaredNorm()) * (rb * rb / FT(2) + width * rb));
      const FT e = CGAL::abs(f - iso);
      // A NaN or an infinity keeps the brick: it is evaluated node by node.
      candidate[b] = (e > bound && std::isfinite(CGAL::to_double(e)) && std::isfinite(CGAL::to_double(bound))) ? 0 : 1;
    }
  }
  for(std::size_t b = 0; b < total; ++b)
    candidates += candidate[b];

  auto keep = [&](const Grid_index& idx) -> bool {
    const std::size_t b = std::size_t(idx[0] / B) +
                          std::size_t(nb[0]) * (std::size_t(idx[1] / B) + std::size_t(nb[1]) * std::size_t(idx[2] / B));
    if(!candidate[b])
      return false;
    Vector x;
    for(int a = 0; a < 3; ++a)
      x[a] = origin[a] + FT(idx[a]) * dx;
    FT f;
    Vector g;
    Matrix H;
    oracle.derivatives(x, f, g, H);
    ++evaluations;
    // |F| <= width |grad F|: no division, and false for NaN.
    return CGAL::abs(f - iso) <= width * sqrt(g.squaredNorm());
  };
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
    std::ostringstream s;
    s.precision(17);
    s << "make_implicit_band: the band |F| / |grad F| <= " << hw << " cells (dx = " << CGAL::to_double(dx)
      << ") of the grid " << sizes[0] << " x " << sizes[1] << " x " << sizes[2]
      << " is empty: the iso-surface f = " << CGAL::to_double(iso) << " does not cross the bounding box";
    throw Invalid_input(s.str());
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
  typedef typename Oracle::Matrix Matrix;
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
    Matrix H;
    oracle.derivatives(p, f, g, H);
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
    std::ostringstream s;
    s.precision(17);
    s << "project_onto_iso_surface: the point " << internal::point_to_string_3(x)
      << " is not near the surface: its projection " << internal::point_to_string_3(p) << " is "
      << CGAL::to_double(moved) << " away (limit " << CGAL::to_double(limit) << ")";
    throw Invalid_input(s.str());
  }
  return p;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_IMPLICIT_BAND_H
