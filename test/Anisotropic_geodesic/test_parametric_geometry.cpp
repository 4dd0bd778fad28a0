// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the parametric-surface groundwork: the models of ParametricSurface_3 (their exact
// jets), the differential geometry computed from a jet (normal, J, G, B, W, K, H, k1, k2,
// principal directions), and the curvature metric MC in parameter coordinates, against
// shared/reference/reference_cases.json (parametric_geometry); the metric as a TensorField of
// the solver (regression_grids.torus_param_24x12_periodic); and the rejection of bad input.
//
// Every numeric comparison states beside it why its tolerance is what it is.

// The package header comes first: the new headers must compile beside every existing one.
#include <CGAL/Anisotropic_geodesic.h>

#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>


namespace {

namespace AG = CGAL::Anisotropic_geodesic;

const double pi = 3.14159265358979323846;
const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

// Reference values are exact (symbolic) values rounded to 10 significant digits, and so are the
// (u, v) inputs: analytic derivatives must match to a relative 1e-8 (meta.tolerance_rationale).
const double rel_tol = 1e-8;

// ------------------------------------------------------------------ reference file



template <int R, int C>
Eigen::Matrix<double, R, C> json_matrix(const nlohmann::json& j)
{
  Eigen::Matrix<double, R, C> m;
  for(int a = 0; a < R; ++a)
    for(int b = 0; b < C; ++b)
      m(a, b) = j.at(a).at(b).get<double>();
  return m;
}

template <int D>
Eigen::Matrix<double, D, 1> json_vector(const nlohmann::json& j)
{
  Eigen::Matrix<double, D, 1> v;
  for(int a = 0; a < D; ++a) v[a] = j.at(a).get<double>();
  return v;
}

// Entry-wise |a - b| <= rel_tol * max(|b_ij|, scale), scale the largest entry of b: the generator
// rounded values like 5.6e-17 (the round-off of a zero entry) to 10 digits, and those entries are
// noise at the scale of the matrix, not values to match relatively.
template <class A, class B>
::testing::AssertionResult near_matrix(const A& a, const B& b, double floor = 0)
{
  double scale = floor;
  for(int i = 0; i < b.rows(); ++i)
    for(int j = 0; j < b.cols(); ++j) scale = std::max(scale, std::abs(double(b(i, j))));
  if(scale == 0) scale = 1; // an all-zero reference: compare absolutely
  for(int i = 0; i < b.rows(); ++i)
    for(int j = 0; j < b.cols(); ++j) {
      const double x = CGAL::to_double(a(i, j)), y = double(b(i, j));
      if(!(std::abs(x - y) <= rel_tol * std::max(std::abs(y), scale)))
        return ::testing::AssertionFailure() << "entry (" << i << ", " << j << "): " << x << " vs reference " << y
                                             << "\ncomputed:\n" << a << "\nreference:\n" << b;
    }
  return ::testing::AssertionSuccess();
}

// Unit vectors equal up to sign: a principal direction has no orientation.
template <class A, class B>
::testing::AssertionResult same_axis(const A& a, const B& b)
{
  Eigen::VectorXd x(a.size()), y(b.size());
  for(int i = 0; i < a.size(); ++i) { x[i] = CGAL::to_double(a[i]); y[i] = b[i]; }
  const double s = x.dot(y) >= 0 ? 1 : -1;
  // Directions are as accurate as the curvature gap allows; the reference points are far from
  // umbilics (gap >= 0.5), so the rounding of (u, v) moves them by ~1e-10 only.
  if((x - s * y).norm() <= 1e-8 * std::max(1.0, y.norm())) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "direction " << x.transpose() << " vs reference " << y.transpose();
}

// The JSON's curvature scale at a point, the floor of scalar comparisons (H = -1.1e-16 at the
// inner equator of the torus is round-off at the scale of k ~ 1).
double curvature_scale(const nlohmann::json& p)
{
  return std::max({std::abs(p.at("k1").get<double>()), std::abs(p.at("k2").get<double>()), 1e-300});
}

template <class FT>
::testing::AssertionResult near_scalar(const FT& a, double b, double scale)
{
  const double x = CGAL::to_double(a);
  if(std::abs(x - b) <= rel_tol * std::max(std::abs(b), scale)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << x << " vs reference " << b;
}



// ------------------------------------------------------------------ the typed test

template <class K>
class ParametricGeometry : public ::testing::Test
{
};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel>
  Kernels;
TYPED_TEST_SUITE(ParametricGeometry, Kernels);

// Checks every reference point of one surface entry of parametric_geometry.
template <class Surface>
void check_surface_entry(const Surface& s, const nlohmann::json& entry, double delta)
{
  typedef typename Surface::FT FT;
  typedef typename Surface::Traits Traits;
  typedef Eigen::Matrix<FT, 2, 1> Coordinates;
  for(const nlohmann::json& p : entry.at("points")) {
    const std::string name = p.at("name").get<std::string>();
    SCOPED_TRACE(name);
    const FT u = p.at("uv").at(0).get<double>(), v = p.at("uv").at(1).get<double>();
    const double ks = curvature_scale(p);

    // The jet and the point.
    const typename Surface::Point_3 q = s.point(u, v);
    const Eigen::Vector3d q_ref = json_vector<3>(p.at("point"));
    Eigen::Matrix<double, 3, 1> qd(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    EXPECT_TRUE(near_matrix(qd, q_ref));

    const AG::Parametric_geometry<Traits> g = AG::compute_parametric_geometry(s, u, v);
    EXPECT_TRUE(near_matrix(g.point, q_ref));
    EXPECT_TRUE(near_matrix(g.normal, json_vector<3>(p.at("normal"))));
    const Eigen::Matrix<double, 2, 3> jt = json_matrix<2, 3>(p.at("J_columns_Su_Sv"));
    EXPECT_TRUE(near_matrix(g.J, jt.transpose()));
    EXPECT_TRUE(near_matrix(g.G, json_matrix<2, 2>(p.at("G"))));
    EXPECT_TRUE(near_matrix(g.B, json_matrix<2, 2>(p.at("B"))));
    // W and B of the Monge patches are 0 at the monkey saddle's origin: floor at the curvature
    // scale (which near_matrix replaces by an absolute 1e-8 there).
    EXPECT_TRUE(near_matrix(g.W, json_matrix<2, 2>(p.at("W_shape_operator"))));
    EXPECT_TRUE(near_scalar(g.gaussian_curvature, p.at("K_gauss").get<double>(), ks * ks));
    EXPECT_TRUE(near_scalar(g.mean_curvature, p.at("H_mean").get<double>(), ks));
    EXPECT_TRUE(near_scalar(g.k1, p.at("k1").get<double>(), ks));
    EXPECT_TRUE(near_scalar(g.k2, p.at("k2").get<double>(), ks));
    EXPECT_GE(g.k1, g.k2);
    EXPECT_EQ(g.umbilic, p.at("umbilic").get<bool>());
    // G^-1 exactly inverts G: relative 1e-12 is round-off of a 2 x 2 inverse with cond(G) <= 10.
    EXPECT_LE((g.G_inverse * g.G - Eigen::Matrix<FT, 2, 2>::Identity()).norm(), FT(1e-12));

    // Principal directions, up to sign, where the reference defines them (not at umbilics).
    if(!p.at("principal_dir_3d_e1_e2").is_null()) {
      const Eigen::Matrix<double, 2, 3> e = json_matrix<2, 3>(p.at("principal_dir_3d_e1_e2"));
      EXPECT_TRUE(same_axis(g.e1, Eigen::Vector3d(e.row(0).transpose())));
      EXPECT_TRUE(same_axis(g.e2, Eigen::Vector3d(e.row(1).transpose())));
      const Eigen::Matrix2d a = json_matrix<2, 2>(p.at("principal_dir_param_a1_a2_Gnormalised"));
      EXPECT_TRUE(same_axis(g.a1, Eigen::Vector2d(a.row(0).transpose())));
      EXPECT_TRUE(same_axis(g.a2, Eigen::Vector2d(a.row(1).transpose())));
    }
    // Eigenpairs of W, G-orthonormal: identities, so only round-off (1e-12 at k ~ 1).
    EXPECT_LE((g.W * g.a1 - g.k1 * g.a1).norm(), FT(1e-12) * FT(ks + 1));
    EXPECT_LE((g.W * g.a2 - g.k2 * g.a2).norm(), FT(1e-12) * FT(ks + 1));
    EXPECT_LE(CGAL::abs(g.a1.dot(g.G * g.a2)), FT(1e-12));
    EXPECT_LE(CGAL::abs(g.a1.dot(g.G * g.a1) - FT(1)), FT(1e-12));
    EXPECT_LE(CGAL::abs(g.e1.dot(g.normal)), FT(1e-12));

    // The MC metric, p = 1 (eigenvector-free), in parameter and tangent coordinates.
    const Eigen::Matrix<FT, 2, 2> mc = AG::curvature_parameter_tensor(g, FT(delta));
    EXPECT_TRUE(near_matrix(mc, json_matrix<2, 2>(p.at("MC_uv"))));
    EXPECT_TRUE(near_matrix(AG::curvature_tangent_tensor(g, FT(delta)), json_matrix<3, 3>(p.at("MC_3"))));
    // The eigenvector-free form equals the principal-frame form G^-1 J^T M3 J G^-1
    // (round-off only: both are a few dozen flops from the same geometry).
    const double s1 = p.at("s1").get<double>(), s2 = p.at("s2").get<double>();
    const Eigen::Matrix<FT, 3, 3> m3 =
      FT(1) / (FT(delta) + CGAL::abs(g.k1)) * g.e1 * g.e1.transpose() +
      FT(1) / (FT(delta) + CGAL::abs(g.k2)) * g.e2 * g.e2.transpose();
    EXPECT_TRUE(near_matrix(AG::parameter_tensor_from_tangent<FT>(g.J, g.G, m3), mc));
    if(p.contains("MC_uv_equals")) {
      // At an umbilic M_uv = s G^-1.
      EXPECT_TRUE(near_matrix(mc, Eigen::Matrix2d(s1 * json_matrix<2, 2>(p.at("G")).inverse())));
    }
    // p = 2 goes through the principal frame: M_uv = s1^2 a1 a1^T + s2^2 a2 a2^T
    // (at an umbilic s1 = s2 and the sum is s^2 G^-1 whatever the frame).
    const Eigen::Matrix<FT, 2, 2> mc2 = AG::curvature_parameter_tensor(g, FT(delta), FT(2));
    Eigen::Matrix2d mc2_ref;
    if(p.at("principal_dir_3d_e1_e2").is_null()) {
      mc2_ref = s1 * s1 * json_matrix<2, 2>(p.at("G")).inverse();
    } else {
      const Eigen::Matrix2d a = json_matrix<2, 2>(p.at("principal_dir_param_a1_a2_Gnormalised"));
      mc2_ref = s1 * s1 * a.row(0).transpose() * a.row(0) + s2 * s2 * a.row(1).transpose() * a.row(1);
    }
    EXPECT_TRUE(near_matrix(mc2, mc2_ref));

    // The TensorField models give the same tensors.
    Coordinates uv;
    uv << u, v;
    const AG::Curvature_tensor_metric<Surface> field(s, FT(delta));
    static_assert(!AG::Curvature_tensor_metric<Surface>::is_constant, "MC varies");
    EXPECT_TRUE(near_matrix(field(std::size_t(0), uv), json_matrix<2, 2>(p.at("MC_uv"))));
    EXPECT_TRUE(near_matrix(field.tangent_tensor(uv), json_matrix<3, 3>(p.at("MC_3"))));
    const AG::Isotropic_surface_metric<Surface> iso(s);
    EXPECT_TRUE(near_matrix(iso(std::size_t(0), uv), Eigen::Matrix2d(json_matrix<2, 2>(p.at("G")).inverse())));
  }
}

const nlohmann::json& entry_for(const nlohmann::json& ref, const std::string& prefix)
{
  for(const nlohmann::json& e : ref.at("parametric_geometry"))
    if(e.at("surface").get<std::string>().rfind(prefix, 0) == 0) return e;
  static const nlohmann::json none;
  ADD_FAILURE() << "no parametric_geometry entry starting with \"" << prefix << "\"";
  return none;
}

TYPED_TEST(ParametricGeometry, ReferenceValues)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const double delta = ref.at("meta").at("delta").get<double>();
  // Every surface entry of the JSON must be covered by a model (none skipped silently).
  EXPECT_EQ(ref.at("parametric_geometry").size(), 6u);
  // Parameters read from the JSON's "surface" strings.
  check_surface_entry(AG::Sphere<Traits>(2), entry_for(ref, "sphere R=2,"), delta);
  // The height is not in the JSON; any h > z of its point (1/3) gives the same geometry.
  check_surface_entry(AG::Cylinder<Traits>(1.5, 1), entry_for(ref, "cylinder r=1.5,"), delta);
  check_surface_entry(AG::Torus<Traits>(2, 1), entry_for(ref, "torus R=2, r=1,"), delta);
  check_surface_entry(AG::Ellipsoid<Traits>(3, 2, 1), entry_for(ref, "ellipsoid a=3,b=2,c=1,"), delta);
  check_surface_entry(AG::Hyperbolic_paraboloid<Traits>(-2, 2, -2, 2), entry_for(ref, "hyperbolic paraboloid"), delta);
  check_surface_entry(AG::Monkey_saddle<Traits>(-1, 1, -1, 1), entry_for(ref, "monkey saddle"), delta);
}

TYPED_TEST(ParametricGeometry, PlanePatchIsFlat)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const AG::Plane_patch<Traits> s(0, 2, -1, 3);
  const auto g = AG::compute_parametric_geometry(s, 0.5, 0.25);
  // Exact: every quantity of the plane is an integer combination of exact inputs.
  EXPECT_EQ(g.k1, 0);
  EXPECT_EQ(g.k2, 0);
  EXPECT_TRUE(g.umbilic);
  EXPECT_EQ(g.G, Eigen::Matrix2d::Identity());
  EXPECT_EQ(AG::curvature_parameter_tensor(g, 0.1), Eigen::Matrix2d::Identity() / 0.1);
  EXPECT_DOUBLE_EQ(s.point(0.5, 0.25).x(), 0.5);
  EXPECT_DOUBLE_EQ(s.u_min(), 0);
  EXPECT_DOUBLE_EQ(s.v_max(), 3);
  EXPECT_FALSE(s.is_periodic(0));
  EXPECT_FALSE(s.is_periodic(1));
}

TYPED_TEST(ParametricGeometry, ParameterRectanglesAndPeriodicity)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const AG::Sphere<Traits> sphere(2);
  EXPECT_FALSE(sphere.is_periodic(0));
  EXPECT_TRUE(sphere.is_periodic(1));
  EXPECT_DOUBLE_EQ(sphere.u_max(), pi);
  EXPECT_DOUBLE_EQ(sphere.period(1), 2 * pi);
  const AG::Torus<Traits> torus(2, 1);
  EXPECT_TRUE(torus.is_periodic(0));
  EXPECT_TRUE(torus.is_periodic(1));
  const AG::Cylinder<Traits> cyl(1.5, 4);
  EXPECT_TRUE(cyl.is_periodic(0));
  EXPECT_FALSE(cyl.is_periodic(1));
  EXPECT_DOUBLE_EQ(cyl.v_max(), 4);
  const AG::Ellipsoid<Traits> ell(3, 2, 1);
  EXPECT_TRUE(ell.is_periodic(0));
  EXPECT_FALSE(ell.is_periodic(1));
  EXPECT_DOUBLE_EQ(ell.v_min(), -pi / 2);
  // Periodic parameters: the jet at u + period equals the jet at u (round-off of sin/cos of
  // arguments ~10, 1e-14).
  const auto j0 = torus.jet(0.3, 1.1), j1 = torus.jet(0.3 + 2 * pi, 1.1 - 2 * pi);
  EXPECT_LE((j0.S - j1.S).norm(), 1e-14);
  EXPECT_LE((j0.S_uv - j1.S_uv).norm(), 1e-14);
}

// The curvature metric of the torus along the meridian gives the closed-form cost of method
// notes section 7: 1/sqrt(s(1/r)) = sqrt(delta + 1/r) per unit length, for any v.
TYPED_TEST(ParametricGeometry, TorusMeridianCost)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const AG::Torus<Traits> torus(2, 1);
  const double delta = 0.1;
  const AG::Curvature_tensor_metric<AG::Torus<Traits>> mc(torus, delta);
  for(double v = 0; v < 2 * pi; v += 0.37) {
    Eigen::Vector2d uv(0.4, v), w(0, 1); // unit parameter speed along v = unit 3D speed (r = 1)
    const Eigen::Matrix2d m = mc(0, uv);
    // Round-off of a 2 x 2 inverse of a well-conditioned tensor.
    EXPECT_NEAR(std::sqrt(w.dot(m.inverse() * w)), std::sqrt(delta + 1), 1e-12) << "v = " << v;
  }
}

// The curvature metric of the torus model, used as the solver's TensorField, reproduces the
// regression grid computed with the closed-form torus tensor (the JSON's torus.M_uv): the tensors
// agree to round-off (1e-16), so the discrete fixed point agrees to the reference's 10 digits.
TEST(ParametricSurfaceMetric, TorusRegressionGridThroughTheSolver)
{
  AG_REQUIRE_REFERENCE();
  typedef CGAL::Simple_cartesian<double> Kernel;
  typedef AG::Anisotropic_geodesic_traits<Kernel> Traits;
  typedef AG::Regular_grid<Traits, 2> Grid2;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Curvature_tensor_metric<Surface> Metric;
  const nlohmann::json& t = ref.at("torus");
  const Surface torus(t.at("R").get<double>(), t.at("r").get<double>());
  const Metric mc(torus, t.at("delta").get<double>());
  const nlohmann::json& c = ref.at("regression_grids").at("torus_param_24x12_periodic");
  // u_i = i 2pi/24, v_j = j 2pi/12, both axes periodic (no duplicated seam node), as the
  // regression grid's own test in test_grid_solver.cpp.
  const Grid2 g({24, 12}, {torus.period(0) / 24, torus.period(1) / 12}, Eigen::Vector2d(0, 0), {true, true});
  AG::Fast_iterative_method<Grid2, Metric> fim(g, mc, AG::axis_stencil<2>());
  fim.add_source_node(g.node({0, 0}));
  const auto f = fim.solve();
  ASSERT_TRUE(f.statistics().converged);
  const nlohmann::json& v = c.at("values");
  ASSERT_EQ(v.size(), 24u);
  for(int i = 0; i < 24; ++i) {
    ASSERT_EQ(v.at(i).size(), 12u);
    for(int j = 0; j < 12; ++j) {
      const double expected = v.at(i).at(j).get<double>();
      // 1e-9 relative: 10-digit rounding of the reference.
      EXPECT_NEAR(f.value(g.node({i, j})), expected, (std::max)(1e-9 * expected, 1e-12))
        << "node (u " << i << ", v " << j << ")";
    }
  }
}

// ------------------------------------------------------------------ bad input

TYPED_TEST(ParametricGeometry, SingularFirstFundamentalForm)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const AG::Sphere<Traits> sphere(2);
  AG_EXPECT_INVALID(AG::compute_parametric_geometry(sphere, 0.0, 0.5), "(u, v) = (0, 0.5)");
  AG_EXPECT_INVALID(AG::compute_parametric_geometry(sphere, 0.0, 0.5), "singular");
  // At u = pi sin u is 1.2e-16, not 0: still singular.
  AG_EXPECT_INVALID(AG::compute_parametric_geometry(sphere, pi, 0.5), "singular");
  const AG::Ellipsoid<Traits> ell(3, 2, 1);
  AG_EXPECT_INVALID(AG::compute_parametric_geometry(ell, 0.2, pi / 2), "singular");
  // Through the tensor fields, as the solver calls them.
  const AG::Curvature_tensor_metric<AG::Sphere<Traits>> mc(sphere, 0.1);
  const AG::Isotropic_surface_metric<AG::Sphere<Traits>> iso(sphere);
  const Eigen::Vector2d pole(0, 1);
  AG_EXPECT_INVALID(mc(0, pole), "(u, v) = (0, 1)");
  AG_EXPECT_INVALID(iso(0, pole), "(u, v) = (0, 1)");
  // Close to the pole but regular: no exception.
  EXPECT_NO_THROW(AG::compute_parametric_geometry(sphere, 1e-6, 0.5));
}

TYPED_TEST(ParametricGeometry, InvalidSurfaceParameters)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  AG_EXPECT_INVALID(AG::Sphere<Traits>(-1), "radius R = -1");
  AG_EXPECT_INVALID(AG::Sphere<Traits>(0), "radius R = 0");
  AG_EXPECT_INVALID(AG::Sphere<Traits>(nan_value), "radius R = nan");
  AG_EXPECT_INVALID(AG::Torus<Traits>(1, 2), "minor radius r = 2");
  AG_EXPECT_INVALID(AG::Torus<Traits>(2, 2), "must be smaller than the major radius R = 2");
  AG_EXPECT_INVALID(AG::Torus<Traits>(2, -0.5), "minor radius r = -0.5");
  AG_EXPECT_INVALID(AG::Torus<Traits>(inf, 1), "major radius R = inf");
  AG_EXPECT_INVALID(AG::Cylinder<Traits>(-1.5, 1), "radius r = -1.5");
  AG_EXPECT_INVALID(AG::Cylinder<Traits>(1.5, 0), "height h = 0");
  AG_EXPECT_INVALID(AG::Ellipsoid<Traits>(3, 2, 0), "semi-axis c = 0");
  AG_EXPECT_INVALID(AG::Ellipsoid<Traits>(3, -2, 1), "semi-axis b = -2");
  AG_EXPECT_INVALID(AG::Plane_patch<Traits>(1, 0, 0, 1), "u0 = 1 must be smaller than u1 = 0");
  AG_EXPECT_INVALID(AG::Hyperbolic_paraboloid<Traits>(0, 1, 0, nan_value), "v1 = nan");
  AG_EXPECT_INVALID(AG::Monkey_saddle<Traits>(0, 1, 2, 2), "v0 = 2 must be smaller than v1 = 2");
}

TYPED_TEST(ParametricGeometry, InvalidMetricParameters)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef AG::Sphere<Traits> Surface;
  const Surface sphere(2);
  AG_EXPECT_INVALID(AG::Curvature_tensor_metric<Surface>(sphere, nan_value), "delta = nan");
  AG_EXPECT_INVALID(AG::Curvature_tensor_metric<Surface>(sphere, 0), "delta = 0");
  AG_EXPECT_INVALID(AG::Curvature_tensor_metric<Surface>(sphere, -0.1), "delta = -0.1");
  AG_EXPECT_INVALID(AG::Curvature_tensor_metric<Surface>(sphere, inf), "delta = inf");
  AG_EXPECT_INVALID(AG::Curvature_tensor_metric<Surface>(sphere, 0.1, 0), "exponent p = 0");
  AG_EXPECT_INVALID(AG::Curvature_tensor_metric<Surface>(sphere, 0.1, nan_value), "exponent p = nan");
  const auto g = AG::compute_parametric_geometry(sphere, 1.0, 0.5);
  AG_EXPECT_INVALID(AG::curvature_parameter_tensor(g, nan_value), "delta = nan");
}

} // namespace
