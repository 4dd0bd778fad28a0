// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_POINT_TO_STRING_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_POINT_TO_STRING_H

#include <CGAL/number_utils.h>

#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// A point of a path in error messages and `Path_result::reason`: all 17 digits, so that the
// point can be given back to the tracer.
template <class Coordinates>
std::string path_point_to_string(const Coordinates& p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(";
  for(int a = 0; a < Coordinates::RowsAtCompileTime; ++a) s << (a ? ", " : "") << CGAL::to_double(p[a]);
  s << ")";
  return s.str();
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_POINT_TO_STRING_H
