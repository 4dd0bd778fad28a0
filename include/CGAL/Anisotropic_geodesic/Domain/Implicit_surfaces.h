// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_IMPLICIT_SURFACES_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_IMPLICIT_SURFACES_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief Which function of the same surface an analytic implicit oracle evaluates.

Both forms have the same zero level set, the same sign and, on the surface, the same normal and
curvatures; their gradients and Hessians differ, and so do their other level sets for the
sphere (none for the torus: the level sets of both forms are tori).
*/
enum class Implicit_function_form
{
  /// `F` is a difference of squares: `R^2 - |x - c|^2` (sphere), `r^2 - d^2` (torus, `d` the
  /// distance to the core circle). No square root for the sphere; `|grad F| = 2 |x - c|`.
  SQUARED,
  /// `F` is the signed distance: `R - |x - c|` (sphere), `r - d` (torus); `|grad F| = 1`.
  SIGNED_DISTANCE,
  /// \cond SKIP_IN_MANUAL
  // The spellings before the package took CGAL's upper-case enumerators.
  Squared [[deprecated("use Implicit_function_form::SQUARED")]] = SQUARED,
  Signed_distance [[deprecated("use Implicit_function_form::SIGNED_DISTANCE")]] = SIGNED_DISTANCE
  /// \endcond
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// A number type `NT` (interval or exact) from a parameter of the oracle (a double).
template <class NT, class FT>
NT to_nt(const FT& v)
{
  return NT(CGAL::to_double(v));
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief The sphere of center `c` and radius `R` as an implicit surface, positive inside:
`F = R^2 - |x - c|^2` (default) or the signed distance `F = R - |x - c|`. Exact derivatives.

The bounding box is the cube of half-side `R + margin` around `c` (default margin `R / 4`), so
that a narrow band around the sphere is not clipped. Principal curvatures `+1/R` on the sphere
(`1/|x - c|` on the level set through `x`: both forms have the concentric spheres as level sets).

`evaluate()` computes `R^2 - |x - c|^2` in any number type: it has the sign of both forms.

\tparam Traits a model of `AnisotropicGeodesicTraits` whose `FT` is a floating-point type

\cgalModels `ImplicitSurfaceOracleWithExactSign_3`
*/
template <class Traits_>
class Implicit_sphere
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
  /// @}

  /// \name Creation
  /// @{

  /*!
  The sphere of center `center` and radius `R`, in form `form`; a negative `margin` (the
  default) means `R / 4`.
  \throws Invalid_input naming `R`, the center or the margin unless finite (and `R` positive).
  */
  Implicit_sphere(const Vector& center, const FT& R,
                  Implicit_function_form form = Implicit_function_form::SQUARED, const FT& margin = FT(-1))
    : c_(center), R_(R), form_(form)
  {
    internal::check_positive_parameter("Implicit_sphere", "radius R", R);
    for(int a = 0; a < 3; ++a)
      internal::check_finite_parameter("Implicit_sphere", "center coordinate", center[a]);
    internal::check_finite_parameter("Implicit_sphere", "margin", margin);
    m_ = margin < FT(0) ? R / FT(4) : margin;
  }
  /// @}

  /// \name Oracle
  /// @{

  /// The value `F(x)`.
  FT value(const Vector& x) const
  {
    const Vector d = x - c_;
    if(form_ == Implicit_function_form::SQUARED)
      return R_ * R_ - d.squaredNorm();
    using std::sqrt;
    return R_ - sqrt(d.squaredNorm());
  }

  /// The value, gradient and Hessian of `F` at `x`. The signed-distance form is not
  /// differentiable at the center (there its gradient and Hessian are set to zero).
  void derivatives(const Vector& x, FT& f, Vector& gradient, Matrix& hessian) const
  {
    const Vector d = x - c_;
    if(form_ == Implicit_function_form::SQUARED) {
      f = R_ * R_ - d.squaredNorm();
      gradient = FT(-2) * d;
      hessian = FT(-2) * Matrix::Identity();
      return;
    }
    using std::sqrt;
    const FT r = sqrt(d.squaredNorm());
    f = R_ - r;
    if(!(r > FT(0))) {
      gradient.setZero();
      hessian.setZero();
      return;
    }
    const Vector u = d / r;
    gradient = -u;
    hessian = -(Matrix::Identity() - u * u.transpose()) / r;
  }

  /// The iso-value, 0.
  FT iso_value() const { return FT(0); }

  /// The cube of half-side `R + margin` around the center.
  std::pair<Vector, Vector> bounding_box() const
  {
    const Vector h = Vector::Constant(R_ + m_);
    return std::make_pair(Vector(c_ - h), Vector(c_ + h));
  }

  /// `R^2 - |x - c|^2` in `NT` (same sign as `F` in both forms).
  template <class NT>
  NT evaluate(const NT& x, const NT& y, const NT& z) const
  {
    const NT dx = x - internal::to_nt<NT>(c_[0]), dy = y - internal::to_nt<NT>(c_[1]),
             dz = z - internal::to_nt<NT>(c_[2]);
    const NT R = internal::to_nt<NT>(R_);
    return R * R - (dx * dx + dy * dy + dz * dz);
  }
  /// @}

  /// \name Access
  /// @{

  /// The center.
  const Vector& center() const { return c_; }
  /// The radius.
  FT radius() const { return R_; }
  /// The form of `F`.
  Implicit_function_form form() const { return form_; }
  /// @}

private:
  Vector c_;
  FT R_, m_;
  Implicit_function_form form_;
};

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief The torus of axis `z`, center 0, major radius `R` and minor (tube) radius `r < R`, as an
implicit surface, positive inside the tube. With `d = sqrt((rho - R)^2 + z^2)`, `rho = sqrt(x^2 + y^2)`,
the distance to the core circle: `F = r^2 - d^2` (default, the reference's "non-distance" form) or
the signed distance `F = r - d`. Exact derivatives.

Both forms have the tori `d = const` as level sets, hence the same curvatures at every point:
`1/d` along the meridian and `cos(v) / (R + d cos v)` along the parallel. They are not
differentiable on the axis `rho = 0` (far from the surface; there the in-plane derivatives are
those of the limit along `x`) nor, for the distance form, on the core circle.

`evaluate()` computes the quartic `4 R^2 (x^2 + y^2) - (x^2 + y^2 + z^2 + R^2 - r^2)^2`, which equals
`(r^2 - d^2) ((R + rho)^2 + z^2 - r^2)`: its second factor is positive for `r < R`, so it has the
sign of `F` everywhere, and it is a polynomial (exact in an exact number type).

The bounding box is `[-(R + r + m), R + r + m]^2 x [-(r + m), r + m]`, margin `m = r / 2` by default.

\tparam Traits a model of `AnisotropicGeodesicTraits` whose `FT` is a floating-point type

\cgalModels `ImplicitSurfaceOracleWithExactSign_3`
*/
template <class Traits_>
class Implicit_torus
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
  /// @}

  /// \name Creation
  /// @{

  /*!
  The torus of radii `R > r > 0` in form `form`; a negative `margin` (the default) means `r / 2`.
  \throws Invalid_input naming `R` or `r` unless `0 < r < R` (finite), or a non-finite margin.
  */
  Implicit_torus(const FT& R, const FT& r, Implicit_function_form form = Implicit_function_form::SQUARED,
                 const FT& margin = FT(-1))
    : R_(R), r_(r), form_(form)
  {
    internal::check_positive_parameter("Implicit_torus", "major radius R", R);
    internal::check_positive_parameter("Implicit_torus", "minor radius r", r);
    if(!(r < R)) {
      throw Invalid_input(internal::precise_error_message("Implicit_torus: minor radius r = ", CGAL::to_double(r),
          " must be below the major radius R = ", CGAL::to_double(R), " (a ring torus)"));
    }
    internal::check_finite_parameter("Implicit_torus", "margin", margin);
    m_ = margin < FT(0) ? r / FT(2) : margin;
  }
  /// @}

  /// \name Oracle
  /// @{

  /// The value `F(x)`.
  FT value(const Vector& x) const
  {
    using std::sqrt;
    const FT rho = sqrt(x[0] * x[0] + x[1] * x[1]);
    const FT d2 = (rho - R_) * (rho - R_) + x[2] * x[2];
    return form_ == Implicit_function_form::SQUARED ? r_ * r_ - d2 : r_ - sqrt(d2);
  }

  /// The value, gradient and Hessian of `F` at `x`.
  void derivatives(const Vector& x, FT& f, Vector& gradient, Matrix& hessian) const
  {
    using std::sqrt;
    FT rho = sqrt(x[0] * x[0] + x[1] * x[1]);
    // In-plane unit direction; on the axis take the limit along +x (the torus is not smooth there).
    FT ex(1), ey(0);
    if(rho > FT(0)) {
      ex = x[0] / rho;
      ey = x[1] / rho;
    }
    const FT q = rho - R_;
    // g = d^2 = q^2 + z^2: grad g = 2 (q e, z), Hess g = 2 (e e^T + (q / rho) (I2 - e e^T)) + 2 e_z e_z^T.
    Vector gg(FT(2) * q * ex, FT(2) * q * ey, FT(2) * x[2]);
    Matrix hg = Matrix::Zero();
    // q / rho -> -infinity on the axis: use a huge finite value rather than a NaN.
    const FT qr = rho > FT(0) ? q / rho : -FT(1) / std::numeric_limits<double>::min();
    const FT e[2] = {ex, ey};
    for(int i = 0; i < 2; ++i)
      for(int j = 0; j < 2; ++j)
        hg(i, j) = FT(2) * (e[i] * e[j] + qr * ((i == j ? FT(1) : FT(0)) - e[i] * e[j]));
    hg(2, 2) = FT(2);
    const FT d2 = q * q + x[2] * x[2];
    if(form_ == Implicit_function_form::SQUARED) {
      f = r_ * r_ - d2;
      gradient = -gg;
      hessian = -hg;
      return;
    }
    // F = r - sqrt(g): grad F = -grad g / (2 d), Hess F = -Hess g / (2 d) + grad g grad g^T / (4 d^3).
    const FT d = sqrt(d2);
    f = r_ - d;
    if(!(d > FT(0))) {
      gradient.setZero();
      hessian.setZero();
      return;
    }
    gradient = -gg / (FT(2) * d);
    hessian = -hg / (FT(2) * d) + (gg * gg.transpose()) / (FT(4) * d * d2);
  }

  /// The iso-value, 0.
  FT iso_value() const { return FT(0); }

  /// The box `[-(R + r + m), R + r + m]^2 x [-(r + m), r + m]`.
  std::pair<Vector, Vector> bounding_box() const
  {
    const FT a = R_ + r_ + m_, b = r_ + m_;
    return std::make_pair(Vector(-a, -a, -b), Vector(a, a, b));
  }

  /// The quartic `4 R^2 (x^2 + y^2) - (x^2 + y^2 + z^2 + R^2 - r^2)^2` in `NT`: same sign as `F`.
  template <class NT>
  NT evaluate(const NT& x, const NT& y, const NT& z) const
  {
    const NT R = internal::to_nt<NT>(R_), r = internal::to_nt<NT>(r_);
    const NT p = x * x + y * y;
    const NT s = p + z * z + R * R - r * r;
    return NT(4) * R * R * p - s * s;
  }
  /// @}

  /// \name Access
  /// @{

  /// The major radius.
  FT major_radius() const { return R_; }
  /// The minor radius.
  FT minor_radius() const { return r_; }
  /// The form of `F`.
  Implicit_function_form form() const { return form_; }
  /// @}

private:
  FT R_, r_, m_;
  Implicit_function_form form_;
};

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief The axis-aligned ellipsoid of semi-axes `a`, `b`, `c` centered at the origin, as the
polynomial implicit surface `F = 1 - x^2/a^2 - y^2/b^2 - z^2/c^2`, positive inside. Exact derivatives.

`evaluate()` computes `a^2 b^2 c^2 F` (no division, same sign). The bounding box is the box of
half-sides `(a, b, c) + margin`, margin `min(a, b, c) / 4` by default.

\tparam Traits a model of `AnisotropicGeodesicTraits` whose `FT` is a floating-point type

\cgalModels `ImplicitSurfaceOracleWithExactSign_3`
*/
template <class Traits_>
class Implicit_ellipsoid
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
  /// @}

  /// \name Creation
  /// @{

  /*!
  The ellipsoid of semi-axes `a`, `b`, `c`; a negative `margin` (the default) means `min(a, b, c) / 4`.
  \throws Invalid_input naming the semi-axis that is not finite and positive, or a non-finite margin.
  */
  Implicit_ellipsoid(const FT& a, const FT& b, const FT& c, const FT& margin = FT(-1))
    : ax_{a, b, c}
  {
    internal::check_positive_parameter("Implicit_ellipsoid", "semi-axis a", a);
    internal::check_positive_parameter("Implicit_ellipsoid", "semi-axis b", b);
    internal::check_positive_parameter("Implicit_ellipsoid", "semi-axis c", c);
    internal::check_finite_parameter("Implicit_ellipsoid", "margin", margin);
    const FT lo = (std::min)(a, (std::min)(b, c));
    m_ = margin < FT(0) ? lo / FT(4) : margin;
  }
  /// @}

  /// \name Oracle
  /// @{

  /// The value `F(x)`.
  FT value(const Vector& x) const
  {
    FT f(1);
    for(int i = 0; i < 3; ++i)
      f -= x[i] * x[i] / (ax_[i] * ax_[i]);
    return f;
  }

  /// The value, gradient and Hessian of `F` at `x`.
  void derivatives(const Vector& x, FT& f, Vector& gradient, Matrix& hessian) const
  {
    f = value(x);
    hessian.setZero();
    for(int i = 0; i < 3; ++i) {
      const FT w = FT(2) / (ax_[i] * ax_[i]);
      gradient[i] = -w * x[i];
      hessian(i, i) = -w;
    }
  }

  /// The iso-value, 0.
  FT iso_value() const { return FT(0); }

  /// The box of half-sides `(a, b, c) + margin`.
  std::pair<Vector, Vector> bounding_box() const
  {
    const Vector h(ax_[0] + m_, ax_[1] + m_, ax_[2] + m_);
    return std::make_pair(Vector(-h), h);
  }

  /// `a^2 b^2 c^2 - x^2 b^2 c^2 - y^2 a^2 c^2 - z^2 a^2 b^2` in `NT`: same sign as `F`.
  template <class NT>
  NT evaluate(const NT& x, const NT& y, const NT& z) const
  {
    const NT a = internal::to_nt<NT>(ax_[0]), b = internal::to_nt<NT>(ax_[1]), c = internal::to_nt<NT>(ax_[2]);
    const NT a2 = a * a, b2 = b * b, c2 = c * c;
    return a2 * b2 * c2 - x * x * b2 * c2 - y * y * a2 * c2 - z * z * a2 * b2;
  }
  /// @}

  /// \name Access
  /// @{

  /// The semi-axis along axis `i` (0, 1, 2).
  FT semi_axis(int i) const { return ax_[i]; }
  /// @}

private:
  FT ax_[3];
  FT m_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_IMPLICIT_SURFACES_H
