// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACE_FROM_POINT_MAP_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACE_FROM_POINT_MAP_H

#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/number_utils.h>

// Eigen/Core must precede the unsupported AutoDiff module, which does not include it itself.
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <array>
#include <cstddef>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// Second-order forward-mode differentiation with nested Eigen AutoDiff scalars: the inner level
// carries d/du, d/dv of the value, the outer level d/du, d/dv of that first-order pair, so the
// outer derivatives' derivatives are the Hessian. Evaluated in double (like the trigonometric
// functions of the analytic models), so any kernel whose FT converts from double works, whatever
// Eigen knows about FT.
typedef Eigen::AutoDiffScalar<Eigen::Vector2d> Autodiff_1;
typedef Eigen::AutoDiffScalar<Eigen::Matrix<Autodiff_1, 2, 1>> Autodiff_2;

// The value, gradient and Hessian of one scalar output, in double.
struct Scalar_jet_2
{
  double value;
  double d_u, d_v;
  double d_uu, d_uv, d_vv;
};

// The seeded variable number `index` (0: u, 1: v) at `x`.
inline Autodiff_2 autodiff_variable(double x, int index)
{
  Autodiff_2 a(Autodiff_1(x, 2, index), 2, index);
  // The outer derivative entries are constants (1 or 0) of the inner level: zero their gradients,
  // which the constructor leaves uninitialised.
  a.derivatives()[0].derivatives().setZero();
  a.derivatives()[1].derivatives().setZero();
  return a;
}

inline Scalar_jet_2 scalar_jet_from_autodiff(const Autodiff_2& a)
{
  Scalar_jet_2 j;
  j.value = a.value().value();
  // Fixed-size derivative vectors: a constant output (`T(1)`) has them zero, not empty.
  j.d_u = a.value().derivatives()[0];
  j.d_v = a.value().derivatives()[1];
  j.d_uu = a.derivatives()[0].derivatives()[0];
  j.d_uv = a.derivatives()[0].derivatives()[1];
  j.d_vv = a.derivatives()[1].derivatives()[1];
  return j;
}

// Calls `f(U, V)` on seeded AutoDiff variables; `f` returns one scalar or an array of them.
template <class F>
auto autodiff_call(const F& f, double u, double v)
{
  const Autodiff_2 U = autodiff_variable(u, 0), V = autodiff_variable(v, 1);
  return f(U, V);
}

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief A user parametric surface given only by its point map `S(u, v)`: the first and second
derivatives of the jet are computed by forward-mode automatic differentiation (Eigen's
`unsupported/Eigen/AutoDiff`, two nested `AutoDiffScalar` levels), so they are exact up to
rounding, not finite differences.

`PointMap` must be a copyable functor with a generic call operator
\code
template <class T> std::array<T, 3> operator()(const T& u, const T& v) const;
\endcode
written with operations that `Eigen::AutoDiffScalar` overloads: `+ - * /`, mixing with `double`
constants, and `sin`, `cos`, `exp`, `log`, `sqrt`, `pow`, `atan2`, ... called unqualified after
`using std::sin;` etc. (argument-dependent lookup finds the AutoDiff overloads). It is called with
`T` a nested AutoDiff scalar over `double` (the derivatives are evaluated in double, as the
trigonometric functions of the analytic models; the results are converted to `FT`).

The user gives the parameter rectangle and which axes are periodic; the orientation is that of
`S_u x S_v`. A jet costs about 7 times an analytic one (torus: 0.34 against 0.05 microseconds).

\tparam Traits a model of `AnisotropicGeodesicTraits`
\tparam PointMap the point-map functor described above

\cgalModels `ParametricSurface_3`
*/
template <class Traits_, class PointMap>
class Parametric_surface_from_point_map
  : public internal::Parametric_surface_base<Traits_, Parametric_surface_from_point_map<Traits_, PointMap>>
{
  typedef internal::Parametric_surface_base<Traits_, Parametric_surface_from_point_map<Traits_, PointMap>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the surface `S = point_map` over `[u0, u1] x [v0, v1]`, periodic along `u` if
  /// `periodic_u` (period `u1 - u0`) and along `v` if `periodic_v`.
  /// Throws `Invalid_input` if a bound is not finite or an interval is empty.
  Parametric_surface_from_point_map(const PointMap& point_map,
                                    const FT& u0, const FT& u1, bool periodic_u,
                                    const FT& v0, const FT& v1, bool periodic_v)
    : Base(u0, u1, periodic_u, v0, v1, periodic_v), f_(point_map)
  {
    internal::check_parameter_interval("Parametric_surface_from_point_map", "u0", u0, "u1", u1);
    internal::check_parameter_interval("Parametric_surface_from_point_map", "v0", v0, "v1", v1);
  }

  /// The point-map functor.
  const PointMap& point_map() const { return f_; }

  /// The jet at `(u, v)`, by automatic differentiation of the point map. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    const auto s = internal::autodiff_call(f_, CGAL::to_double(u), CGAL::to_double(v));
    Jet j;
    for(int c = 0; c < 3; ++c) {
      const internal::Scalar_jet_2 d = internal::scalar_jet_from_autodiff(s[std::size_t(c)]);
      j.S[c] = FT(d.value);
      j.S_u[c] = FT(d.d_u);
      j.S_v[c] = FT(d.d_v);
      j.S_uu[c] = FT(d.d_uu);
      j.S_uv[c] = FT(d.d_uv);
      j.S_vv[c] = FT(d.d_vv);
    }
    return j;
  }

private:
  PointMap f_;
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief Makes a `Parametric_surface_from_point_map` (deduces `PointMap`).
\tparam Traits a model of `AnisotropicGeodesicTraits`, given explicitly
*/
template <class Traits, class PointMap>
Parametric_surface_from_point_map<Traits, PointMap>
make_parametric_surface_from_point_map(const PointMap& point_map,
                                       const typename Traits::FT& u0, const typename Traits::FT& u1,
                                       bool periodic_u,
                                       const typename Traits::FT& v0, const typename Traits::FT& v1,
                                       bool periodic_v)
{
  return Parametric_surface_from_point_map<Traits, PointMap>(point_map, u0, u1, periodic_u, v0, v1, periodic_v);
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACE_FROM_POINT_MAP_H
