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

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief Thrown instead of allocating or starting a loop whose size the input sets when its
estimate exceeds the limits of `Resource_limits.h` (`memory_limit()`, `work_limit()`): a grid of
10^10 nodes, a volume header announcing 10^12 voxels, a smoothing kernel wider than the image.

The message names the input that sets the size, the estimate and the limit, so that `what()` can
be shown to a user as is. Nothing has been allocated when it is thrown.
*/
class Resource_limit : public std::runtime_error
{
public:
  /// Constructs the exception with the message `what`.
  explicit Resource_limit(const std::string& what) : std::runtime_error(what) {}
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_ERRORS_H
