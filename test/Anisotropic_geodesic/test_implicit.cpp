// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the analytic implicit surfaces: the oracles (sphere, torus, ellipsoid, user functor
// with AutoDiff or supplied derivatives), the geometry of the level sets (normal, Kindlmann tensor,
// principal curvatures) and the curvature tensor MV against shared/reference/reference_cases.json
// (implicit_geometry); the certified side-of-surface predicate with SC<double>, EPICK and EPECK;
// the narrow band (node count, culling, memory) and the projection onto the iso-surface; the
// band solve against the closed-form sphere and torus distances; and the rejection of bad input.
//
// Every numeric comparison states beside it why its tolerance is what it is.

// A kernel first: Path/trace_anisotropic_geodesic_path.h calls CGAL::squared_distance without
// including a kernel (reported). Then the package header: the new headers must compile beside
// every existing one.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <CGAL/Anisotropic_geodesic/Discretization/Implicit_band.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surface_from_functor.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Implicit_geometry.h>
#include <CGAL/Anisotropic_geodesic/Metric/Implicit_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Predicates/Side_of_implicit_surface_3.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;

const double pi = 3.14159265358979323846;
const double nan_value = std::numeric_limits<double>::quiet_NaN();

// Reference values are exact (symbolic) values rounded to 10 significant digits, and so are the
// points: analytic derivatives must match to a relative 1e-8 (meta.tolerance_rationale).
const double rel_tol = 1e-8;

template <int R, int C>
Eigen::Matrix<double, R, C> json_matrix(const nlohmann::json& j)
{
  Eigen::Matrix<double, R, C> m;
  for(int a = 0; a < R; ++a)
    for(int b = 0; b < C; ++b) m(a, b) = j.at(a).at(b).get<double>();
  return m;
}

Eigen::Vector3d json_vector(const nlohmann::json& j)
{
  return Eigen::Vector3d(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

// Entry-wise |a - b| <= rel_tol * max(|b_ij|, scale), scale the largest entry of b (at least
// `floor`): entries such as 5.6e-17 are the round-off of a zero at the scale of the matrix.
template <class A, class B>
::testing::AssertionResult near_matrix(const A& a, const B& b, double floor = 0)
{
  double scale = floor;
  for(int i = 0; i < b.rows(); ++i)
    for(int j = 0; j < b.cols(); ++j) scale = std::max(scale, std::abs(double(b(i, j))));
  if(scale == 0) scale = 1;
  for(int i = 0; i < b.rows(); ++i)
    for(int j = 0; j < b.cols(); ++j) {
      const double x = CGAL::to_double(a(i, j)), y = double(b(i, j));
      if(!(std::abs(x - y) <= rel_tol * std::max(std::abs(y), scale)))
        return ::testing::AssertionFailure() << "entry (" << i << ", " << j << "): " << x << " vs reference " << y
                                             << "\ncomputed:\n" << a << "\nreference:\n" << b;
    }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult near_scalar(double x, double b, double scale)
{
  if(std::abs(x - b) <= rel_tol * std::max(std::abs(b), scale)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << x << " vs reference " << b;
}

template <class K>
class Implicit : public ::testing::Test
{
};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel>
  Kernels;
TYPED_TEST_SUITE(Implicit, Kernels);

// Checks one reference point: value, gradient, Hessian, normal, geometry tensor, curvatures, MV.
template <class Oracle>
void check_point(const Oracle& o, const nlohmann::json& p, double delta, bool derivatives_of_this_form)
{
  typedef typename Oracle::Vector Vector;
  typedef typename Oracle::FT FT;
  SCOPED_TRACE(p.at("name").get<std::string>());
  const Eigen::Vector3d xd = json_vector(p.at("point"));
  const Vector x(xd[0], xd[1], xd[2]);
  const auto g = AG::compute_implicit_geometry(o, x);
  const double kscale = std::max(std::abs(p.at("k1").get<double>()), std::abs(p.at("k2").get<double>()));
  if(derivatives_of_this_form) {
    // F is ~1e-16 at the points on the surface (the rounding of the reference point): compare
    // absolutely at the scale of |grad F| times the point's rounding (1e-9).
    EXPECT_NEAR(CGAL::to_double(g.value), p.at("F_value").get<double>(),
                1e-9 * p.at("abs_grad").get<double>());
    EXPECT_TRUE(near_matrix(g.gradient, json_vector(p.at("grad_F"))));
    EXPECT_TRUE(near_matrix(g.hessian, json_matrix<3, 3>(p.at("hessian_F"))));
    EXPECT_TRUE(near_scalar(CGAL::to_double(g.gradient_norm), p.at("abs_grad").get<double>(), 0));
  }
  EXPECT_TRUE(near_matrix(g.normal, json_vector(p.at("normal_outward"))));
  EXPECT_TRUE(near_matrix(g.geometry_tensor, json_matrix<3, 3>(p.at("geometry_tensor")), kscale));
  EXPECT_TRUE(near_scalar(CGAL::to_double(g.k1), p.at("k1").get<double>(), kscale));
  EXPECT_TRUE(near_scalar(CGAL::to_double(g.k2), p.at("k2").get<double>(), kscale));
  EXPECT_TRUE(near_scalar(CGAL::to_double(g.gaussian_curvature),
                          p.at("k1").get<double>() * p.at("k2").get<double>(), kscale * kscale));
  EXPECT_TRUE(near_scalar(CGAL::to_double(g.mean_curvature),
                          0.5 * (p.at("k1").get<double>() + p.at("k2").get<double>()), kscale));
  EXPECT_TRUE(near_scalar(CGAL::to_double(g.geometry_tensor.trace()), p.at("trace_T").get<double>(), kscale));
  // Frame and principal directions: orthonormal, tangent, eigenvectors of the geometry tensor.
  EXPECT_NEAR(CGAL::to_double(g.e1.dot(g.normal)), 0, 1e-14);
  EXPECT_NEAR(CGAL::to_double(g.e2.dot(g.e1)), 0, 1e-14);
  if(!g.umbilic) {
    EXPECT_TRUE(near_matrix(g.geometry_tensor * g.e1, g.k1 * g.e1, kscale));
    EXPECT_TRUE(near_matrix(g.geometry_tensor * g.e2, g.k2 * g.e2, kscale));
  }
  // The reference MV uses eps = min(s1, s2): normal factor 1.
  AG::Implicit_curvature_tensor_metric<Oracle> mv(o, FT(delta));
  mv.set_normal_factor(FT(1));
  EXPECT_TRUE(near_matrix(mv.tensor(x), json_matrix<3, 3>(p.at("MV_eps_equals_min_s"))));
  EXPECT_TRUE(near_matrix(mv(0u, x), json_matrix<3, 3>(p.at("MV_eps_equals_min_s"))));
}

TYPED_TEST(Implicit, ReferenceGeometry)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  const nlohmann::json& ig = ref.at("implicit_geometry");
  const double delta = ref.at("meta").at("delta").get<double>();
  // Sphere: the reference function is the signed distance R - |x|; the squared form has the same
  // level sets, hence the same normal, tensor, curvatures and MV (not the same derivatives).
  const FT R = ig.at("sphere").at("R").get<double>();
  const AG::Implicit_sphere<Traits> sd(Vector(0, 0, 0), R, AG::Implicit_function_form::SIGNED_DISTANCE);
  const AG::Implicit_sphere<Traits> sq(Vector(0, 0, 0), R);
  for(const nlohmann::json& p : ig.at("sphere").at("points")) {
    check_point(sd, p, delta, true);
    check_point(sq, p, delta, false);
  }
  // Torus: both forms with their own derivatives; the curvatures and MV of both are the reference's.
  const FT Rt = ig.at("torus").at("R").get<double>(), rt = ig.at("torus").at("r").get<double>();
  const AG::Implicit_torus<Traits> tf(Rt, rt, AG::Implicit_function_form::SQUARED);
  const AG::Implicit_torus<Traits> td(Rt, rt, AG::Implicit_function_form::SIGNED_DISTANCE);
  int n = 0;
  for(const nlohmann::json& pt : ig.at("torus").at("points")) {
    nlohmann::json a = pt.at("non_distance_f"), b = pt.at("signed_distance");
    a["name"] = pt.at("label").get<std::string>() + " (f)";
    b["name"] = pt.at("label").get<std::string>() + " (signed distance)";
    check_point(tf, a, delta, true);
    check_point(td, b, delta, true);
    // The expected meridian / parallel curvatures, and the two forms agree with each other.
    const Eigen::Vector3d xd = json_vector(a.at("point"));
    const auto g1 = AG::compute_implicit_geometry(tf, Vector(xd[0], xd[1], xd[2]));
    const auto g2 = AG::compute_implicit_geometry(td, Vector(xd[0], xd[1], xd[2]));
    EXPECT_NEAR(CGAL::to_double(g1.k1), CGAL::to_double(g2.k1), 1e-8);
    EXPECT_NEAR(CGAL::to_double(g1.k2), CGAL::to_double(g2.k2), 1e-8);
    ++n;
  }
  EXPECT_EQ(n, 6);
}

// The user functor: derivatives by nested AutoDiff equal the analytic ones (to rounding: AutoDiff
// is exact forward differentiation, no step), and supplied derivatives are used as is.
struct Torus_functor
{
  double R, r;
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const
  {
    using std::sqrt;
    const T q = sqrt(x * x + y * y) - R;
    return r * r - (q * q + z * z);
  }
};

struct Ellipsoid_functor
{
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const
  {
    return T(1) - x * x - T(4) * y * y - T(16) * z * z;  // semi-axes 1, 1/2, 1/4
  }
};

template <class FT>
struct Supplied_sphere
{
  typedef Eigen::Matrix<FT, 3, 1> V;
  typedef Eigen::Matrix<FT, 3, 3> M;
  mutable int calls = 0;
  FT operator()(const FT& x, const FT& y, const FT& z) const { return FT(1) - x * x - y * y - z * z; }
  void derivatives(const V& x, FT& f, V& g, M& H) const
  {
    ++calls;
    f = FT(1) - x.squaredNorm();
    g = FT(-2) * x;
    H = FT(-2) * M::Identity();
  }
};

TYPED_TEST(Implicit, FunctorOracles)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  typedef Eigen::Matrix<FT, 3, 3> Matrix;
  const AG::Implicit_torus<Traits> torus(2, 1);
  const auto box = torus.bounding_box();
  const auto ft = AG::make_implicit_surface<Traits>(Torus_functor{2, 1}, FT(0), box.first, box.second);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for(int i = 0; i < 50; ++i) {
    const Vector x(u(rng), u(rng), u(rng) / 3);
    FT f1, f2;
    Vector g1, g2;
    Matrix H1, H2;
    torus.derivatives(x, f1, g1, H1);
    ft.derivatives(x, f2, g2, H2);
    // Both are exact formulas evaluated in double: agreement to a few ulps of the largest entry
    // (the in-plane Hessian has a 1/rho term, up to ~10 at these points): 1e-12 relative.
    EXPECT_TRUE(std::abs(CGAL::to_double(f1 - f2)) <= 1e-12 * (1 + std::abs(CGAL::to_double(f1))));
    const double gs = CGAL::to_double(g1.template lpNorm<Eigen::Infinity>()) + 1;
    const double hs = CGAL::to_double(H1.template lpNorm<Eigen::Infinity>()) + 1;
    EXPECT_LE(CGAL::to_double((g1 - g2).template lpNorm<Eigen::Infinity>()), 1e-12 * gs);
    EXPECT_LE(CGAL::to_double((H1 - H2).template lpNorm<Eigen::Infinity>()), 1e-12 * hs);
  }
  // An ellipsoid functor against Implicit_ellipsoid: F differs by a constant factor only? No:
  // 1 - x^2 - 4y^2 - 16z^2 is exactly Implicit_ellipsoid(1, 1/2, 1/4)'s F (powers of two).
  const AG::Implicit_ellipsoid<Traits> ell(1, 0.5, 0.25);
  const auto eb = ell.bounding_box();
  const auto fe = AG::make_implicit_surface<Traits>(Ellipsoid_functor(), FT(0), eb.first, eb.second);
  const Vector x(0.3, -0.2, 0.1);
  const auto ga = AG::compute_implicit_geometry(ell, x), gb = AG::compute_implicit_geometry(fe, x);
  EXPECT_NEAR(CGAL::to_double(ga.k1), CGAL::to_double(gb.k1), 1e-13);  // same exact formula, rounding only
  EXPECT_NEAR(CGAL::to_double(ga.k2), CGAL::to_double(gb.k2), 1e-13);
  // Supplied derivatives are called (and not AutoDiff).
  Supplied_sphere<FT> s;
  const AG::Implicit_surface_from_functor<Traits, Supplied_sphere<FT>> os(s, FT(0), Vector(-2, -2, -2),
                                                                          Vector(2, 2, 2));
  const auto gs = AG::compute_implicit_geometry(os, Vector(0, 0.6, 0.8));
  EXPECT_EQ(os.functor().calls, 1);
  EXPECT_NEAR(CGAL::to_double(gs.k1), 1, 1e-15);  // sphere of radius 1: k = 1 to rounding
  EXPECT_NEAR(CGAL::to_double(gs.k2), 1, 1e-15);
  EXPECT_TRUE(gs.umbilic);
  // The iso-value shifts the surface: f = 1 - |x|^2 = 0.75 is the sphere of radius 1/2.
  const auto half = AG::make_implicit_surface<Traits>(Ellipsoid_functor(), FT(0.75), eb.first, eb.second);
  EXPECT_NEAR(CGAL::to_double(AG::compute_implicit_geometry(half, Vector(0.5, 0, 0)).value), 0, 1e-16);
}

// Closed form: at the vertex (a, 0, 0) of the ellipsoid the principal curvatures are a/b^2 and a/c^2,
// along y and z. Near an umbilic (b = c (1 + 1e-7)) the stable formula keeps the gap k1 - k2 to
// ~1e-8 of itself, where (T +- sqrt(2|G|^2 - T^2))/2 would lose about half the digits.
TYPED_TEST(Implicit, EllipsoidCurvaturesAndUmbilics)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  const AG::Implicit_ellipsoid<Traits> e(2, 1, 0.5);
  const auto g = AG::compute_implicit_geometry(e, Vector(2, 0, 0));
  EXPECT_TRUE(near_scalar(CGAL::to_double(g.k1), 2 / 0.25, 8));
  EXPECT_TRUE(near_scalar(CGAL::to_double(g.k2), 2 / 1.0, 8));
  EXPECT_NEAR(std::abs(CGAL::to_double(g.e1[2])), 1, 1e-12);  // k1 = a/c^2 along z
  EXPECT_NEAR(std::abs(CGAL::to_double(g.e2[1])), 1, 1e-12);
  EXPECT_FALSE(g.umbilic);

  const double b = 1, c = 1 + 1e-7;
  const AG::Implicit_ellipsoid<Traits> n(1, b, c);
  const auto gn = AG::compute_implicit_geometry(n, Vector(1, 0, 0));
  const double gap = 1 / (b * b) - 1 / (c * c);  // exact gap ~2e-7 (to the rounding of c)
  EXPECT_NEAR(CGAL::to_double(gn.k1 - gn.k2), gap, 1e-8 * gap);
  // Kindlmann's formula from the trace and the Frobenius norm, for comparison (not asserted beyond
  // showing that it is worse or equal).
  const double T = CGAL::to_double(gn.geometry_tensor.trace()), F = CGAL::to_double(gn.geometry_tensor.norm());
  const double kg = std::sqrt(std::max(0.0, 2 * F * F - T * T));
  EXPECT_GE(std::abs(kg - gap) + 1e-300, std::abs(CGAL::to_double(gn.k1 - gn.k2) - gap));
  // The exact sphere is umbilic.
  const AG::Implicit_ellipsoid<Traits> s(1, 1, 1);
  EXPECT_TRUE(AG::compute_implicit_geometry(s, Vector(0.6, 0, 0.8)).umbilic);
}

// ------------------------------------------------------------------ predicates

// Points exactly on the surface in binary: a nontrivial dyadic point on the UNIT sphere does not
// exist (x^2 + y^2 + z^2 = 4^k with integers forces all even, then descent), so the exact cases
// use the sphere of radius 5 with (3, 4, 0), (0, -3, 4), radius 3 with (1, 2, 2), the torus (2, 1)
// with (3, 0, 0) and (2, 0, 1), and the ellipsoid (2, 1, 0.5) with (1, 0.5, sqrt(1/8)) ... not exact;
// its vertices (2, 0, 0) and (0, 0, 0.5) are.
template <class K>
void check_predicates()
{
  typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
  typedef Traits::Vector<3> Vector;
  typedef typename K::Point_3 Point;
  typedef AG::Implicit_sphere<Traits> Sphere;
  const Sphere s5(Vector(0, 0, 0), 5), s3(Vector(0, 0, 0), 3), s1(Vector(0, 0, 0), 1);
  const Sphere s5d(Vector(0, 0, 0), 5, AG::Implicit_function_form::SIGNED_DISTANCE);
  AG::Side_of_implicit_surface_3<Sphere, K> side5(s5), side3(s3), side1(s1), side5d(s5d);
  const double tiny = std::nextafter(0.0, 1.0);  // the smallest subnormal
  EXPECT_EQ(side5(Point(3, 4, 0)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(side5(Point(0, -3, 4)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(side5d(Point(3, 4, 0)), CGAL::ON_ORIENTED_BOUNDARY);  // same sign for both forms
  EXPECT_EQ(side3(Point(1, 2, 2)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(side3(Point(-2, 1, -2)), CGAL::ON_ORIENTED_BOUNDARY);
  // One ulp away on either side: inside (positive) for the point moved inwards.
  EXPECT_EQ(side5(Point(std::nextafter(3.0, 0.0), 4, 0)), CGAL::ON_POSITIVE_SIDE);
  EXPECT_EQ(side5(Point(std::nextafter(3.0, 4.0), 4, 0)), CGAL::ON_NEGATIVE_SIDE);
  EXPECT_EQ(side3(Point(1, 2, std::nextafter(2.0, 0.0))), CGAL::ON_POSITIVE_SIDE);
  EXPECT_EQ(side3(Point(1, 2, std::nextafter(2.0, 3.0))), CGAL::ON_NEGATIVE_SIDE);
  // The double evaluation of 25 - (9 + 16 + z^2) gives exactly 0 (z^2 underflows): wrong. The
  // exact sign is negative (outside).
  EXPECT_EQ(25.0 - (9.0 + 16.0 + tiny * tiny), 0.0);
  EXPECT_EQ(side5(Point(3, 4, tiny)), CGAL::ON_NEGATIVE_SIDE);
  EXPECT_EQ(side5(Point(3, 4, 1e-200)), CGAL::ON_NEGATIVE_SIDE);
  // (0.6, 0.8, 0) in doubles is not on the unit sphere: 1 - (0.6^2 + 0.8^2) rounds to 0 in double
  // arithmetic, but the exact value for the doubles nearest to 0.6 and 0.8 is -4.4e-17 (outside).
  EXPECT_EQ(1.0 - (0.6 * 0.6 + 0.8 * 0.8), 0.0);
  EXPECT_EQ(side1(Point(0.6, 0.8, 0)), CGAL::ON_NEGATIVE_SIDE);
  EXPECT_EQ(side1.sign(Point(0.6, 0.8, 0)), CGAL::NEGATIVE);
  // Torus (2, 1): exact points on it, and one ulp off; the quartic decides.
  typedef AG::Implicit_torus<Traits> Torus;
  const Torus t(2, 1), td(2, 1, AG::Implicit_function_form::SIGNED_DISTANCE);
  AG::Side_of_implicit_surface_3<Torus, K> st(t), std_(td);
  EXPECT_EQ(st(Point(3, 0, 0)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(st(Point(0, -2, 1)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(st(Point(-1, 0, 0)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(std_(Point(0, 1, 0)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(st(Point(std::nextafter(3.0, 0.0), 0, 0)), CGAL::ON_POSITIVE_SIDE);
  EXPECT_EQ(st(Point(std::nextafter(3.0, 4.0), 0, 0)), CGAL::ON_NEGATIVE_SIDE);
  EXPECT_EQ(st(Point(2, 0, std::nextafter(1.0, 0.0))), CGAL::ON_POSITIVE_SIDE);
  EXPECT_EQ(st(Point(0, 0, 0)), CGAL::ON_NEGATIVE_SIDE);  // the hole
  EXPECT_EQ(st(Point(2, 0, 0)), CGAL::ON_POSITIVE_SIDE);  // the core circle
  // Ellipsoid vertices.
  typedef AG::Implicit_ellipsoid<Traits> Ell;
  AG::Side_of_implicit_surface_3<Ell, K> se(Ell(2, 1, 0.5));
  EXPECT_EQ(se(Point(2, 0, 0)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(se(Point(0, 0, -0.5)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(se(Point(0, std::nextafter(1.0, 0.0), 0)), CGAL::ON_POSITIVE_SIDE);

  // The filter decides random points alone: count the exact evaluations, and check the filtered
  // answers against the exact ones (an exact-only evaluation through CGAL::Exact_rational).
  side5.reset_statistics();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-6, 6);
  int disagreements = 0;
  for(int i = 0; i < 20000; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    const CGAL::Oriented_side r = side5(Point(x, y, z));
    const CGAL::Exact_rational X(x), Y(y), Z(z);
    const CGAL::Sign e = CGAL::sign(s5.evaluate<CGAL::Exact_rational>(X, Y, Z));
    disagreements += (int(r) != int(e));
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(side5.number_of_calls(), 20000u);
  // Random points are on the surface with probability 0: the interval evaluation (error ~1e-14
  // against |F| ~ 1..25) decides them all.
  EXPECT_EQ(side5.number_of_exact_evaluations(), 0u);
  // Points exactly on the surface whose evaluation is exact in double arithmetic give the point
  // interval [0, 0]: the filter certifies ZERO alone. Points whose interval straddles 0 need the
  // exact evaluation.
  side5.reset_statistics();
  for(int i = 0; i < 10; ++i) EXPECT_EQ(side5(Point(3, 4, 0)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(side5.number_of_exact_evaluations(), 0u);
  for(int i = 0; i < 10; ++i) EXPECT_EQ(side5(Point(3, 4, tiny)), CGAL::ON_NEGATIVE_SIDE);
  EXPECT_EQ(side5.number_of_exact_evaluations(), 10u);
}

TEST(ImplicitPredicates, SimpleCartesianDouble) { check_predicates<CGAL::Simple_cartesian<double>>(); }
TEST(ImplicitPredicates, Epick) { check_predicates<CGAL::Exact_predicates_inexact_constructions_kernel>(); }

TEST(ImplicitPredicates, Epeck)
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel K;
  check_predicates<K>();
  // With exact coordinates (3/5, 4/5, 0) IS on the unit sphere, and (3/5 + 1e-30, 4/5, 0) is not.
  typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
  typedef AG::Implicit_sphere<Traits> Sphere;
  const Sphere s1(Traits::Vector<3>(0, 0, 0), 1);
  AG::Side_of_implicit_surface_3<Sphere, K> side(s1);
  const K::FT x = K::FT(3) / K::FT(5), y = K::FT(4) / K::FT(5);
  EXPECT_EQ(side(K::Point_3(x, y, 0)), CGAL::ON_ORIENTED_BOUNDARY);
  EXPECT_EQ(side(K::Point_3(x + K::FT(1e-30), y, 0)), CGAL::ON_NEGATIVE_SIDE);
  EXPECT_EQ(side(K::Point_3(x - K::FT(1e-30), y, 0)), CGAL::ON_POSITIVE_SIDE);
  EXPECT_EQ(side.number_of_exact_evaluations(), 3u);  // the intervals of 3/5 contain the on-point
  // A constructed point: the midpoint of two exact points of the sphere of radius 5 is inside.
  const Sphere s5(Traits::Vector<3>(0, 0, 0), 5);
  AG::Side_of_implicit_surface_3<Sphere, K> side5(s5);
  EXPECT_EQ(side5(CGAL::midpoint(K::Point_3(3, 4, 0), K::Point_3(4, 3, 0))), CGAL::ON_POSITIVE_SIDE);
  AG_EXPECT_INVALID(side5(Traits::Vector<3>(nan_value, 0, 0)), "non-finite");
}

// ------------------------------------------------------------------ band and projection

// The issue's memory requirement: a 512^3 bounding grid (134 million slots) holds a thin band
// in memory proportional to the band. The sphere's shell of half-width 8 cells: its node count is
// the shell volume / dx^3 (boundary term ~ (R/dx)^1.5 ~ 1e4 against 8e6 nodes: 0.5%), the bricks
// that hold them store at most twice as many slots (the shell is 16 cells thick, bricks 8: about
// 1.7 observed), and a slot costs one byte of presence plus the brick tables.
TEST(ImplicitBand, Band512CubedIsProportionalToTheShell)
{
  typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
  const AG::Implicit_sphere<Traits> s(Eigen::Vector3d(0, 0, 0), 1.0, AG::Implicit_function_form::SIGNED_DISTANCE);
  AG::Implicit_band_statistics st;
  const auto band = AG::make_implicit_band(s, 512, AG::Implicit_band_options<double>(), &st);
  const double dx = band.spacing()[0], w = 8 * dx, ro = 1 + w, ri = 1 - w;
  const double expected = 4.0 / 3.0 * pi * (ro * ro * ro - ri * ri * ri) / (dx * dx * dx);
  std::cout << "[ figures  ] 512^3 band: " << band.number_of_nodes() << " nodes (shell volume / dx^3 = " << expected
            << "), " << band.number_of_slots() << " slots, built in " << st.seconds << " s\n";
  EXPECT_EQ(st.bounding_nodes, std::size_t(512) * 512 * 512);
  EXPECT_NEAR(double(band.number_of_nodes()), expected, 0.005 * expected);
  EXPECT_LE(band.number_of_slots(), 2 * band.number_of_nodes());
}

// Node count of the band |F| / |grad F| <= w around a sphere against the volume of the shell
// divided by dx^3. For the signed distance the shell is R +- w; for F = R^2 - r^2 it is
// sqrt(R^2 + w^2) +- w. Lattice points in a shell of radii ~R/dx = 100 cells: the count differs
// from volume / dx^3 by a boundary term of order (R/dx)^1.5 ~ 10^3 against ~2e6 nodes, so 0.5%
// is a safe bound (the observed difference is printed).
TYPED_TEST(Implicit, BandNodeCountAndCulling)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  typedef AG::Implicit_sphere<Traits> Sphere;
  const double R = 1.0;
  for(AG::Implicit_function_form form : {AG::Implicit_function_form::SIGNED_DISTANCE, AG::Implicit_function_form::SQUARED}) {
    const Sphere s(Vector(0.1, -0.05, 0.02), R, form);
    const int N = 251;
    AG::Implicit_band_statistics st;
    const auto band = AG::make_implicit_band(s, N, AG::Implicit_band_options<FT>(), &st);
    const double dx = CGAL::to_double(band.spacing()[0]);
    EXPECT_NEAR(dx, 2.5 * R / (N - 1), 1e-15);  // box [c - 1.25 R, c + 1.25 R]
    const double w = 8 * dx;
    double ri = R - w, ro = R + w;
    if(form == AG::Implicit_function_form::SQUARED) {
      ri = std::sqrt(R * R + w * w) - w;
      ro = std::sqrt(R * R + w * w) + w;
    }
    const double expected = 4.0 / 3.0 * pi * (ro * ro * ro - ri * ri * ri) / (dx * dx * dx);
    const double got = double(band.number_of_nodes());
    std::cout << "band around the sphere, N = " << N << ": " << got << " nodes, shell volume / dx^3 = " << expected
              << " (relative difference " << (got - expected) / expected << "); " << st.candidate_bricks << " of "
              << st.bricks << " bricks evaluated, " << st.evaluations << " evaluations, " << st.seconds << " s\n";
    EXPECT_NEAR(got, expected, 0.005 * expected);
    EXPECT_EQ(st.band_nodes, band.number_of_nodes());
    // Culling: the bricks evaluated node by node are at most 3 times those that hold band nodes
    // (the culling margin is about one brick on each side of a 2-brick-thick shell).
    std::cout << "  " << band.number_of_blocks() << " bricks hold band nodes\n";
    EXPECT_LE(st.candidate_bricks, 3 * band.number_of_blocks());
    // Every band node is within the band, and the culling loses no node: the same band without it.
    AG::Implicit_band_options<FT> full;
    full.lipschitz = std::numeric_limits<double>::infinity();
    const auto band_full = AG::make_implicit_band(s, 61, full);
    const auto band_cull = AG::make_implicit_band(s, 61);
    EXPECT_EQ(band_full.number_of_nodes(), band_cull.number_of_nodes());
  }
  // Torus and ellipsoid (squared forms, not distance functions): culling loses no node either.
  const AG::Implicit_torus<Traits> t(2, 0.5);
  const AG::Implicit_ellipsoid<Traits> e(1.5, 1, 0.4);
  AG::Implicit_band_options<FT> full;
  full.lipschitz = std::numeric_limits<double>::infinity();
  for(int N : {40, 97}) {
    EXPECT_EQ(AG::make_implicit_band(t, N).number_of_nodes(), AG::make_implicit_band(t, N, full).number_of_nodes());
    EXPECT_EQ(AG::make_implicit_band(e, N).number_of_nodes(), AG::make_implicit_band(e, N, full).number_of_nodes());
  }
  // The band nodes satisfy the band rule, and their metric MV is SPD (no Invalid_input).
  const auto bt = AG::make_implicit_band(t, 40);
  const double dx = CGAL::to_double(bt.spacing()[0]);
  for(std::size_t n = 0; n < bt.number_of_slots(); ++n)
    if(bt.is_node(typename AG::Regular_grid_3<Traits>::Node_index(n))) {
      const auto g = AG::compute_implicit_geometry(t, bt.coordinates(typename AG::Regular_grid_3<Traits>::Node_index(n)));
      ASSERT_LE(std::abs(CGAL::to_double(g.distance_estimate)), 8 * dx * (1 + 1e-12));
    }
}

// A binary phantom with sharp edges, as a skull-stripped scan: a ball and a thin slab, 100 inside
// and 0 outside.
double sharp_phantom(const Eigen::Vector3d& x)
{
  const bool ball = (x - Eigen::Vector3d(0.5, -0.3, 0.2)).norm() < 9.3;
  const bool slab = std::abs(x[2] + 2.1) < 1.4 && std::abs(x[0]) < 13.2 && std::abs(x[1]) < 11.7;
  return (ball || slab) ? 100.0 : 0.0;
}

// A sphere of radius 1 whose profile tanh(12 (1 - |x|)) is flat a few cells away from the surface.
struct Steep_sphere_functor
{
  template <class T>
  T operator()(const T& x, const T& y, const T& z) const
  {
    using std::sqrt;
    using std::tanh;
    return tanh(T(12) * (T(1) - sqrt(x * x + y * y + z * z)));
  }
};

// The bricks of `band`'s bounding grid that hold band nodes but that the rule "cull from the jet
// at the brick's center" (Taylor bound, factor 1.5: the culling before the fix) would skip.
template <class Oracle, class Grid>
int bricks_dropped_by_center_jet(const Oracle& oracle, const Grid& band)
{
  typedef typename Oracle::FT FT;
  typedef typename Oracle::Vector Vector;
  typedef typename Oracle::Matrix Matrix;
  const double dx = CGAL::to_double(band.spacing()[0]), w = 8 * dx, rb = std::sqrt(3.0) * 3.5 * dx;
  int dropped = 0;
  for(std::size_t b = 0; b < band.number_of_blocks(); ++b) {
    const auto i0 = band.grid_index(typename Grid::Node_index(b * Grid::block_size));
    Vector c;
    for(int a = 0; a < 3; ++a)
      c[a] = band.origin()[a] + FT(0.5 * (i0[a] + (std::min)(i0[a] + 7, band.sizes()[a] - 1))) * band.spacing()[a];
    FT f;
    Vector g;
    Matrix H;
    oracle.derivatives(c, f, g, H);
    const double bound = 1.5 * ((w + rb) * std::sqrt(CGAL::to_double(g.squaredNorm())) +
                                std::sqrt(CGAL::to_double(H.squaredNorm())) * (rb * rb / 2 + w * rb));
    if(std::abs(CGAL::to_double(f - oracle.iso_value())) > bound) ++dropped;
  }
  return dropped;
}

// The brick culling must lose no band node, also where the jet at a brick's center says nothing
// about the rest of the brick: sharp image edges (the B-spline oracle bounds f and |grad f| over
// each brick, exactly) and a steep analytic profile (the sign-change guard). Both bands apply the
// same rule to the same nodes, so they must be equal node for node (no tolerance). The old
// center-jet rule is shown to drop bricks of these bands, so the comparison can fail.
TYPED_TEST(Implicit, BandCullingKeepsSharpEdges)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  typedef AG::Regular_grid_3<Traits> Grid;
  AG::Implicit_band_options<FT> full;
  full.lipschitz = std::numeric_limits<double>::infinity();
  auto expect_same_band = [](const Grid& culled, const Grid& all) {
    ASSERT_EQ(culled.number_of_nodes(), all.number_of_nodes());
    std::size_t missing = 0;
    for(std::size_t n = 0; n < all.number_of_slots(); ++n)
      if(all.is_node(typename Grid::Node_index(n)) &&
         culled.node(all.grid_index(typename Grid::Node_index(n))) == Grid::null_node)
        ++missing;
    EXPECT_EQ(missing, 0u);
  };
  const auto image = AG::Volume_image<double, float>::sample(sharp_phantom, {{32, 30, 28}}, Eigen::Vector3d(1, 1, 1),
                                                             Eigen::Vector3d(-15.5, -14.5, -13.5));
  int dropped_total = 0;
  for(double sigma : {0.0, 1.0}) {
    AG::Bspline_volume_options bo;
    bo.smoothing_sigma = sigma;
    const AG::Bspline_volume_oracle<Traits> oracle(image, 50, bo);
    AG::Implicit_band_statistics sc;
    const Grid culled = AG::make_implicit_band(oracle, 80, AG::Implicit_band_options<FT>(), &sc);
    const Grid all = AG::make_implicit_band(oracle, 80, full);
    const int dropped = bricks_dropped_by_center_jet(oracle, all);
    std::cout << "sharp phantom, sigma " << sigma << ": " << all.number_of_nodes() << " band nodes, "
              << sc.candidate_bricks << " of " << sc.bricks << " bricks evaluated; the center-jet rule would drop "
              << dropped << " of the " << all.number_of_blocks() << " bricks with band nodes\n";
    EXPECT_LT(sc.candidate_bricks, sc.bricks);  // the culling does cull
    expect_same_band(culled, all);
    dropped_total += dropped;
  }
  EXPECT_GT(dropped_total, 0);
  // Analytic oracle without box bounds: the center-jet rule plus the sign-change guard.
  const auto steep = AG::make_implicit_surface<Traits>(Steep_sphere_functor(), FT(0), Vector(-1.6, -1.6, -1.6),
                                                       Vector(1.6, 1.6, 1.6));
  AG::Implicit_band_statistics ss;
  const Grid culled = AG::make_implicit_band(steep, 81, AG::Implicit_band_options<FT>(), &ss);
  const Grid all = AG::make_implicit_band(steep, 81, full);
  const int dropped = bricks_dropped_by_center_jet(steep, all);
  std::cout << "steep sphere: " << all.number_of_nodes() << " band nodes, " << ss.candidate_bricks << " of "
            << ss.bricks << " bricks evaluated; the center-jet rule would drop " << dropped << " bricks\n";
  EXPECT_LT(ss.candidate_bricks, ss.bricks);
  EXPECT_GT(dropped, 0);
  expect_same_band(culled, all);
}

TYPED_TEST(Implicit, ProjectionOntoIsoSurface)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  const AG::Implicit_sphere<Traits> s(Vector(0, 0, 0), 2);
  const Vector p = AG::project_onto_iso_surface(s, Vector(0.3, 0.4, 2.05));
  // Newton on R^2 - r^2 along the ray: converges quadratically to r = R; 4 ulps of R.
  EXPECT_NEAR(CGAL::to_double(p.norm()), 2, 1e-15 * 4);
  EXPECT_NEAR(CGAL::to_double(p[0] / p[1]), 0.75, 1e-14);  // stays on the ray (sphere: normal steps)
  const AG::Implicit_torus<Traits> t(2, 1);
  const Vector q = AG::project_onto_iso_surface(t, Vector(3.1, 0.2, 0.3));
  EXPECT_NEAR(CGAL::to_double(t.value(q)), 0, 1e-14);  // |F| at the rounding of r^2 - d^2 ~ 1
  // Bad input.
  AG_EXPECT_INVALID(AG::project_onto_iso_surface(s, Vector(0, 0, 0)), "gradient of the implicit function vanishes");
  AG_EXPECT_INVALID(AG::project_onto_iso_surface(s, Vector(0, 0, 1.0)), "is not near the surface");
  AG_EXPECT_INVALID(AG::project_onto_iso_surface(s, Vector(0, 0, 1.0), FT(0.5)), "(0, 0, 1)");
  EXPECT_NEAR(CGAL::to_double(AG::project_onto_iso_surface(s, Vector(0, 0, 1.0), FT(1.5)).norm()), 2, 1e-14);
  AG_EXPECT_INVALID(AG::project_onto_iso_surface(s, Vector(0, 0, 9)), "outside the bounding box");
  AG_EXPECT_INVALID(AG::project_onto_iso_surface(s, Vector(nan_value, 0, 0)), "non-finite");
}

// ------------------------------------------------------------------ solves on the band

// Sphere R = 2, delta = 0.1, p = 1: on the surface MV = s I (s = 1/(delta + 1/R)) and the distance
// is R * angle * sqrt(delta + 1/R) (closed_form_distances.sphere). The band solve (26 neighbours,
// default eps = 0.1 s, h = 8 cells) converges at first order (method notes, sections 3 and 5):
// the band error (paths through the inner level sets) and the grid error both scale with dx.
// Errors at 12 targets on the surface (angles 1.5 and 2.0 from a point source at a non-node point),
// interpolated trilinearly; the observed order of their mean over 3 grids must exceed 0.6
// (measured 0.75 and 0.81; the max error is noisier with the alignment of the grid: 0.98, 0.43). Closer to the source the error is larger but also first order: there the
// field has a kink across the surface (normal cost 1/sqrt(eps) = 3.5 per unit length) that the
// trilinear interpolation smears over a cell (measured +25% at angle 0.25 for N = 33, +16% at 97).
template <class Traits>
double sphere_band_error(int N, double* seconds, double* max_error)
{
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  typedef AG::Implicit_sphere<Traits> Sphere;
  typedef AG::Regular_grid_3<Traits> Grid;
  typedef AG::Implicit_curvature_tensor_metric<Sphere> Metric;
  const double R = 2, delta = 0.1;
  const Sphere s(Vector(0, 0, 0), R);
  const Grid band = AG::make_implicit_band(s, N);
  const Metric mv(s, delta);
  AG::Fast_iterative_method<Grid, Metric, CGAL::Sequential_tag> fim(band, mv);
  // A source given near the surface, projected onto it: at polar angle 0.3, azimuth 0.2.
  const Vector seed = AG::project_onto_iso_surface(s, Vector(1.02 * R * std::sin(0.3) * std::cos(0.2),
                                                             1.02 * R * std::sin(0.3) * std::sin(0.2), 1.02 * R * std::cos(0.3)));
  fim.add_source(seed);
  AG::Fim_options<FT> o;
  o.number_of_threads = 1;
  const auto field = fim.solve(o);
  *seconds = field.statistics().seconds;
  const Eigen::Vector3d n0 = Eigen::Vector3d(CGAL::to_double(seed[0]), CGAL::to_double(seed[1]), CGAL::to_double(seed[2])) / R;
  // An orthonormal tangent basis at the seed, and great circles through it.
  const Eigen::Vector3d a = n0.cross(Eigen::Vector3d(0, 0, 1)).normalized(), b = n0.cross(a);
  double err = 0, sum = 0;
  int count = 0;
  for(int dir = 0; dir < 6; ++dir)
    for(double angle : {1.5, 2.0}) {
      const double phi = dir * pi / 3 + 0.1;
      const Eigen::Vector3d t = std::cos(phi) * a + std::sin(phi) * b;
      const Eigen::Vector3d x = R * (std::cos(angle) * n0 + std::sin(angle) * t);
      const double exact = R * angle * std::sqrt(delta + 1 / R);
      const double g = CGAL::to_double(field.value_at(Vector(x[0], x[1], x[2])));
      err = std::max(err, std::abs(g - exact) / exact);
      sum += std::abs(g - exact) / exact;
      ++count;
    }
  *max_error = err;
  return sum / count;
}

TYPED_TEST(Implicit, SphereBandConvergence)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  // The closed form used below is the reference's (same R, delta, formula).
  const nlohmann::json& sp = ref.at("closed_form_distances").at("sphere");
  ASSERT_EQ(sp.at("R").get<double>(), 2.0);
  ASSERT_EQ(sp.at("delta").get<double>(), 0.1);
  const double r3 = sp.at("pairs").at(2).at("AG_MC").get<double>();
  EXPECT_NEAR(2 * 0.5 * std::sqrt(0.1 + 0.5), r3, 1e-9);
  const int Ns[3] = {33, 49, 73};
  double e[3], emax[3], sec[3];
  for(int i = 0; i < 3; ++i) {
    e[i] = sphere_band_error<Traits>(Ns[i], &sec[i], &emax[i]);
    std::cout << "sphere band N = " << Ns[i] << ": mean relative error " << e[i] << ", max " << emax[i] << " ("
              << sec[i] << " s)\n";
  }
  for(int i = 1; i < 3; ++i) {
    const double order = std::log(e[i - 1] / e[i]) / std::log(double(Ns[i] - 1) / double(Ns[i - 1] - 1));
    std::cout << "  observed order " << order << "\n";
    EXPECT_GT(order, 0.6);
  }
  // First order with the measured constant: mean 4.1%, max 5.8% at 14 cells per radius (N = 73).
  EXPECT_LT(e[2], 0.05);
  EXPECT_LT(emax[2], 0.07);
}

// Torus (2, 1): the meridian from the outer equator is a minimising AG geodesic of length
// r dv sqrt(delta + 1/r) (torus.meridian). The band error with eps = 0.1 s is positive and first
// order (sphere test above; method notes, section 3: +14% on a thin band), so: the values decrease
// from N = 61 to N = 91, and the first-order Richardson extrapolation (1.5 g91 - g61) / 0.5 matches
// the closed form to 3% (the extrapolation removes the C dx term, not the smaller O(dx^2) and
// interpolation terms; measured below 2%).
template <class Traits>
std::vector<double> torus_meridian_values(int N, const std::vector<double>& dvs)
{
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  typedef AG::Implicit_torus<Traits> Torus;
  typedef AG::Regular_grid_3<Traits> Grid;
  typedef AG::Implicit_curvature_tensor_metric<Torus> Metric;
  const double R = 2, r = 1, delta = 0.1;
  const Torus t(R, r, AG::Implicit_function_form::SIGNED_DISTANCE);
  const Grid band = AG::make_implicit_band(t, N);
  const Metric mv(t, delta);
  AG::Fast_iterative_method<Grid, Metric, CGAL::Sequential_tag> fim(band, mv);
  fim.add_source(Vector(R + r, 0, 0));
  AG::Fim_options<FT> o;
  o.number_of_threads = 1;
  const auto field = fim.solve(o);
  std::cout << "torus band N = " << N << ": " << band.number_of_nodes() << " nodes, " << field.statistics().seconds
            << " s\n";
  std::vector<double> g;
  for(double dv : dvs)
    g.push_back(CGAL::to_double(field.value_at(Vector(R + r * std::cos(dv), 0, r * std::sin(dv)))));
  return g;
}

TYPED_TEST(Implicit, TorusMeridian)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const nlohmann::json& tm = ref.at("torus");
  ASSERT_EQ(tm.at("R").get<double>(), 2.0);
  ASSERT_EQ(tm.at("r").get<double>(), 1.0);
  ASSERT_EQ(tm.at("delta").get<double>(), 0.1);
  std::vector<double> dvs, exact;
  for(const nlohmann::json& row : tm.at("meridian").at("values"))
    if(row.at("dv").get<double>() < 2) {  // pi/4 and pi/2 (beyond, the inner side: longer solves)
      dvs.push_back(row.at("dv").get<double>());
      exact.push_back(row.at("AG_MC").get<double>());
    }
  ASSERT_EQ(dvs.size(), 2u);
  const std::vector<double> g61 = torus_meridian_values<Traits>(61, dvs), g91 = torus_meridian_values<Traits>(91, dvs);
  for(std::size_t i = 0; i < dvs.size(); ++i) {
    const double extrapolated = (1.5 * g91[i] - g61[i]) / 0.5;
    std::cout << "  meridian dv = " << dvs[i] << ": " << g61[i] << " (N = 61), " << g91[i] << " (N = 91), extrapolated "
              << extrapolated << ", exact " << exact[i] << "\n";
    EXPECT_LT(g91[i], g61[i]);
    EXPECT_GT(g91[i], exact[i]);
    EXPECT_NEAR(extrapolated, exact[i], 0.03 * exact[i]);
  }
}

// ------------------------------------------------------------------ bad input

TYPED_TEST(Implicit, InvalidInput)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  typedef AG::Implicit_sphere<Traits> Sphere;
  const Sphere s(Vector(0, 0, 0), 1);
  AG_EXPECT_INVALID(Sphere(Vector(0, 0, 0), FT(-1)), "radius R = -1");
  AG_EXPECT_INVALID(Sphere(Vector(0, 0, 0), FT(nan_value)), "radius R = nan");
  AG_EXPECT_INVALID(AG::Implicit_torus<Traits>(FT(1), FT(2)), "must be below the major radius");
  AG_EXPECT_INVALID(AG::Implicit_ellipsoid<Traits>(FT(1), FT(0), FT(1)), "semi-axis b = 0");
  AG_EXPECT_INVALID(AG::make_implicit_surface<Traits>(Ellipsoid_functor(), FT(0), Vector(0, 0, 0), Vector(1, -1, 1)),
                    "bounding box axis 1");
  // Zero gradient: the geometry names the point.
  AG_EXPECT_INVALID(AG::compute_implicit_geometry(s, Vector(0, 0, 0)), "gradient of the implicit function is zero at (0, 0, 0)");
  // Metric parameters.
  typedef AG::Implicit_curvature_tensor_metric<Sphere> Metric;
  AG_EXPECT_INVALID(Metric(s, FT(nan_value)), "delta = nan");
  AG_EXPECT_INVALID(Metric(s, FT(0)), "delta = 0");
  AG_EXPECT_INVALID(Metric(s, FT(0.1), FT(-2)), "exponent p = -2");
  Metric m(s, FT(0.1));
  AG_EXPECT_INVALID(m.set_normal_factor(FT(nan_value)), "normal factor = nan");
  AG_EXPECT_INVALID(m.set_normal_speed(FT(0)), "normal speed eps = 0");
  // Relative delta: delta / diagonal (the box of the unit sphere has side 2.5).
  const Metric rel(s, FT(1), FT(1), AG::Delta_scale::RELATIVE_TO_DIAGONAL);
  EXPECT_NEAR(CGAL::to_double(rel.delta()), 1 / (2.5 * std::sqrt(3.0)), 1e-15);
  // Absolute eps and exponent 2: MV = s^2 on the tangent plane of the unit sphere, eps on the normal.
  Metric m2(s, FT(0.1), FT(2));
  m2.set_normal_speed(FT(0.25));
  const auto M = m2.tensor(Vector(0, 0, 1));
  EXPECT_NEAR(CGAL::to_double(M(0, 0)), 1 / (1.1 * 1.1), 1e-15);
  EXPECT_NEAR(CGAL::to_double(M(2, 2)), 0.25, 1e-15);
  // The default normal factor, 0.1 min(s1, s2).
  EXPECT_NEAR(CGAL::to_double(m.tensor(Vector(0, 0, 1))(2, 2)), 0.1 / 1.1, 1e-15);
  // Band: empty (the iso-surface misses the box), bad N and h.
  const auto far = AG::make_implicit_surface<Traits>(Ellipsoid_functor(), FT(0), Vector(2, 2, 2), Vector(3, 3, 3));
  AG_EXPECT_INVALID(AG::make_implicit_band(far, 20), "is empty");
  AG_EXPECT_INVALID(AG::make_implicit_band(s, 2), "N = 2");
  AG::Implicit_band_options<FT> bad;
  bad.half_width = FT(nan_value);
  AG_EXPECT_INVALID(AG::make_implicit_band(s, 20, bad), "half-width h = nan");
  // A seed far from the surface is rejected before it is used as a source.
  // (Newton from r = 0.7 on the unit sphere converges to r = 1, 0.3 away; the default limit is 5% of
  // the box diagonal 2.5 sqrt(3), 0.217.)
  AG_EXPECT_INVALID(AG::project_onto_iso_surface(s, Vector(0, 0, 0.7)), "not near the surface");
  // Close to the center, Newton's first step leaves the box.
  AG_EXPECT_INVALID(AG::project_onto_iso_surface(s, Vector(0.01, 0.02, 0.1)), "left the bounding box");
}

} // namespace
