// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_GRID_STENCIL_H
#define CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_GRID_STENCIL_H

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The neighbourhood of a grid node used by the Hopf-Lax local update: integer offsets
(the *vertices*) and the simplices spanned by them (the faces opposite the node).

The local update at node `x` minimises, over every simplex `s` of the stencil and every point
`y` of `s`, the linear interpolation of the distance at `y` plus the cost `|x - y|` of the
straight move in the metric `M(x)^-1`. The simplices of `D` vertices form a fan around `x`
whose union is a star-shaped neighbourhood; the lower-dimensional simplices (single vertices
and, in 3D, pairs) are their faces, tried when the minimiser lies on the boundary of a simplex.

The stencil must be symmetric (`o` is a vertex if and only if `-o` is): the solver uses the
vertices of a node also as the nodes that depend on it.

Use the factory functions `axis_stencil()`, `box_stencil()` and `wide_stencil_2()`, or
`selling_stencil()` for the adaptive stencils of `Selling_update`, which have no fixed offsets.

\tparam D the dimension, 2 or 3
*/
template <int D>
struct Grid_stencil
{
  /// The vertex offsets.
  std::vector<std::array<int, D>> vertices;
  /// Simplices of two vertices (indices into `vertices`): the triangles of the fan in 2D,
  /// the edges of the fan's faces in 3D.
  std::vector<std::array<int, 2>> pairs;
  /// Simplices of three vertices (3D only): the tetrahedra of the fan.
  std::vector<std::array<int, 3>> triples;
  /// The largest absolute offset coordinate.
  int radius = 0;
  /// A short name for reports (`"4"`, `"8"`, `"16"`, `"6"`, `"26"`, `"selling"`).
  std::string name;
  /// `true` for `selling_stencil()`: the offsets are chosen per node from the tensor
  /// (`Selling_update`), and `vertices`, `pairs` and `triples` are empty.
  bool adaptive = false;
};

namespace internal {

template <int D>
inline void finish_stencil(Grid_stencil<D>& s)
{
  s.radius = 0;
  for(const auto& o : s.vertices)
    for(int a = 0; a < D; ++a)
      s.radius = (std::max)(s.radius, std::abs(o[a]));
}

// Collect the 2-vertex faces of a set of triangles (3D fans), without duplicates.
inline void pairs_of_triples(Grid_stencil<3>& s)
{
  std::set<std::array<int, 2>> edges;
  for(const auto& t : s.triples)
    for(int i = 0; i < 3; ++i) {
      std::array<int, 2> e{(std::min)(t[i], t[(i + 1) % 3]), (std::max)(t[i], t[(i + 1) % 3])};
      edges.insert(e);
    }
  s.pairs.assign(edges.begin(), edges.end());
}

// A 2D fan from offsets sorted by angle: triangles between consecutive offsets.
inline Grid_stencil<2> fan_2(std::vector<std::array<int, 2>> offsets, const std::string& name)
{
  std::sort(offsets.begin(), offsets.end(), [](const std::array<int, 2>& a, const std::array<int, 2>& b) {
    return std::atan2(double(a[1]), double(a[0])) < std::atan2(double(b[1]), double(b[0]));
  });
  Grid_stencil<2> s;
  s.vertices = offsets;
  const int n = int(offsets.size());
  for(int i = 0; i < n; ++i)
    s.pairs.push_back({i, (i + 1) % n});
  s.name = name;
  finish_stencil(s);
  return s;
}

inline int vertex_id_3(Grid_stencil<3>& s, const std::array<int, 3>& o)
{
  auto it = std::find(s.vertices.begin(), s.vertices.end(), o);
  if(it != s.vertices.end())
    return int(it - s.vertices.begin());
  s.vertices.push_back(o);
  return int(s.vertices.size()) - 1;
}

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

The axis-neighbour stencil of the paper: 4 neighbours and 4 quadrant triangles in 2D,
6 neighbours, 8 octant tetrahedra and their 12 faces in 3D. With it the Hopf-Lax update is
exactly the Godunov upwind update of the paper (method notes, section 4). Its accuracy drops
with the anisotropy of the metric.
*/
template <int D>
Grid_stencil<D> axis_stencil();

/// \cond SKIP_IN_MANUAL
template <>
inline Grid_stencil<2> axis_stencil<2>()
{
  return internal::fan_2({{1, 0}, {0, 1}, {-1, 0}, {0, -1}}, "4");
}

template <>
inline Grid_stencil<3> axis_stencil<3>()
{
  Grid_stencil<3> s;
  s.name = "6";
  for(int sx : {1, -1})
    for(int sy : {1, -1})
      for(int sz : {1, -1}) {
        int a = internal::vertex_id_3(s, {sx, 0, 0});
        int b = internal::vertex_id_3(s, {0, sy, 0});
        int c = internal::vertex_id_3(s, {0, 0, sz});
        s.triples.push_back({a, b, c});
      }
  internal::pairs_of_triples(s);
  internal::finish_stencil(s);
  return s;
}
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

The box stencil: the 8 neighbours of the 3 x 3 square with its 8 triangles in 2D; in 3D the
26 neighbours of the 3 x 3 x 3 cube, whose surface is split into 48 triangles (each unit square
of a cube face cut along the diagonal through the face centre, so the fan keeps the symmetries
of the cube), giving 48 tetrahedra and their 72 edges.
*/
template <int D>
Grid_stencil<D> box_stencil();

/// \cond SKIP_IN_MANUAL
template <>
inline Grid_stencil<2> box_stencil<2>()
{
  return internal::fan_2({{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}, "8");
}

template <>
inline Grid_stencil<3> box_stencil<3>()
{
  Grid_stencil<3> s;
  s.name = "26";
  for(int a = 0; a < 3; ++a)
    for(int sa : {1, -1}) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      std::array<int, 3> f{0, 0, 0};
      f[a] = sa;
      for(int qb : {1, -1})
        for(int qc : {1, -1}) {
          std::array<int, 3> pb = f, pc = f, pbc = f;
          pb[b] = qb;
          pc[c] = qc;
          pbc[b] = qb;
          pbc[c] = qc;
          int i0 = internal::vertex_id_3(s, f), ib = internal::vertex_id_3(s, pb),
              ic = internal::vertex_id_3(s, pc), ibc = internal::vertex_id_3(s, pbc);
          s.triples.push_back({i0, ib, ibc});
          s.triples.push_back({i0, ic, ibc});
        }
    }
  internal::pairs_of_triples(s);
  internal::finish_stencil(s);
  return s;
}
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

The wide 2D stencil of the 16 primitive offsets `(i, j)` with `max(|i|, |j|) <= 2`, sorted by
angle, and the 16 triangles between consecutive ones. Its triangles are narrower in angle
(at most 26.6 degrees instead of 45), which keeps the interpolation error small when the
metric is strongly anisotropic and its axes are not aligned with the grid.
*/
inline Grid_stencil<2> wide_stencil_2()
{
  std::vector<std::array<int, 2>> o;
  for(int i = -2; i <= 2; ++i)
    for(int j = -2; j <= 2; ++j)
      if((i != 0 || j != 0) && std::gcd(std::abs(i), std::abs(j)) == 1)
        o.push_back({i, j});
  return internal::fan_2(o, "16");
}

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

The adaptive stencil of Selling's decomposition (Mirebeau 2014): at each node the tensor, in
grid units, is written `sum_k rho_k e_k e_k^T` with `rho_k >= 0` and integer offsets `e_k` of an
obtuse superbase (3 in 2D, 6 in 3D), and the node reads its neighbours `x +- e_k`; the offsets
grow with the anisotropy (about its square root) and an isotropic metric gives the 4 (6) axis
neighbours. The local update is the Eulerian scheme of `Selling_update`, monotone and causal; it
also has a second-order mode (`Fim_options::order`). `Hopf_lax_update` on a `Regular_grid`,
given this stencil, delegates to `Selling_update`. It has no fixed offsets: only its name
(`"selling"`) and the flag `adaptive`.
*/
template <int D>
Grid_stencil<D> selling_stencil()
{
  Grid_stencil<D> s;
  s.name = "selling";
  s.adaptive = true;
  return s;
}

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

The stencil named `name`: `"4"`, `"8"`, `"16"` in 2D, `"6"`, `"26"` in 3D, `"selling"` in both,
as used by the command line's `--stencil`.

\throws Invalid_input if `name` is not one of those for dimension `D`.
*/
template <int D>
Grid_stencil<D> grid_stencil_by_name(const std::string& name)
{
  if(name == "selling") return selling_stencil<D>();
  if constexpr(D == 2) {
    if(name == "4") return axis_stencil<2>();
    if(name == "8") return box_stencil<2>();
    if(name == "16") return wide_stencil_2();
    throw Invalid_input("unknown 2D stencil '" + name + "' (expected 4, 8, 16 or selling)");
  } else {
    if(name == "6") return axis_stencil<3>();
    if(name == "26") return box_stencil<3>();
    throw Invalid_input("unknown 3D stencil '" + name + "' (expected 6, 26 or selling)");
  }
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_GRID_STENCIL_H
