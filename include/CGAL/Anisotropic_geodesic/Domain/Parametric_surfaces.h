// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACES_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACES_H

#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// Trigonometric functions are evaluated in double: the models only need `FT` to be constructible
// from a double, as for every kernel with an inexact `FT` the package targets.
template <class FT>
FT ag_sin(const FT& x) { return FT(std::sin(CGAL::to_double(x))); }
template <class FT>
FT ag_cos(const FT& x) { return FT(std::cos(CGAL::to_double(x))); }

template <class FT>
Eigen::Matrix<FT, 3, 1> vec3(const FT& x, const FT& y, const FT& z)
{
  Eigen::Matrix<FT, 3, 1> r;
  r << x, y, z;
  return r;
}

// The parameter rectangle and the periodicity flags shared by every model, and `point()` from
// `jet()` (CRTP), so that each model only writes its own derivatives.
template <class Traits, class Derived>
class Parametric_surface_base
{
public:
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_3 Point_3;

  /// The lower end of the parameter interval of `u`.
  FT u_min() const { return lo_[0]; }
  /// The upper end of the parameter interval of `u` (excluded when `u` is periodic).
  FT u_max() const { return hi_[0]; }
  /// The lower end of the parameter interval of `v`.
  FT v_min() const { return lo_[1]; }
  /// The upper end of the parameter interval of `v` (excluded when `v` is periodic).
  FT v_max() const { return hi_[1]; }
  /// The lower end of the parameter interval of `axis` (0 for `u`, 1 for `v`).
  FT parameter_min(int axis) const { return lo_[axis == 0 ? 0 : 1]; }
  /// The upper end of the parameter interval of `axis` (0 for `u`, 1 for `v`).
  FT parameter_max(int axis) const { return hi_[axis == 0 ? 0 : 1]; }
  /// The length of the parameter interval of `axis`: its period when `is_periodic(axis)`.
  FT period(int axis) const { return parameter_max(axis) - parameter_min(axis); }
  /// `true` if `S` is periodic along `axis` (0 for `u`, 1 for `v`) with period `period(axis)`.
  bool is_periodic(int axis) const { return periodic_[axis == 0 ? 0 : 1]; }
  /// `true` if both ends of `axis` are poles (the surface degenerates to a point there); `false`
  /// for every model but the sphere.
  bool has_poles(int /* axis */) const { return false; }

  /// The point `S(u, v)`.
  Point_3 point(const FT& u, const FT& v) const
  {
    const auto s = static_cast<const Derived&>(*this).jet(u, v).S;
    return Point_3(s[0], s[1], s[2]);
  }

protected:
  Parametric_surface_base(const FT& u0, const FT& u1, bool pu, const FT& v0, const FT& v1, bool pv)
  {
    lo_[0] = u0; hi_[0] = u1; periodic_[0] = pu;
    lo_[1] = v0; hi_[1] = v1; periodic_[1] = pv;
  }

private:
  FT lo_[2], hi_[2];
  bool periodic_[2];
};

template <class FT>
FT ag_two_pi() { return FT(6.283185307179586476925286766559); }
template <class FT>
FT ag_half_pi() { return FT(1.5707963267948966192313216916398); }
template <class FT>
FT ag_pi() { return FT(3.1415926535897932384626433832795); }

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The plane patch `S(u, v) = (u, v, 0)` over `[u0, u1] x [v0, v1]`, normal `+z`.

Flat (`k1 = k2 = 0` everywhere): with it the curvature metric is `G^-1 / delta` and the
isotropic metric the identity, a sanity case for the parametric pipeline.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Plane_patch : public internal::Parametric_surface_base<Traits_, Plane_patch<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Plane_patch<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the patch over `[u0, u1] x [v0, v1]`.
  /// Throws `Invalid_input` if a bound is not finite or an interval is empty.
  Plane_patch(const FT& u0 = FT(-1), const FT& u1 = FT(1), const FT& v0 = FT(-1), const FT& v1 = FT(1))
    : Base(u0, u1, false, v0, v1, false)
  {
    internal::check_parameter_interval("Plane_patch", "u0", u0, "u1", u1);
    internal::check_parameter_interval("Plane_patch", "v0", v0, "v1", v1);
  }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    const FT o(0), l(1);
    Jet j;
    j.S = vec3(u, v, o);
    j.S_u = vec3(l, o, o);
    j.S_v = vec3(o, l, o);
    j.S_uu = j.S_uv = j.S_vv = vec3(o, o, o);
    return j;
  }
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The sphere of radius `R` centred at the origin,
`S(u, v) = R (sin u cos v, sin u sin v, cos u)`: `u` the polar angle in `[0, pi]`, `v` the
longitude, periodic of period `2 pi`.

`S_u x S_v` is the outward normal, so `k1 = k2 = 1/R`. The first fundamental form is singular
at the poles `u = 0` and `u = pi`; `compute_parametric_geometry()` throws there. A grid on it should
be staggered in `u` (method notes, section 1).

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Sphere : public internal::Parametric_surface_base<Traits_, Sphere<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Sphere<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the sphere of radius `R`. Throws `Invalid_input` unless `R` is finite and positive.
  explicit Sphere(const FT& R)
    : Base(FT(0), internal::ag_pi<FT>(), false, FT(0), internal::ag_two_pi<FT>(), true), R_(R)
  {
    internal::check_positive_parameter("Sphere", "radius R", R);
  }

  /// The radius.
  FT radius() const { return R_; }

  /// `true` for `axis` 0: `theta = 0` and `theta = pi` are poles, where `G` is singular. A grid
  /// from `make_parameter_grid()` is then staggered, half a cell away from them.
  bool has_poles(int axis) const { return axis == 0; }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    const FT su = internal::ag_sin(u), cu = internal::ag_cos(u);
    const FT sv = internal::ag_sin(v), cv = internal::ag_cos(v);
    const FT o(0);
    Jet j;
    j.S = vec3(R_ * su * cv, R_ * su * sv, R_ * cu);
    j.S_u = vec3(R_ * cu * cv, R_ * cu * sv, -R_ * su);
    j.S_v = vec3(-R_ * su * sv, R_ * su * cv, o);
    j.S_uu = -j.S;
    j.S_uv = vec3(-R_ * cu * sv, R_ * cu * cv, o);
    j.S_vv = vec3(-R_ * su * cv, -R_ * su * sv, o);
    return j;
  }

private:
  FT R_;
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The torus of major radius `R` and minor radius `r` around the `z` axis,
`S(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)`, both parameters periodic of
period `2 pi`.

`S_u x S_v` is the outward normal: the meridian curvature (along `v`) is `1/r` and the parallel
curvature (along `u`) `cos v / (R + r cos v)`.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Torus : public internal::Parametric_surface_base<Traits_, Torus<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Torus<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the torus. Throws `Invalid_input` unless `0 < r < R`, both finite (with `r >= R`
  /// the surface intersects itself and `G` is singular on the axis).
  Torus(const FT& R, const FT& r)
    : Base(FT(0), internal::ag_two_pi<FT>(), true, FT(0), internal::ag_two_pi<FT>(), true), R_(R), r_(r)
  {
    internal::check_positive_parameter("Torus", "major radius R", R);
    internal::check_positive_parameter("Torus", "minor radius r", r);
    if(!(r < R))
      throw Invalid_input("Torus: minor radius r = " + internal::number_to_string(r) +
                          " must be smaller than the major radius R = " + internal::number_to_string(R));
  }

  /// The major radius.
  FT major_radius() const { return R_; }
  /// The minor radius.
  FT minor_radius() const { return r_; }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    const FT su = internal::ag_sin(u), cu = internal::ag_cos(u);
    const FT sv = internal::ag_sin(v), cv = internal::ag_cos(v);
    const FT rho = R_ + r_ * cv, o(0);
    Jet j;
    j.S = vec3(rho * cu, rho * su, r_ * sv);
    j.S_u = vec3(-rho * su, rho * cu, o);
    j.S_v = vec3(-r_ * sv * cu, -r_ * sv * su, r_ * cv);
    j.S_uu = vec3(-rho * cu, -rho * su, o);
    j.S_uv = vec3(r_ * sv * su, -r_ * sv * cu, o);
    j.S_vv = vec3(-r_ * cv * cu, -r_ * cv * su, -r_ * sv);
    return j;
  }

private:
  FT R_, r_;
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The open cylinder of radius `r` and height `h` around the `z` axis,
`S(u, v) = (r cos u, r sin u, v)`: `u` the angle, periodic of period `2 pi`, `v = z` in `[0, h]`.

`S_u x S_v` is the outward normal: `k1 = 1/r` around, `k2 = 0` along the axis.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Cylinder : public internal::Parametric_surface_base<Traits_, Cylinder<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Cylinder<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the cylinder. Throws `Invalid_input` unless `r` and `h` are finite and positive.
  Cylinder(const FT& r, const FT& h)
    : Base(FT(0), internal::ag_two_pi<FT>(), true, FT(0), h, false), r_(r), h_(h)
  {
    internal::check_positive_parameter("Cylinder", "radius r", r);
    internal::check_positive_parameter("Cylinder", "height h", h);
  }

  /// The radius.
  FT radius() const { return r_; }
  /// The height.
  FT height() const { return h_; }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    const FT su = internal::ag_sin(u), cu = internal::ag_cos(u);
    const FT o(0), l(1);
    Jet j;
    j.S = vec3(r_ * cu, r_ * su, v);
    j.S_u = vec3(-r_ * su, r_ * cu, o);
    j.S_v = vec3(o, o, l);
    j.S_uu = vec3(-r_ * cu, -r_ * su, o);
    j.S_uv = j.S_vv = vec3(o, o, o);
    return j;
  }

private:
  FT r_, h_;
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The ellipsoid of semi-axes `a`, `b`, `c` along `x`, `y`, `z`,
`S(u, v) = (a cos v cos u, b cos v sin u, c sin v)`: `u` the longitude, periodic of period
`2 pi`, `v` the latitude in `[-pi/2, pi/2]`.

`S_u x S_v` is the outward normal. `G` is singular at the poles `v = +-pi/2`. With `a > b > c`
the four umbilics are at `y = 0`, `x^2 = a^2 (a^2 - b^2) / (a^2 - c^2)`,
`z^2 = c^2 (b^2 - c^2) / (a^2 - c^2)`.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Ellipsoid : public internal::Parametric_surface_base<Traits_, Ellipsoid<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Ellipsoid<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the ellipsoid. Throws `Invalid_input` unless `a`, `b`, `c` are finite and positive.
  Ellipsoid(const FT& a, const FT& b, const FT& c)
    : Base(FT(0), internal::ag_two_pi<FT>(), true, -internal::ag_half_pi<FT>(), internal::ag_half_pi<FT>(), false),
      a_(a), b_(b), c_(c)
  {
    internal::check_positive_parameter("Ellipsoid", "semi-axis a", a);
    internal::check_positive_parameter("Ellipsoid", "semi-axis b", b);
    internal::check_positive_parameter("Ellipsoid", "semi-axis c", c);
  }

  /// The semi-axis along `x`.
  FT a() const { return a_; }
  /// The semi-axis along `y`.
  FT b() const { return b_; }
  /// The semi-axis along `z`.
  FT c() const { return c_; }

  /// `true` for `axis` 1: `v = -pi/2` and `v = pi/2` are poles, where `G` is singular. A grid
  /// from `make_parameter_grid()` is then staggered, half a cell away from them, and linked
  /// across them (a grid through the poles was refused: "G is singular").
  bool has_poles(int axis) const { return axis == 1; }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    const FT su = internal::ag_sin(u), cu = internal::ag_cos(u);
    const FT sv = internal::ag_sin(v), cv = internal::ag_cos(v);
    const FT o(0);
    Jet j;
    j.S = vec3(a_ * cv * cu, b_ * cv * su, c_ * sv);
    j.S_u = vec3(-a_ * cv * su, b_ * cv * cu, o);
    j.S_v = vec3(-a_ * sv * cu, -b_ * sv * su, c_ * cv);
    j.S_uu = vec3(-a_ * cv * cu, -b_ * cv * su, o);
    j.S_uv = vec3(a_ * sv * su, -b_ * sv * cu, o);
    j.S_vv = vec3(-a_ * cv * cu, -b_ * cv * su, -c_ * sv);
    return j;
  }

private:
  FT a_, b_, c_;
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The hyperbolic paraboloid `z = (x^2 - y^2) / 2` as the Monge patch
`S(u, v) = (u, v, (u^2 - v^2) / 2)` over `[u0, u1] x [v0, v1]`, upward normal
`(-z_x, -z_y, 1) / |.|`.

Saddle everywhere: `k1 = 1`, `k2 = -1` at the origin.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Hyperbolic_paraboloid : public internal::Parametric_surface_base<Traits_, Hyperbolic_paraboloid<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Hyperbolic_paraboloid<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the patch over `[u0, u1] x [v0, v1]`.
  /// Throws `Invalid_input` if a bound is not finite or an interval is empty.
  Hyperbolic_paraboloid(const FT& u0 = FT(-1), const FT& u1 = FT(1), const FT& v0 = FT(-1), const FT& v1 = FT(1))
    : Base(u0, u1, false, v0, v1, false)
  {
    internal::check_parameter_interval("Hyperbolic_paraboloid", "u0", u0, "u1", u1);
    internal::check_parameter_interval("Hyperbolic_paraboloid", "v0", v0, "v1", v1);
  }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    const FT o(0), l(1);
    Jet j;
    j.S = vec3(u, v, (u * u - v * v) / FT(2));
    j.S_u = vec3(l, o, u);
    j.S_v = vec3(o, l, -v);
    j.S_uu = vec3(o, o, l);
    j.S_uv = vec3(o, o, o);
    j.S_vv = vec3(o, o, -l);
    return j;
  }
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The monkey saddle `z = x^3 - 3 x y^2` as the Monge patch
`S(u, v) = (u, v, u^3 - 3 u v^2)` over `[u0, u1] x [v0, v1]`, upward normal.

The origin is a flat umbilic (`k1 = k2 = 0`), where a metric built from principal directions
is undefined and the eigenvector-free curvature metric is `G^-1 / delta`.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Monkey_saddle : public internal::Parametric_surface_base<Traits_, Monkey_saddle<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Monkey_saddle<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the patch over `[u0, u1] x [v0, v1]`.
  /// Throws `Invalid_input` if a bound is not finite or an interval is empty.
  Monkey_saddle(const FT& u0 = FT(-1), const FT& u1 = FT(1), const FT& v0 = FT(-1), const FT& v1 = FT(1))
    : Base(u0, u1, false, v0, v1, false)
  {
    internal::check_parameter_interval("Monkey_saddle", "u0", u0, "u1", u1);
    internal::check_parameter_interval("Monkey_saddle", "v0", v0, "v1", v1);
  }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    const FT o(0), l(1), three(3), six(6);
    Jet j;
    j.S = vec3(u, v, u * u * u - three * u * v * v);
    j.S_u = vec3(l, o, three * u * u - three * v * v);
    j.S_v = vec3(o, l, -six * u * v);
    j.S_uu = vec3(o, o, six * u);
    j.S_uv = vec3(o, o, -six * v);
    j.S_vv = vec3(o, o, -six * u);
    return j;
  }
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_PARAMETRIC_SURFACES_H
