// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_ERRORS_H
#define CGAL_ANISOTROPIC_GEODESIC_ERRORS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief Thrown by the public entry points of the package when an input is invalid
(a non-finite or non-SPD tensor, a seed outside the domain, a wrong size, an
unreadable file, ...).

The message names the offending value, so that `what()` can be shown to a user as is.
Internal invariants are checked with `CGAL_precondition` and `CGAL_assertion` instead.
*/
class Invalid_input : public std::invalid_argument
{
public:
  /// Constructs the exception with the message `what`.
  explicit Invalid_input(const std::string& what) : std::invalid_argument(what) {}
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_ERRORS_H
