// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_COMPOUND_CYLINDER_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_COMPOUND_CYLINDER_H

#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/number_utils.h>

#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The compound cylinder of the paper's Fig. 8: two coaxial cylinders of radii `r1` (below)
and `r2` (above) around the `z` axis, joined by a smooth junction, as the surface of revolution
`S(u, v) = (r(v) cos u, r(v) sin u, v)`: `u` the angle, periodic of period `2 pi`, `v = z` in
`[0, h]`.

The radius is
\f[ r(v) = r_1 + (r_2 - r_1)\, P\!\left(\frac{v - (h - w)/2}{w}\right), \qquad
    P(t) = \begin{cases} 0 & t \le 0 \\ t^3 (10 - 15 t + 6 t^2) & 0 < t < 1 \\ 1 & t \ge 1 \end{cases} \f]
(the quintic "smoothstep", `P' = 30 t^2 (1 - t)^2`, `P'' = 60 t (1 - t) (1 - 2 t)`, both zero at
`t = 0` and `t = 1`), `w` the `junction_width`: `r` is exactly `r1` for
`v <= (h - w)/2`, exactly `r2` for `v >= (h + w)/2`, and C2 everywhere, so the curvature is
continuous across the ends of the junction.

`S_u x S_v = r (cos u, sin u, -r')` is the outward normal. On the cylindrical parts the
principal curvatures are `1/r_i` around and `0` along the axis; in the junction they are
`1 / (r sqrt(1 + r'^2))` around and `-r'' / (1 + r'^2)^(3/2)` along the meridian.
`r1 == r2` is allowed (a plain cylinder).

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Compound_cylinder : public internal::Parametric_surface_base<Traits_, Compound_cylinder<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Compound_cylinder<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;

  /// Creates the compound cylinder of radii `r1` (for small `v`) and `r2`, height `h`, with a
  /// junction of width `h / 4` centred at `v = h/2` (the defaults give `r1 = 1`, `r2 = 2`,
  /// `h = 4`, a junction over `[1.5, 2.5]`).
  /// Throws `Invalid_input` naming the value unless `r1`, `r2` and `h` are finite and positive.
  explicit Compound_cylinder(const FT& r1 = FT(1), const FT& r2 = FT(2), const FT& h = FT(4))
    : Compound_cylinder(r1, r2, h, h / FT(4))
  {
  }

  /// Creates the compound cylinder of radii `r1` (for small `v`) and `r2`, height `h`, with a
  /// junction of width `junction_width` centred at `v = h/2`.
  /// Throws `Invalid_input` naming the value unless `r1`, `r2`, `h` and `junction_width` are
  /// finite and positive and `junction_width <= h`.
  Compound_cylinder(const FT& r1, const FT& r2, const FT& h, const FT& junction_width)
    : Base(FT(0), internal::ag_two_pi<FT>(), true, FT(0), h, false), r1_(r1), r2_(r2), h_(h), w_(junction_width)
  {
    internal::check_positive_parameter("Compound_cylinder", "radius r1", r1);
    internal::check_positive_parameter("Compound_cylinder", "radius r2", r2);
    internal::check_positive_parameter("Compound_cylinder", "height h", h);
    internal::check_positive_parameter("Compound_cylinder", "junction_width", junction_width);
    if(!(junction_width <= h))
      throw Invalid_input("Compound_cylinder: junction_width = " + internal::number_to_string(junction_width) +
                          " must not exceed the height h = " + internal::number_to_string(h));
  }

  /// The radius of the lower part.
  FT r1() const { return r1_; }
  /// The radius of the upper part.
  FT r2() const { return r2_; }
  /// The height.
  FT height() const { return h_; }
  /// The width of the junction.
  FT junction_width() const { return w_; }
  /// The lower end `(h - w)/2` of the junction: `r = r1` below it.
  FT junction_begin() const { return (h_ - w_) / FT(2); }
  /// The upper end `(h + w)/2` of the junction: `r = r2` above it.
  FT junction_end() const { return (h_ + w_) / FT(2); }

  /// The radius `r(v)` of the parallel at height `v`.
  FT radius(const FT& v) const
  {
    FT r, dr, ddr;
    profile(v, r, dr, ddr);
    return r;
  }

  /// The jet at `(u, v)`. Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    using internal::vec3;
    FT r, dr, ddr;
    profile(v, r, dr, ddr);
    const FT su = internal::ag_sin(u), cu = internal::ag_cos(u);
    const FT o(0), l(1);
    Jet j;
    j.S = vec3(r * cu, r * su, v);
    j.S_u = vec3(-r * su, r * cu, o);
    j.S_v = vec3(dr * cu, dr * su, l);
    j.S_uu = vec3(-r * cu, -r * su, o);
    j.S_uv = vec3(-dr * su, dr * cu, o);
    j.S_vv = vec3(ddr * cu, ddr * su, o);
    return j;
  }

private:
  // r(v), r'(v), r''(v).
  void profile(const FT& v, FT& r, FT& dr, FT& ddr) const
  {
    const FT t = (v - junction_begin()) / w_;
    if(!(t > FT(0))) { r = r1_; dr = ddr = FT(0); return; }
    if(!(t < FT(1))) { r = r2_; dr = ddr = FT(0); return; }
    const FT d = r2_ - r1_, s = FT(1) - t;
    r = r1_ + d * t * t * t * (FT(10) - FT(15) * t + FT(6) * t * t);
    dr = d * FT(30) * t * t * s * s / w_;
    ddr = d * FT(60) * t * s * (FT(1) - FT(2) * t) / (w_ * w_);
  }

  FT r1_, r2_, h_, w_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_COMPOUND_CYLINDER_H
