// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the solver core on regular grids: the Fast Iterative Method with the Hopf-Lax
// update, checked against the discrete reference solutions of
// shared/reference/reference_cases.json (regression_grids), against the closed form of a
// constant tensor (observed convergence orders, method notes section 5), and for its
// documented properties (labels, thread count, periodic axes, stop distance, iteration cap,
// progress callback, input validation, kernel genericity).
//
// Every numeric comparison states beside it why its tolerance is what it is.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <CGAL/Anisotropic_geodesic.h>

#include <Eigen/Eigenvalues>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include "test_tensors.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#ifndef AG_SHARED_DIR
#define AG_SHARED_DIR "../shared"
#endif

namespace {

using ag_test::rotated_2;
using ag_test::rotated_3;

namespace AG = CGAL::Anisotropic_geodesic;

typedef CGAL::Simple_cartesian<double> Kernel;
typedef AG::Anisotropic_geodesic_traits<Kernel> Traits;
typedef AG::Regular_grid<Traits, 2> Grid2;
typedef AG::Regular_grid<Traits, 3> Grid3;
typedef AG::Constant_tensor_field<Traits, 2> Constant2;
typedef AG::Constant_tensor_field<Traits, 3> Constant3;
typedef Eigen::Matrix2d Mat2;
typedef Eigen::Matrix3d Mat3;
typedef Eigen::Vector2d Vec2;
typedef Eigen::Vector3d Vec3;

template <class Grid, class Field, class Tag = CGAL::Sequential_tag>
using Fim = AG::Fast_iterative_method<Grid, Field, Tag>;

const double pi = 3.14159265358979323846;
const double inf = std::numeric_limits<double>::infinity();

// ------------------------------------------------------------------ reference file



template <int D>
Eigen::Matrix<double, D, D> json_matrix(const nlohmann::json& j)
{
  Eigen::Matrix<double, D, D> m;
  for(int a = 0; a < D; ++a)
    for(int b = 0; b < D; ++b)
      m(a, b) = j.at(a).at(b).get<double>();
  return m;
}

// ------------------------------------------------------------------ tensors and closed forms

// The exact distance of a constant tensor: sqrt(d^T M^-1 d).
template <int D>
double closed_form(const Eigen::Matrix<double, D, D>& m, const Eigen::Matrix<double, D, 1>& d)
{
  return std::sqrt(d.dot(m.inverse() * d));
}

// A cube grid [-L, L]^D of N nodes per axis.
template <int D>
AG::Regular_grid<Traits, D> cube_grid(int n, double half_width,
                                      const std::array<bool, D>& periodic = std::array<bool, D>())
{
  typename AG::Regular_grid<Traits, D>::Grid_index sizes;
  std::array<double, D> spacing;
  Eigen::Matrix<double, D, 1> origin;
  for(int a = 0; a < D; ++a) {
    sizes[a] = n;
    spacing[a] = 2 * half_width / (n - 1);
    origin[a] = -half_width;
  }
  return AG::Regular_grid<Traits, D>(sizes, spacing, origin, periodic);
}

struct Errors
{
  double linf = 0, l1 = 0, max_exact = 0;
  std::size_t unreached = 0;
};

// Error of a constant-tensor solve from a point source at `src` against the closed form, over
// every node.
template <class Grid, class Field>
Errors constant_tensor_errors(const Grid& g, const Field& f, const Eigen::Matrix<double, Grid::dimension, Grid::dimension>& m,
                              const Eigen::Matrix<double, Grid::dimension, 1>& src)
{
  Errors e;
  std::size_t count = 0;
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(typename Grid::Node_index(n))) continue;
    const double exact = closed_form<Grid::dimension>(m, g.coordinates(typename Grid::Node_index(n)) - src);
    const double v = f.value(typename Grid::Node_index(n));
    if(!(v < inf)) {
      ++e.unreached;
      continue;
    }
    e.linf = (std::max)(e.linf, std::abs(v - exact));
    e.l1 += std::abs(v - exact);
    e.max_exact = (std::max)(e.max_exact, exact);
    ++count;
  }
  e.l1 /= double(count);
  return e;
}

template <int D>
Errors solve_constant_cube(const Eigen::Matrix<double, D, D>& m, int n, double half_width,
                           const AG::Grid_stencil<D>& stencil, double ball_radius)
{
  typedef AG::Regular_grid<Traits, D> Grid;
  typedef AG::Constant_tensor_field<Traits, D> Field;
  const Grid g = cube_grid<D>(n, half_width);
  const Field tf(m);
  Fim<Grid, Field, CGAL::Parallel_if_available_tag> fim(g, tf, stencil);
  const Eigen::Matrix<double, D, 1> src = Eigen::Matrix<double, D, 1>::Zero();
  fim.add_source(src);
  AG::Fim_options<double> o;
  o.initialization_radius = ball_radius;
  const auto field = fim.solve(o);
  EXPECT_TRUE(field.statistics().converged);
  return constant_tensor_errors(g, field, m, src);
}

template <int D>
AG::Grid_stencil<D> default_stencil()
{
  return Fim<AG::Regular_grid<Traits, D>, AG::Constant_tensor_field<Traits, D>>::Local_update::default_stencil();
}

// Observed orders log2(e_k / e_{k+1}) for grids whose spacing halves each time.
std::vector<double> orders(const std::vector<double>& e)
{
  std::vector<double> r;
  for(std::size_t k = 0; k + 1 < e.size(); ++k)
    r.push_back(std::log2(e[k] / e[k + 1]));
  return r;
}

// ================================================================== 1. regression grids

// The JSON values are the fixed point of the paper's causal quadrant scheme (4 neighbours,
// 1-D fallbacks a + h sqrt((M^-1)_ii)), which is exactly the Hopf-Lax update over
// axis_stencil<2>(). They are rounded to 10 significant digits, so the tolerance is 1e-9
// relative (meta.tolerance_rationale.regression_grids); the solver's own tolerance, 1e-12,
// is far below it.
TEST(Regression, Grid2d9x9AxisStencil)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& c = ref.at("regression_grids").at("grid2d_9x9");
  const Mat2 m = json_matrix<2>(c.at("M"));
  // Independent check of the JSON's tensor against its description R(30) diag(1, 0.1) R^T
  // (10 significant digits in the file).
  EXPECT_LT((m - rotated_2(30, 1, 0.1)).cwiseAbs().maxCoeff(), 1e-9);

  const Grid2 g({9, 9}, {0.25, 0.25}, Vec2(-1, -1));
  const Constant2 tf(m);
  Fim<Grid2, Constant2> fim(g, tf, AG::axis_stencil<2>());
  fim.add_source_node(g.node({4, 4}));
  const auto f = fim.solve();
  ASSERT_TRUE(f.statistics().converged);
  const nlohmann::json& v = c.at("values");
  for(int i = 0; i < 9; ++i)
    for(int j = 0; j < 9; ++j) {
      const double expected = v.at(i).at(j).get<double>();
      const double got = f.value(g.node({i, j}));
      // 1e-9 relative: 10-digit rounding of the reference (0 at the source: absolute 1e-12).
      EXPECT_NEAR(got, expected, (std::max)(1e-9 * expected, 1e-12)) << "node (" << i << ", " << j << ")";
    }
}

TEST(Regression, Grid3d5x5x5AxisStencil)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& c = ref.at("regression_grids").at("grid3d_5x5x5");
  const Mat3 m = json_matrix<3>(c.at("M"));
  // The description says Rx(20)Rz(30)diag(1, .3, .1)(.)^T: 10 significant digits in the file.
  EXPECT_LT((m - rotated_3(1, 0.3, 0.1)).cwiseAbs().maxCoeff(), 1e-9);

  const Grid3 g({5, 5, 5}, {0.5, 0.5, 0.5}, Vec3(-1, -1, -1));
  const Constant3 tf(m);
  Fim<Grid3, Constant3> fim(g, tf, AG::axis_stencil<3>());
  fim.add_source_node(g.node({2, 2, 2}));
  const auto f = fim.solve();
  ASSERT_TRUE(f.statistics().converged);
  const nlohmann::json& v = c.at("values");
  for(int i = 0; i < 5; ++i)
    for(int j = 0; j < 5; ++j)
      for(int k = 0; k < 5; ++k) {
        const double expected = v.at(i).at(j).at(k).get<double>();
        const double got = f.value(g.node({i, j, k}));
        // 1e-9 relative: 10-digit rounding of the reference.
        EXPECT_NEAR(got, expected, (std::max)(1e-9 * expected, 1e-12))
            << "node (" << i << ", " << j << ", " << k << ")";
      }
}

// The MC tensor of the torus R = 2, r = 1 in its (u, v) parameter domain, delta = 0.1, as
// given by the JSON's `torus.M_uv` formula.
struct Torus_mc_tensor
{
  double R = 2, r = 1, delta = 0.1;
  Mat2 operator()(const Vec2& x) const
  {
    const double v = x[1];
    const double w = R + r * std::cos(v);
    const double su = 1 / (delta + std::abs(std::cos(v)) / w);
    const double sv = 1 / (delta + 1 / r);
    Mat2 m;
    m << su / (w * w), 0, 0, sv / (r * r);
    return m;
  }
};

TEST(Regression, TorusParam24x12PeriodicAxisStencil)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& c = ref.at("regression_grids").at("torus_param_24x12_periodic");
  // The JSON's torus section states the tensor this functor implements.
  const nlohmann::json& t = ref.at("torus");
  EXPECT_EQ(t.at("R").get<double>(), 2.0);
  EXPECT_EQ(t.at("r").get<double>(), 1.0);
  EXPECT_EQ(t.at("delta").get<double>(), 0.1);
  EXPECT_THAT(t.at("M_uv").get<std::string>(), ::testing::HasSubstr("s_u/(R+r cos v)^2"));

  // u_i = i 2pi/24, v_j = j 2pi/12, both axes periodic (no duplicated seam node).
  const Grid2 g({24, 12}, {2 * pi / 24, 2 * pi / 12}, Vec2(0, 0), {true, true});
  const auto tf = AG::make_tensor_field<Traits, 2>(Torus_mc_tensor());
  Fim<Grid2, decltype(tf)> fim(g, tf, AG::axis_stencil<2>());
  fim.add_source_node(g.node({0, 0}));
  const auto f = fim.solve();
  ASSERT_TRUE(f.statistics().converged);
  const nlohmann::json& v = c.at("values");
  ASSERT_EQ(v.size(), 24u);
  for(int i = 0; i < 24; ++i) {
    ASSERT_EQ(v.at(i).size(), 12u);
    for(int j = 0; j < 12; ++j) {
      const double expected = v.at(i).at(j).get<double>();
      const double got = f.value(g.node({i, j}));
      // 1e-9 relative: 10-digit rounding of the reference.
      EXPECT_NEAR(got, expected, (std::max)(1e-9 * expected, 1e-12)) << "node (u " << i << ", v " << j << ")";
    }
  }
}

// The torus solution is symmetric under v -> -v and u -> -u (the tensor is, and the source is
// at (0, 0)); the discrete scheme keeps that symmetry up to rounding. Independent of the JSON.
TEST(Regression, TorusParam24x12IsSymmetricAcrossBothSeams)
{
  const Grid2 g({24, 12}, {2 * pi / 24, 2 * pi / 12}, Vec2(0, 0), {true, true});
  const auto tf = AG::make_tensor_field<Traits, 2>(Torus_mc_tensor());
  for(const auto& stencil : {AG::axis_stencil<2>(), default_stencil<2>()}) {
    SCOPED_TRACE("stencil " + stencil.name);
    Fim<Grid2, decltype(tf)> fim(g, tf, stencil);
    fim.add_source_node(g.node({0, 0}));
    const auto f = fim.solve();
    for(int i = 0; i < 24; ++i)
      for(int j = 0; j < 12; ++j) {
        const double a = f.value(g.node({i, j}));
        // Mirror images: 1e-12 relative covers the solver tolerance (1e-12 per update).
        EXPECT_NEAR(a, f.value(g.node({(24 - i) % 24, j})), 1e-11 * (1 + a)) << "u mirror of (" << i << ", " << j << ")";
        EXPECT_NEAR(a, f.value(g.node({i, (12 - j) % 12})), 1e-11 * (1 + a)) << "v mirror of (" << i << ", " << j << ")";
      }
  }
}

// The lines v = const and u = const through the source are straight grid lines; along the
// meridian u = 0 the metric is constant (cost r sqrt(delta + 1/r) per radian), along the outer
// equator v = 0 too, and on the top circle v = pi/2 the cost is minimal (V-shaped, JSON
// torus.top_circle_AG). On these lines the discrete solution is the exact 1-D one, so the
// closed forms of the JSON's torus section hold to their 10 digits
// (numerics_reference_solver.torus_param_grid_check_128x64 reports the same).
TEST(Regression, TorusClosedFormsOnGridLines128x64)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& t = ref.at("torus");
  const Grid2 g({128, 64}, {2 * pi / 128, 2 * pi / 64}, Vec2(0, 0), {true, true});
  const auto tf = AG::make_tensor_field<Traits, 2>(Torus_mc_tensor());
  Fim<Grid2, decltype(tf)> fim(g, tf, AG::axis_stencil<2>());
  fim.add_source_node(g.node({0, 0}));
  const auto f = fim.solve();
  // Meridian: dv = pi/4, pi/2, pi are v nodes 8, 16, 32 (both ways round for pi).
  const int dv_nodes[3] = {8, 16, 32};
  for(int k = 0; k < 3; ++k) {
    const double expected = t.at("meridian").at("values").at(k).at("AG_MC").get<double>();
    // 1e-9 relative: 10-digit rounding of the closed form; the 1-D discrete value is exact.
    EXPECT_NEAR(f.value(g.node({0, dv_nodes[k]})), expected, 1e-9 * expected) << "meridian dv node " << dv_nodes[k];
    EXPECT_NEAR(f.value(g.node({0, (64 - dv_nodes[k]) % 64})), expected, 1e-9 * expected);
  }
  // Outer equator, du = pi/4 (u node 16): the first AG row with du = 0.785...
  for(const auto& row : t.at("outer_equator").at("AG").at("rows")) {
    if(std::abs(row.at("du").get<double>() - pi / 4) > 1e-9) continue;
    const double expected = row.at("equator_length").get<double>();
    // 1e-9 relative, as above.
    EXPECT_NEAR(f.value(g.node({16, 0})), expected, 1e-9 * expected);
    EXPECT_NEAR(f.value(g.node({128 - 16, 0})), expected, 1e-9 * expected);
  }
  // Top circle from a source on it: du = pi/4, pi/2, pi are u nodes 16, 32, 64.
  Fim<Grid2, decltype(tf)> top(g, tf, AG::axis_stencil<2>());
  top.add_source_node(g.node({0, 16}));
  const auto ft = top.solve();
  const int du_nodes[3] = {16, 32, 64};
  for(int k = 0; k < 3; ++k) {
    const double expected = t.at("top_circle_AG").at("values").at(k).at("AG_MC").get<double>();
    // 1e-9 relative, as above.
    EXPECT_NEAR(ft.value(g.node({du_nodes[k], 16})), expected, 1e-9 * expected) << "top circle du node " << du_nodes[k];
  }
}

// ================================================================== 2. constant tensor, closed form

struct Order_case
{
  const char* name;
  double small_eigenvalue;  // M = R(30) diag(1, small) R^T
  double lo, hi;            // accepted Linf order range
};

// Observed Linf orders on [-1, 1]^2 at N = 41, 81, 161 (h halves), point source at the origin
// with exact values in the ball of radius 0.2.
void check_orders_2d(const AG::Grid_stencil<2>& stencil, const Order_case& c)
{
  SCOPED_TRACE(std::string("stencil ") + stencil.name + ", case " + c.name);
  const Mat2 m = rotated_2(30, 1, c.small_eigenvalue);
  std::vector<double> linf, l1;
  for(int n : {41, 81, 161}) {
    const Errors e = solve_constant_cube<2>(m, n, 1.0, stencil, 0.2);
    EXPECT_EQ(e.unreached, 0u);
    linf.push_back(e.linf);
    l1.push_back(e.l1);
  }
  const std::vector<double> o = orders(linf);
  for(std::size_t k = 0; k < o.size(); ++k) {
    EXPECT_GE(o[k], c.lo) << "Linf order between refinements " << k << " and " << k + 1 << " (errors " << linf[k] << ", " << linf[k + 1] << ")";
    EXPECT_LE(o[k], c.hi) << "Linf order between refinements " << k << " and " << k + 1;
  }
  // The L1 order is about 1 for every case (method notes 5: 0.96 even at ratio 10);
  // margin 0.15 below, 0.25 above.
  for(double ol : orders(l1)) {
    EXPECT_GE(ol, 0.85);
    EXPECT_LE(ol, 1.25);
  }
}

// method.md section 5, 4/6-neighbour scheme with exact values in a ball: isotropic 0.99,
// ratio 3.16: 0.81-0.92, ratio 10: 0.70-0.73 in Linf. Margins: 0.1 for the isotropic case,
// 0.1 on each side at ratio 3.16, 0.12 below / 0.12 above at ratio 10 (the coarsest pair is
// pre-asymptotic there: this implementation measures 0.66 and 0.72).
TEST(ConstantTensor, ConvergenceOrder2dAxisStencil)
{
  const AG::Grid_stencil<2> s = AG::axis_stencil<2>();
  check_orders_2d(s, {"isotropic", 1.0, 0.89, 1.10});
  check_orders_2d(s, {"ratio 3.16", 0.1, 0.71, 1.02});
  check_orders_2d(s, {"ratio 10", 0.01, 0.58, 0.85});
}

// The default (wide) stencil: method notes section 5, "order about 1" with exact ball values;
// the reference solver's 8-neighbour orders are 1.03-1.05 (isotropic), 0.90-1.00 (3.16),
// 0.81-0.84 (ratio 10). Margins 0.13-0.2 on each side, wide enough for any of the wide
// stencils (8 or 16 neighbours), which converge alike.
TEST(ConstantTensor, ConvergenceOrder2dDefaultStencil)
{
  const AG::Grid_stencil<2> s = default_stencil<2>();
  check_orders_2d(s, {"isotropic", 1.0, 0.90, 1.20});
  check_orders_2d(s, {"ratio 3.16", 0.1, 0.80, 1.12});
  check_orders_2d(s, {"ratio 10", 0.01, 0.65, 1.05});
}

TEST(ConstantTensor, ConvergenceOrder2dWideStencil16)
{
  const AG::Grid_stencil<2> s = AG::wide_stencil_2();
  check_orders_2d(s, {"isotropic", 1.0, 0.90, 1.20});
  check_orders_2d(s, {"ratio 3.16", 0.1, 0.80, 1.12});
  check_orders_2d(s, {"ratio 10", 0.01, 0.65, 1.05});
}

// method.md section 4: the 4-neighbour accuracy falls with the anisotropy; the wide stencils
// are more accurate (8 neighbours at N = 161: 1.06% against 2.94% at ratio 10).
TEST(ConstantTensor, WideStencilsBeatAxisStencilAtRatio10)
{
  const Mat2 m = rotated_2(30, 1, 0.01);
  for(int n : {41, 81, 161}) {
    const double axis = solve_constant_cube<2>(m, n, 1.0, AG::axis_stencil<2>(), 0.2).linf;
    const double def = solve_constant_cube<2>(m, n, 1.0, default_stencil<2>(), 0.2).linf;
    const double wide = solve_constant_cube<2>(m, n, 1.0, AG::wide_stencil_2(), 0.2).linf;
    const double box = solve_constant_cube<2>(m, n, 1.0, AG::box_stencil<2>(), 0.2).linf;
    // Strict comparisons with a factor: the notes report a factor of about 3 between 4 and
    // 8 neighbours; asking for 1.5 leaves room for any implementation detail.
    EXPECT_LT(1.5 * def, axis) << "N = " << n;
    EXPECT_LT(1.5 * box, axis) << "N = " << n;
    EXPECT_LT(1.5 * wide, axis) << "N = " << n;
    // Relative Linf at N = 161 (method notes 4: 2.94% for 4 neighbours, 1.06% for 8):
    // bounds 4% and 1.5% (max exact value over the domain as the scale).
    if(n == 161) {
      const Errors ea = solve_constant_cube<2>(m, n, 1.0, AG::axis_stencil<2>(), 0.2);
      const Errors ed = solve_constant_cube<2>(m, n, 1.0, default_stencil<2>(), 0.2);
      EXPECT_LT(ea.linf / ea.max_exact, 0.04);
      EXPECT_LT(ed.linf / ed.max_exact, 0.015);
    }
  }
}

// method.md section 4: speed ratio 5.5 with the fast axis at 50 degrees, point source, relative
// error at a point on the fast axis: 4 neighbours 37% (N = 121), 8 neighbours 3.3%.
// The setting of the notes is not fully specified (domain, point), so the test asks only for
// the qualitative statement: the default stencil is at least 4 times more accurate there, and
// below 6% (the 8-neighbour figure with a factor of about 2 of room).
TEST(ConstantTensor, FastDirectionOffAxisNeedsWideStencil)
{
  const Mat2 m = rotated_2(50, 1, 1 / (5.5 * 5.5));  // speeds 1 and 1/5.5 (sqrt of eigenvalues)
  const Grid2 g = cube_grid<2>(121, 1.0);
  const Constant2 tf(m);
  const Vec2 target(0.9 * std::cos(50 * pi / 180), 0.9 * std::sin(50 * pi / 180));
  const double exact = closed_form<2>(m, target);
  double err[2];
  int k = 0;
  for(const auto& s : {AG::axis_stencil<2>(), default_stencil<2>()}) {
    Fim<Grid2, Constant2> fim(g, tf, s);
    fim.add_source(Vec2(0, 0));
    const auto f = fim.solve();
    err[k++] = std::abs(f.value_at(target) - exact) / exact;
  }
  EXPECT_GT(err[0], 4 * err[1]) << "axis " << err[0] << ", default " << err[1];
  EXPECT_LT(err[1], 0.06);
}

// 3D orders on [-0.5, 0.5]^3 at N = 11, 21, 41 (h = 0.1, 0.05, 0.025), exact values in a
// ball of radius 0.2. method.md gives 2D figures only; the 3D orders of a first-order scheme
// are the same in the limit but these grids are coarse (the ball holds 2 cells at N = 11), so
// the accepted range is wide: [0.6, 1.3] for every pair (measured 0.73-1.12).
void check_orders_3d(const AG::Grid_stencil<3>& stencil, const Mat3& m, const char* name)
{
  SCOPED_TRACE(std::string("stencil ") + stencil.name + ", " + name);
  std::vector<double> linf;
  for(int n : {11, 21, 41}) {
    const Errors e = solve_constant_cube<3>(m, n, 0.5, stencil, 0.2);
    EXPECT_EQ(e.unreached, 0u);
    linf.push_back(e.linf);
  }
  const std::vector<double> o = orders(linf);
  for(std::size_t k = 0; k < o.size(); ++k) {
    EXPECT_GE(o[k], 0.6) << "errors " << linf[k] << ", " << linf[k + 1];
    EXPECT_LE(o[k], 1.3) << "errors " << linf[k] << ", " << linf[k + 1];
  }
}

TEST(ConstantTensor, ConvergenceOrder3d)
{
  AG_REQUIRE_REFERENCE();
  const Mat3 m_json = json_matrix<3>(ref.at("closed_form_distances").at("space_constant_3d").at("M"));
  const Mat3 m_10 = rotated_3(1, 0.1, 0.01);  // speed ratio 10
  for(const auto& s : {AG::axis_stencil<3>(), default_stencil<3>()}) {
    check_orders_3d(s, Mat3::Identity(), "isotropic");
    check_orders_3d(s, m_json, "space_constant_3d");
    check_orders_3d(s, m_10, "ratio 10");
  }
}

TEST(ConstantTensor, DefaultStencilBeatsAxisStencil3dAtRatio10)
{
  const Mat3 m = rotated_3(1, 0.1, 0.01);
  for(int n : {11, 21, 41}) {
    const double axis = solve_constant_cube<3>(m, n, 0.5, AG::axis_stencil<3>(), 0.2).linf;
    const double def = solve_constant_cube<3>(m, n, 0.5, default_stencil<3>(), 0.2).linf;
    // Measured factor about 2 (0.29 against 0.14 at N = 41); 1.3 leaves room.
    EXPECT_LT(1.3 * def, axis) << "N = " << n;
  }
}

// JSON closed_form_distances.plane_constant_2d on [-1, 1]^2 at N = 201 (100 cells per unit),
// ball initialisation of radius 0.2.
TEST(ConstantTensor, JsonPlaneValuesOnFineGrid)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& c = ref.at("closed_form_distances").at("plane_constant_2d");
  const Mat2 m = json_matrix<2>(c.at("M"));
  EXPECT_LT((m - rotated_2(30, 1, 0.1)).cwiseAbs().maxCoeff(), 1e-9);  // 10 digits in the file
  const Vec2 src(c.at("source").at(0).get<double>(), c.at("source").at(1).get<double>());
  const Grid2 g = cube_grid<2>(201, 1.0);
  const Constant2 tf(m);
  for(const auto& s : {default_stencil<2>(), AG::axis_stencil<2>()}) {
    SCOPED_TRACE("stencil " + s.name);
    Fim<Grid2, Constant2> fim(g, tf, s);
    fim.add_source(src);
    AG::Fim_options<double> o;
    o.initialization_radius = 0.2;
    const auto f = fim.solve(o);
    for(const auto& p : c.at("values")) {
      const Vec2 x(p.at("x").at(0).get<double>(), p.at("x").at(1).get<double>());
      const double expected = p.at("g").get<double>();
      // The JSON value is the closed form (checked to 1e-9).
      EXPECT_NEAR(closed_form<2>(m, x - src), expected, 1e-9 * expected);
      // tolerance_rationale.closed_form_distances: rel error < 2-5% at ~100 cells per unit.
      // 2% for the wide default stencil (measured Linf 0.4% at N = 161), 5% for the
      // 4-neighbour one (measured 1.4% at N = 161).
      const double tol = s.name == "4" ? 0.05 : 0.02;
      EXPECT_NEAR(f.value_at(x), expected, tol * expected) << "at (" << x[0] << ", " << x[1] << ")";
    }
  }
}

// JSON closed_form_distances.space_constant_3d on [-1, 1]^3 at N = 41 (20 cells per unit).
TEST(ConstantTensor, JsonSpaceValuesOnGrid)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& c = ref.at("closed_form_distances").at("space_constant_3d");
  const Mat3 m = json_matrix<3>(c.at("M"));
  const Vec3 src(c.at("source").at(0).get<double>(), c.at("source").at(1).get<double>(),
                 c.at("source").at(2).get<double>());
  const Grid3 g = cube_grid<3>(41, 1.0);
  const Constant3 tf(m);
  Fim<Grid3, Constant3, CGAL::Parallel_if_available_tag> fim(g, tf, default_stencil<3>());
  fim.add_source(src);
  AG::Fim_options<double> o;
  o.initialization_radius = 0.2;
  const auto f = fim.solve(o);
  for(const auto& p : c.at("values")) {
    const Vec3 x(p.at("x").at(0).get<double>(), p.at("x").at(1).get<double>(), p.at("x").at(2).get<double>());
    const double expected = p.at("g").get<double>();
    EXPECT_NEAR(closed_form<3>(m, x - src), expected, 1e-9 * expected);  // 10 digits in the file
    // 20 cells per unit only (3D): the measured relative error of the 26-neighbour stencil is
    // at most 1.2% at these points and its Linf over the grid 1.6%; 3% leaves a factor 2.
    EXPECT_NEAR(f.value_at(x), expected, 0.03 * expected) << "at (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  }
}

// Point symmetry, and the 1-D edge values next to the source: the 1-D update a + |y|_N is
// the exact cost of the straight move (method notes 4: a + h sqrt((M^-1)_ii)).
TEST(ConstantTensor, PointSymmetryAndEdgeValues)
{
  const Mat2 m = rotated_2(30, 1, 0.1);
  const Grid2 g = cube_grid<2>(41, 1.0);
  const Constant2 tf(m);
  Fim<Grid2, Constant2> fim(g, tf, AG::axis_stencil<2>());
  fim.add_source_node(g.node({20, 20}));
  const auto f = fim.solve();
  // A constant metric is invariant under x -> -x and so is the stencil: the discrete solution
  // from the centre node is point-symmetric (solver tolerance 1e-12 per update: 1e-11).
  EXPECT_EQ(f.value(g.node({20, 20})), 0.0);
  for(int i = 0; i < 41; ++i)
    for(int j = 0; j < 41; ++j) {
      const double a = f.value(g.node({i, j})), b = f.value(g.node({40 - i, 40 - j}));
      EXPECT_NEAR(a, b, 1e-11 * (1 + a)) << "point symmetry at (" << i << ", " << j << ")";
    }
  // 1-D edge values next to the source: a + h sqrt((M^-1)_ii) exactly (method notes 4).
  const Mat2 n = m.inverse();
  const double h = 0.05;
  EXPECT_NEAR(f.value(g.node({21, 20})), h * std::sqrt(n(0, 0)), 1e-14);
  EXPECT_NEAR(f.value(g.node({20, 21})), h * std::sqrt(n(1, 1)), 1e-14);
}

// ================================================================== 3. multi-source labels

// Two separate-solve values closer than this are an exact near-tie: either label is right.
const double tie = 1e-9;

// Which nodes have their multi-source value compared with the min of the separate solves.
enum Value_check {
  all_nodes,           // every node (enough slots that no label a node needs is evicted)
  away_from_triples,   // nodes off the Voronoi boundaries whose third-nearest source is
                       // at least 0.5 farther than the nearest (away from triple points)
  no_values            // labels only
};

struct Label_check
{
  std::size_t nodes = 0, ties = 0, wrong_labels = 0, wrong_labels_off_boundary = 0;
  std::size_t checked_values = 0, wrong_values = 0, below_min = 0;
  double max_value_error = 0;
};

// Solves each source separately (label irrelevant) and all together with `slots` label slots,
// and compares the labels with the argmin of the separate solves (except near-ties) and the
// values with their min (on the nodes selected by `vc`).
template <class Grid, class Field>
Label_check check_labels(const Grid& g, const Field& tf, const typename Fim<Grid, Field>::Stencil& stencil,
                         const std::vector<typename Grid::Coordinates>& sources, int slots, Value_check vc)
{
  typedef typename Grid::Node_index Node;
  std::vector<std::vector<double>> separate;
  for(const auto& s : sources) {
    Fim<Grid, Field, CGAL::Parallel_if_available_tag> one(g, tf, stencil);
    one.add_source(s, 3);
    separate.push_back(one.solve().values());
  }
  Fim<Grid, Field, CGAL::Parallel_if_available_tag> all(g, tf, stencil);
  for(std::size_t i = 0; i < sources.size(); ++i)
    all.add_source(sources[i], int(i));
  AG::Fim_options<double> o;
  o.label_slots = slots;
  const auto f = all.solve(o);
  EXPECT_EQ(f.statistics().label_slots, slots);

  std::vector<int> argmin(g.number_of_slots(), -1);
  std::vector<double> best(g.number_of_slots(), inf), second(g.number_of_slots(), inf),
      third(g.number_of_slots(), inf);
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(Node(n))) continue;
    for(std::size_t i = 0; i < sources.size(); ++i) {
      const double v = separate[i][n];
      if(v < best[n]) { third[n] = second[n]; second[n] = best[n]; best[n] = v; argmin[n] = int(i); }
      else if(v < second[n]) { third[n] = second[n]; second[n] = v; }
      else if(v < third[n]) third[n] = v;
    }
  }
  Label_check r;
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(Node(n))) continue;
    ++r.nodes;
    // Each label slot is an upper bound of its separate solution, so a value below the min
    // of the separate solves would be wrong; slack 1e-10 for the fixed points reached to the
    // solver tolerance (1e-12 per update, accumulated along a characteristic).
    if(f.value(Node(n)) < best[n] - 1e-10) ++r.below_min;
    const bool is_tie = second[n] - best[n] < tie;
    if(is_tie) ++r.ties;
    bool boundary = false;
    for(const auto& off : stencil.vertices) {
      const Node m = g.neighbor(Node(n), off);
      if(m != Grid::null_node && argmin[m] != argmin[n]) boundary = true;
    }
    if(!is_tie && f.label(Node(n)) != argmin[n]) {
      ++r.wrong_labels;
      if(!boundary) ++r.wrong_labels_off_boundary;
    }
    const bool check = vc == all_nodes || (vc == away_from_triples && !boundary && third[n] - best[n] >= 0.5);
    if(check) {
      ++r.checked_values;
      const double err = std::abs(f.value(Node(n)) - best[n]);
      r.max_value_error = (std::max)(r.max_value_error, err);
      // 1e-10: both solves are their scheme's fixed point to the solver tolerance (1e-12 per
      // update), accumulated over at most about 100 nodes along a characteristic.
      if(err > 1e-10) ++r.wrong_values;
    }
  }
  return r;
}

std::vector<Vec2> sources_2d()
{
  return {Vec2(-0.53, -0.41), Vec2(0.47, -0.29), Vec2(0.11, 0.62), Vec2(-0.71, 0.38), Vec2(0.66, 0.71)};
}
std::vector<Vec3> sources_3d()
{
  return {Vec3(-0.53, -0.41, 0.2), Vec3(0.47, -0.29, -0.3), Vec3(0.11, 0.62, 0.05), Vec3(-0.2, 0.1, -0.66)};
}

void expect_exact(const Label_check& r)
{
  EXPECT_EQ(r.wrong_labels, 0u) << "of " << r.nodes << " nodes (" << r.ties << " near-ties skipped)";
  EXPECT_EQ(r.below_min, 0u);
  EXPECT_EQ(r.wrong_values, 0u) << "of " << r.checked_values << " checked nodes; max error " << r.max_value_error;
}

// A varying tensor field (not constant: the per-node path of the update).
struct Swirl_tensor
{
  Mat2 operator()(const Vec2& x) const
  {
    const double a = std::atan2(x[1], x[0] + 1e-3) + 0.3;
    return rotated_2(a * 180 / pi, 1.0, 0.15 + 0.1 * x.squaredNorm());
  }
};

// Two slots: labels equal the argmin everywhere (documented: also next to Voronoi boundaries),
// values equal the min away from triple points, where a third label may be evicted.
TEST(Labels, FiveSources2dDefaultStencilTwoSlots)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const Constant2 tf(rotated_2(30, 1, 0.1));
  expect_exact(check_labels(g, tf, default_stencil<2>(), sources_2d(), 2, away_from_triples));
}

TEST(Labels, FiveSources2dVaryingTensorTwoSlots)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  expect_exact(check_labels(g, tf, default_stencil<2>(), sources_2d(), 2, away_from_triples));
}

// The 4-neighbour stencil is not causal for a rotated anisotropic tensor (values depend on
// larger neighbour values), so an evicted third label perturbs values far from the triple
// points (measured: 2e-6 at nodes whose third source is 0.5 farther): labels only.
TEST(Labels, FiveSources2dAxisStencilTwoSlotsLabels)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const Constant2 tf(rotated_2(30, 1, 0.1));
  expect_exact(check_labels(g, tf, AG::axis_stencil<2>(), sources_2d(), 2, no_values));
}

// Three slots: at most three regions meet anywhere, so no label a node needs is evicted and
// every value equals the min of the separate solves.
TEST(Labels, FiveSources2dDefaultStencilThreeSlots)
{
  const Grid2 g = cube_grid<2>(121, 1.0);
  const Constant2 tf(rotated_2(30, 1, 0.1));
  expect_exact(check_labels(g, tf, default_stencil<2>(), sources_2d(), 3, all_nodes));
}

TEST(Labels, FiveSources2dAxisStencilThreeSlots)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const Constant2 tf(rotated_2(30, 1, 0.1));
  expect_exact(check_labels(g, tf, AG::axis_stencil<2>(), sources_2d(), 3, all_nodes));
}

TEST(Labels, FiveSources2dVaryingTensorThreeSlots)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  expect_exact(check_labels(g, tf, default_stencil<2>(), sources_2d(), 3, all_nodes));
}

// As many slots as labels: nothing is ever evicted, so each label's slot must be that label's
// separate solution at every node, whatever the stencil.
TEST(Labels, TwoSources2dAxisStencilFourSlots)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const Constant2 tf(rotated_2(30, 1, 0.1));
  std::vector<Vec2> s = sources_2d();
  s.resize(2);
  expect_exact(check_labels(g, tf, AG::axis_stencil<2>(), s, 4, all_nodes));
}

TEST(Labels, FourSources3dDefaultStencilTwoSlots)
{
  AG_REQUIRE_REFERENCE();
  const Grid3 g = cube_grid<3>(33, 1.0);
  const Constant3 tf(json_matrix<3>(ref.at("closed_form_distances").at("space_constant_3d").at("M")));
  expect_exact(check_labels(g, tf, default_stencil<3>(), sources_3d(), 2, away_from_triples));
}

TEST(Labels, FourSources3dAxisStencilFourSlots)
{
  AG_REQUIRE_REFERENCE();
  const Grid3 g = cube_grid<3>(33, 1.0);
  const Constant3 tf(json_matrix<3>(ref.at("closed_form_distances").at("space_constant_3d").at("M")));
  expect_exact(check_labels(g, tf, AG::axis_stencil<3>(), sources_3d(), 4, all_nodes));
}

// One slot (label_slots = 1) is documented as weaker: a node keeps only its best label, so a
// node next to a Voronoi boundary may miss the other label's value. With the default (wide)
// stencil what must still hold: wrong labels only next to a boundary, values never below the
// true minimum. With the non-causal 4-neighbour stencil the lost values propagate into the
// regions (observed: wrong labels two nodes from a boundary, values off by 0.07): only the
// lower bound is asserted there, the rest is printed.
TEST(Labels, OneSlotErrsOnlyNextToVoronoiBoundaries)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const Constant2 tf(rotated_2(30, 1, 0.1));
  for(const auto& s : {default_stencil<2>(), AG::axis_stencil<2>()}) {
    SCOPED_TRACE("stencil " + s.name);
    const Label_check r = check_labels(g, tf, s, sources_2d(), 1, away_from_triples);
    if(s.name != "4") {
      EXPECT_EQ(r.wrong_labels_off_boundary, 0u) << r.wrong_labels << " wrong labels in all";
    }
    EXPECT_EQ(r.below_min, 0u);
    // Informational: what one slot gets wrong.
    std::cout << "[ label_slots 1, stencil " << s.name << " ] " << r.wrong_labels << " wrong labels ("
              << r.wrong_labels_off_boundary << " not next to a boundary), " << r.wrong_values << " of "
              << r.checked_values << " values away from boundaries off by more than 1e-10 (max "
              << r.max_value_error << "), " << r.nodes << " nodes\n";
  }
}

// Node sources and point sources on nodes carry their labels.
TEST(Labels, NodeSourcesCarryTheirLabels)
{
  const Grid2 g = cube_grid<2>(41, 1.0);
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> fim(g, tf);
  fim.add_source_node(g.node({5, 5}), 4);
  fim.add_source(g.coordinates(g.node({35, 35})), 9);
  const auto f = fim.solve();
  EXPECT_EQ(f.statistics().label_slots, 2);  // 0 = automatic: 2 slots for several labels
  EXPECT_EQ(f.label(g.node({5, 5})), 4);
  EXPECT_EQ(f.label(g.node({35, 35})), 9);
  EXPECT_EQ(f.value(g.node({35, 35})), 0.0);
  EXPECT_EQ(f.label(g.node({0, 10})), 4);
  EXPECT_EQ(f.label(g.node({40, 30})), 9);
  // One label: automatic choice of one slot.
  Fim<Grid2, Constant2> one(g, tf);
  one.add_source_node(g.node({5, 5}), 4);
  one.add_source_node(g.node({35, 35}), 4);
  EXPECT_EQ(one.solve().statistics().label_slots, 1);
}

// ================================================================== 4. thread-count invariance

template <class Grid, class Field>
void expect_same_fields(const Grid& g, const Field& a, const Field& b, const char* what)
{
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(typename Grid::Node_index(n))) continue;
    const double va = a.value(typename Grid::Node_index(n)), vb = b.value(typename Grid::Node_index(n));
    // Documented as bit-for-bit identical; the brief allows 1e-12.
    if(va < inf || vb < inf) {
      EXPECT_NEAR(va, vb, 1e-12) << what << ", " << g.describe(typename Grid::Node_index(n));
    }
    EXPECT_EQ(a.label(typename Grid::Node_index(n)), b.label(typename Grid::Node_index(n))) << what;
  }
}

TEST(Threads, SameResultForAnyThreadCount2d)
{
  // 97 x 89 nodes: several blocks, partial blocks at the border, a varying tensor, three labels.
  const Grid2 g({97, 89}, {0.021, 0.023}, Vec2(-1, -1));
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  typedef decltype(tf) Field;
  const std::vector<Vec2> src = {Vec2(-0.5, -0.4), Vec2(0.4, 0.3), Vec2(0.5, -0.7)};
  AG::Fim_options<double> o;
  o.label_slots = 2;
  auto run_seq = [&] {
    Fim<Grid2, Field, CGAL::Sequential_tag> fim(g, tf);
    for(std::size_t i = 0; i < src.size(); ++i) fim.add_source(src[i], int(i));
    return fim.solve(o);
  };
  auto run_par = [&](int threads) {
    Fim<Grid2, Field, CGAL::Parallel_tag> fim(g, tf);
    for(std::size_t i = 0; i < src.size(); ++i) fim.add_source(src[i], int(i));
    AG::Fim_options<double> p = o;
    p.number_of_threads = threads;
    return fim.solve(p);
  };
  const auto s = run_seq();
  const auto p1 = run_par(1);
  const auto p2 = run_par(2);
  EXPECT_EQ(p1.statistics().threads, 1);
  EXPECT_EQ(p2.statistics().threads, 2);
  expect_same_fields(g, s, p1, "sequential vs 1 thread");
  expect_same_fields(g, s, p2, "sequential vs 2 threads");
  EXPECT_EQ(s.statistics().iterations, p2.statistics().iterations);
}

TEST(Threads, SameResultForAnyThreadCount3d)
{
  const Grid3 g({29, 27, 25}, {0.07, 0.075, 0.08}, Vec3(-1, -1, -1));
  const Constant3 tf(rotated_3(1, 0.3, 0.1));
  auto run = [&](auto tag, int threads) {
    typedef decltype(tag) Tag;
    Fim<Grid3, Constant3, Tag> fim(g, tf);
    fim.add_source(Vec3(0.01, 0.02, -0.03), 0);
    fim.add_source(Vec3(0.6, 0.5, 0.4), 1);
    AG::Fim_options<double> o;
    o.number_of_threads = threads;
    o.initialization_radius = 0.15;
    return fim.solve(o);
  };
  const auto s = run(CGAL::Sequential_tag(), 0);
  expect_same_fields(g, s, run(CGAL::Parallel_tag(), 1), "sequential vs 1 thread");
  expect_same_fields(g, s, run(CGAL::Parallel_tag(), 2), "sequential vs 2 threads");
}

// ------------------------------------------------------------------ front width

// The front width changes the order of the updates, not the scheme: the solve converges to the
// same fixed point. The reference is the plain method (infinite width) on the same grid; the
// values may differ only by the changes below the tolerance (1e-12) that the two orders leave
// undone, hence 1e-10 (measured: 4e-16 on a 1000^2 torus).
template <class Grid, class Field>
void expect_same_fixed_point(const Grid& g, const Field& plain, const Field& f, double width)
{
  EXPECT_TRUE(f.statistics().converged) << "width " << width;
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    const typename Grid::Node_index k(n);
    if(!g.is_node(k)) continue;
    ASSERT_TRUE(plain.value(k) < inf && f.value(k) < inf) << "width " << width << ", " << g.describe(k);
    EXPECT_NEAR(plain.value(k), f.value(k), 1e-10) << "width " << width << ", " << g.describe(k);
    EXPECT_EQ(plain.label(k), f.label(k)) << "width " << width << ", " << g.describe(k);
  }
}

TEST(FrontWidth, SameFixedPointAsThePlainMethod2dWithLabels)
{
  const Grid2 g({97, 89}, {0.021, 0.023}, Vec2(-1, -1));
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  typedef decltype(tf) Field;
  const std::vector<Vec2> src = {Vec2(-0.5, -0.4), Vec2(0.4, 0.3), Vec2(0.5, -0.7)};
  auto run = [&](double width, int sources, int threads) {
    Fim<Grid2, Field, CGAL::Parallel_tag> fim(g, tf);
    for(int i = 0; i < sources; ++i) fim.add_source(src[std::size_t(i)], i);
    AG::Fim_options<double> o;
    o.front_width = width;
    o.label_slots = sources > 1 ? 2 : 0;
    o.number_of_threads = threads;
    return fim.solve(o);
  };
  for(int sources : {1, 3}) {
    const auto plain = run(inf, sources, 1);
    for(double width : {0.0, 0.25, 1.0, 4.0}) {
      const auto f = run(width, sources, 2);
      expect_same_fixed_point(g, plain, f, width);
      // Bit for bit the same for any number of threads, as without a window.
      expect_same_fields(g, f, run(width, sources, 1), "front width, 1 vs 2 threads");
      // One slot: the window changes the order of the updates. Two slots: it is not used.
      if(sources == 1 && width < 4) {
        EXPECT_NE(f.statistics().node_updates, plain.statistics().node_updates) << "width " << width;
      }
      if(sources > 1) {
        EXPECT_EQ(f.statistics().node_updates, plain.statistics().node_updates) << "width " << width;
      }
    }
  }
}

// The documented gain: on a parametric surface's curvature metric a width of 1 halves the updates
// (measured 3.42 to 1.76 updates per node on this 200^2 torus). It is that metric's default.
TEST(FrontWidth, SavesUpdatesOnTheTorusCurvatureMetric)
{
  const AG::Torus<Traits> torus(2, 1);
  const Grid2 g = AG::make_parameter_grid(torus, 200, 200);
  const AG::Curvature_tensor_metric<AG::Torus<Traits>> mc(torus, 0.1);
  auto run = [&](double width) {
    Fim<Grid2, AG::Curvature_tensor_metric<AG::Torus<Traits>>, CGAL::Parallel_tag> fim(g, mc);
    fim.add_source(Vec2(0.1, 0.2));
    AG::Fim_options<double> o;
    o.front_width = width;
    return fim.solve(o);
  };
  const auto plain = run(inf), narrow = run(1), by_default = run(-1);
  expect_same_fixed_point(g, plain, narrow, 1);
  EXPECT_LT(double(narrow.statistics().node_updates), 0.7 * double(plain.statistics().node_updates));
  EXPECT_EQ(by_default.statistics().node_updates, narrow.statistics().node_updates);
  expect_same_fields(g, narrow, by_default, "default vs width 1");
}

// Several label slots: the metric's default width (1 here) must not hold the fronts back. With the
// window on the smallest slot value, the front of one label waited for nodes whose smallest value
// came from another label: the 4-slot Voronoi solve of a 200^2 torus segmentation took 456,504
// iterations instead of 264. The cap (10 times the plain method's iterations) keeps a regression
// from running for minutes; the window is off with several slots, so the solves are the same.
TEST(FrontWidth, SeveralSlotsAreNotHeldBackOnTheTorusCurvatureMetric)
{
  const AG::Torus<Traits> torus(2, 1);
  const Grid2 g = AG::make_parameter_grid(torus, 120, 120);
  const AG::Curvature_tensor_metric<AG::Torus<Traits>> mc(torus, 0.1);
  const std::vector<Vec2> src = {Vec2(0.1, 0.2), Vec2(2.0, 0.5), Vec2(4.0, 3.0), Vec2(5.5, 5.0),
                                 Vec2(1.0, 4.0), Vec2(3.0, 1.5)};
  auto run = [&](double width, std::size_t cap) {
    Fim<Grid2, AG::Curvature_tensor_metric<AG::Torus<Traits>>, CGAL::Parallel_tag> fim(g, mc);
    for(std::size_t i = 0; i < src.size(); ++i) fim.add_source(src[i], int(i));
    AG::Fim_options<double> o;
    o.front_width = width;
    o.label_slots = 4;
    o.max_iterations = cap;
    return fim.solve(o);
  };
  const auto plain = run(inf, std::numeric_limits<std::size_t>::max());
  ASSERT_TRUE(plain.statistics().converged);
  const auto by_default = run(-1, 10 * plain.statistics().iterations);
  ASSERT_TRUE(by_default.statistics().converged) << by_default.statistics().iterations << " iterations";
  EXPECT_EQ(by_default.statistics().iterations, plain.statistics().iterations);
  expect_same_fields(g, plain, by_default, "4 slots, default width vs plain");
}

// In 3D too (a constant tensor, non-causal simplices, 2 labels).
TEST(FrontWidth, SameFixedPointAsThePlainMethod3d)
{
  const Grid3 g({21, 19, 17}, {0.1, 0.11, 0.12}, Vec3(-1, -1, -1));
  const Constant3 tf(rotated_3(1, 0.3, 0.1));
  auto run = [&](double width) {
    Fim<Grid3, Constant3, CGAL::Sequential_tag> fim(g, tf);
    fim.add_source(Vec3(0.01, 0.02, -0.03), 0);
    fim.add_source(Vec3(0.6, 0.5, 0.4), 1);
    AG::Fim_options<double> o;
    o.front_width = width;
    return fim.solve(o);
  };
  const auto plain = run(inf);
  for(double width : {0.0, 0.5, 2.0}) expect_same_fixed_point(g, plain, run(width), width);
  // A field without a default width (here a constant one) is solved by the plain method.
  EXPECT_EQ(run(-1).statistics().node_updates, plain.statistics().node_updates);
}

// ================================================================== 5. periodic wrap

// x periodic on [0, P), P = N h (no seam node), y not periodic. A node source at i0 = 1 (near
// the left edge). The distance of a constant tensor is the closed form of the nearest image.
// The sizes are deliberately not multiples of the grid's block side (a power of 2).
TEST(Periodic, WrapThroughTheSeam2d)
{
  const int nx = 50, ny = 21;
  const double h = 0.04;
  const double period = nx * h;
  const Grid2 g({nx, ny}, {h, h}, Vec2(0, 0), {true, false});
  EXPECT_NEAR(g.period(0), period, 1e-15);
  const Mat2 m = Vec2(1.0, 0.25).asDiagonal();  // diagonal: mirror-symmetric about x = x0
  const Constant2 tf(m);
  for(const auto& s : {default_stencil<2>(), AG::axis_stencil<2>()}) {
    SCOPED_TRACE("stencil " + s.name);
    Fim<Grid2, Constant2> fim(g, tf, s);
    const int i0 = 1, j0 = 10;
    fim.add_source_node(g.node({i0, j0}));
    const auto f = fim.solve();
    const Vec2 x0 = g.coordinates(g.node({i0, j0}));
    for(int i = 0; i < nx; ++i)
      for(int j = 0; j < ny; ++j) {
        const double v = f.value(g.node({i, j}));
        // Mirror symmetry about the source column, through the seam: node i0 + k and i0 - k
        // (mod nx) have the same value up to the solver tolerance (1e-12 per update).
        const int im = ((2 * i0 - i) % nx + nx) % nx;
        EXPECT_NEAR(v, f.value(g.node({im, j})), 1e-11 * (1 + v)) << "mirror of (" << i << ", " << j << ")";
        // Closed form with the minimal image. This diagonal tensor is aligned with the grid,
        // so even the 4-neighbour scheme is accurate: first-order error of at most about
        // 2 cells' cost (1 + log) on this coarse grid; 4% relative beyond two cells of the
        // source, absolute 2 h sqrt(max N) near it.
        Vec2 d = g.coordinates(g.node({i, j})) - x0;
        d[0] -= period * std::round(d[0] / period);
        const double exact = closed_form<2>(m, d);
        EXPECT_NEAR(v, exact, (std::max)(0.04 * exact, 2 * h * 2.0)) << "node (" << i << ", " << j << ")";
      }
    // The nodes at the right edge are reached through the seam: nearer than straight across.
    const double right = f.value(g.node({nx - 1, j0}));
    EXPECT_NEAR(right, 2 * h, 1e-12);  // two cells through the seam along the x axis (exact 1-D)
    EXPECT_LT(right, f.value(g.node({i0 + 3, j0})));
  }
}

TEST(Periodic, WrapThroughTheSeam3d)
{
  // z periodic, 19 nodes (not a multiple of the 3D block side 8), source near z = 0.
  const Grid3 g({13, 11, 19}, {0.1, 0.1, 0.1}, Vec3(0, 0, 0), {false, false, true});
  const Constant3 tf(Mat3(Vec3(1.0, 0.5, 0.2).asDiagonal()));
  for(const auto& s : {default_stencil<3>(), AG::axis_stencil<3>()}) {
    SCOPED_TRACE("stencil " + s.name);
    Fim<Grid3, Constant3> fim(g, tf, s);
    const int k0 = 0;
    fim.add_source_node(g.node({6, 5, k0}));
    const auto f = fim.solve();
    for(int i = 0; i < 13; ++i)
      for(int j = 0; j < 11; ++j)
        for(int k = 0; k < 19; ++k) {
          const double v = f.value(g.node({i, j, k}));
          // Mirror symmetry through the seam (z -> -z about the source) and in x, y: the
          // solver tolerance (1e-12 per update).
          EXPECT_NEAR(v, f.value(g.node({i, j, (19 - k) % 19})), 1e-11 * (1 + v))
              << "z mirror of (" << i << ", " << j << ", " << k << ")";
          EXPECT_NEAR(v, f.value(g.node({12 - i, 10 - j, k})), 1e-11 * (1 + v))
              << "xy mirror of (" << i << ", " << j << ", " << k << ")";
        }
    // Along the z axis the 1-D value is exact: k cells through the seam cost k h / sqrt(0.2).
    EXPECT_NEAR(f.value(g.node({6, 5, 18})), 0.1 / std::sqrt(0.2), 1e-12);
    EXPECT_NEAR(f.value(g.node({6, 5, 15})), 0.4 / std::sqrt(0.2), 1e-12);
  }
}

// A point source between the seam nodes: exact initialisation with the minimal image.
TEST(Periodic, PointSourceStraddlingTheSeam)
{
  const int nx = 37;
  const double h = 0.05, period = nx * h;
  const Grid2 g({nx, 15}, {h, h}, Vec2(0, 0), {true, false});
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> fim(g, tf);
  const Vec2 src(period - 0.3 * h, 7 * h);  // between node nx-1 and node 0 (across the seam)
  fim.add_source(src);
  const auto f = fim.solve();
  // The corners of the cell get the exact isotropic distance (minimal image): 1e-14.
  EXPECT_NEAR(f.value(g.node({nx - 1, 7})), 0.7 * h, 1e-14);
  EXPECT_NEAR(f.value(g.node({0, 7})), 0.3 * h, 1e-14);
  // Farther nodes: isotropic closed form with the nearest image, first-order error; 3% relative
  // or one cell's cost absolute.
  for(int i = 0; i < nx; ++i)
    for(int j = 0; j < 15; ++j) {
      Vec2 d = g.coordinates(g.node({i, j})) - src;
      d[0] -= period * std::round(d[0] / period);
      EXPECT_NEAR(f.value(g.node({i, j})), d.norm(), (std::max)(0.03 * d.norm(), h)) << i << ", " << j;
    }
}

// ================================================================== 6. stop distance, cap, callback

// Solves from one point source with and without a stop distance and compares. With `exact`,
// reached values must equal the unrestricted ones. Otherwise (non-causal simplices, documented in
// Fim_options::stop_distance: a node can depend on larger values cut off beyond the stop) they
// must be upper bounds of them, within a quarter of one cell's largest cost
// h sqrt(lambda_max(M^-1)), far below the scheme's own error.
void check_stop_distance(const Mat2& m, const AG::Grid_stencil<2>& s, double stop, bool exact = true)
{
  SCOPED_TRACE("stencil " + s.name);
  const Grid2 g = cube_grid<2>(81, 1.0);
  const double h = 0.025;
  const double lmax_dual = Eigen::SelfAdjointEigenSolver<Mat2>(m.inverse()).eigenvalues().maxCoeff();
  const Constant2 tf(m);
  Fim<Grid2, Constant2> fim(g, tf, s);
  fim.add_source(Vec2(0.013, -0.021));
  const auto full = fim.solve();
  AG::Fim_options<double> o;
  o.stop_distance = stop;
  const auto part = fim.solve(o);
  EXPECT_TRUE(part.statistics().converged);
  std::size_t reached = 0, beyond = 0, differ = 0;
  double max_diff = 0;
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(n)) continue;
    if(part.is_reached(n)) {
      ++reached;
      EXPECT_LE(part.value(n), stop);
      EXPECT_EQ(part.label(n), 0);
      // Reached nodes carry the unrestricted value: 1e-10 for two fixed points reached to
      // the solver tolerance (1e-12 per update).
      const double d = std::abs(part.value(n) - full.value(n));
      EXPECT_GE(part.value(n), full.value(n) - 1e-10) << g.describe(n);
      max_diff = (std::max)(max_diff, d);
      if(d > (exact ? 1e-10 : 0.25 * h * std::sqrt(lmax_dual))) ++differ;
    } else {
      ++beyond;
      EXPECT_EQ(part.label(n), -1);
      EXPECT_EQ(part.value(n), inf);
      // Unreached nodes lie beyond the stop distance, or (non-causal stencils) so close to it
      // that losing the larger neighbours beyond the cut raised them above it.
      EXPECT_GT(full.value(n), stop - h * std::sqrt(lmax_dual)) << g.describe(n);
    }
  }
  EXPECT_EQ(differ, 0u) << "reached nodes whose value differs from the unrestricted solve (max difference "
                        << max_diff << ")";
  EXPECT_GT(reached, 100u);
  EXPECT_GT(beyond, 100u);
  EXPECT_EQ(part.statistics().reached_nodes, reached);
}

TEST(Stopping, StopDistanceDefaultStencil)
{
  check_stop_distance(Mat2::Identity(), default_stencil<2>(), 0.6);
  check_stop_distance(rotated_2(30, 1, 0.1), default_stencil<2>(), 0.8);
}

TEST(Stopping, StopDistanceAxisStencilIsotropic)
{
  check_stop_distance(Mat2::Identity(), AG::axis_stencil<2>(), 0.6);
}

// With a strongly anisotropic rotated tensor the 4- and 8-neighbour stencils have simplices
// that are not causal (obtuse in the metric): a node's value can depend on a larger value, so
// cutting the front at the stop distance can change the values just below it.
TEST(Stopping, StopDistanceNonCausalStencils)
{
  // Measured differences: axis 0.0126 (ratio 3.16) and 0.0035 (ratio 10), 8 neighbours 2.7e-9,
  // 16 neighbours 0.
  check_stop_distance(rotated_2(30, 1, 0.1), AG::axis_stencil<2>(), 0.8, false);
  check_stop_distance(rotated_2(30, 1, 0.01), AG::axis_stencil<2>(), 1.5, false);
  check_stop_distance(rotated_2(30, 1, 0.01), AG::box_stencil<2>(), 1.5, false);
  check_stop_distance(rotated_2(30, 1, 0.01), default_stencil<2>(), 1.5);
  check_stop_distance(rotated_2(30, 1, 0.01), AG::wide_stencil_2(), 1.5);
}

TEST(Stopping, IterationCapReportsNotConverged)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> fim(g, tf);
  fim.add_source(Vec2(0, 0));
  const auto full = fim.solve();
  EXPECT_TRUE(full.statistics().converged);
  EXPECT_GT(full.statistics().iterations, 2u);
  AG::Fim_options<double> o;
  o.max_iterations = 2;
  const auto capped = fim.solve(o);
  EXPECT_FALSE(capped.statistics().converged);
  EXPECT_EQ(capped.statistics().iterations, 2u);
  EXPECT_LT(capped.statistics().reached_nodes, full.statistics().reached_nodes);
  // Values computed so far are upper bounds of the converged ones (values only decrease).
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(g.is_node(n) && capped.is_reached(n)) {
      EXPECT_GE(capped.value(n), full.value(n) - 1e-12);
    }
  }
}

TEST(Stopping, ProgressCallbackIsCalledAndCanCancel)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> fim(g, tf);
  fim.add_source(Vec2(0, 0));
  std::vector<AG::Fim_progress> seen;
  AG::Fim_options<double> o;
  o.progress = [&](const AG::Fim_progress& p) {
    seen.push_back(p);
    return true;
  };
  const auto f = fim.solve(o);
  EXPECT_TRUE(f.statistics().converged);
  ASSERT_EQ(seen.size(), f.statistics().iterations);
  for(std::size_t k = 0; k < seen.size(); ++k) {
    EXPECT_EQ(seen[k].iterations, k + 1);
    if(k > 0) {
      EXPECT_GE(seen[k].node_updates, seen[k - 1].node_updates);
    }
  }
  EXPECT_EQ(seen.back().active_blocks, 0u);
  EXPECT_EQ(seen.back().node_updates, f.statistics().node_updates);

  int calls = 0;
  o.progress = [&](const AG::Fim_progress&) { return ++calls < 3; };
  const auto cancelled = fim.solve(o);
  EXPECT_EQ(calls, 3);
  EXPECT_FALSE(cancelled.statistics().converged);
  EXPECT_EQ(cancelled.statistics().iterations, 3u);
}

// The free function forwards its named parameters.
TEST(Stopping, FreeFunctionNamedParameters)
{
  const Grid2 g = cube_grid<2>(41, 1.0);
  const Constant2 tf(rotated_2(30, 1, 0.1));
  const std::vector<Vec2> src = {Vec2(-0.3, 0.1), Vec2(0.4, -0.2)};
  const auto f = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(g, tf, src);
  Fim<Grid2, Constant2> fim(g, tf);
  fim.add_source(src[0], 0);
  fim.add_source(src[1], 1);
  expect_same_fields(g, f, fim.solve(), "free function vs class");

  int calls = 0;
  const auto s = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(
      g, tf, src, AG::parameters::stop_distance(0.5).callback([&](const AG::Fim_progress&) {
        ++calls;
        return true;
      }));
  EXPECT_GT(calls, 0);
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(g.is_node(n) && s.is_reached(n)) {
      EXPECT_LE(s.value(n), 0.5);
    }
  }
  EXPECT_LT(s.statistics().reached_nodes, g.number_of_nodes());

  const auto c = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(
      g, tf, src, CGAL::parameters::number_of_iterations(1));
  EXPECT_FALSE(c.statistics().converged);
  EXPECT_EQ(c.statistics().iterations, 1u);
}

// ================================================================== 9. invalid input



TEST(InvalidInput, ConstantTensorNotSpd)
{
  const Grid2 g = cube_grid<2>(11, 1.0);
  Mat2 m;
  m << 1, 0, 0, -2;
  const Constant2 tf(m);
  AG_EXPECT_INVALID((Fim<Grid2, Constant2>(g, tf)), "not symmetric positive definite");
  AG_EXPECT_INVALID((Fim<Grid2, Constant2>(g, tf)), "-2");
  Mat2 z = Mat2::Zero();
  const Constant2 tz(z);
  AG_EXPECT_INVALID((Fim<Grid2, Constant2>(g, tz)), "not symmetric positive definite");
}

TEST(InvalidInput, ConstantTensorNaN)
{
  const Grid3 g = cube_grid<3>(5, 1.0);
  Mat3 m = Mat3::Identity();
  m(1, 2) = m(2, 1) = std::numeric_limits<double>::quiet_NaN();
  const Constant3 tf(m);
  AG_EXPECT_INVALID((Fim<Grid3, Constant3>(g, tf)), "non-finite");
  AG_EXPECT_INVALID((Fim<Grid3, Constant3>(g, tf)), "nan");
  Mat3 i = Mat3::Identity();
  i(0, 0) = inf;
  const Constant3 ti(i);
  AG_EXPECT_INVALID((Fim<Grid3, Constant3>(g, ti)), "inf");
}

TEST(InvalidInput, ConstantTensorNotSymmetric)
{
  const Grid2 g = cube_grid<2>(11, 1.0);
  Mat2 m;
  m << 1, 0.5, 0.25, 1;
  const Constant2 tf(m);
  AG_EXPECT_INVALID((Fim<Grid2, Constant2>(g, tf)), "not symmetric");
  AG_EXPECT_INVALID((Fim<Grid2, Constant2>(g, tf)), "0.25");
}

TEST(InvalidInput, FunctorTensorNotSpdAtOneNode)
{
  const Grid2 g({11, 9}, {0.1, 0.1}, Vec2(0, 0));
  // Non-SPD only at node (3, 5), at (0.3, 0.5).
  auto bad = [](const Vec2& x) -> Mat2 {
    Mat2 m = Mat2::Identity();
    if(std::abs(x[0] - 0.3) < 1e-9 && std::abs(x[1] - 0.5) < 1e-9) m(1, 1) = -0.5;
    return m;
  };
  const auto tf = AG::make_tensor_field<Traits, 2>(bad);
  typedef decltype(tf) Field;
  AG_EXPECT_INVALID((Fim<Grid2, Field>(g, tf)), "node (3, 5)");
  AG_EXPECT_INVALID((Fim<Grid2, Field>(g, tf)), "-0.5");
  AG_EXPECT_INVALID((Fim<Grid2, Field>(g, tf)), "not symmetric positive definite");
  // 3D: NaN at node (1, 2, 3) only.
  const Grid3 g3({4, 4, 4}, {1.0, 1.0, 1.0}, Vec3(0, 0, 0));
  auto nan3 = [](const Vec3& x) -> Mat3 {
    Mat3 m = Mat3::Identity();
    if((x - Vec3(1, 2, 3)).norm() < 1e-9) m(2, 2) = std::numeric_limits<double>::quiet_NaN();
    return m;
  };
  const auto tf3 = AG::make_tensor_field<Traits, 3>(nan3);
  typedef decltype(tf3) Field3;
  AG_EXPECT_INVALID((Fim<Grid3, Field3>(g3, tf3)), "node (1, 2, 3)");
  AG_EXPECT_INVALID((Fim<Grid3, Field3>(g3, tf3)), "non-finite");
}

// The tensors are prepared by several threads with Parallel_tag: the error must name the same
// node as the sequential preparation (the first bad node in slot order, although later blocks
// may be processed first), and a valid field must give bit-identical distances.
TEST(InvalidInput, ParallelPreparationNamesTheSameNode)
{
  const Grid2 g({200, 150}, {0.01, 0.01}, Vec2(0, 0));
  // Non-SPD on a scattered set of nodes, in many blocks.
  auto bad = [](const Vec2& x) -> Mat2 {
    Mat2 m = Mat2::Identity();
    const int i = int(std::lround(x[0] / 0.01)), j = int(std::lround(x[1] / 0.01));
    if(i > 40 && (i * 7 + j * 13) % 97 == 3) m(0, 0) = -1 - 0.001 * i;
    return m;
  };
  const auto tf = AG::make_tensor_field<Traits, 2>(bad);
  typedef decltype(tf) Field;
  auto message = [&](auto tag) {
    try {
      Fim<Grid2, Field, decltype(tag)> fim(g, tf);
    } catch(const AG::Invalid_input& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string seq = message(CGAL::Sequential_tag());
  EXPECT_THAT(seq, ::testing::HasSubstr("not symmetric positive definite"));
  // The first bad node in slot order: the smallest (block, local index) among the bad nodes.
  Grid2::Node_index first = Grid2::null_node;
  for(Grid2::Node_index n = 0; n < g.number_of_slots() && first == Grid2::null_node; ++n)
    if(g.is_node(n) && bad(g.coordinates(n))(0, 0) < 0) first = n;
  ASSERT_NE(first, Grid2::null_node);
  EXPECT_THAT(seq, ::testing::HasSubstr(g.describe(first)));
#ifdef CGAL_LINKED_WITH_TBB
  for(int run = 0; run < 5; ++run) EXPECT_EQ(message(CGAL::Parallel_tag()), seq);
  const auto sw = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  typedef decltype(sw) Swirl_field;
  Fim<Grid2, Swirl_field, CGAL::Sequential_tag> fs(g, sw);
  Fim<Grid2, Swirl_field, CGAL::Parallel_tag> fp(g, sw);
  EXPECT_EQ(fs.local_update().max_step_cost(), fp.local_update().max_step_cost());
  fs.add_source(Vec2(1.003, 0.7));
  fp.add_source(Vec2(1.003, 0.7));
  const auto a = fs.solve(), b = fp.solve();
  ASSERT_EQ(a.values().size(), b.values().size());
  EXPECT_TRUE(a.values() == b.values());  // exactly, not to a tolerance
#endif
}

TEST(InvalidInput, Sources)
{
  const Grid2 g = cube_grid<2>(11, 1.0);
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> fim(g, tf);
  AG_EXPECT_INVALID(fim.add_source(Vec2(5, 0.5)), "outside the domain");
  AG_EXPECT_INVALID(fim.add_source(Vec2(5, 0.5)), "(5, 0.5)");
  AG_EXPECT_INVALID(fim.add_source(Vec2(0, -1.25)), "-1.25");
  AG_EXPECT_INVALID(fim.add_source(Vec2(std::numeric_limits<double>::quiet_NaN(), 0)), "non-finite");
  AG_EXPECT_INVALID(fim.add_source(Vec2(std::numeric_limits<double>::quiet_NaN(), 0)), "nan");
  AG_EXPECT_INVALID(fim.add_source(Vec2(0, inf)), "inf");
  AG_EXPECT_INVALID(fim.add_source(Vec2(0, 0), -3), "label -3");
  AG_EXPECT_INVALID(fim.add_source_node(g.node({1, 1}), -1), "label -1");
  AG_EXPECT_INVALID(fim.add_source_node(Grid2::null_node), "not a node");
  AG_EXPECT_INVALID(fim.add_source_node(Grid2::Node_index(g.number_of_slots() + 7)),
                    std::to_string(g.number_of_slots() + 7));
  EXPECT_EQ(fim.number_of_sources(), 0u);  // rejected sources are not kept
  AG_EXPECT_INVALID(fim.solve(), "no source");
  fim.add_source(Vec2(0.5, 0.5));
  EXPECT_EQ(fim.number_of_sources(), 1u);
  fim.clear_sources();
  AG_EXPECT_INVALID(fim.solve(), "no source");
}

TEST(InvalidInput, SourceInSparseGridAwayFromNodes)
{
  // Keep only x < 0.3: a point at x = 0.8 is inside the bounding box but has no node near it.
  const Grid2 g({11, 11}, {0.1, 0.1}, Vec2(0, 0), {false, false},
                [](const Grid2::Grid_index& i) { return i[0] <= 3; });
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> fim(g, tf);
  AG_EXPECT_INVALID(fim.add_source(Vec2(0.875, 0.5)), "(0.875, 0.5)");
  AG_EXPECT_INVALID(fim.add_source(Vec2(0.875, 0.5)), "no node");
  AG_EXPECT_INVALID(fim.add_source_node(Grid2::Node_index(g.node({2, 2}) + 9)), "not a node");
  fim.add_source(Vec2(0.15, 0.5));
  EXPECT_NO_THROW(fim.solve());
}

TEST(InvalidInput, Options)
{
  const Grid2 g = cube_grid<2>(11, 1.0);
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> fim(g, tf);
  fim.add_source(Vec2(0, 0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    AG::Fim_options<double> o;
    o.tolerance = -1;
    AG_EXPECT_INVALID(fim.solve(o), "tolerance -1");
    o.tolerance = nan;
    AG_EXPECT_INVALID(fim.solve(o), "tolerance");
    AG_EXPECT_INVALID(fim.solve(o), "nan");
  }
  {
    AG::Fim_options<double> o;
    o.stop_distance = nan;
    AG_EXPECT_INVALID(fim.solve(o), "stop distance");
    AG_EXPECT_INVALID(fim.solve(o), "nan");
    o.stop_distance = -2;
    AG_EXPECT_INVALID(fim.solve(o), "stop distance -2");
  }
  {
    AG::Fim_options<double> o;
    o.label_slots = 7;
    AG_EXPECT_INVALID(fim.solve(o), "label slots 7");
    o.label_slots = -1;
    AG_EXPECT_INVALID(fim.solve(o), "label slots -1");
  }
  {
    AG::Fim_options<double> o;
    o.initialization_radius = -0.5;
    AG_EXPECT_INVALID(fim.solve(o), "initialization radius -0.5");
    o.initialization_radius = nan;
    AG_EXPECT_INVALID(fim.solve(o), "initialization radius");
    o.initialization_radius = inf;
    AG_EXPECT_INVALID(fim.solve(o), "initialization radius");
  }
  {
    AG::Fim_options<double> o;
    o.max_block_sweeps = 0;
    AG_EXPECT_INVALID(fim.solve(o), "sweeps 0");
    AG::Fim_options<double> p;
    p.number_of_threads = -4;
    AG_EXPECT_INVALID(fim.solve(p), "threads -4");
    AG::Fim_options<double> q;
    q.front_width = nan;
    AG_EXPECT_INVALID(fim.solve(q), "front width is NaN");
  }
  // Valid edge values are accepted.
  AG::Fim_options<double> ok;
  ok.tolerance = 0;
  ok.stop_distance = 0;
  ok.label_slots = 4;
  EXPECT_NO_THROW(fim.solve(ok));
}

// ================================================================== 10. kernel genericity

template <class K>
class KernelGeneric : public ::testing::Test
{};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(KernelGeneric, Kernels);

TYPED_TEST(KernelGeneric, ConstantTensorSolve2dAnd3d)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Tr;
  typedef typename Tr::FT FT;
  {
    typedef AG::Regular_grid<Tr, 2> G;
    typedef AG::Constant_tensor_field<Tr, 2> F;
    typedef typename Tr::template Matrix<2> M;
    typedef typename G::Coordinates C;
    M m;
    m << FT(0.775), FT(0.3897114317), FT(0.3897114317), FT(0.325);
    const G g({41, 41}, {FT(0.05), FT(0.05)}, C(FT(-1), FT(-1)));
    const F tf(m);
    AG::Fast_iterative_method<G, F, CGAL::Sequential_tag> fim(g, tf);
    fim.add_source(C(FT(0.01), FT(-0.02)), 2);
    AG::Fim_options<FT> o;
    o.initialization_radius = FT(0.2);
    const auto f = fim.solve(o);
    EXPECT_TRUE(f.statistics().converged);
    const M n = m.inverse();
    for(typename G::Node_index k = 0; k < g.number_of_slots(); ++k) {
      if(!g.is_node(k)) continue;
      const C d = g.coordinates(k) - C(FT(0.01), FT(-0.02));
      const double exact = std::sqrt(CGAL::to_double(d.dot(n * d)));
      // Default stencil at h = 0.05 (20 cells per unit): first-order error, measured Linf
      // 0.07 for this ratio-3.16 tensor; 0.12 absolute.
      EXPECT_NEAR(CGAL::to_double(f.value(k)), exact, 0.12);
      EXPECT_EQ(f.label(k), 2);
    }
    FT v;
    C grad;
    EXPECT_TRUE(f.interpolate(C(FT(0.52), FT(0.33)), v, grad));
  }
  {
    typedef AG::Regular_grid<Tr, 3> G;
    typedef typename G::Coordinates C;
    auto iso = [](const C&) { return Eigen::Matrix<FT, 3, 3>::Identity().eval(); };
    const auto tf = AG::make_tensor_field<Tr, 3>(iso);
    const G g({9, 9, 9}, {FT(0.25), FT(0.25), FT(0.25)}, C(FT(-1), FT(-1), FT(-1)));
    AG::Fast_iterative_method<G, decltype(tf), CGAL::Parallel_if_available_tag> fim(g, tf, AG::axis_stencil<3>());
    fim.add_source_node(g.node({4, 4, 4}));
    const auto f = fim.solve();
    // Along the axes the 6-neighbour isotropic solution is exact: k h.
    EXPECT_NEAR(CGAL::to_double(f.value(g.node({8, 4, 4}))), 1.0, 1e-14);
    EXPECT_NEAR(CGAL::to_double(f.value(g.node({4, 0, 4}))), 1.0, 1e-14);
    // The isotropic 6-neighbour value at the diagonal node (1, 1, 1) h, by hand: the face-diagonal
    // nodes (0, 1, 1) h get the 2-D Godunov root of 2 (a - h)^2 = h^2, a = h (1 + 1/sqrt 2), and
    // (1, 1, 1) h the octant root of 3 (g - a)^2 = h^2, g = a + h / sqrt 3 (rounding: 1e-14).
    EXPECT_NEAR(CGAL::to_double(f.value(g.node({5, 4, 5}))), 0.25 * (1 + 1 / std::sqrt(2.0)), 1e-14);
    EXPECT_NEAR(CGAL::to_double(f.value(g.node({5, 5, 5}))),
                0.25 * (1 + 1 / std::sqrt(2.0) + 1 / std::sqrt(3.0)), 1e-14);
  }
}

} // namespace
