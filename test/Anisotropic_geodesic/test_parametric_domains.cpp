// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the further models of ParametricSurface_3: Compound_cylinder, Height_field_surface
// (derivatives supplied or by AutoDiff), Face_like_surface, Parametric_surface_from_point_map and
// Bspline_surface (with its control-net reader). Each jet is checked against central finite
// differences of point() with a tolerance derived from the truncation error of the difference
// quotient (bounds on the third and fourth derivatives stated per surface) plus its rounding
// error; principal curvatures against closed forms; the compound cylinder's MC against
// shared/reference/reference_cases.json (compound_cylinder); and the rejection of bad input.

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Domain/Bspline_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Domain/Height_field_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_from_point_map.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;

const double pi = 3.14159265358979323846;
const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
const double eps = std::numeric_limits<double>::epsilon();

template <class P>
Eigen::Vector3d to_eigen(const P& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <class V>
Eigen::Vector3d to_eigen_vector(const V& v)
{
  return Eigen::Vector3d(CGAL::to_double(v[0]), CGAL::to_double(v[1]), CGAL::to_double(v[2]));
}

// Bounds on the derivatives of S near the tested point, from which the finite-difference
// tolerances follow: d3 >= max |third partial derivative|, d4 >= max |fourth partial derivative|
// (each component), s_max >= |S| (for the rounding error of the difference quotient).
struct Derivative_bounds
{
  double d3, d4, s_max;
};

// The jet at (u, v) against central differences of point() with step h. Taylor's theorem gives,
// per component:
//  (S(u+h) - S(u-h)) / 2h          - S_u  : <= h^2 d3 / 6,  rounding <= eps s_max / h
//  (S(u+h) - 2 S + S(u-h)) / h^2   - S_uu : <= h^2 d4 / 12, rounding <= 4 eps s_max / h^2
//  (S(++) - S(+-) - S(-+) + S(--)) / 4h^2 - S_uv : <= h^2 d4 / 3, rounding <= eps s_max / h^2
// The tolerance is twice the sum (a margin for the rounding of u +- h itself).
template <class Surface>
void expect_jet_matches_finite_differences(const Surface& s, double u, double v, double h,
                                           const Derivative_bounds& b)
{
  SCOPED_TRACE("(u, v) = (" + std::to_string(u) + ", " + std::to_string(v) + "), h = " + std::to_string(h));
  auto P = [&](double a, double c) { return to_eigen(s.point(a, c)); };
  const auto j = s.jet(u, v);
  const Eigen::Vector3d S = P(u, v);
  const double tol1 = 2 * (h * h * b.d3 / 6 + eps * b.s_max / h);
  const double tol2 = 2 * (h * h * b.d4 / 12 + 4 * eps * b.s_max / (h * h));
  const double tol12 = 2 * (h * h * b.d4 / 3 + eps * b.s_max / (h * h));
  // point() and jet().S are the same evaluation.
  EXPECT_LE((to_eigen_vector(j.S) - S).template lpNorm<Eigen::Infinity>(), 0.0);
  const Eigen::Vector3d fu = (P(u + h, v) - P(u - h, v)) / (2 * h);
  const Eigen::Vector3d fv = (P(u, v + h) - P(u, v - h)) / (2 * h);
  const Eigen::Vector3d fuu = (P(u + h, v) - 2 * S + P(u - h, v)) / (h * h);
  const Eigen::Vector3d fvv = (P(u, v + h) - 2 * S + P(u, v - h)) / (h * h);
  const Eigen::Vector3d fuv = (P(u + h, v + h) - P(u + h, v - h) - P(u - h, v + h) + P(u - h, v - h)) / (4 * h * h);
  EXPECT_LE((to_eigen_vector(j.S_u) - fu).template lpNorm<Eigen::Infinity>(), tol1) << "S_u " << j.S_u.transpose() << " vs " << fu.transpose();
  EXPECT_LE((to_eigen_vector(j.S_v) - fv).template lpNorm<Eigen::Infinity>(), tol1) << "S_v " << j.S_v.transpose() << " vs " << fv.transpose();
  EXPECT_LE((to_eigen_vector(j.S_uu) - fuu).template lpNorm<Eigen::Infinity>(), tol2) << "S_uu " << j.S_uu.transpose() << " vs " << fuu.transpose();
  EXPECT_LE((to_eigen_vector(j.S_vv) - fvv).template lpNorm<Eigen::Infinity>(), tol2) << "S_vv " << j.S_vv.transpose() << " vs " << fvv.transpose();
  EXPECT_LE((to_eigen_vector(j.S_uv) - fuv).template lpNorm<Eigen::Infinity>(), tol12) << "S_uv " << j.S_uv.transpose() << " vs " << fuv.transpose();
}

// Two jets equal entry-wise within `tol` (absolute).
template <class J1, class J2>
::testing::AssertionResult same_jet(const J1& a, const J2& b, double tol)
{
  const Eigen::Vector3d x[6] = {to_eigen_vector(a.S), to_eigen_vector(a.S_u), to_eigen_vector(a.S_v),
                                to_eigen_vector(a.S_uu), to_eigen_vector(a.S_uv), to_eigen_vector(a.S_vv)};
  const Eigen::Vector3d y[6] = {to_eigen_vector(b.S), to_eigen_vector(b.S_u), to_eigen_vector(b.S_v),
                                to_eigen_vector(b.S_uu), to_eigen_vector(b.S_uv), to_eigen_vector(b.S_vv)};
  const char* names[6] = {"S", "S_u", "S_v", "S_uu", "S_uv", "S_vv"};
  for(int k = 0; k < 6; ++k)
    if(!((x[k] - y[k]).template lpNorm<Eigen::Infinity>() <= tol))
      return ::testing::AssertionFailure() << names[k] << ": " << x[k].transpose() << " vs " << y[k].transpose();
  return ::testing::AssertionSuccess();
}

// ------------------------------------------------------------------ functors

// h = (u^2 + v^2) / 2 with its derivatives supplied.
struct Paraboloid_jet
{
  std::array<double, 6> operator()(double u, double v) const { return {{(u * u + v * v) / 2, u, v, 1., 0., 1.}}; }
};

// The same height, generic: derivatives by AutoDiff.
struct Paraboloid_generic
{
  template <class T>
  T operator()(const T& u, const T& v) const { return (u * u + v * v) / 2.; }
};

// A transcendental height for the AutoDiff path: h = sin(2u) exp(-v^2) + u v^3 / 3.
struct Wavy_generic
{
  template <class T>
  T operator()(const T& u, const T& v) const
  {
    using std::exp;
    using std::sin;
    return sin(2. * u) * exp(-v * v) + u * v * v * v / 3.;
  }
};

// The torus (R, r) = (3, 1) written as a point map, as a user would.
struct Torus_point_map
{
  template <class T>
  std::array<T, 3> operator()(const T& u, const T& v) const
  {
    using std::cos;
    using std::sin;
    const T rho = 3. + cos(v);
    return {{rho * cos(u), rho * sin(u), sin(v)}};
  }
};

// A point map with a constant coordinate (the plane z = 0).
struct Plane_point_map
{
  template <class T>
  std::array<T, 3> operator()(const T& u, const T& v) const { return {{u, v, T(0.)}}; }
};

// ------------------------------------------------------------------ the typed tests

template <class K>
class ParametricDomains : public ::testing::Test
{
};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel>
  Kernels;
TYPED_TEST_SUITE(ParametricDomains, Kernels);

// ---------------------------------------------------------- compound cylinder

// The smoothstep of the documentation, written again here: r, r', r'' at v.
void compound_profile(double r1, double r2, double h, double w, double v, double& r, double& dr, double& ddr)
{
  double t = (v - (h - w) / 2) / w;
  t = std::min(1.0, std::max(0.0, t));
  r = r1 + (r2 - r1) * (10 * std::pow(t, 3) - 15 * std::pow(t, 4) + 6 * std::pow(t, 5));
  dr = (r2 - r1) * (30 * t * t - 60 * t * t * t + 30 * t * t * t * t) / w;
  ddr = (r2 - r1) * (60 * t - 180 * t * t + 120 * t * t * t) / (w * w);
}

TYPED_TEST(ParametricDomains, CompoundCylinderCurvaturesAndMC)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  const nlohmann::json& cc = ref.at("compound_cylinder");
  const double r1 = cc.at("r1").get<double>(), r2 = cc.at("r2").get<double>();
  const double delta = cc.at("delta").get<double>();
  const double h = 4, w = 1;
  const AG::Compound_cylinder<Traits> s(r1, r2, h, w);
  EXPECT_TRUE(s.is_periodic(0));
  EXPECT_FALSE(s.is_periodic(1));
  EXPECT_NEAR(CGAL::to_double(s.period(0)), 2 * pi, 1e-15);
  EXPECT_EQ(s.v_min(), FT(0));
  EXPECT_EQ(s.v_max(), FT(h));
  EXPECT_EQ(s.junction_begin(), FT(1.5));
  EXPECT_EQ(s.junction_end(), FT(2.5));
  // Exactly r1 and r2 outside the junction (the smoothstep is exactly 0 and 1 there).
  EXPECT_EQ(s.radius(1.5), FT(r1));
  EXPECT_EQ(s.radius(2.5), FT(r2));
  EXPECT_EQ(s.radius(0), FT(r1));
  EXPECT_EQ(s.radius(4), FT(r2));

  // Cylindrical parts: k = 1/r around, 0 along the axis; MC has s(1/r) around and 1/delta along
  // (compound_cylinder.MC_part1/2, 10 significant digits: relative 1e-8).
  const struct { double v, r; const char* part; } parts[] = {{0.5, r1, "MC_part1"}, {1.2, r1, "MC_part1"},
                                                              {3.5, r2, "MC_part2"}, {2.9, r2, "MC_part2"}};
  for(const auto& p : parts) {
    SCOPED_TRACE(std::string(p.part) + " at v = " + std::to_string(p.v));
    for(double u : {0.0, 1.1, 4.0}) {
      const auto g = AG::compute_parametric_geometry(s, u, p.v);
      // Round-off only: the jet is r (cos u, sin u, v) with exact zeros along the axis.
      EXPECT_NEAR(CGAL::to_double(g.k1), 1 / p.r, 1e-14);
      EXPECT_NEAR(CGAL::to_double(g.k2), 0, 1e-14);
      // The outward normal.
      EXPECT_NEAR(CGAL::to_double(g.normal[0]), std::cos(u), 1e-14);
      EXPECT_NEAR(CGAL::to_double(g.normal[1]), std::sin(u), 1e-14);
      const Eigen::Matrix<FT, 3, 3> M3 = AG::curvature_tangent_tensor(g, FT(delta));
      const Eigen::Matrix<FT, 3, 1> around = g.J.col(0).normalized(), axis(0, 0, 1);
      const double s_around = CGAL::to_double(around.dot(M3 * around));
      const double s_axis = CGAL::to_double(axis.dot(M3 * axis));
      const double ref_around = cc.at(p.part).at("s_around").template get<double>();
      const double ref_axis = cc.at(p.part).at("s_axis").template get<double>();
      EXPECT_NEAR(s_around, ref_around, 1e-8 * ref_around);
      EXPECT_NEAR(s_axis, ref_axis, 1e-8 * ref_axis);
      EXPECT_NEAR(CGAL::to_double(around.dot(M3 * axis)), 0, 1e-12);
    }
  }

  // In the junction: k around = 1 / (r sqrt(1 + r'^2)), along the meridian -r'' / (1 + r'^2)^(3/2),
  // from the profile written again above (an independent closed form; round-off only).
  for(double v : {1.6, 1.8, 2.0, 2.3, 2.45}) {
    SCOPED_TRACE("junction v = " + std::to_string(v));
    double r, dr, ddr;
    compound_profile(r1, r2, h, w, v, r, dr, ddr);
    EXPECT_NEAR(CGAL::to_double(s.radius(v)), r, 1e-14);
    const double k_around = 1 / (r * std::sqrt(1 + dr * dr));
    const double k_meridian = -ddr / std::pow(1 + dr * dr, 1.5);
    const auto g = AG::compute_parametric_geometry(s, 0.7, v);
    EXPECT_NEAR(CGAL::to_double(g.k1), std::max(k_around, k_meridian), 1e-12);
    EXPECT_NEAR(CGAL::to_double(g.k2), std::min(k_around, k_meridian), 1e-12);
  }

  // Jet vs finite differences. Bounds: |r'''| <= 60 |r2 - r1| / w^3 = 60, |r''''| <= 360
  // |r2 - r1| / w^4 = 360 (derivatives of the smoothstep), and the u-derivatives are bounded by
  // r + |r'| + ... <= 2 + 1.875; points stay more than h away from the C2 ends of the junction,
  // where r''' jumps.
  const Derivative_bounds b{60, 360, 5};
  for(double v : {0.7, 1.7, 2.0, 2.2, 3.3})
    for(double u : {0.0, 2.5, 6.0}) expect_jet_matches_finite_differences(s, u, v, 1e-3, b);
}

TYPED_TEST(ParametricDomains, CompoundCylinderDefaultsAndBadInput)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef AG::Compound_cylinder<Traits> CC;
  const CC d;
  EXPECT_EQ(d.r1(), 1);
  EXPECT_EQ(d.r2(), 2);
  EXPECT_EQ(d.height(), 4);
  EXPECT_EQ(d.junction_width(), 1);
  // Without a width, the junction is a quarter of the height (command line: r1,r2,h).
  EXPECT_EQ(CC(1, 3, 2).junction_width(), 0.5);
  EXPECT_EQ(CC(1, 3, 2).junction_begin(), 0.75);
  // r1 == r2 is a plain cylinder: k = 1/r everywhere, also in the "junction".
  const CC plain(1.5, 1.5, 2, 0.5);
  EXPECT_NEAR(CGAL::to_double(AG::compute_parametric_geometry(plain, 0.3, 1.0).k1), 1 / 1.5, 1e-15);
  // r2 < r1 is fine too (the junction narrows).
  EXPECT_NO_THROW(CC(2, 1, 4, 1));
  AG_EXPECT_INVALID(CC(0, 2, 4, 1), "radius r1 = 0");
  AG_EXPECT_INVALID(CC(-1, 2, 4, 1), "radius r1 = -1");
  AG_EXPECT_INVALID(CC(1, nan_value, 4, 1), "radius r2 = nan");
  AG_EXPECT_INVALID(CC(1, 2, inf, 1), "height h = inf");
  AG_EXPECT_INVALID(CC(1, 2, -4, 1), "height h = -4");
  AG_EXPECT_INVALID(CC(1, 2, nan_value), "height h = nan");
  AG_EXPECT_INVALID(CC(1, 2, 4, 0), "junction_width = 0");
  AG_EXPECT_INVALID(CC(1, 2, 4, 5), "junction_width = 5 must not exceed the height h = 4");
}

// ---------------------------------------------------------- height fields

TYPED_TEST(ParametricDomains, HeightFieldParaboloidBothForms)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const auto supplied = AG::make_height_field_surface<Traits>(Paraboloid_jet(), -2, 2, -2, 2);
  const auto autodiff = AG::make_height_field_surface<Traits>(Paraboloid_generic(), -2, 2, -2, 2);
  static_assert(AG::internal::Height_function_supplies_jet<Paraboloid_jet, double>::value, "jet form");
  static_assert(!AG::internal::Height_function_supplies_jet<Paraboloid_generic, double>::value, "AutoDiff form");
  EXPECT_FALSE(supplied.is_periodic(0));
  EXPECT_EQ(supplied.u_min(), -2);
  EXPECT_EQ(supplied.v_max(), 2);
  for(double u : {0.0, 0.6, -1.3})
    for(double v : {0.0, -0.8, 1.9}) {
      // AutoDiff of a polynomial is exact arithmetic on the same operations: same values to 1 ulp.
      EXPECT_TRUE(same_jet(autodiff.jet(u, v), supplied.jet(u, v), 4 * eps * 4));
      // A quadratic: the difference quotients have no truncation error (d3 = d4 = 0), only rounding.
      expect_jet_matches_finite_differences(autodiff, u, v, 1e-3, Derivative_bounds{0, 0, 5});
    }
  // Upward normal, cup opening upwards: k1 = k2 = -1 at the origin (method notes 1: k > 0 where
  // the surface bends away from n; the sphere with outward normal has +1/R). Exact arithmetic.
  for(const auto& g : {AG::compute_parametric_geometry(supplied, 0., 0.), AG::compute_parametric_geometry(autodiff, 0., 0.)}) {
    EXPECT_EQ(g.k1, -1);
    EXPECT_EQ(g.k2, -1);
    EXPECT_TRUE(g.umbilic);
    EXPECT_EQ(g.normal[2], 1);
  }
  // Off the axis, at radius rho: k_meridian = -1 / (1 + rho^2)^(3/2), k_parallel = -1 / sqrt(1 + rho^2)
  // (surface of revolution of z = rho^2 / 2). At (0.6, -0.8), rho = 1. Round-off only.
  const auto g = AG::compute_parametric_geometry(autodiff, 0.6, -0.8);
  EXPECT_NEAR(CGAL::to_double(g.k1), -1 / std::pow(2.0, 1.5), 1e-14);
  EXPECT_NEAR(CGAL::to_double(g.k2), -1 / std::sqrt(2.0), 1e-14);
  // The meridian direction of k1 is radial: e1 parallel to (0.6, -0.8, rho) / |.|.
  const Eigen::Vector3d radial = Eigen::Vector3d(0.6, -0.8, 1).normalized();
  EXPECT_NEAR(std::abs(to_eigen_vector(g.e1).dot(radial)), 1, 1e-12);
}

TYPED_TEST(ParametricDomains, HeightFieldAutodiffTranscendental)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const auto s = AG::make_height_field_surface<Traits>(Wavy_generic(), -1, 1, -1, 1);
  for(double u : {-0.7, 0.1, 0.9})
    for(double v : {-0.5, 0.3, 0.8}) {
      // The closed-form derivatives of h = sin(2u) exp(-v^2) + u v^3 / 3; round-off only.
      const double e = std::exp(-v * v), s2 = std::sin(2 * u), c2 = std::cos(2 * u);
      const std::array<double, 6> ref = {{s2 * e + u * v * v * v / 3, 2 * c2 * e + v * v * v / 3,
                                          -2 * v * s2 * e + u * v * v, -4 * s2 * e, -4 * v * c2 * e + v * v,
                                          (4 * v * v - 2) * s2 * e + 2 * u * v}};
      const auto hj = s.height_jet(u, v);
      for(int k = 0; k < 6; ++k) EXPECT_NEAR(CGAL::to_double(hj[std::size_t(k)]), ref[std::size_t(k)], 1e-14) << k;
      // |third, fourth derivatives| <= 8 + 2 and 16 + 12 + 2 on [-1, 1]^2 (of sin(2u) exp(-v^2):
      // 2^k from sin, |(exp(-v^2))^(k)| <= 12 for k <= 4; of u v^3 / 3: <= 2).
      expect_jet_matches_finite_differences(s, u, v, 1e-3, Derivative_bounds{20, 50, 2});
    }
}

TYPED_TEST(ParametricDomains, FaceLikeSurface)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  const AG::Face_like_surface<Traits> face;
  EXPECT_EQ(face.u_min(), -1);
  EXPECT_EQ(face.u_max(), 1);
  EXPECT_EQ(face.v_min(), -1);
  EXPECT_EQ(face.v_max(), 1);
  EXPECT_EQ(face.height_scale(), 1);
  // The hand-written Gaussian derivatives against AutoDiff of the generic height(): two
  // independent differentiations of the same formula, equal to round-off (h ~ 1, h'' ~ 100).
  auto generic = [&face](const auto& u, const auto& v) { return face.height(u, v); };
  const auto ad = AG::make_height_field_surface<Traits>(generic, -1, 1, -1, 1);
  for(double u = -0.95; u < 1; u += 0.19)
    for(double v = -0.95; v < 1; v += 0.19) EXPECT_TRUE(same_jet(face.jet(u, v), ad.jet(u, v), 1e-12));
  // Finite differences at the features. Bounds from the bumps' widths: a Gaussian of width sigma
  // has |g'''| <= 1.38 / sigma^3, |g''''| <= 3 / sigma^4; the narrowest (lips 0.06 / 0.05, brows
  // 0.1 / 0.06, eye sockets 0.12 / 0.07) dominate: d3 <= 3000, d4 <= 1.5e5 summed over all bumps.
  const Derivative_bounds b{3000, 1.5e5, 2};
  for(const auto& p : std::vector<std::array<double, 2>>{{0, 0}, {0, -0.05}, {0.3, 0.35}, {-0.3, 0.18}, {0, -0.45},
                                                        {0.38, -0.2}, {0, -0.72}, {0.8, 0.8}})
    expect_jet_matches_finite_differences(face, p[0], p[1], 1e-4, b);
  // The nose ridge bends away from the upward normal: k > 0 (method notes 1), strongly across it
  // (the nose alone gives a / sigma^2 = 0.3 / 0.07^2 = 61, the dome 1.6 more) and gently along
  // it (0.3 / 0.2^2 = 7.5, plus the dome's 1): bounds that leave room for the other bumps' tails.
  const auto g = AG::compute_parametric_geometry(face, 0., -0.05);
  EXPECT_GT(CGAL::to_double(g.k1), 55.0);
  EXPECT_LT(CGAL::to_double(g.k1), 70.0);
  EXPECT_GT(CGAL::to_double(g.k2), 5.0);
  EXPECT_LT(CGAL::to_double(g.k2), 12.0);
  // The strong direction is across the ridge (along u), by the symmetry u -> -u.
  EXPECT_NEAR(std::abs(CGAL::to_double(g.e1[0])), 1.0, 1e-12);
  EXPECT_GT(face.jet(0, -0.05).S[2], face.jet(0.2, -0.05).S[2]);
  // height_scale multiplies the height.
  const AG::Face_like_surface<Traits> flat(FT(0.5));
  EXPECT_NEAR(CGAL::to_double(flat.jet(0.1, 0.2).S[2]), 0.5 * CGAL::to_double(face.jet(0.1, 0.2).S[2]), 1e-15);
  AG_EXPECT_INVALID(AG::Face_like_surface<Traits>(FT(nan_value)), "height_scale = nan");
}

TYPED_TEST(ParametricDomains, HeightFieldBadInput)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef AG::Height_field_surface<Traits, Paraboloid_jet> H;
  AG_EXPECT_INVALID(H(Paraboloid_jet(), 1, 1, 0, 1), "u0 = 1 must be smaller than u1 = 1");
  AG_EXPECT_INVALID(H(Paraboloid_jet(), 0, 1, nan_value, 1), "v0 = nan is not finite");
  AG_EXPECT_INVALID(H(Paraboloid_jet(), 0, inf, 0, 1), "u1 = inf is not finite");
}

// ---------------------------------------------------------- point map (AutoDiff)

TYPED_TEST(ParametricDomains, PointMapTorusEqualsAnalyticTorus)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const auto s = AG::make_parametric_surface_from_point_map<Traits>(Torus_point_map(), 0, 2 * pi, true, 0, 2 * pi, true);
  const AG::Torus<Traits> torus(3, 1);
  EXPECT_TRUE(s.is_periodic(0));
  EXPECT_TRUE(s.is_periodic(1));
  EXPECT_EQ(s.period(1), torus.period(1));
  for(double u = -1; u < 7; u += 0.37)
    for(double v = -1; v < 7; v += 0.41) {
      // The same double operations in another order: round-off of numbers of size R + r = 4.
      EXPECT_TRUE(same_jet(s.jet(u, v), torus.jet(u, v), 1e-12));
    }
  const auto g = AG::compute_parametric_geometry(s, 0.4, 0.0);
  // The outer equator: k = 1/r along the meridian and 1/(R + r) along it; round-off only.
  EXPECT_NEAR(CGAL::to_double(g.k1), 1.0, 1e-14);
  EXPECT_NEAR(CGAL::to_double(g.k2), 0.25, 1e-14);
  // Trigonometric: every derivative is bounded by R + r = 4.
  expect_jet_matches_finite_differences(s, 0.4, 2.2, 1e-3, Derivative_bounds{4, 4, 4});
  // A constant output has zero derivatives (not uninitialised ones): exactly the plane's jet.
  const auto plane = AG::make_parametric_surface_from_point_map<Traits>(Plane_point_map(), -1, 1, false, -1, 1, false);
  EXPECT_FALSE(plane.is_periodic(0));
  EXPECT_TRUE(same_jet(plane.jet(0.3, -0.7), AG::Plane_patch<Traits>().jet(0.3, -0.7), 0.0));
  AG_EXPECT_INVALID(AG::make_parametric_surface_from_point_map<Traits>(Torus_point_map(), 0, -1, true, 0, 1, true),
                    "u0 = 0 must be smaller than u1 = -1");
  AG_EXPECT_INVALID(AG::make_parametric_surface_from_point_map<Traits>(Torus_point_map(), 0, 1, true, nan_value, 1, true),
                    "v0 = nan");
}

// ---------------------------------------------------------- B-spline surfaces

template <class Traits>
AG::Bspline_control_net<Traits> grid_net(int nu, int nv, bool pu, bool pv,
                                         const std::function<Eigen::Vector3d(int, int)>& f)
{
  AG::Bspline_control_net<Traits> net;
  net.number_of_u = nu;
  net.number_of_v = nv;
  net.periodic_u = pu;
  net.periodic_v = pv;
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const Eigen::Vector3d p = f(i, j);
      net.points.push_back(typename Traits::Point_3(p[0], p[1], p[2]));
    }
  return net;
}

TYPED_TEST(ParametricDomains, BsplineOfPlaneNetIsThePlane)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const Eigen::Vector3d O(0.5, -1, 2), a(1, 0.25, -0.5), b(-0.3, 2, 0.75);
  const AG::Bspline_surface<Traits> s(grid_net<Traits>(7, 5, false, false, [&](int i, int j) { return Eigen::Vector3d(O + i * a + j * b); }));
  EXPECT_EQ(s.u_min(), 1);
  EXPECT_EQ(s.u_max(), 5);
  EXPECT_EQ(s.v_min(), 1);
  EXPECT_EQ(s.v_max(), 3);
  EXPECT_FALSE(s.is_periodic(0));
  // Uniform cubic B-splines reproduce affine functions: S = O + u a + v b, S_u = a, S_v = b and no
  // second derivatives. Exact up to the rounding of 16 weighted sums of numbers ~ 10: 1e-14.
  for(double u : {1.0, 1.3, 2.0, 3.77, 5.0})
    for(double v : {1.0, 1.5, 2.99, 3.0}) {
      const auto j = s.jet(u, v);
      EXPECT_LE((to_eigen_vector(j.S) - (O + u * a + v * b)).norm(), 1e-14);
      EXPECT_LE((to_eigen_vector(j.S_u) - a).norm(), 1e-14);
      EXPECT_LE((to_eigen_vector(j.S_v) - b).norm(), 1e-14);
      EXPECT_LE(to_eigen_vector(j.S_uu).norm(), 1e-14);
      EXPECT_LE(to_eigen_vector(j.S_uv).norm(), 1e-14);
      EXPECT_LE(to_eigen_vector(j.S_vv).norm(), 1e-14);
      const auto g = AG::compute_parametric_geometry(s, u, v);
      EXPECT_NEAR(CGAL::to_double(g.k1), 0, 1e-13);
      EXPECT_NEAR(CGAL::to_double(g.k2), 0, 1e-13);
    }
}

TYPED_TEST(ParametricDomains, BsplineExampleNetFromFile)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const std::string file = std::string(AG_SOURCE_DIR) + "/examples/Anisotropic_geodesic/data/bspline_bumpy_6x6.txt";
  const AG::Bspline_control_net<Traits> net = AG::read_bspline_control_net<Traits>(file);
  ASSERT_EQ(net.number_of_u, 6);
  ASSERT_EQ(net.number_of_v, 6);
  EXPECT_FALSE(net.periodic_u);
  EXPECT_FALSE(net.periodic_v);
  EXPECT_EQ(to_eigen(net(3, 3)), Eigen::Vector3d(1.5, 1.5, 1.2));
  EXPECT_EQ(to_eigen(net(1, 2)), Eigen::Vector3d(0.5, 1.0, 0.2));
  const AG::Bspline_surface<Traits> s(file);
  EXPECT_EQ(s.u_min(), 1);
  EXPECT_EQ(s.u_max(), 4);
  // At a knot (3, 3) the surface is the B-spline average of the 3 x 3 neighbourhood, weights
  // (1/6, 2/3, 1/6) per axis (exact up to round-off).
  const double w[3] = {1. / 6, 2. / 3, 1. / 6};
  Eigen::Vector3d avg = Eigen::Vector3d::Zero();
  for(int b = 0; b < 3; ++b)
    for(int a = 0; a < 3; ++a) avg += w[a] * w[b] * to_eigen(net(2 + a, 2 + b));
  EXPECT_LE((to_eigen(s.point(3, 3)) - avg).norm(), 1e-15);
  // Jet vs finite differences inside spans (more than h from the integer knots, where the third
  // derivative jumps). Piecewise bicubic: S_uuuu = S_vvvv = 0, so the pure second differences
  // are exact but for rounding; the third derivative along an axis is the third difference of
  // the control points (|.| <= 8 max |P| <= 20), and the mixed fourth derivatives S_uuuv, S_uvvv
  // are bounded by 8 * |B3'| <= 8 times that: d3 = 20, d4 = 160.
  const Derivative_bounds b{20, 160, 4};
  for(double u : {1.25, 2.5, 3.1, 3.9})
    for(double v : {1.5, 2.7, 3.45}) expect_jet_matches_finite_differences(s, u, v, 1e-3, b);
  EXPECT_NO_THROW(AG::compute_parametric_geometry(s, 2.5, 2.5));
}

TYPED_TEST(ParametricDomains, BsplinePeriodicTube)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const int n = 8;
  const AG::Bspline_surface<Traits> s(grid_net<Traits>(n, 5, true, false, [&](int i, int j) {
    const double t = 2 * pi * i / n, rad = 1 + 0.1 * j;
    return Eigen::Vector3d(rad * std::cos(t), rad * std::sin(t), 0.5 * j);
  }));
  EXPECT_TRUE(s.is_periodic(0));
  EXPECT_FALSE(s.is_periodic(1));
  EXPECT_EQ(s.u_min(), 0);
  EXPECT_EQ(s.period(0), n);
  for(double u : {0.0, 0.3, 7.9})
    for(double v : {1.2, 2.6}) {
      // Periodic: the same 16 products in the same order, so equal to the last bit.
      EXPECT_TRUE(same_jet(s.jet(u + n, v), s.jet(u, v), 1e-14));
      EXPECT_TRUE(same_jet(s.jet(u - 2 * n, v), s.jet(u, v), 1e-14));
    }
  // C2 across the seam u = 0: the jet just left and right of it agree up to the third
  // derivative (<= 20) times the offset.
  EXPECT_TRUE(same_jet(s.jet(-1e-9, 2.5), s.jet(1e-9, 2.5), 1e-7));
  // Finite differences inside spans, also just beside the seam (bounds as for the example net).
  for(double u : {0.5, 7.5, 3.3})
    for(double v : {1.5, 2.4}) expect_jet_matches_finite_differences(s, u, v, 1e-3, Derivative_bounds{20, 160, 4});
  // Far periods are reduced first (no overflow of the span index); a NaN parameter gives a NaN
  // jet, which the geometry rejects, and never an out-of-range control point.
  EXPECT_TRUE(same_jet(s.jet(0.3 + 8e6, 1.7), s.jet(0.3, 1.7), 1e-8));
  EXPECT_TRUE(std::isnan(CGAL::to_double(s.jet(nan_value, 1.7).S[0])));
  EXPECT_TRUE(std::isnan(CGAL::to_double(s.jet(0.5, nan_value).S[0])));
  AG_EXPECT_INVALID(AG::compute_parametric_geometry(s, nan_value, 1.7), "is singular");
  // The tube bends away from S_u x S_v (outward here): k1 > 0, about 1 / radius.
  const auto g = AG::compute_parametric_geometry(s, 0.5, 2.5);
  EXPECT_GT(CGAL::to_double(g.k1), 0.5);
  EXPECT_LT(CGAL::to_double(g.k1), 1.2);
}

template <class Traits>
std::string read_error(const std::string& text)
{
  std::istringstream in(text);
  return ag_test::thrown_message([&] { AG::read_bspline_control_net<Traits>(in, "net.txt"); });
}

TYPED_TEST(ParametricDomains, BsplineReaderErrors)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  using ::testing::HasSubstr;
  std::string points16;
  for(int k = 0; k < 16; ++k) points16 += std::to_string(k % 4) + " " + std::to_string(k / 4) + " 0\n";
  // A valid net with comments, blank lines and periodicity flags reads fine.
  {
    std::istringstream in("# comment\n\nbspline 3 4 4 1 0   # periodic in u\n" + points16);
    const auto net = AG::read_bspline_control_net<Traits>(in, "ok.txt");
    EXPECT_TRUE(net.periodic_u);
    EXPECT_FALSE(net.periodic_v);
    EXPECT_EQ(net.points.size(), 16u);
  }
  EXPECT_THAT(read_error<Traits>(""), HasSubstr("net.txt: no header"));
  EXPECT_THAT(read_error<Traits>("spline 3 4 4\n" + points16), HasSubstr("net.txt:1: expected the header"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4\n"), HasSubstr("net.txt:1: expected the header"));
  EXPECT_THAT(read_error<Traits>("bspline 2 4 4\n" + points16), HasSubstr("net.txt:1: degree 2 is not supported"));
  EXPECT_THAT(read_error<Traits>("#\nbspline 3 3 4\n"), HasSubstr("net.txt:2: nu = 3 must be at least 4"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4 4 2 0\n" + points16), HasSubstr("net.txt:1: the periodicity flags must be 0 or 1"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4 4\n1 2 3\n"), HasSubstr("net.txt: expected nu * nv = 16 control points, found 1"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4 4\n" + points16 + "9 9 9\n"),
              HasSubstr("net.txt:18: more than nu * nv = 16 control points: '9 9 9'"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4 4\n0 0 0\n1 nan 0\n"), HasSubstr("net.txt:3: coordinate y = nan is not finite"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4 4\n0 0 inf\n"), HasSubstr("net.txt:2: coordinate z = inf is not finite"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4 4\n0 abc 0\n"), HasSubstr("net.txt:2: coordinate y = 'abc' is not a number"));
  EXPECT_THAT(read_error<Traits>("bspline 3 4 4\n0 0\n"), HasSubstr("net.txt:2: expected three coordinates 'x y z', got '0 0'"));
  AG_EXPECT_INVALID(AG::read_bspline_control_net<Traits>("/nonexistent/net.txt"), "cannot open the file '/nonexistent/net.txt'");
  AG_EXPECT_INVALID(AG::Bspline_surface<Traits>(std::string("/nonexistent/net.txt")), "/nonexistent/net.txt");

  // The constructor from a net checks it as well.
  auto net = grid_net<Traits>(4, 4, false, false, [](int i, int j) { return Eigen::Vector3d(i, j, 0); });
  EXPECT_NO_THROW(AG::Bspline_surface<Traits>{net});
  net.points[5] = typename Traits::Point_3(1, nan_value, 0);
  AG_EXPECT_INVALID(AG::Bspline_surface<Traits>{net}, "control point 5 (i = 1, j = 1) has the coordinate nan");
  net.points.pop_back();
  AG_EXPECT_INVALID(AG::Bspline_surface<Traits>{net}, "the control net has 15 points, expected number_of_u * number_of_v = 16");
  auto small = grid_net<Traits>(3, 4, true, false, [](int i, int j) { return Eigen::Vector3d(i, j, 0); });
  AG_EXPECT_INVALID(AG::Bspline_surface<Traits>{small}, "number_of_u = 3 must be at least 4");
}

} // namespace
