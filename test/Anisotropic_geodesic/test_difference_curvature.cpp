// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the difference-curvature metric MDC (method notes, section 2) and of the tangent-plane
// tensor field mapped to parameter coordinates (section 1):
//  (a) the transported difference vanishes on a cylinder and on a sphere (closed form: l = 0,
//      MDC = I / delta_DC), while the naive one does not on the cylinder (closed form of the JSON note);
//  (b) the compound cylinder of shared/reference/reference_cases.json (a sharp step between two nodes);
//  (c) the invariance of normalised mode under uniform scaling, and the drift of paper-literal mode
//      with the grid step (observed orders over four grids);
//  (d) the metric through Fast_iterative_method on a torus, bounded by the isotropic solve
//      (comparison principle of the monotone scheme);
//  the tangent tensor field against G^-1 and against the curvature metric (closed-form principal
//  frame of the torus from the point and the normal); and the rejection of bad input.
//
// Every numeric comparison states beside it why its tolerance is what it is.

// The headers under test come first: they must be self-contained.
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Tangent_tensor_field.h>

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;

const double pi = 3.14159265358979323846;
const double nan_value = std::numeric_limits<double>::quiet_NaN();

// Rounding floor of a difference of O(1) tensors: each entry of M3(x) - R M3(nb) R^T carries a few
// ulps (1e-16) of error from the rotation and the jet; divided by a neighbour distance >= 0.01 in
// normalised mode this stays below 1e-13. 1e-12 leaves a margin and is far below any real
// difference here (>= 1e-2).
const double zero_l = 1e-12;
// Values of the reference file have 10 significant digits (meta.tolerance_rationale).
const double ref_tol = 1e-9;

template <class K>
class DifferenceCurvature : public ::testing::Test
{
};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel>
  Kernels;
TYPED_TEST_SUITE(DifferenceCurvature, Kernels);

// A surface of revolution with a sharp step of radius: r1 below z_step, r2 above, each part an
// exact cylinder (r' = 0 on both sides). The reference numbers assume this: the curvature tensor
// jumps between two grid nodes. Local to the test (the smooth Compound_cylinder is another model).
template <class Traits_>
class Sharp_step_cylinder
  : public AG::internal::Parametric_surface_base<Traits_, Sharp_step_cylinder<Traits_>>
{
  typedef AG::internal::Parametric_surface_base<Traits_, Sharp_step_cylinder<Traits_>> Base;

public:
  typedef Traits_ Traits;
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_3 Point_3;
  typedef AG::Parametric_surface_jet<Traits> Jet;

  Sharp_step_cylinder(const FT& r1, const FT& r2, const FT& z_step, const FT& h)
    : Base(FT(0), AG::internal::ag_two_pi<FT>(), true, FT(0), h, false), r1_(r1), r2_(r2), z_step_(z_step)
  {}

  FT radius_at(const FT& v) const { return v < z_step_ ? r1_ : r2_; }

  Jet jet(const FT& u, const FT& v) const
  {
    const FT r = radius_at(v), su = FT(std::sin(CGAL::to_double(u))), cu = FT(std::cos(CGAL::to_double(u)));
    const FT o(0), l(1);
    Jet j;
    j.S << r * cu, r * su, v;
    j.S_u << -r * su, r * cu, o;
    j.S_v << o, o, l;
    j.S_uu << -r * cu, -r * su, o;
    j.S_uv << o, o, o;
    j.S_vv << o, o, o;
    return j;
  }

private:
  FT r1_, r2_, z_step_;
};

template <class Grid, class F>
void for_each_node(const Grid& grid, F f)
{
  for(std::size_t i = 0; i < grid.number_of_slots(); ++i)
    if(grid.is_node(typename Grid::Node_index(i)))
      f(typename Grid::Node_index(i));
}

// |a - b| <= tol * max(|b|, floor) in the max norm of matrices.
template <class A, class B>
::testing::AssertionResult near_matrix(const A& a, const B& b, double tol, double floor = 0)
{
  double scale = floor, err = 0;
  for(int i = 0; i < b.rows(); ++i)
    for(int j = 0; j < b.cols(); ++j) {
      scale = std::max(scale, std::abs(CGAL::to_double(b(i, j))));
      err = std::max(err, std::abs(CGAL::to_double(a(i, j)) - CGAL::to_double(b(i, j))));
    }
  if(err <= tol * scale)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max entry error " << err << " > " << tol << " * " << scale << "\n"
                                       << a << "\nvs\n" << b;
}

// Checks that every difference is zero and M_uv = G^-1 / delta_DC at every node (MDC3 = I / delta_DC).
template <class Metric, class Grid, class Surface>
void expect_flat_difference(const Metric& mdc, const Grid& grid, const Surface& s, double delta_dc)
{
  double lmax = 0, gmax = 0;
  int bad = 0;
  for_each_node(grid, [&](typename Grid::Node_index n) {
    for(double l : mdc.differences(n)) lmax = std::max(lmax, std::abs(CGAL::to_double(l)));
    gmax = std::max(gmax, CGAL::to_double(mdc.eigenvalues(n)[0]));
    const auto uv = grid.coordinates(n);
    const auto g = AG::compute_parametric_geometry(s, uv[0], uv[1]);
    // M_uv = G^-1 J^T (delta_DC I + C)^-1 J G^-1 with C ~ 1e-24: a few roundings of well-conditioned
    // 2 x 2 products (cond G <= 1/sin^2 of the first staggered polar angle, < 1e3 here).
    if(!near_matrix(mdc(n, uv), g.G_inverse / delta_dc, 1e-12)) {
      if(++bad < 3) ADD_FAILURE() << "M_uv != G^-1 / delta_DC at " << grid.describe(n);
    }
  });
  EXPECT_EQ(bad, 0);
  EXPECT_LE(lmax, zero_l);
  EXPECT_LE(gmax, 4 * zero_l * zero_l); // g = sum of l^2
}

// ------------------------------------------------------------------ (a) cylinder and sphere

TYPED_TEST(DifferenceCurvature, TransportedDifferenceVanishesOnCylinder)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef AG::Cylinder<Traits> Surface;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  const nlohmann::json& cc = ref.at("compound_cylinder");
  const double r = cc.at("r1").get<double>(), delta = cc.at("delta").get<double>();
  const double delta_dc = 0.1;

  const Surface cyl(r, 2);
  const int nu = 48, nv = 11;
  const Grid grid({nu, nv}, {FT(2 * pi / nu), FT(0.2)}, typename Grid::Coordinates(0, 0), {true, false});
  for(auto mode : {AG::Difference_curvature_mode::NORMALISED, AG::Difference_curvature_mode::PAPER_LITERAL}) {
    const Metric mdc(cyl, grid, delta, delta_dc, mode);
    expect_flat_difference(mdc, grid, cyl, delta_dc);
  }

  // Without transport the tangent frames of neighbours around the axis differ by the angle
  // dtheta: l_theta = sqrt(2) s_around sin(dtheta) (the JSON note), not 0; along the axis 0.
  const Metric naive(cyl, grid, delta, delta_dc, AG::Difference_curvature_mode::PAPER_LITERAL, FT(1),
                     AG::Difference_curvature_transport::NONE);
  const double s_around = cc.at("MC_part1").at("s_around").get<double>();
  const double expected = std::sqrt(2.0) * s_around * std::sin(2 * pi / nu);
  for_each_node(grid, [&](typename Grid::Node_index n) {
    const auto& l = naive.differences(n);
    // s_around has 10 significant digits.
    EXPECT_NEAR(CGAL::to_double(l[0]), expected, ref_tol * expected) << grid.describe(n);
    EXPECT_NEAR(CGAL::to_double(l[1]), expected, ref_tol * expected) << grid.describe(n);
    EXPECT_LE(std::abs(CGAL::to_double(l[2])), zero_l);
    EXPECT_LE(std::abs(CGAL::to_double(l[3])), zero_l);
    // T has the rows l t_u and -l t_u: C = 2 l^2 t_u t_u^T, so g = (2 l^2, 0), and MDC is wrongly slow around.
    EXPECT_NEAR(CGAL::to_double(naive.eigenvalues(n)[0]), 2 * expected * expected, 2 * ref_tol * 2 * expected * expected);
  });
  EXPECT_GT(expected, 0.1); // the naive error is not small at 48 nodes per turn
}

TYPED_TEST(DifferenceCurvature, TransportedDifferenceVanishesOnSphere)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef AG::Sphere<Traits> Surface;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  const Surface sphere(1.5);
  const int nt = 24, np = 48;
  const double delta = 0.1, delta_dc = 0.25;
  // Staggered polar axis (method notes, section 1), not periodic: at the first and last rows the
  // other side is reused.
  const Grid grid({nt, np}, {FT(pi / nt), FT(2 * pi / np)}, typename Grid::Coordinates(pi / (2 * nt), 0),
                  {false, true});
  // With poles, the neighbour across the pole of (0, i) is (0, i + np / 2): transported, the
  // difference is still 0.
  const Grid polar = Grid::with_poles({nt, np}, {FT(pi / nt), FT(2 * pi / np)},
                                      typename Grid::Coordinates(pi / (2 * nt), 0));
  for(auto mode : {AG::Difference_curvature_mode::NORMALISED, AG::Difference_curvature_mode::PAPER_LITERAL}) {
    expect_flat_difference(Metric(sphere, grid, delta, delta_dc, mode), grid, sphere, delta_dc);
    expect_flat_difference(Metric(sphere, polar, delta, delta_dc, mode), polar, sphere, delta_dc);
  }
  // Exponent p = 2 as well: M3 = f^2 P is still transported onto itself.
  expect_flat_difference(Metric(sphere, grid, delta, delta_dc, AG::Difference_curvature_mode::NORMALISED, FT(2)),
                         grid, sphere, delta_dc);
}

// ------------------------------------------------------------------ (b) compound cylinder

TYPED_TEST(DifferenceCurvature, CompoundCylinderReference)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef Sharp_step_cylinder<Traits> Surface;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  const nlohmann::json& cc = ref.at("compound_cylinder");
  const double r1 = cc.at("r1").get<double>(), r2 = cc.at("r2").get<double>(), delta = cc.at("delta").get<double>();
  const double l_ref = cc.at("l_axial_across_junction").get<double>();
  const double g_ref = cc.at("g").at(0).get<double>();
  const double axis_ref = cc.at("MDC_at_junction").at("axis_direction").get<double>();
  const double around_ref = cc.at("MDC_at_junction").at("around_direction").get<double>();
  const double away_ref = cc.at("MDC_away_from_junction").at("both").get<double>();
  ASSERT_DOUBLE_EQ(cc.at("g").at(1).get<double>(), 0.0);
  ASSERT_DOUBLE_EQ(cc.at("l_around").get<double>(), 0.0);

  // v in [0, 2] with step 0.1; the radius jumps at z = 1.05, between rows 10 and 11.
  const int nu = 32, nv = 21;
  const Surface s(r1, r2, 1.05, 2);
  const Grid grid({nu, nv}, {FT(2 * pi / nu), FT(0.1)}, typename Grid::Coordinates(0, 0), {true, false});
  // The reference uses delta_DC = delta (MDC away = 1 / delta) and raw differences.
  const Metric mdc(s, grid, delta, delta, AG::Difference_curvature_mode::PAPER_LITERAL);

  auto e_theta = [&](typename Grid::Node_index n) {
    const double u = CGAL::to_double(grid.coordinates(n)[0]);
    return Eigen::Matrix<FT, 3, 1>(-std::sin(u), std::cos(u), 0);
  };
  const Eigen::Matrix<FT, 3, 1> e_z(0, 0, 1);
  for(int i = 0; i < nu; ++i) {
    for(int row : {10, 11}) {
      const auto n = grid.node({i, row});
      const auto& l = mdc.differences(n);
      // Row 10 sees the step above (l_v^+), row 11 below (l_v^-); nothing changes around.
      const int across = (row == 10) ? 2 : 3, same = (row == 10) ? 3 : 2;
      EXPECT_NEAR(CGAL::to_double(l[across]), l_ref, ref_tol * l_ref) << grid.describe(n);
      EXPECT_LE(std::abs(CGAL::to_double(l[same])), zero_l);
      EXPECT_LE(std::abs(CGAL::to_double(l[0])), zero_l);
      EXPECT_LE(std::abs(CGAL::to_double(l[1])), zero_l);
      // T^T T = l^2 e_z e_z^T: g = (l^2, 0).
      EXPECT_NEAR(CGAL::to_double(mdc.eigenvalues(n)[0]), g_ref, ref_tol * g_ref);
      EXPECT_LE(std::abs(CGAL::to_double(mdc.eigenvalues(n)[1])), zero_l);
      const Eigen::Matrix<FT, 3, 3> M3 = mdc.tangent_tensor(n);
      const Eigen::Matrix<FT, 3, 1> et = e_theta(n);
      EXPECT_NEAR(CGAL::to_double(e_z.dot(M3 * e_z)), axis_ref, ref_tol * axis_ref) << grid.describe(n);
      EXPECT_NEAR(CGAL::to_double(et.dot(M3 * et)), around_ref, ref_tol * around_ref) << grid.describe(n);
      EXPECT_LE(std::abs(CGAL::to_double(et.dot(M3 * e_z))), 1e-12 * around_ref);
      // In parameters (J = [r e_theta, e_z]): M_uv = diag(around / r^2, axis).
      const double r = row == 10 ? r1 : r2;
      Eigen::Matrix<FT, 2, 2> expected;
      expected << around_ref / (r * r), 0, 0, axis_ref;
      EXPECT_TRUE(near_matrix(mdc(n, grid.coordinates(n)), expected, ref_tol));
    }
    // Away from the junction (and at the borders, where the other side is reused): I / delta.
    for(int row : {0, 5, 9, 12, 15, 20}) {
      const auto n = grid.node({i, row});
      const Eigen::Matrix<FT, 3, 3> M3 = mdc.tangent_tensor(n);
      const Eigen::Matrix<FT, 3, 1> et = e_theta(n);
      EXPECT_NEAR(CGAL::to_double(e_z.dot(M3 * e_z)), away_ref, ref_tol * away_ref) << grid.describe(n);
      EXPECT_NEAR(CGAL::to_double(et.dot(M3 * et)), away_ref, ref_tol * away_ref) << grid.describe(n);
      EXPECT_LE(CGAL::to_double(mdc.eigenvalues(n)[0]), zero_l * zero_l);
    }
  }

  // Normalised mode divides by the neighbour distance across the step, sqrt(0.1^2 + (r2 - r1)^2)
  // for nodes at the same angle.
  const Metric normalised(s, grid, delta, delta, AG::Difference_curvature_mode::NORMALISED);
  const double dist = std::sqrt(0.01 + (r2 - r1) * (r2 - r1));
  EXPECT_NEAR(CGAL::to_double(normalised.differences(grid.node({3, 10}))[2]), l_ref / dist, ref_tol * l_ref / dist);
}

// ------------------------------------------------------------------ (c) scaling and grid step

// Scaling the surface by lambda with delta -> delta / lambda multiplies M3 by lambda (p = 1) and
// every neighbour distance by lambda: normalised l, g and MDC3 are unchanged, M_uv is divided by
// lambda^2 and the distances are multiplied by lambda. Paper-literal l is multiplied by lambda.
TYPED_TEST(DifferenceCurvature, NormalisedModeIsScaleInvariant)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  const double R = 2, r = 1, delta = 0.1, delta_dc = 0.1, lambda = 2.7;
  const Surface small(R, r), large(lambda * R, lambda * r);
  const int nu = 48, nv = 24;
  const Grid grid({nu, nv}, {FT(2 * pi / nu), FT(2 * pi / nv)}, typename Grid::Coordinates(0, 0), {true, true});

  const Metric a(small, grid, delta, delta_dc), b(large, grid, delta / lambda, delta_dc);
  const Metric a_raw(small, grid, delta, delta_dc, AG::Difference_curvature_mode::PAPER_LITERAL);
  const Metric b_raw(large, grid, delta / lambda, delta_dc, AG::Difference_curvature_mode::PAPER_LITERAL);
  const Metric a_p2(small, grid, delta, delta_dc, AG::Difference_curvature_mode::NORMALISED, FT(2));
  const Metric b_p2(large, grid, delta / lambda, delta_dc, AG::Difference_curvature_mode::NORMALISED, FT(2));
  // Differences of O(1) tensors at a step of ~0.13: the same few ulps, relative to the l's (which
  // are O(0.1-1), or 0 by symmetry on the equators, hence the absolute floor).
  const double tol = 1e-11;
  double lmax = 0;
  for_each_node(grid, [&](typename Grid::Node_index n) {
    for(int k = 0; k < 4; ++k) {
      const double la = CGAL::to_double(a.differences(n)[k]), lb = CGAL::to_double(b.differences(n)[k]);
      EXPECT_NEAR(lb, la, tol * std::max(1.0, la)) << grid.describe(n);
      lmax = std::max(lmax, la);
      // Paper-literal: l scales with lambda; so does normalised l for p = 2 (M3 ~ length^2).
      const double ra = CGAL::to_double(a_raw.differences(n)[k]), rb = CGAL::to_double(b_raw.differences(n)[k]);
      EXPECT_NEAR(rb, lambda * ra, tol * std::max(1.0, lambda * ra));
      const double pa = CGAL::to_double(a_p2.differences(n)[k]), pb = CGAL::to_double(b_p2.differences(n)[k]);
      EXPECT_NEAR(pb, lambda * pa, tol * std::max(1.0, lambda * pa));
    }
    for(int k = 0; k < 2; ++k)
      EXPECT_NEAR(CGAL::to_double(b.eigenvalues(n)[k]), CGAL::to_double(a.eigenvalues(n)[k]),
                  tol * std::max(1.0, CGAL::to_double(a.eigenvalues(n)[k])));
    const auto uv = grid.coordinates(n);
    EXPECT_TRUE(near_matrix(b.tangent_tensor(n), a.tangent_tensor(n), tol));
    const Eigen::Matrix<FT, 2, 2> scaled = FT(lambda * lambda) * b(n, uv);
    EXPECT_TRUE(near_matrix(scaled, a(n, uv), tol));
  });
  EXPECT_GT(lmax, 0.1); // the torus has real differences: the invariance is not the trivial 0 = 0

  // The distances scale by lambda: the solver is homogeneous (tolerance 1e-12 absolute on values
  // of order 1-10, so relative 1e-9 leaves a margin).
  typedef AG::Fast_iterative_method<Grid, Metric, CGAL::Sequential_tag> Fim;
  Fim fa(grid, a), fb(grid, b);
  fa.add_source_node(grid.node({0, 0}));
  fb.add_source_node(grid.node({0, 0}));
  const auto ga = fa.solve(), gb = fb.solve();
  double gmax = 0;
  for_each_node(grid, [&](typename Grid::Node_index n) {
    const double va = CGAL::to_double(ga.value(n)), vb = CGAL::to_double(gb.value(n));
    EXPECT_NEAR(vb, lambda * va, 1e-9 * std::max(1.0, lambda * va)) << grid.describe(n);
    gmax = std::max(gmax, va);
  });
  EXPECT_GT(gmax, 1.0);
}

// At a fixed point of the torus, paper-literal l shrinks like the grid step (order 1 to 0: MDC
// drifts to I / delta_DC), while normalised l converges to a non-zero limit (first order: a
// one-sided difference quotient). Four grids, each twice as fine, share the coarse nodes.
TYPED_TEST(DifferenceCurvature, PaperLiteralDriftsWithGridStep)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  const Surface torus(2, 1);
  const double delta = 0.1, delta_dc = 0.1;
  std::vector<double> raw_u, raw_v, norm_u, norm_v, raw_g, norm_g;
  for(int k = 0; k < 4; ++k) {
    const int f = 1 << k, nu = 32 * f, nv = 32 * f;
    const Grid grid({nu, nv}, {FT(2 * pi / nu), FT(2 * pi / nv)}, typename Grid::Coordinates(0, 0), {true, true});
    const Metric raw(torus, grid, delta, delta_dc, AG::Difference_curvature_mode::PAPER_LITERAL);
    const Metric nrm(torus, grid, delta, delta_dc);
    const auto n = grid.node({4 * f, 2 * f}); // (u, v) = (pi / 4, pi / 8)
    raw_u.push_back(CGAL::to_double(raw.differences(n)[0]));
    raw_v.push_back(CGAL::to_double(raw.differences(n)[2]));
    norm_u.push_back(CGAL::to_double(nrm.differences(n)[0]));
    norm_v.push_back(CGAL::to_double(nrm.differences(n)[2]));
    raw_g.push_back(CGAL::to_double(raw.eigenvalues(n)[0]));
    norm_g.push_back(CGAL::to_double(nrm.eigenvalues(n)[0]));
  }
  for(int k = 0; k < 3; ++k) {
    // Raw l = |dM3/ds| h + O(h^2): halves with the step, up to the O(h) correction (measured
    // ratios 2.003 along u, 2.31, 2.15, 2.08 along v on these grids).
    EXPECT_GT(raw_u[k] / raw_u[k + 1], 1.9) << "grid " << k;
    EXPECT_LT(raw_u[k] / raw_u[k + 1], 2.4) << "grid " << k;
    EXPECT_GT(raw_v[k] / raw_v[k + 1], 1.9) << "grid " << k;
    EXPECT_LT(raw_v[k] / raw_v[k + 1], 2.4) << "grid " << k;
  }
  EXPECT_LT(raw_g[3], raw_g[0] / 40); // g ~ h^2: 1/64 in the limit (measured 1/64.2)
  // Normalised g tends to a limit instead: MDC keeps its anisotropy under refinement.
  EXPECT_GT(norm_g[3], 0.5 * norm_g[0]);
  EXPECT_GT(norm_g[3], 0.3);
  for(const std::vector<double>* l : {&norm_u, &norm_v}) {
    const std::vector<double>& x = *l;
    // A difference quotient: successive changes shrink at least like h (observed orders over the
    // three refinements: 2.0 along u, the parallel being a symmetry circle; 1.13, 1.06 along v).
    for(int k = 0; k < 2; ++k) {
      const double order = std::log2(std::abs(x[k + 1] - x[k]) / std::abs(x[k + 2] - x[k + 1]));
      EXPECT_GT(order, 0.8) << "refinement " << k;
    }
    EXPECT_GT(x[3], 0.2); // a finite, non-zero limit (0.277 along u, 0.53 along v)
  }
}

// ------------------------------------------------------------------ (d) through the solver

// The MDC tensors on the tangent plane lie between I / (delta_DC + g_max) and I / delta_DC, so
// (Loewner order kept by the congruence of the parameter map, and the Hopf-Lax scheme monotone in
// the tensor) the MDC distances lie between sqrt(delta_DC) and sqrt(delta_DC + g_max) times the
// isotropic (surface geodesic) distances of the same grid.
TYPED_TEST(DifferenceCurvature, TorusThroughFastIterativeMethod)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  typedef AG::Isotropic_surface_metric<Surface> Iso;
  const Surface torus(2, 1);
  const double delta = 0.1, delta_dc = 0.1;
  const int nu = 64, nv = 32;
  const Grid grid({nu, nv}, {FT(2 * pi / nu), FT(2 * pi / nv)}, typename Grid::Coordinates(0, 0), {true, true});
  const Metric mdc(torus, grid, delta, delta_dc);

  double gmax = 0;
  for_each_node(grid, [&](typename Grid::Node_index n) {
    const auto uv = grid.coordinates(n);
    const Eigen::Matrix<FT, 2, 2> m = mdc(n, uv);
    for(int i = 0; i < 2; ++i)
      for(int j = 0; j < 2; ++j) ASSERT_TRUE(std::isfinite(CGAL::to_double(m(i, j)))) << grid.describe(n);
    ASSERT_EQ(m(0, 1), m(1, 0));
    ASSERT_GT(CGAL::to_double(m(0, 0)), 0);
    ASSERT_GT(CGAL::to_double(m.determinant()), 0) << grid.describe(n);
    // In an orthonormal tangent frame MDC3 has the eigenvalues 1 / (delta_DC + g_k).
    const auto g = AG::compute_parametric_geometry(torus, uv[0], uv[1]);
    Eigen::Matrix<FT, 3, 2> F;
    F.col(0) = g.J.col(0).normalized();
    F.col(1) = g.normal.cross(F.col(0));
    const Eigen::Matrix<FT, 2, 2> t = F.transpose() * mdc.tangent_tensor(n) * F;
    const double tr = CGAL::to_double(t.trace()), det = CGAL::to_double(t.determinant());
    const double g1 = CGAL::to_double(mdc.eigenvalues(n)[0]), g2 = CGAL::to_double(mdc.eigenvalues(n)[1]);
    ASSERT_GE(g1, g2);
    ASSERT_GE(g2, 0);
    // Rounding of the map to parameters and back (cond G <= 9): relative 1e-12.
    EXPECT_NEAR(tr, 1 / (delta_dc + g1) + 1 / (delta_dc + g2), 1e-12 * tr);
    EXPECT_NEAR(det, 1 / ((delta_dc + g1) * (delta_dc + g2)), 1e-12 * det);
    gmax = std::max(gmax, g1);
  });
  EXPECT_GT(gmax, 0.5); // the metric is anisotropic somewhere: the sandwich below is not trivial

  typedef AG::Fast_iterative_method<Grid, Metric> Fim;
  Fim fim(grid, mdc);
  fim.add_source_node(grid.node({0, 0}));
  const auto d = fim.solve();
  EXPECT_TRUE(d.statistics().converged);
  EXPECT_EQ(d.statistics().reached_nodes, grid.number_of_nodes());

  AG::Fast_iterative_method<Grid, Iso> iso_fim(grid, Iso(torus));
  iso_fim.add_source_node(grid.node({0, 0}));
  const auto iso = iso_fim.solve();
  const double lo = std::sqrt(delta_dc), hi = std::sqrt(delta_dc + gmax);
  double below_hi = 0;
  for_each_node(grid, [&](typename Grid::Node_index n) {
    const double v = CGAL::to_double(d.value(n)), vi = CGAL::to_double(iso.value(n));
    ASSERT_TRUE(std::isfinite(v)) << grid.describe(n);
    // Both solves reach their fixed points to ~1e-12 (solver tolerance): relative 1e-9 margin.
    EXPECT_GE(v, lo * vi * (1 - 1e-9)) << grid.describe(n);
    EXPECT_LE(v, hi * vi * (1 + 1e-9)) << grid.describe(n);
    if(vi > 0) below_hi = std::max(below_hi, v / (lo * vi));
  });
  EXPECT_GT(below_hi, 1.05); // and MDC is measurably slower than I / delta_DC somewhere
}

// ------------------------------------------------------------------ tangent tensor field

TYPED_TEST(DifferenceCurvature, TangentTensorFieldIdentityIsIsotropic)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Torus<Traits> Surface;
  typedef Eigen::Matrix<FT, 3, 3> M3;
  const Surface torus(2, 1);
  const auto field = AG::make_tangent_tensor_field(
    torus, [](const typename Traits::Point_3&, const typename Traits::Vector_3&) -> M3 { return M3::Identity(); });
  for(double u : {0.0, 0.7, 2.5})
    for(double v : {0.0, 1.2, 3.0, 4.4}) {
      const Eigen::Matrix<FT, 2, 1> uv(u, v);
      const auto g = AG::compute_parametric_geometry(torus, uv[0], uv[1]);
      // G^-1 (J^T J) G^-1 = G^-1 up to a few roundings of a product with cond G <= 9.
      EXPECT_TRUE(near_matrix(field(0, uv), g.G_inverse, 1e-14));
    }
}

// The MC tensor of a torus from the point and the normal alone (closed form, no parameters):
// the parallel direction e_par = z x p / |z x p| with k_par = cos v / (R + r cos v), cos v =
// (rho - R) / r, rho the distance to the axis; the meridian direction n x e_par with k_mer = 1 / r.
template <class Traits>
struct Torus_mc_from_point
{
  double R, r, delta;
  Eigen::Matrix<typename Traits::FT, 3, 3> operator()(const typename Traits::Point_3& p,
                                                     const typename Traits::Vector_3& n) const
  {
    typedef typename Traits::FT FT;
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y());
    const double rho = std::hypot(x, y), cosv = (rho - R) / r;
    const Eigen::Matrix<double, 3, 1> nn(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
    const Eigen::Matrix<double, 3, 1> e_par(-y / rho, x / rho, 0);
    const Eigen::Matrix<double, 3, 1> e_mer = nn.cross(e_par);
    const double s_par = 1 / (delta + std::abs(cosv / (R + r * cosv))), s_mer = 1 / (delta + 1 / r);
    const Eigen::Matrix<double, 3, 3> m = s_par * e_par * e_par.transpose() + s_mer * e_mer * e_mer.transpose();
    return m.template cast<FT>();
  }
};

TYPED_TEST(DifferenceCurvature, TangentTensorFieldOfMcIsCurvatureMetric)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Regular_grid_2<Traits> Grid;
  const double R = 2, r = 1, delta = 0.1;
  const Surface torus(R, r);
  const AG::Tangent_tensor_field<Surface, Torus_mc_from_point<Traits>> field(torus, {R, r, delta});
  const AG::Curvature_tensor_metric<Surface> mc(torus, delta);
  const int nu = 16, nv = 12;
  const Grid grid({nu, nv}, {FT(2 * pi / nu), FT(2 * pi / nv)}, typename Grid::Coordinates(0.1, 0.05), {true, true});
  for_each_node(grid, [&](typename Grid::Node_index n) {
    const auto uv = grid.coordinates(n);
    // Two independent computations of the same tensor (exact jet vs closed form from the point):
    // a few roundings, and cos v = (rho - R) / r loses at most a digit: relative 1e-12.
    EXPECT_TRUE(near_matrix(field(n, uv), mc(n, uv), 1e-12)) << grid.describe(n);
    EXPECT_TRUE(near_matrix(field.tangent_tensor(uv), mc.tangent_tensor(uv), 1e-12)) << grid.describe(n);
  });
}

// ------------------------------------------------------------------ bad input

TYPED_TEST(DifferenceCurvature, RejectsBadInput)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef AG::Cylinder<Traits> Surface;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  typedef typename Grid::Coordinates C;
  const Surface cyl(1, 2);
  const Grid grid({16, 5}, {FT(2 * pi / 16), FT(0.5)}, C(0, 0), {true, false});
  AG_EXPECT_INVALID(Metric(cyl, grid, nan_value, 0.1), "delta = nan");
  AG_EXPECT_INVALID(Metric(cyl, grid, 0.0, 0.1), "delta = 0");
  AG_EXPECT_INVALID(Metric(cyl, grid, -1.0, 0.1), "delta = -1");
  AG_EXPECT_INVALID(Metric(cyl, grid, 0.1, nan_value), "delta_DC = nan");
  AG_EXPECT_INVALID(Metric(cyl, grid, 0.1, 0.0), "delta_DC = 0");
  AG_EXPECT_INVALID(Metric(cyl, grid, 0.1, -2.0), "delta_DC = -2");
  AG_EXPECT_INVALID(Metric(cyl, grid, 0.1, 0.1, AG::Difference_curvature_mode::NORMALISED, FT(nan_value)),
                    "exponent p = nan");

  // Periodicity of the grid against the surface's.
  const Grid v_periodic({16, 5}, {FT(2 * pi / 16), FT(0.4)}, C(0, 0), {true, true});
  AG_EXPECT_INVALID(Metric(cyl, v_periodic, 0.1, 0.1), "grid axis 1 (v) is periodic but the surface is not periodic");
  const Grid wrong_period({16, 5}, {FT(0.3), FT(0.5)}, C(0, 0), {true, false});
  AG_EXPECT_INVALID(Metric(cyl, wrong_period, 0.1, 0.1), "grid axis 0 (u) has period");
  const Grid duplicated_seam({17, 5}, {FT(2 * pi / 16), FT(0.5)}, C(0, 0), {false, false});
  AG_EXPECT_INVALID(Metric(cyl, duplicated_seam, 0.1, 0.1), "make the grid axis periodic");
  const Grid too_high({16, 5}, {FT(2 * pi / 16), FT(0.6)}, C(0, 0), {true, false});
  AG_EXPECT_INVALID(Metric(cyl, too_high, 0.1, 0.1), "outside the surface's parameter interval");
  // A patch shorter than one period is fine.
  const Grid patch({8, 5}, {FT(2 * pi / 16), FT(0.5)}, C(0, 0), {false, false});
  EXPECT_NO_THROW(Metric(cyl, patch, 0.1, 0.1));

  // A sphere grid through the pole: G is singular there.
  const AG::Sphere<Traits> sphere(1);
  const Grid through_pole({9, 16}, {FT(pi / 8), FT(2 * pi / 16)}, C(0, 0), {false, true});
  AG_EXPECT_INVALID((AG::Difference_curvature_tensor_metric<AG::Sphere<Traits>, Grid>(sphere, through_pole, 0.1, 0.1)),
                    "singular");

  // Tangent tensor field: non-finite and non-symmetric tensors are named with (u, v).
  typedef Eigen::Matrix<FT, 3, 3> M3;
  const auto nan_field = AG::make_tangent_tensor_field(
    cyl, [](const typename Traits::Point_3&, const typename Traits::Vector_3&) -> M3 { return M3::Constant(FT(nan_value)); });
  AG_EXPECT_INVALID(nan_field(0, C(0.5, 1)), "non-finite entry");
  AG_EXPECT_INVALID(nan_field(0, C(0.5, 1)), "(u, v) = (0.5, 1)");
  const auto skew_field =
    AG::make_tangent_tensor_field(cyl, [](const typename Traits::Point_3&, const typename Traits::Vector_3&) -> M3 {
      M3 m = M3::Identity();
      m(0, 1) = 0.5;
      return m;
    });
  AG_EXPECT_INVALID(skew_field.tangent_tensor(C(0.5, 1)), "not symmetric");
}

} // namespace
