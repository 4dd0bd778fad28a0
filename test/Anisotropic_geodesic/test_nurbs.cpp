// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of Nurbs_surface and read_nurbs_control_net(): a uniform cubic net written as a NURBS
// against Bspline_surface (another basis code); the exact rational torus and sphere of
// examples/Anisotropic_geodesic/data against the analytic surfaces (points, principal
// curvatures, jets against finite differences) and their MC distances against the closed forms
// of shared/reference/reference_cases.json; the rejection of bad files and nets.

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Bspline_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Nurbs_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <CGAL/Simple_cartesian.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Nurbs_surface<Traits> Nurbs;
typedef AG::Regular_grid_2<Traits> Grid;
typedef Grid::Coordinates UV;
typedef Eigen::Vector3d V3;

const double pi = 3.14159265358979323846;
const double eps = std::numeric_limits<double>::epsilon();

std::string data_file(const std::string& name)
{
  return std::string(AG_SOURCE_DIR) + "/examples/Anisotropic_geodesic/data/" + name;
}

template <class Jet>
std::vector<V3> jet_vectors(const Jet& j)
{
  return {j.S, j.S_u, j.S_v, j.S_uu, j.S_uv, j.S_vv};
}

// The largest entry-wise difference of two jets.
template <class J1, class J2>
double jet_difference(const J1& a, const J2& b)
{
  const std::vector<V3> x = jet_vectors(a), y = jet_vectors(b);
  double d = 0;
  for(std::size_t k = 0; k < x.size(); ++k) d = std::max(d, (x[k] - y[k]).lpNorm<Eigen::Infinity>());
  return d;
}

// The jet against central differences of point() with step h; d3, d4 bound the third and fourth
// partial derivatives, s_max |S|. Taylor's theorem gives the truncation errors h^2 d3 / 6 (first
// derivatives), h^2 d4 / 12 (pure second), h^2 d4 / 3 (mixed), rounding eps s_max / h and
// 4 eps s_max / h^2; the tolerance is twice their sum.
template <class S>
void expect_jet_matches_finite_differences(const S& s, double u, double v, double h, double d3, double d4,
                                           double s_max)
{
  SCOPED_TRACE("(u, v) = (" + std::to_string(u) + ", " + std::to_string(v) + ")");
  auto P = [&](double a, double b) { return V3(s.point(a, b).x(), s.point(a, b).y(), s.point(a, b).z()); };
  const auto jet = s.jet(u, v);
  const std::vector<V3> j = jet_vectors(jet);
  const V3 c = P(u, v);
  auto err = [](const V3& a, const V3& b) { return (a - b).lpNorm<Eigen::Infinity>(); };
  const double t1 = 2 * (h * h * d3 / 6 + eps * s_max / h), t2 = 2 * (h * h * d4 / 12 + 4 * eps * s_max / (h * h));
  const double t12 = 2 * (h * h * d4 / 3 + eps * s_max / (h * h));
  EXPECT_LE(err(j[1], (P(u + h, v) - P(u - h, v)) / (2 * h)), t1);
  EXPECT_LE(err(j[2], (P(u, v + h) - P(u, v - h)) / (2 * h)), t1);
  EXPECT_LE(err(j[3], (P(u + h, v) - 2 * c + P(u - h, v)) / (h * h)), t2);
  EXPECT_LE(err(j[5], (P(u, v + h) - 2 * c + P(u, v - h)) / (h * h)), t2);
  EXPECT_LE(err(j[4], (P(u + h, v + h) - P(u + h, v - h) - P(u - h, v + h) + P(u - h, v - h)) / (4 * h * h)), t12);
}

// ------------------------------------------------- a uniform cubic net as a NURBS

// Bspline_surface's basis is B3(u - i) (centred at i); the NURBS basis N_{i,3} over the knots
// t_k = k - 2 is the same function, so the two surfaces agree over [1, n - 2] (open axis); a
// periodic axis of n points is the open NURBS of the n + 3 points P_0 .. P_{n-1}, P_0, P_1, P_2
// (over [1, n + 1], one period).
TEST(Nurbs, UniformCubicNetEqualsBsplineSurface)
{
  const int nu = 7, nv = 6;
  for(bool periodic_u : {false, true}) {
    SCOPED_TRACE(periodic_u ? "periodic u" : "open u");
    AG::Bspline_control_net<Traits> b;
    b.number_of_u = nu;
    b.number_of_v = nv;
    b.periodic_u = periodic_u;
    auto P = [](int i, int j) {
      return Traits::Point_3(i + 0.3 * std::sin(1.7 * j), j + 0.2 * std::cos(2.3 * i), std::sin(i + 0.5 * j));
    };
    for(int j = 0; j < nv; ++j)
      for(int i = 0; i < nu; ++i) b.points.push_back(P(i, j));
    const AG::Bspline_surface<Traits> bs(b);
    AG::Nurbs_control_net<Traits> n;
    n.degree_u = n.degree_v = 3;
    n.number_of_u = periodic_u ? nu + 3 : nu;
    n.number_of_v = nv;
    n.periodic_u = periodic_u;
    for(int k = 0; k < n.number_of_u + 4; ++k) n.knots_u.push_back(k - 2);
    for(int k = 0; k < nv + 4; ++k) n.knots_v.push_back(k - 2);
    for(int i = 0; i < n.number_of_u; ++i)
      for(int j = 0; j < nv; ++j) {
        n.points.push_back(P(i % nu, j));
        n.weights.push_back(1);
      }
    const Nurbs ns(n);
    EXPECT_EQ(ns.u_min(), 1);
    EXPECT_EQ(ns.u_max(), periodic_u ? nu + 1 : nu - 2);
    EXPECT_EQ(ns.is_periodic(0), periodic_u);
    EXPECT_FALSE(ns.has_poles(0));
    // Both sum 16 products of the same size (coordinates ~ 7, basis <= 2/3, derivatives <= 2):
    // rounding only, 1e-13.
    for(double u : {1.0, 1.25, 2.5, 3.0, 4.75, 5.0})
      for(double v : {1.0, 1.5, 2.0, 3.99}) {
        EXPECT_LE(jet_difference(ns.jet(u, v), bs.jet(u, v)), 1e-13) << u << " " << v;
        if(periodic_u) {
          EXPECT_LE(jet_difference(ns.jet(u - nu, v), bs.jet(u, v)), 1e-12);
        }
      }
  }
}

// ------------------------------------------------- the exact rational torus

TEST(Nurbs, RationalTorusIsTheTorus)
{
  const Nurbs s(data_file("nurbs_torus.txt"));
  const double R = 2, r = 1;
  const AG::Torus<Traits> torus(R, r);
  EXPECT_TRUE(s.is_periodic(0));
  EXPECT_TRUE(s.is_periodic(1));
  EXPECT_EQ(s.period(0), 1);
  EXPECT_FALSE(s.has_poles(0) || s.has_poles(1));
  int checked = 0;
  // Samples over the whole square, the double knots 1/4, 1/2, 3/4 (where the second
  // derivatives of the parameterization jump) and the seam 0 included.
  for(int iu = 0; iu < 24; ++iu)
    for(int iv = 0; iv < 20; ++iv) {
      const double tu = iu / 24., tv = iv / 20.;
      const auto p = s.point(tu, tv);
      const double rho = std::hypot(p.x(), p.y());
      const double a = std::atan2(p.y(), p.x()), b = std::atan2(p.z(), rho - R);
      // On the torus to rounding (coordinates <= 3): 1e-14.
      EXPECT_LE((V3(p.x(), p.y(), p.z()) - V3(torus.point(a, b).x(), torus.point(a, b).y(), torus.point(a, b).z())).norm(),
                1e-14);
      const auto g = AG::compute_parametric_geometry(s, tu, tv);
      const auto e = AG::compute_parametric_geometry(torus, a, b);
      // Principal curvatures (1 / r and cos b / (R + r cos b)) from exact derivatives: rounding
      // of the quotient rule and the 2 x 2 eigenproblem, 1e-12.
      EXPECT_NEAR(g.k1, e.k1, 1e-12) << tu << " " << tv;
      EXPECT_NEAR(g.k2, e.k2, 1e-12) << tu << " " << tv;
      EXPECT_LE((g.normal - e.normal).norm(), 1e-12);
      ++checked;
    }
  EXPECT_EQ(checked, 24 * 20);
  // The jet against finite differences inside spans (farther than h from the knots). Bounds from
  // the rational quarter circle over a parameter quarter (measured with a computer algebra
  // system: |C'''| <= 437, |C''''| <= 5788, |C'| <= 6.7, |C''| <= 44 for the unit circle) times
  // the radius 3: d3 = 3 * 437, d4 = 3 * 5788 (the mixed ones are smaller products).
  for(double tu : {0.1, 0.37, 0.6, 0.91})
    for(double tv : {0.05, 0.3, 0.55, 0.8}) expect_jet_matches_finite_differences(s, tu, tv, 1e-4, 1311, 17364, 3);
  // Periodic in both parameters: any value is reduced (to rounding of the reduction).
  EXPECT_LE(jet_difference(s.jet(0.3 + 5, -0.7), s.jet(0.3, 0.3)), 1e-11);
}

TEST(Nurbs, RationalSphereHasPolesAndUnitCurvature)
{
  const Nurbs s(data_file("nurbs_sphere.txt"));
  EXPECT_FALSE(s.is_periodic(0));
  EXPECT_TRUE(s.is_periodic(1));
  EXPECT_TRUE(s.has_poles(0));
  EXPECT_FALSE(s.has_poles(1));
  EXPECT_EQ(s.u_min(), 0);
  EXPECT_EQ(s.u_max(), 1);
  for(int iu = 0; iu < 16; ++iu)
    for(int iv = 0; iv < 12; ++iv) {
      const double tu = 1. / 64 + iu / 16., tv = iv / 12.;
      const auto p = s.point(tu, tv);
      EXPECT_NEAR(std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()), 1, 1e-15);
      const auto g = AG::compute_parametric_geometry(s, tu, tv);
      // Umbilic everywhere: both principal curvatures 1 in magnitude, rounding only.
      EXPECT_NEAR(std::abs(g.k1), 1, 1e-12) << tu << " " << tv;
      EXPECT_NEAR(std::abs(g.k2), 1, 1e-12) << tu << " " << tv;
      // u runs from the north pole: z decreases, as the analytic Sphere's theta.
      EXPECT_NEAR(std::abs(g.normal.dot(V3(p.x(), p.y(), p.z()))), 1, 1e-12);
    }
  // The poles: the grid is staggered there, half a cell away (as for Sphere).
  const Grid grid = AG::make_parameter_grid(s, 32, 64);
  EXPECT_TRUE(grid.has_poles());
}

// ------------------------------------------------- MC distances against closed forms

AG::Distance_field<Grid> solve_from(const Grid& grid, const AG::Curvature_tensor_metric<Nurbs>& metric, const UV& seed)
{
  AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<Nurbs>> fim(grid, metric);
  fim.add_source(seed);
  return fim.solve();
}

// The rational circle's parameter of the angle a (in [0, 2 pi)): the angle of point(t) grows
// with t, so bisection on it (60 halvings, to rounding).
double circle_parameter(const std::function<double(double)>& angle_of, double a)
{
  double lo = 0, hi = 1;
  for(int k = 0; k < 60; ++k) {
    const double mid = (lo + hi) / 2;
    (angle_of(mid) < a ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

double angle_in_0_2pi(double y, double x)
{
  const double a = std::atan2(y, x);
  return a < 0 ? a + 2 * pi : a;
}

// The torus (2, 1) of the reference file with MC: meridian and outer-equator distances (closed
// forms), measured between the same 3D points on the NURBS chart.
TEST(Nurbs, TorusMCDistancesMatchClosedForms)
{
  AG_REQUIRE_REFERENCE();
  const auto& tor = ref["torus"];
  ASSERT_EQ(tor["R"].get<double>(), 2.0);
  ASSERT_EQ(tor["r"].get<double>(), 1.0);
  const double delta = tor["delta"];
  const Nurbs s(data_file("nurbs_torus.txt"));
  const AG::Curvature_tensor_metric<Nurbs> mc(s, delta);
  const Grid grid = AG::make_parameter_grid(s, 256, 128);
  auto tu_of = [&](double a) {
    return circle_parameter([&](double t) { return angle_in_0_2pi(s.point(t, 0).y(), s.point(t, 0).x()); }, a);
  };
  auto tv_of = [&](double b) {
    return circle_parameter(
        [&](double t) {
          const auto p = s.point(0, t);
          return angle_in_0_2pi(p.z(), p.x() - 2);
        },
        b);
  };
  int checked = 0;
  {
    const UV from(tu_of(0.3), tv_of(0.2));
    const auto field = solve_from(grid, mc, from);
    for(const auto& v : tor["meridian"]["values"]) {
      const double b = 0.2 + v["dv"].get<double>();
      if(b >= 2 * pi - 1e-9) continue;
      const double d = field.value_at(UV(tu_of(0.3), tv_of(b))), exact = v["AG_MC"];
      // First order on 256 x 128 cells: measured at most 0.7% off (the analytic chart's test allows 3%).
      EXPECT_NEAR(d, exact, 0.015 * exact) << "meridian dv = " << v["dv"];
      ++checked;
    }
  }
  {
    const UV from(tu_of(0), tv_of(0));
    const auto field = solve_from(grid, mc, from);
    for(const auto& v : tor["outer_equator"]["safe_values"]) {
      if(v["du"].get<double>() > 1.9) continue;
      const double d = field.value_at(UV(tu_of(v["du"].get<double>()), tv_of(0))), exact = v["AG_MC"];
      EXPECT_NEAR(d, exact, 0.015 * exact) << "outer equator du = " << v["du"];
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);
}

// The unit sphere: MC is (delta + 1) times the 3D metric, so the distance is sqrt(delta + 1)
// times the great-circle angle; meridian pairs and one over the pole.
TEST(Nurbs, SphereMCDistancesMatchClosedForm)
{
  const double delta = 0.1;
  const Nurbs s(data_file("nurbs_sphere.txt"));
  const AG::Curvature_tensor_metric<Nurbs> mc(s, delta);
  const Grid grid = AG::make_parameter_grid(s, 128, 256);
  // The meridian parameter of the polar angle theta: z = cos theta decreases with t.
  auto tu_of = [&](double theta) {
    return circle_parameter([&](double t) { return std::acos(std::max(-1., std::min(1., s.point(t, 0).z()))); }, theta);
  };
  const UV from(tu_of(0.6), 0.0);
  const auto field = solve_from(grid, mc, from);
  int checked = 0;
  for(double theta : {1.0, 1.6, 2.4}) {
    const double exact = std::sqrt(delta + 1) * (theta - 0.6);
    // First order, 128 cells along a meridian of length pi: measured at most 0.2% off.
    EXPECT_NEAR(field.value_at(UV(tu_of(theta), 0.0)), exact, 0.01 * exact) << "theta = " << theta;
    ++checked;
  }
  // Over the north pole to the meridian half a turn around (v = 1/2 is the opposite direction).
  const double over_pole = std::sqrt(delta + 1) * (0.6 + 0.4);
  EXPECT_NEAR(field.value_at(UV(tu_of(0.4), 0.5)), over_pole, 0.01 * over_pole);
  EXPECT_EQ(checked, 3);
}

// ------------------------------------------------- bad input

std::string read_error(const std::string& text)
{
  std::istringstream in(text);
  return ag_test::thrown_message([&] { AG::read_nurbs_control_net<Traits>(in, "net.txt"); });
}

std::string small_net(const std::string& header, const std::string& ku, const std::string& kv, const std::string& last)
{
  std::string s = header + "\n" + ku + "\n" + kv + "\n";
  for(int k = 0; k < 3; ++k) s += std::to_string(k) + " 0 0 1\n";
  return s + last + "\n";
}

TEST(Nurbs, ReaderAndConstructorErrors)
{
  const std::string good_u = "0 0 1 1", good_v = "0 0 1 1";
  EXPECT_EQ(read_error(small_net("nurbs 1 1 2 2", good_u, good_v, "1 1 0 1")), "<no exception>");
  EXPECT_NE(read_error("").find("no header"), std::string::npos);
  EXPECT_NE(read_error("bspline 3 4 4").find("expected the header"), std::string::npos);
  EXPECT_NE(read_error("nurbs 0 1 2 2").find("DEG_U = 0 must be in 1..10"), std::string::npos);
  EXPECT_NE(read_error("nurbs 2 1 2 2").find("NU = 2 must be more than DEG_U = 2"), std::string::npos);
  EXPECT_NE(read_error("nurbs 1 1 2 2 2").find("periodicity flag of u must be 0 or 1, got 2"), std::string::npos);
  EXPECT_NE(read_error("nurbs 1 1 2 2\n0 0 1\n").find("net.txt:2: expected the 4 knots along u"), std::string::npos);
  EXPECT_NE(read_error("nurbs 1 1 2 2\n0 1 0.5 1\n").find("knot 2 along u = 0.5 is smaller"), std::string::npos);
  EXPECT_NE(read_error("nurbs 1 1 2 2\n0 0 nan 1\n").find("knot 2 along u = 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(read_error("nurbs 1 1 2 2\n0 0 1 1\n").find("knot vector along v is missing"), std::string::npos);
  EXPECT_NE(read_error(small_net("nurbs 1 1 2 2", good_u, good_v, "1 1 0 0")).find("net.txt:7: weight w = 0 must be positive"),
            std::string::npos);
  EXPECT_NE(read_error(small_net("nurbs 1 1 2 2", good_u, good_v, "1 1 inf 1")).find("z = 'inf' is not a finite number"),
            std::string::npos);
  EXPECT_NE(read_error(small_net("nurbs 1 1 2 2", good_u, good_v, "1 1 0")).find("expected 'x y z w'"), std::string::npos);
  EXPECT_NE(read_error(small_net("nurbs 1 1 2 2", good_u, good_v, "1 1 0 1\n2 2 2 1")).find("more than NU * NV = 4"),
            std::string::npos);
  EXPECT_NE(read_error("nurbs 1 1 2 2\n0 0 1 1\n0 0 1 1\n0 0 0 1\n").find("expected NU * NV = 4 control points, found 1"),
            std::string::npos);
  AG_EXPECT_INVALID(AG::read_nurbs_control_net<Traits>(std::string("/nonexistent/n.txt")), "/nonexistent/n.txt");

  std::istringstream in(small_net("nurbs 1 1 2 2", good_u, good_v, "1 1 0 1"));
  const AG::Nurbs_control_net<Traits> net = AG::read_nurbs_control_net<Traits>(in);
  EXPECT_NO_THROW(Nurbs{net});
  auto bad = net;
  bad.knots_u = {0, 1, 1, 1};
  AG_EXPECT_INVALID(Nurbs{bad}, "the parameter interval [knot 1, knot 2] along u is empty");
  bad = net;
  bad.weights[2] = -1;
  AG_EXPECT_INVALID(Nurbs{bad}, "control point 2 (i = 1, j = 0) has the weight -1");
  bad = net;
  bad.points.pop_back();
  AG_EXPECT_INVALID(Nurbs{bad}, "the net has 3 points and 4 weights");
  bad = net;
  bad.periodic_u = true;
  AG_EXPECT_INVALID(Nurbs{bad}, "marked periodic along u but does not close");
  // A quadratic with a triple interior knot breaks the surface there.
  AG::Nurbs_control_net<Traits> q;
  q.degree_u = 2;
  q.degree_v = 1;
  q.number_of_u = 6;
  q.number_of_v = 2;
  q.knots_u = {0, 0, 0, 1, 1, 1, 2, 2, 2};
  q.knots_v = {0, 0, 1, 1};
  for(int k = 0; k < 12; ++k) {
    q.points.push_back(Traits::Point_3(k / 2, k % 2, 0));
    q.weights.push_back(1);
  }
  AG_EXPECT_INVALID(Nurbs{q}, "the interior knot 1 along u has multiplicity 3, more than the degree 2");
}

} // namespace
