// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACE_JET_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACE_JET_H

#include <Eigen/Core>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The second-order jet of a parametric surface `S(u, v)` at one parameter point: the
position and its first and second partial derivatives, as returned by `jet(u, v)` of a
`ParametricSurface_3` model.

The derivatives are the exact (analytic) ones: the curvature computed from them
(`compute_parametric_geometry()`) carries no discretization error, as the method notes require
(curvature is never estimated by finite differences on the sample grid).

\tparam Traits a model of `AnisotropicGeodesicTraits`
*/
template <class Traits>
struct Parametric_surface_jet
{
  /// The number type.
  typedef typename Traits::FT FT;
  /// A 3D vector of `FT` (Eigen, fixed size).
  typedef Eigen::Matrix<FT, 3, 1> Vector;

  Vector S;    ///< The position `S(u, v)`.
  Vector S_u;  ///< The first derivative along `u`.
  Vector S_v;  ///< The first derivative along `v`.
  Vector S_uu; ///< The second derivative along `u`.
  Vector S_uv; ///< The mixed second derivative.
  Vector S_vv; ///< The second derivative along `v`.
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACE_JET_H
