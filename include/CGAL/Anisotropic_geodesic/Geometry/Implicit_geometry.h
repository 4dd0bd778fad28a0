// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_IMPLICIT_GEOMETRY_H
#define CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_IMPLICIT_GEOMETRY_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief The differential geometry of the level set of an implicit function through a point, as
computed by `compute_implicit_geometry()` from the oracle's exact value, gradient and Hessian.

Conventions (method notes, section 3): `F = f - iso` is positive inside, `n = -grad F / |grad F|`
is the outward normal, `P = I - n n^T`, Kindlmann's geometry tensor is `G = -P H P / |grad F|`
(symmetric, `G n = 0`); the principal curvatures are its eigenvalues in the tangent plane, so a
sphere has `k = +1/R`. They depend only on the level set, not on the scaling of `f`.

\tparam Traits a model of `AnisotropicGeodesicTraits`
*/
template <class Traits>
struct Implicit_geometry
{
  /// The number type.
  typedef typename Traits::FT FT;
  /// A 3D vector of `FT`.
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  /// A 3 x 3 matrix of `FT`.
  typedef Eigen::Matrix<FT, 3, 3> Matrix;

  Vector point;      ///< The point `x`.
  FT value;          ///< `F(x) = f(x) - iso`.
  Vector gradient;   ///< `grad F(x)` (that of `f`).
  Matrix hessian;    ///< The Hessian of `F` at `x`.
  FT gradient_norm;  ///< `|grad F(x)|`, positive.
  /// `F / |grad F|`, the first-order estimate of the signed distance to the iso-surface (positive inside).
  FT distance_estimate;
  Vector normal;     ///< The outward unit normal `-grad F / |grad F|`.
  Matrix geometry_tensor; ///< Kindlmann's geometry tensor `-P H P / |grad F|`.
  Vector t1;         ///< A unit tangent vector (first vector of the orthonormal frame of the tangent plane).
  Vector t2;         ///< `n x t1`, so that `(t1, t2, n)` is direct.
  FT k1;             ///< The larger principal curvature (signed: `k1 >= k2`).
  FT k2;             ///< The smaller principal curvature.
  Vector e1;         ///< The unit principal direction of `k1` (tangent).
  Vector e2;         ///< The unit principal direction of `k2`, `n x e1`.
  FT gaussian_curvature; ///< `K = k1 k2`.
  FT mean_curvature;     ///< `H = (k1 + k2) / 2`.
  /// `true` if `k1 - k2 <= 2 umbilic_tolerance max(|k1|, |k2|)` (a flat point is umbilic); the
  /// principal directions are then an arbitrary orthonormal tangent pair.
  bool umbilic;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Vector>
std::string point_to_string_3(const Vector& x)
{
  return point_to_string(x);
}

// A unit vector orthogonal to the unit vector n: n crossed with the axis least aligned with n.
template <class Vector>
Vector orthogonal_unit(const Vector& n)
{
  int a = 0;
  for(int i = 1; i < 3; ++i)
    if(std::abs(CGAL::to_double(n[i])) < std::abs(CGAL::to_double(n[a])))
      a = i;
  const Vector t = n.cross(Vector::Unit(a));
  return t / t.norm();
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief Computes the geometry of the level set of `oracle` through `x`: normal, geometry tensor,
principal curvatures and directions, Gaussian and mean curvature.

The curvatures are computed in an orthonormal tangent frame `(t1, t2)` from the entries
`g_ij = t_i^T G t_j` as `k = (g11 + g22)/2 +- hypot((g11 - g22)/2, g12)`, which keeps full
precision near umbilics (the formula `(T +- sqrt(2 |G|_F^2 - T^2)) / 2` of Kindlmann et al. and of
the paper loses half the digits there). The direction of `k1` is at the angle
`atan2(2 g12, g11 - g22) / 2` from `t1`. Constant time: one call of `oracle.derivatives()`.

\tparam Oracle a model of `ImplicitSurfaceOracle_3`
\param oracle the implicit surface
\param x a point of the oracle's bounding box
\param umbilic_tolerance relative tolerance of the `umbilic` flag
\throws Invalid_input naming `x` if the value or the gradient there is not finite or the
gradient is zero (the level set is not a smooth surface there).
*/
template <class Oracle>
Implicit_geometry<typename Oracle::Traits>
compute_implicit_geometry(const Oracle& oracle, const typename Oracle::Vector& x,
                          const typename Oracle::FT& umbilic_tolerance = typename Oracle::FT(1e-10))
{
  typedef typename Oracle::FT FT;
  typedef typename Oracle::Matrix Matrix;
  using std::sqrt;
  Implicit_geometry<typename Oracle::Traits> g;
  g.point = x;
  FT f;
  oracle.derivatives(x, f, g.gradient, g.hessian);
  g.value = f - oracle.iso_value();
  bool finite = std::isfinite(CGAL::to_double(g.value));
  for(int i = 0; i < 3; ++i)
    finite = finite && std::isfinite(CGAL::to_double(g.gradient[i]));
  if(!finite)
    throw Invalid_input("compute_implicit_geometry: the value or the gradient of the implicit function is not "
                        "finite at " + internal::point_to_string_3(x));
  g.gradient_norm = sqrt(g.gradient.squaredNorm());
  if(!(g.gradient_norm > FT(0)) || !std::isfinite(CGAL::to_double(g.gradient_norm)))
    throw Invalid_input("compute_implicit_geometry: the gradient of the implicit function is zero at " +
                        internal::point_to_string_3(x) + " (the level set through it is not a smooth surface)");
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(!std::isfinite(CGAL::to_double(g.hessian(i, j))))
        throw Invalid_input("compute_implicit_geometry: the Hessian of the implicit function is not finite at " +
                            internal::point_to_string_3(x));
  g.distance_estimate = g.value / g.gradient_norm;
  g.normal = -g.gradient / g.gradient_norm;
  const Matrix P = Matrix::Identity() - g.normal * g.normal.transpose();
  const Matrix Gt = -(P * g.hessian * P) / g.gradient_norm;
  g.geometry_tensor = FT(0.5) * (Gt + Gt.transpose());

  g.t1 = internal::orthogonal_unit(g.normal);
  g.t2 = g.normal.cross(g.t1);
  const FT g11 = g.t1.dot(g.geometry_tensor * g.t1), g22 = g.t2.dot(g.geometry_tensor * g.t2),
           g12 = g.t1.dot(g.geometry_tensor * g.t2);
  const FT mid = (g11 + g22) / FT(2);
  const FT half = (g11 - g22) / FT(2);
  const FT rad = FT(std::hypot(CGAL::to_double(half), CGAL::to_double(g12)));
  g.k1 = mid + rad;
  g.k2 = mid - rad;
  g.gaussian_curvature = g.k1 * g.k2;
  g.mean_curvature = mid;
  const FT scale = (std::max)(CGAL::abs(g.k1), CGAL::abs(g.k2));
  g.umbilic = !(rad > umbilic_tolerance * scale);
  if(g.umbilic) {
    g.e1 = g.t1;
    g.e2 = g.t2;
  } else {
    const double theta = 0.5 * std::atan2(CGAL::to_double(g12), CGAL::to_double(half));
    g.e1 = FT(std::cos(theta)) * g.t1 + FT(std::sin(theta)) * g.t2;
    g.e1 /= sqrt(g.e1.squaredNorm());
    g.e2 = g.normal.cross(g.e1);
  }
  return g;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_IMPLICIT_GEOMETRY_H
