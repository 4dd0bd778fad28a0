// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_PARAMETER_GRID_H
#define CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_PARAMETER_GRID_H

#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>

#include <array>
#include <sstream>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
namespace internal {


template <class S>
bool surface_has_poles(const S& s, int axis)
{
  if constexpr(has_member<optional_member::has_poles, S>) return s.has_poles(axis);
  else return false;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The regular grid of `nu` x `nv` nodes over the parameter rectangle of `surface`, laid out
as each axis requires:
- a periodic axis of period `P` gets nodes `min + i P / n`, without a duplicated seam node;
- an axis whose ends are poles (`surface.has_poles(axis)`, the polar angle of a sphere) gets
  nodes `min + (i + 1/2) L / n`, half a cell away from the poles, and the grid links the nodes
  across each pole (`Regular_grid::Poles`; the other axis must be periodic with `nv` even);
- any other axis gets `n` nodes from `min` to `max`, both included.

\tparam Surface a model of `ParametricSurface_3`
\throws Invalid_input if a size is too small for its axis, or poles are requested with an odd
number of nodes around.
*/
template <class Surface>
Regular_grid<typename Surface::Traits, 2> make_parameter_grid(const Surface& surface, int nu, int nv)
{
  typedef typename Surface::Traits Traits;
  typedef typename Traits::FT FT;
  typedef Regular_grid<Traits, 2> Grid;
  const std::array<int, 2> n{nu, nv};
  std::array<FT, 2> h;
  typename Grid::Coordinates origin;
  std::array<bool, 2> periodic{};
  int pole_axis = -1;
  for(int a = 0; a < 2; ++a) {
    const FT lo = surface.parameter_min(a), length = surface.parameter_max(a) - surface.parameter_min(a);
    const int minimum = surface.is_periodic(a) ? 3 : 2;
    if(n[a] < minimum) {
      throw Invalid_input(internal::error_message("make_parameter_grid: ", n[a], " nodes along ",
                              (a == 0 ? "u" : "v"), "; at least ", minimum, " are needed"));
    }
    if(surface.is_periodic(a)) {
      periodic[a] = true;
      h[a] = length / FT(n[a]);
      origin[a] = lo;
    } else if(internal::surface_has_poles(surface, a)) {
      pole_axis = a;
      h[a] = length / FT(n[a]);
      origin[a] = lo + h[a] / FT(2);
    } else {
      h[a] = length / FT(n[a] - 1);
      origin[a] = lo;
    }
  }
  if(pole_axis >= 0) {
    typename Grid::Poles poles;
    poles.polar_axis = pole_axis;
    poles.azimuth_axis = 1 - pole_axis;
    if(!periodic[poles.azimuth_axis])
      throw Invalid_input("make_parameter_grid: a surface with poles needs a periodic azimuthal axis");
    return Grid::with_poles({nu, nv}, h, origin, poles);
  }
  return Grid({nu, nv}, h, origin, periodic);
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_PARAMETER_GRID_H
