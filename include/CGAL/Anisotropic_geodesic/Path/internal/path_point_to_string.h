// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_POINT_TO_STRING_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_POINT_TO_STRING_H

#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// A point of a path in error messages and `Path_result::reason`: all 17 digits, so that the
// point can be given back to the tracer (`point_to_string()`).
template <class Coordinates>
std::string path_point_to_string(const Coordinates& p)
{
  return point_to_string(p);
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_POINT_TO_STRING_H
