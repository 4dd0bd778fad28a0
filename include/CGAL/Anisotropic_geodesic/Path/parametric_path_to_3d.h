// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_PARAMETRIC_PATH_TO_3D_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_PARAMETRIC_PATH_TO_3D_H

#include <CGAL/number_utils.h>
#include <CGAL/squared_distance_3.h>

#include <cmath>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicPath

\brief Maps a path in the parameter domain of `surface` (as written by
`trace_anisotropic_geodesic_path()`) to 3D points `surface.point(u, v)`, written to `out`, and
returns the length of the 3D polyline.

Coordinates on periodic axes are first reduced into `[parameter_min, parameter_min + period)`,
so unwrapped paths are accepted. The 3D length is the sum of the chord lengths between
consecutive points: with steps of half a cell it is within `O(h^2)` of the curve's length.

\tparam Surface a model of `ParametricSurface_3`
\tparam InputIterator an input iterator over 2D coordinates `c` with `c[0] = u`, `c[1] = v`
\tparam OutputIterator an output iterator accepting `Surface::Point_3`
*/
template <class Surface, class InputIterator, class OutputIterator>
typename Surface::FT parametric_path_to_3d(const Surface& surface, InputIterator begin, InputIterator end,
                                           OutputIterator out)
{
  typedef typename Surface::FT FT;
  typedef typename Surface::Point_3 Point_3;
  FT length(0);
  bool first = true;
  Point_3 previous;
  for(; begin != end; ++begin) {
    FT uv[2] = {FT((*begin)[0]), FT((*begin)[1])};
    for(int a = 0; a < 2; ++a)
      if(surface.is_periodic(a)) {
        const FT per = surface.period(a), lo = surface.parameter_min(a);
        uv[a] -= per * FT(std::floor(CGAL::to_double((uv[a] - lo) / per)));
      }
    const Point_3 p = surface.point(uv[0], uv[1]);
    if(!first)
      length += CGAL::sqrt(CGAL::squared_distance(previous, p));
    previous = p;
    first = false;
    *out++ = p;
  }
  return length;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_PARAMETRIC_PATH_TO_3D_H
