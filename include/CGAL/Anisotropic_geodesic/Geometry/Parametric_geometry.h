// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_PARAMETRIC_GEOMETRY_H
#define CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_PARAMETRIC_GEOMETRY_H

#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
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
\ingroup PkgAnisotropicGeodesicMetrics

\brief The first- and second-order differential geometry of a parametric surface at one
parameter point, as computed by `compute_parametric_geometry()` from the exact jet.

Conventions (method notes, section 1): `J = [S_u S_v]`, `G = J^T J`,
`n = S_u x S_v / |S_u x S_v|`, `B_ij = -<S_ij, n>`, Weingarten map `W = G^-1 B`; the principal
curvatures are the eigenvalues of `W`, so a sphere with outward normal has `k = +1/R`.

\tparam Traits a model of `AnisotropicGeodesicTraits`
*/
template <class Traits>
struct Parametric_geometry
{
  /// The number type.
  typedef typename Traits::FT FT;
  /// A 2D vector of `FT`.
  typedef Eigen::Matrix<FT, 2, 1> Vector2;
  /// A 3D vector of `FT`.
  typedef Eigen::Matrix<FT, 3, 1> Vector3;
  /// A 2 x 2 matrix of `FT`.
  typedef Eigen::Matrix<FT, 2, 2> Matrix2;
  /// The 3 x 2 Jacobian type.
  typedef Eigen::Matrix<FT, 3, 2> Jacobian;

  Vector3 point;     ///< `S(u, v)`.
  Vector3 normal;    ///< The unit normal `S_u x S_v / |S_u x S_v|`.
  Jacobian J;        ///< The Jacobian `[S_u S_v]`.
  Matrix2 G;         ///< The first fundamental form `J^T J`.
  Matrix2 G_inverse; ///< `G^-1`, the isotropic metric in parameter coordinates.
  Matrix2 B;         ///< The second fundamental form, `B_ij = -<S_ij, n>`.
  Matrix2 W;         ///< The Weingarten map (shape operator) `G^-1 B`; not symmetric in general.
  FT k1;             ///< The larger principal curvature (signed: `k1 >= k2`).
  FT k2;             ///< The smaller principal curvature.
  FT gaussian_curvature; ///< `K = det W = k1 k2`.
  FT mean_curvature;     ///< `H = tr W / 2 = (k1 + k2) / 2`.
  /// `true` if `k1 - k2 <= 2 umbilic_tolerance max(|k1|, |k2|)` (relative; a flat point is umbilic).
  /// At an umbilic the principal directions below are an arbitrary orthonormal pair.
  bool umbilic;
  /// The parameter direction of `k1`, normalised for `G`: `W a1 = k1 a1`, `a1^T G a1 = 1`.
  Vector2 a1;
  /// The parameter direction of `k2`, normalised for `G` and `G`-orthogonal to `a1`.
  Vector2 a2;
  Vector3 e1;        ///< The unit 3D tangent `J a1` of `k1`.
  Vector3 e2;        ///< The unit 3D tangent `J a2` of `k2`.
};

namespace internal {

template <class FT>
std::string uv_to_string(const FT& u, const FT& v)
{
  std::ostringstream s;
  s.precision(17);
  s << "(u, v) = (" << CGAL::to_double(u) << ", " << CGAL::to_double(v) << ")";
  return s.str();
}

template <class FT>
FT sign_of(const FT& x) { return FT(int(x > FT(0)) - int(x < FT(0))); }

} // namespace internal

namespace internal {

// compute_parametric_geometry(), optionally without the principal directions (a1, a2, e1, e2
// are then zero): the curvature metric with p = 1 and the isotropic metric do not need them,
// and they are a tenth of the time of a grid's tensor setup.
template <class Traits>
Parametric_geometry<Traits>
parametric_geometry(const Parametric_surface_jet<Traits>& jet, const typename Traits::FT& u,
                    const typename Traits::FT& v, double umbilic_tolerance, bool directions)
{
  typedef typename Traits::FT FT;
  typedef Parametric_geometry<Traits> Geometry;
  typedef typename Geometry::Vector2 Vector2;
  typedef typename Geometry::Vector3 Vector3;
  typedef typename Geometry::Matrix2 Matrix2;

  Geometry g;
  g.point = jet.S;
  const Vector3 cross = jet.S_u.cross(jet.S_v);
  const FT E = jet.S_u.squaredNorm(), F = jet.S_u.dot(jet.S_v), Gv = jet.S_v.squaredNorm();
  const FT det = cross.squaredNorm();
  const FT nc = CGAL::sqrt(det);
  const double ncd = CGAL::to_double(nc), scale = CGAL::to_double(E + Gv);
  if(!std::isfinite(ncd) || !std::isfinite(scale) || !(ncd > 1e-12 * scale)) {
    throw Invalid_input(internal::precise_error_message("the first fundamental form G is singular at ",
        internal::uv_to_string(u, v), ": |S_u x S_v| = ", ncd, ", |S_u|^2 + |S_v|^2 = ", scale,
        " (a pole or a degenerate parameterisation)"));
  }
  g.normal = cross / nc;
  g.J.col(0) = jet.S_u;
  g.J.col(1) = jet.S_v;
  g.G << E, F, F, Gv;
  g.G_inverse << Gv / det, -F / det, -F / det, E / det;
  const FT L = -jet.S_uu.dot(g.normal), M = -jet.S_uv.dot(g.normal), N = -jet.S_vv.dot(g.normal);
  g.B << L, M, M, N;
  g.W = g.G_inverse * g.B;

  // G = C C^T with C lower triangular; c22 = |S_u x S_v| / c11 since det G = c11^2 c22^2.
  const FT c11 = CGAL::sqrt(E), c21 = F / c11, c22 = nc / c11;
  Matrix2 Ci; // C^-1
  Ci << FT(1) / c11, FT(0), -c21 / (c11 * c22), FT(1) / c22;
  Matrix2 A = Ci * g.B * Ci.transpose();
  const FT a00 = A(0, 0), a11 = A(1, 1), a01 = (A(0, 1) + A(1, 0)) / FT(2);
  const FT m = (a00 + a11) / FT(2), h = (a00 - a11) / FT(2);
  const FT d = CGAL::sqrt(h * h + a01 * a01);
  g.k1 = m + d;
  g.k2 = m - d;
  g.mean_curvature = m;
  g.gaussian_curvature = (L * N - M * M) / det;
  g.umbilic = CGAL::to_double(d) <= umbilic_tolerance * CGAL::to_double(CGAL::abs(m) + d);

  if(!directions) {
    g.a1 = g.a2 = Vector2::Zero();
    g.e1 = g.e2 = Vector3::Zero();
    return g;
  }
  // Eigenvector of k1 of [[a00, a01], [a01, a11]]: of the two equivalent forms take the one
  // without cancellation (h + d with h >= 0, d - h with h < 0).
  Vector2 y1;
  if(h >= FT(0))
    y1 << h + d, a01;
  else
    y1 << a01, d - h;
  const FT ny = y1.norm();
  if(ny > FT(0))
    y1 /= ny;
  else
    y1 << FT(1), FT(0); // d = 0: every direction is principal
  Vector2 y2;
  y2 << -y1[1], y1[0];
  // a = C^-T y: then a^T G a = y^T y = 1 and W a = k a.
  g.a1 = Ci.transpose() * y1;
  g.a2 = Ci.transpose() * y2;
  g.e1 = g.J * g.a1;
  g.e2 = g.J * g.a2;
  // Unit up to rounding already; renormalise so that users can rely on |e_i| = 1.
  g.e1 /= g.e1.norm();
  g.e2 /= g.e2.norm();
  return g;
}

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief Computes the differential geometry at `(u, v)` from the jet `jet` of the surface there.

`u` and `v` only name the point in error messages. The principal curvatures are the eigenvalues
of the symmetric matrix `L^-1 B L^-T`, `G = L L^T` the Cholesky factorisation, which has the
eigenvalues of `W` but, unlike `W`, is symmetric: its closed-form 2 x 2 eigen-decomposition
gives orthogonal eigenvectors and real eigenvalues even where rounding makes `W` slightly
non-normal (near umbilics). `det G` is taken as `|S_u x S_v|^2` (Lagrange's identity), which
keeps its relative accuracy where `E G - F^2` would cancel. Constant time.

\param jet the jet of the surface at `(u, v)`
\param u the first parameter of the point (for error messages only)
\param v the second parameter of the point (for error messages only)
\param umbilic_tolerance the relative threshold of the `umbilic` flag. The default 1e-8 flags
points whose principal directions are undetermined in practice; it leaves a margin for inputs
known to ~10 digits (at the reference umbilic of the ellipsoid, whose `(u, v)` is rounded to 10
digits, the relative gap is 2.6e-11).

\pre `jet` holds finite values.
\throws Invalid_input naming `(u, v)` if the first fundamental form is singular there:
`|S_u x S_v| <= 1e-12 (|S_u|^2 + |S_v|^2)`, or not finite. The bound is relative to the size of
`G` and not to `|S_u| |S_v|`, so that a pole at which `S_v` is only a rounding residue (the
sphere at `u = pi`, where `sin u` is 1.2e-16 and not 0) is caught as well.
*/
template <class Traits>
Parametric_geometry<Traits>
compute_parametric_geometry(const Parametric_surface_jet<Traits>& jet,
                            const typename Traits::FT& u, const typename Traits::FT& v,
                            double umbilic_tolerance = 1e-8)
{
  return internal::parametric_geometry<Traits>(jet, u, v, umbilic_tolerance, true);
}

/*!
\ingroup PkgAnisotropicGeodesicMetrics

\brief Computes the differential geometry of the surface `s` at `(u, v)`:
`compute_parametric_geometry(s.jet(u, v), u, v, umbilic_tolerance)`.

\tparam Surface a model of `ParametricSurface_3`
\throws Invalid_input naming `(u, v)` where `G` is singular.
*/
template <class Surface>
Parametric_geometry<typename Surface::Traits>
compute_parametric_geometry(const Surface& s, const typename Surface::FT& u, const typename Surface::FT& v,
                            double umbilic_tolerance = 1e-8)
{
  return compute_parametric_geometry<typename Surface::Traits>(s.jet(u, v), u, v, umbilic_tolerance);
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_GEOMETRY_PARAMETRIC_GEOMETRY_H
