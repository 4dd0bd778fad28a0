// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_IMPLICIT_SURFACE_FROM_FUNCTOR_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_IMPLICIT_SURFACE_FROM_FUNCTOR_H

#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief An implicit surface `f(x) = iso` from a user functor, with the derivatives either computed
by Eigen's forward-mode automatic differentiation (`unsupported/Eigen/AutoDiff`, nested for the
Hessian) or supplied by the functor.

The functor `F` provides
- `template <class T> T operator()(const T& x, const T& y, const T& z) const`, the value of `f`
  (a *generic* functor: it is called with `FT`, with nested `Eigen::AutoDiffScalar`, and by
  `evaluate()` with interval and exact number types; write `using std::sqrt; sqrt(t)` so that
  argument-dependent lookup finds the overloads of these types), and optionally
- `void derivatives(const Vector& x, FT& f, Vector& gradient, Matrix& hessian) const`: when it
  exists, it is used instead of automatic differentiation (and `operator()` may then be a plain
  `FT operator()(FT, FT, FT)`, unless `evaluate()` is used).

The sign convention of the package applies: `f - iso` must be positive inside.
Automatic differentiation costs about 10 evaluations of `f` per call of `derivatives()`.

When `F::operator()` is a polynomial (ring operations only), `evaluate()` is exact in an exact
number type and the class models `ImplicitSurfaceOracleWithExactSign_3`.

\tparam Traits a model of `AnisotropicGeodesicTraits` whose `FT` is a floating-point type
\tparam F the functor

\cgalModels `ImplicitSurfaceOracle_3`
*/
template <class Traits_, class F>
class Implicit_surface_from_functor
{
public:
  /// \name Types
  /// @{

  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// A point or vector of R^3.
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  /// A 3 x 3 matrix.
  typedef Eigen::Matrix<FT, 3, 3> Matrix;
  /// The functor type.
  typedef F Functor;
  /// @}

  /// \name Creation
  /// @{

  /*!
  The iso-surface `f = iso` of `f` (copied) inside the box of corners `box_min` and `box_max`.
  \throws Invalid_input naming the iso-value if it is not finite, or the box if a corner is not
  finite or `box_min[a] < box_max[a]` fails on some axis.
  */
  Implicit_surface_from_functor(const F& f, const FT& iso, const Vector& box_min, const Vector& box_max)
    : f_(f), iso_(iso), lo_(box_min), hi_(box_max)
  {
    internal::check_finite_parameter("Implicit_surface_from_functor", "iso-value", iso);
    for(int a = 0; a < 3; ++a)
      if(!std::isfinite(CGAL::to_double(lo_[a])) || !std::isfinite(CGAL::to_double(hi_[a])) || !(lo_[a] < hi_[a])) {
        throw Invalid_input(internal::precise_error_message("Implicit_surface_from_functor: bounding box axis ", a,
                                " is [", CGAL::to_double(lo_[a]), ", ", CGAL::to_double(hi_[a]),
                                "]; it must be finite and non-empty"));
      }
  }
  /// @}

  /// \name Oracle
  /// @{

  /// The value `f(x)`.
  FT value(const Vector& x) const { return f_(x[0], x[1], x[2]); }

  /// The value, gradient and Hessian of `f` at `x`: from the functor if it supplies them, by
  /// nested forward automatic differentiation otherwise (exact up to rounding, no step size).
  void derivatives(const Vector& x, FT& f, Vector& gradient, Matrix& hessian) const
  {
    constexpr bool supplied = internal::has_member<internal::optional_member::derivatives, F, FT, Vector, Matrix>;
    derivatives_impl(x, f, gradient, hessian, std::integral_constant<bool, supplied>());
  }

  /// The iso-value.
  FT iso_value() const { return iso_; }

  /// The bounding box given at construction.
  std::pair<Vector, Vector> bounding_box() const { return std::make_pair(lo_, hi_); }

  /// `f(x, y, z) - iso` in `NT`: exact in an exact `NT` when `F` is a polynomial.
  template <class NT>
  NT evaluate(const NT& x, const NT& y, const NT& z) const
  {
    return f_(x, y, z) - internal::to_nt<NT>(iso_);
  }
  /// @}

  /// The functor.
  const F& functor() const { return f_; }

private:
  void derivatives_impl(const Vector& x, FT& f, Vector& gradient, Matrix& hessian, std::true_type) const
  {
    f_.derivatives(x, f, gradient, hessian);
  }

  void derivatives_impl(const Vector& x, FT& f, Vector& gradient, Matrix& hessian, std::false_type) const
  {
    // Second order by nesting: the inner scalar carries d/dx, the outer one d/dx of (f, d/dx f).
    typedef Eigen::AutoDiffScalar<Vector> AD1;
    typedef Eigen::Matrix<AD1, 3, 1> Vector1;
    typedef Eigen::AutoDiffScalar<Vector1> AD2;
    AD2 v[3];
    for(int i = 0; i < 3; ++i) {
      v[i].value() = AD1(x[i], 3, i);
      v[i].derivatives() = Vector1::Unit(3, i);
    }
    const AD2 r = f_(v[0], v[1], v[2]);
    f = r.value().value();
    gradient = r.value().derivatives();
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        hessian(i, j) = r.derivatives()[i].derivatives()[j];
    // Symmetric in exact arithmetic; averaged so that rounding does not break the symmetry.
    hessian = FT(0.5) * (hessian + hessian.transpose()).eval();
  }

  F f_;
  FT iso_;
  Vector lo_, hi_;
};

/*!
\ingroup PkgAnisotropicGeodesicDomains
\brief Makes an `Implicit_surface_from_functor<Traits, F>` (see its constructor).
*/
template <class Traits, class F>
Implicit_surface_from_functor<Traits, F>
make_implicit_surface(const F& f, const typename Traits::FT& iso, const Eigen::Matrix<typename Traits::FT, 3, 1>& box_min,
                      const Eigen::Matrix<typename Traits::FT, 3, 1>& box_max)
{
  return Implicit_surface_from_functor<Traits, F>(f, iso, box_min, box_max);
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_IMPLICIT_SURFACE_FROM_FUNCTOR_H
