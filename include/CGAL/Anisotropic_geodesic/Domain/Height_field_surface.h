// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_HEIGHT_FIELD_SURFACE_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_HEIGHT_FIELD_SURFACE_H

#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_from_point_map.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// `true` if `F(FT, FT)` returns the jet `std::array<FT, 6>` of the height itself.
template <class F, class FT>
struct Height_function_supplies_jet
  : std::is_same<std::decay_t<decltype(std::declval<const F&>()(std::declval<const FT&>(), std::declval<const FT&>()))>,
                 std::array<FT, 6>>
{
};

// {h, h_u, h_v, h_uu, h_uv, h_vv} of a functor that supplies them.
template <class FT, class F>
std::array<FT, 6> height_jet(const F& f, const FT& u, const FT& v, std::true_type)
{
  return f(u, v);
}

// ... or of a generic functor, by automatic differentiation.
template <class FT, class F>
std::array<FT, 6> height_jet(const F& f, const FT& u, const FT& v, std::false_type)
{
  const Scalar_jet_2 d = scalar_jet_from_autodiff(autodiff_call(f, CGAL::to_double(u), CGAL::to_double(v)));
  return {{FT(d.value), FT(d.d_u), FT(d.d_v), FT(d.d_uu), FT(d.d_uv), FT(d.d_vv)}};
}

// The jet of the Monge patch S(u, v) = (u, v, h(u, v)) from that of h.
template <class Jet, class FT>
Jet monge_patch_jet(const FT& u, const FT& v, const std::array<FT, 6>& h)
{
  const FT o(0), l(1);
  Jet j;
  j.S = vec3(u, v, h[0]);
  j.S_u = vec3(l, o, h[1]);
  j.S_v = vec3(o, l, h[2]);
  j.S_uu = vec3(o, o, h[3]);
  j.S_uv = vec3(o, o, h[4]);
  j.S_vv = vec3(o, o, h[5]);
  return j;
}

// The exponential in double, like the trigonometric functions of the analytic models.
template <class FT>
FT height_field_exp(const FT& x) { return FT(std::exp(CGAL::to_double(x))); }

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The height field (Monge patch) `S(u, v) = (u, v, h(u, v))` over the rectangle
`[u0, u1] x [v0, v1]`, with the upward normal `(-h_u, -h_v, 1) / |.|`, for a height function `h`
given by a functor.

The functor `HeightFunction` takes one of two forms:
- it supplies the derivatives itself: `std::array<FT, 6> operator()(const FT& u, const FT& v) const`
  returns `{h, h_u, h_v, h_uu, h_uv, h_vv}` (exact derivatives, the caller's responsibility);
- or it is generic, `template <class T> T operator()(const T& u, const T& v) const`, and the
  derivatives are computed by automatic differentiation (Eigen's AutoDiff, as in
  `Parametric_surface_from_point_map`, whose documentation lists the operations allowed).

The form is chosen from the return type of `HeightFunction` called with two `FT`: exactly
`std::array<FT, 6>` selects the first.

With the upward normal, a cup opening upwards has negative principal curvatures: the paraboloid
`h = (u^2 + v^2) / 2` has `k1 = k2 = -1` at the origin (method notes, section 1: `k > 0` where
the surface bends away from `n`).

\tparam Traits a model of `AnisotropicGeodesicTraits`
\tparam HeightFunction a copyable functor of one of the two forms above

\cgalModels `ParametricSurface_3`
*/
template <class Traits_, class HeightFunction>
class Height_field_surface
  : public internal::Parametric_surface_base<Traits_, Height_field_surface<Traits_, HeightFunction>>
{
  typedef internal::Parametric_surface_base<Traits_, Height_field_surface<Traits_, HeightFunction>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the height field of `h` over `[u0, u1] x [v0, v1]`.
  /// Throws `Invalid_input` if a bound is not finite or an interval is empty.
  explicit Height_field_surface(const HeightFunction& h, const FT& u0 = FT(-1), const FT& u1 = FT(1),
                                const FT& v0 = FT(-1), const FT& v1 = FT(1))
    : Base(u0, u1, false, v0, v1, false), h_(h)
  {
    internal::check_parameter_interval("Height_field_surface", "u0", u0, "u1", u1);
    internal::check_parameter_interval("Height_field_surface", "v0", v0, "v1", v1);
  }

  /// The height functor.
  const HeightFunction& height_function() const { return h_; }

  /// `{h, h_u, h_v, h_uu, h_uv, h_vv}` at `(u, v)`.
  std::array<FT, 6> height_jet(const FT& u, const FT& v) const
  {
    return internal::height_jet(h_, u, v, internal::Height_function_supplies_jet<HeightFunction, FT>());
  }

  /// The jet at `(u, v)`. Constant time (one call of the functor).
  Jet jet(const FT& u, const FT& v) const { return internal::monge_patch_jet<Jet>(u, v, height_jet(u, v)); }

private:
  HeightFunction h_;
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief Makes a `Height_field_surface` over `[u0, u1] x [v0, v1]` (deduces `HeightFunction`).
\tparam Traits a model of `AnisotropicGeodesicTraits`, given explicitly
*/
template <class Traits, class HeightFunction>
Height_field_surface<Traits, HeightFunction>
make_height_field_surface(const HeightFunction& h,
                          const typename Traits::FT& u0 = typename Traits::FT(-1),
                          const typename Traits::FT& u1 = typename Traits::FT(1),
                          const typename Traits::FT& v0 = typename Traits::FT(-1),
                          const typename Traits::FT& v1 = typename Traits::FT(1))
{
  return Height_field_surface<Traits, HeightFunction>(h, u0, u1, v0, v1);
}

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The face-like height field of the paper's Fig. 1: a Monge patch
`S(u, v) = (u, v, h(u, v))` over `[-1, 1]^2` (`v` points up the face), upward normal, whose
height is a sum of ten axis-aligned Gaussian bumps,
\f[ h(u, v) = \lambda \sum_{i=1}^{10} a_i
    \exp\left(-\frac{(u - c_i)^2}{2 \sigma_i^2} - \frac{(v - d_i)^2}{2 \tau_i^2}\right), \f]
\f$\lambda\f$ the `height_scale` (default 1), with

| feature | \f$a_i\f$ | \f$(c_i, d_i)\f$ | \f$(\sigma_i, \tau_i)\f$ |
| :------ | --------: | :--------------- | :----------------------- |
| face (dome) | 0.50 | (0, 0) | (0.55, 0.70) |
| nose ridge | 0.30 | (0, -0.05) | (0.07, 0.20) |
| two brows | 0.10 | (&plusmn;0.30, 0.35) | (0.16, 0.06) |
| two eye sockets | -0.12 | (&plusmn;0.30, 0.18) | (0.10, 0.07) |
| two cheeks | 0.08 | (&plusmn;0.38, -0.20) | (0.14, 0.14) |
| lips | 0.06 | (0, -0.45) | (0.14, 0.05) |
| chin | 0.10 | (0, -0.72) | (0.16, 0.10) |

Ridges (nose, brows) give one strong principal curvature and valleys beside them, the features
the curvature metric follows in the paper's figure. The jet is analytic (derivatives of the
Gaussians), the exponentials evaluated in double.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Face_like_surface : public internal::Parametric_surface_base<Traits_, Face_like_surface<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Face_like_surface<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// The number of Gaussian bumps.
  static constexpr int number_of_bumps = 10;

  /// Creates the face over `[-1, 1]^2` with heights multiplied by `height_scale`.
  /// Throws `Invalid_input` unless `height_scale` is finite.
  explicit Face_like_surface(const FT& height_scale = FT(1))
    : Base(FT(-1), FT(1), false, FT(-1), FT(1), false), scale_(height_scale)
  {
    internal::check_finite_parameter("Face_like_surface", "height_scale", height_scale);
  }

  /// The factor \f$\lambda\f$ of the heights.
  FT height_scale() const { return scale_; }

  /// The height `h(u, v)`, generic in the number type `T` (double, or an Eigen AutoDiff scalar:
  /// `exp` is found by argument-dependent lookup). The amplitudes are multiplied by
  /// `to_double(height_scale())`.
  template <class T>
  T height(const T& u, const T& v) const
  {
    using std::exp;
    const double lambda = CGAL::to_double(scale_);
    T h = T(0);
    for(int i = 0; i < number_of_bumps; ++i) {
      const Bump& b = bump(i);
      const T du = u - b.c, dv = v - b.d;
      h += (lambda * b.a) * exp(-(du * du) / (2 * b.sigma * b.sigma) - (dv * dv) / (2 * b.tau * b.tau));
    }
    return h;
  }

  /// The jet at `(u, v)`: analytic derivatives of the Gaussians. Constant time (at most 10 exponentials).
  Jet jet(const FT& u, const FT& v) const
  {
    std::array<FT, 6> h;
    h.fill(FT(0));
    for(int i = 0; i < number_of_bumps; ++i) {
      const Bump& b = bump(i);
      const FT du = u - FT(b.c), dv = v - FT(b.d);
      const FT is2 = FT(b.inverse_sigma2), it2 = FT(b.inverse_tau2);
      const FT q = (du * du * is2 + dv * dv * it2) / FT(2);
      // Far from a bump (q > 60) its terms are below 1e-20 (exp(-60) times the polynomial factors
      // <= 1e6 on [-1, 1]^2), far below the rounding of the sum: skipping it saves the exponential.
      if(q > FT(60)) continue;
      // g = a exp(-q): g_u = -g du / sigma^2, g_uu = g (du^2 / sigma^4 - 1 / sigma^2), g_uv = g_u g_v / g.
      const FT g = scale_ * FT(b.a) * internal::height_field_exp(-q);
      const FT pu = du * is2, pv = dv * it2;
      h[0] += g;
      h[1] -= g * pu;
      h[2] -= g * pv;
      h[3] += g * (pu * pu - is2);
      h[4] += g * pu * pv;
      h[5] += g * (pv * pv - it2);
    }
    return internal::monge_patch_jet<Jet>(u, v, h);
  }

private:
  struct Bump
  {
    double a, c, d, sigma, tau, inverse_sigma2, inverse_tau2;
    Bump(double a_, double c_, double d_, double s_, double t_)
      : a(a_), c(c_), d(d_), sigma(s_), tau(t_), inverse_sigma2(1. / (s_ * s_)), inverse_tau2(1. / (t_ * t_))
    {
    }
  };

  static const Bump& bump(int i)
  {
    static const Bump bumps[number_of_bumps] = {
      {0.50, 0., 0., 0.55, 0.70},                                        // face (dome)
      {0.30, 0., -0.05, 0.07, 0.20},                                     // nose ridge
      {0.10, -0.30, 0.35, 0.16, 0.06}, {0.10, 0.30, 0.35, 0.16, 0.06},   // brows
      {-0.12, -0.30, 0.18, 0.10, 0.07}, {-0.12, 0.30, 0.18, 0.10, 0.07}, // eye sockets
      {0.08, -0.38, -0.20, 0.14, 0.14}, {0.08, 0.38, -0.20, 0.14, 0.14}, // cheeks
      {0.06, 0., -0.45, 0.14, 0.05},                                     // lips
      {0.10, 0., -0.72, 0.16, 0.10}                                      // chin
    };
    return bumps[i];
  }

  FT scale_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_HEIGHT_FIELD_SURFACE_H
