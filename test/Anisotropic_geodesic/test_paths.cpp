// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the path tracer (method notes section 6): characteristic backtracking through a
// solved distance field, against the closed forms of shared/reference/reference_cases.json
// (path_tests, closed_form_distances.cylinder, torus.top_circle_AG), with the observed
// convergence of the path's own cost, and its documented behaviour (nearest of several sources,
// periodic seams, projection, step cap, input validation, thin barriers of the metric). Every test body runs on
// Simple_cartesian<double> and EPICK.
//
// Every numeric comparison states beside it why its tolerance is what it is.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

// The headers used, not the umbrella: this suite does not depend on unrelated modules.
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Domain/Height_field_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Metric/Constant_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Tensor_field_from_functor.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>
#include <CGAL/Anisotropic_geodesic/compute_anisotropic_geodesic_distances.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <iterator>
#include <limits>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;

const double pi = 3.14159265358979323846;

template <class K>
struct Types
{
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Regular_grid_2<Traits> Grid;
  typedef typename Grid::Coordinates Coordinates;
  typedef std::vector<Coordinates, Eigen::aligned_allocator<Coordinates>> Path;
  typedef AG::Constant_tensor_field<Traits, 2> Constant;
};

// Largest Euclidean distance from the points of `path` to the segment [a, b].
template <class Path, class C>
double max_deviation_from_segment(const Path& path, const C& a, const C& b)
{
  double worst = 0;
  const C ab = b - a;
  for(const C& p : path) {
    double t = (p - a).dot(ab) / ab.squaredNorm();
    t = std::min(1.0, std::max(0.0, t));
    worst = std::max(worst, double((p - (a + t * ab)).norm()));
  }
  return worst;
}

template <class K>
class Paths : public ::testing::Test
{};
typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(Paths, Kernels);

// ------------------------------------------------------------------ constant tensor (path_tests)

// The path_tests case: speed ratio 3.16 at 30 degrees. The exact field is
// g = sqrt(x^T M^-1 x); its characteristic is the straight segment, the steepest descent path
// curves and costs 9.76% more.
template <class K>
struct Constant_case
{
  typedef Types<K> T;
  typename T::Grid grid;
  typename T::Constant metric;
  typename T::Coordinates source, target;
  double g_exact;
  AG::Distance_field<typename T::Grid> field;

  static typename T::Grid make_grid()
  {
    // [-1, 1]^2, h = 1/40: the target (0.7, -0.4) is 28 cells from the source.
    return typename T::Grid({81, 81}, {0.025, 0.025}, typename T::Coordinates(-1, -1));
  }

  explicit Constant_case(const nlohmann::json& pt)
    : grid(make_grid()),
      metric((typename T::Constant::Matrix() << pt["M"][0][0].get<double>(), pt["M"][0][1].get<double>(),
              pt["M"][1][0].get<double>(), pt["M"][1][1].get<double>()).finished()),
      source(pt["source"][0].get<double>(), pt["source"][1].get<double>()),
      target(pt["target"][0].get<double>(), pt["target"][1].get<double>()),
      g_exact(pt["g_target"].get<double>()),
      field(AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(
        grid, metric, std::vector<typename T::Coordinates>{source}))
  {}
};

TYPED_TEST(Paths, ConstantTensorCharacteristicIsTheStraightSegment)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& pt = ref["path_tests"];
  typedef Types<TypeParam> T;
  Constant_case<TypeParam> c(pt);
  const std::vector<typename T::Coordinates> sources{c.source};

  typename T::Path path;
  const auto r = AG::trace_anisotropic_geodesic_path(c.field, c.metric, sources, c.target, std::back_inserter(path));
  ASSERT_TRUE(r.reached) << r.reason;
  EXPECT_EQ(r.status, AG::Path_status::REACHED_SOURCE);
  EXPECT_EQ(r.source_index, 0);
  EXPECT_EQ(r.label, 0);
  EXPECT_EQ(path.size(), r.number_of_points);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), c.target);  // written from the target ...
  EXPECT_EQ(path.back(), c.source);   // ... to the source
  // The reference path is the segment (its deviation is 5e-14 in the JSON); the discrete
  // gradient's direction error of ~1% moves the path by well under a cell (h = 0.025).
  const double dev = max_deviation_from_segment(path, c.source, c.target);
  EXPECT_LT(dev, 0.025) << "max deviation " << dev;
  // Path cost vs the exact distance: the 16-neighbour first-order solve is within ~0.5% at
  // this resolution and the path's cost can only exceed the exact value by O(deviation^2).
  EXPECT_NEAR(r.ag_length, c.g_exact, 0.01 * c.g_exact);
  EXPECT_NEAR(r.ag_length, r.g_target, 0.01 * c.g_exact);  // self-consistency: dg/dtau = -1
  EXPECT_NEAR(r.g_target, c.g_exact, 0.01 * c.g_exact);
  // The parameter-space length of a near-straight path is |target - source| (to O(dev^2)).
  EXPECT_NEAR(r.coordinate_length, (c.target - c.source).norm(), 2e-3);
  EXPECT_LT(r.finish_length, 0.2);  // the straight finish starts within 2 cells of the source
}

TYPED_TEST(Paths, ConstantTensorSteepestDescentIsWorse)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& pt = ref["path_tests"];
  typedef Types<TypeParam> T;
  Constant_case<TypeParam> c(pt);
  const std::vector<typename T::Coordinates> sources{c.source};
  const nlohmann::json& sd = pt["results"]["steepest descent -grad g"];

  typename T::Path path;
  const auto r = AG::trace_anisotropic_geodesic_path(c.field, c.metric, sources, c.target, std::back_inserter(path),
                                                     CGAL::parameters::algorithm(AG::Path_direction::STEEPEST_DESCENT));
  ASSERT_TRUE(r.reached) << r.reason;
  // The reference overshoot is 9.76% (exact field); the brief asks for at least 5%. Through the
  // solved field the overshoot is ~11.5%: the direction of -grad g depends on the discrete
  // gradient's direction error near the point source (first order, a few % within a few cells),
  // which the characteristic is insensitive to at first order and steepest descent is not
  // (the exact-field test below isolates the tracer: 0.2% there).
  std::cout << "steepest descent through the solved field: cost / g = " << r.ag_length / c.g_exact << "\n";
  EXPECT_GT(r.ag_length / c.g_exact - 1, 0.05);
  EXPECT_NEAR(r.ag_length / c.g_exact, sd["cost_over_g_target"].get<double>(), 0.03);
  // The reference path bows out by 0.2445 from the segment; a few cells of discretization error.
  EXPECT_NEAR(max_deviation_from_segment(path, c.source, c.target), sd["max_dev_from_segment"].get<double>(), 0.05);
}

// The tracer alone: the field is the exact g = sqrt(x^T M^-1 x) sampled at the nodes (no solver
// error), so only multilinear interpolation (O(h^2) in g, O(h) in grad g far from the source) and
// the integration remain.
TYPED_TEST(Paths, ExactNodalFieldIsolatesTheTracer)
{
  AG_REQUIRE_REFERENCE();
  const nlohmann::json& pt = ref["path_tests"];
  typedef Types<TypeParam> T;
  typedef typename T::Coordinates C;
  Constant_case<TypeParam> c(pt);
  const typename T::Constant::Matrix mi = c.metric.tensor().inverse();
  std::vector<double> values(c.grid.number_of_slots(), std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> labels(c.grid.number_of_slots(), -1);
  for(std::size_t n = 0; n < values.size(); ++n)
    if(c.grid.is_node(typename T::Grid::Node_index(n))) {
      const C x = c.grid.coordinates(typename T::Grid::Node_index(n)) - c.source;
      values[n] = std::sqrt(double(x.dot(mi * x)));
      labels[n] = 0;
    }
  const AG::Distance_field<typename T::Grid> exact_field(c.grid, values, labels, AG::Fim_statistics());
  const std::vector<C> sources{c.source};
  for(auto dir : {AG::Path_direction::CHARACTERISTIC, AG::Path_direction::STEEPEST_DESCENT}) {
    const bool sd = dir == AG::Path_direction::STEEPEST_DESCENT;
    const nlohmann::json& res = pt["results"][sd ? "steepest descent -grad g" : "characteristic -M grad g"];
    typename T::Path path;
    const auto r = AG::trace_anisotropic_geodesic_path(exact_field, c.metric, sources, c.target,
                                                       std::back_inserter(path), CGAL::parameters::algorithm(dir));
    ASSERT_TRUE(r.reached) << r.reason;
    std::cout << (sd ? "steepest descent" : "characteristic") << " on the exact nodal field: cost / g = "
              << r.ag_length / c.g_exact << "\n";
    // cost / g of the reference (1 and 1.0976, exact gradient). The characteristic is insensitive
    // to the O(h) direction error of the multilinear gradient (measured 1.00001). Steepest
    // descent is not: -grad g is a stiff flow here (the M^-1 eigenvalues differ tenfold) and it
    // zigzags across the valley of the cheap axis: measured 1.1044 at half-cell steps (an
    // independent re-implementation in Python gives the same 1.1044, and 1.0975 with the exact
    // gradient), hence the 1% tolerance for it.
    EXPECT_NEAR(r.ag_length / c.g_exact, res["cost_over_g_target"].get<double>(), sd ? 0.01 : 0.001);
    // Deviation from the segment: 0 and 0.2445 in the reference; a fraction of a cell (h = 0.025).
    EXPECT_NEAR(max_deviation_from_segment(path, c.source, c.target), res["max_dev_from_segment"].get<double>(),
                0.0125);
  }
}

TYPED_TEST(Paths, ProjectionFunctorIsAppliedAfterEachStep)
{
  AG_REQUIRE_REFERENCE();
  typedef Types<TypeParam> T;
  typedef typename T::Coordinates C;
  Constant_case<TypeParam> c(ref["path_tests"]);
  const std::vector<C> sources{c.source};
  // Project onto the line through source and target (the exact path): every point then lies on
  // it to rounding, and with a constant M the cost of collinear monotone segments adds up to the
  // closed form sqrt(d^T M^-1 d) exactly (to rounding).
  const C dir = (c.target - c.source).normalized();
  auto onto_line = [&](const C& x) -> C { return c.source + dir * (x - c.source).dot(dir); };
  typename T::Path path;
  const auto r = AG::trace_anisotropic_geodesic_path(c.field, c.metric, sources, c.target, std::back_inserter(path),
                                                     CGAL::parameters::projection_functor(onto_line));
  ASSERT_TRUE(r.reached) << r.reason;
  EXPECT_LT(max_deviation_from_segment(path, c.source, c.target), 1e-12);
  EXPECT_NEAR(r.ag_length, c.g_exact, 1e-8);  // the JSON value has 10 significant digits
}

// ------------------------------------------------------------------ nearest of two sources

TYPED_TEST(Paths, EndsAtTheNearestOfTwoSources)
{
  AG_REQUIRE_REFERENCE();
  typedef Types<TypeParam> T;
  typedef typename T::Coordinates C;
  Constant_case<TypeParam> c(ref["path_tests"]);
  const typename T::Constant::Matrix mi = c.metric.tensor().inverse();
  auto g = [&](const C& a, const C& b) { return std::sqrt(double((b - a).dot(mi * (b - a)))); };
  // Two seeds. M has eigenvalues 1 along 30 degrees (cost 1 per unit) and 0.1 across (cost
  // 3.16). The first target is 0.6 from seed 0 along the cheap axis and 0.35 from seed 1 across
  // it: seed 1 is nearer in the Euclidean sense, seed 0 in the metric (0.6 vs 1.1), so ending
  // at the Euclidean-nearest seed would fail. The second target is 0.5 from seed 1 along the
  // cheap axis.
  const C e(std::cos(pi / 6), std::sin(pi / 6)), f(-std::sin(pi / 6), std::cos(pi / 6));
  const C t1(0.1, 0.1);
  const std::vector<C> sources{C(t1 - 0.6 * e), C(t1 + 0.35 * f)};
  const auto field = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(c.grid, c.metric, sources);
  int k = 0;
  for(const C& target : {t1, C(sources[1] + 0.5 * e)}) {
    const int nearest = g(sources[0], target) < g(sources[1], target) ? 0 : 1;
    const int euclid = (sources[0] - target).norm() < (sources[1] - target).norm() ? 0 : 1;
    if(k++ == 0) {
      ASSERT_NE(nearest, euclid);  // the case is built so
    }
    ASSERT_LT(std::min(g(sources[0], target), g(sources[1], target)),
              0.8 * std::max(g(sources[0], target), g(sources[1], target)));  // a clear margin
    typename T::Path path;
    const auto r = AG::trace_anisotropic_geodesic_path(field, c.metric, sources, target, std::back_inserter(path));
    ASSERT_TRUE(r.reached) << r.reason;
    EXPECT_EQ(r.source_index, nearest);
    EXPECT_EQ(r.label, nearest);  // labels follow the order of the sources
    EXPECT_EQ(path.back(), sources[std::size_t(nearest)]);
    const double exact = g(sources[std::size_t(nearest)], target);
    EXPECT_NEAR(r.ag_length, exact, 0.01 * exact);  // first-order solve, ~0.5% at h = 1/40
  }
}

// ------------------------------------------------------------------ cylinder helix, seam

// Cylinder r = 1.5 with MC, delta = 0.1: M_uv = diag(s1/r^2, 1/delta) is constant, the distance
// min_k sqrt((r |dtheta + 2 pi k|)^2 (delta + 1/r) + dz^2 delta), the path a straight line in
// (theta, z) (a helix in 3D).
TYPED_TEST(Paths, CylinderHelixAndSeamCrossing)
{
  AG_REQUIRE_REFERENCE();
  typedef Types<TypeParam> T;
  typedef typename T::Traits Traits;
  typedef typename T::Coordinates C;
  typedef AG::Cylinder<Traits> Surface;
  typedef AG::Curvature_tensor_metric<Surface> Metric;
  const nlohmann::json& cyl = ref["closed_form_distances"]["cylinder"];
  const double r = cyl["r"].get<double>(), delta = cyl["delta"].get<double>();
  const Surface surface(r, 3.0);
  const Metric mc(surface, delta);
  // theta periodic with 128 nodes (h = 0.049), z in [-1, 1.5] with h = 0.05; the metric is
  // evaluated at any z (the jet does not depend on the height interval).
  const int nt = 128, nz = 51;
  const typename T::Grid grid({nt, nz}, {2 * pi / nt, 0.05}, C(0, -1), {true, false});

  for(int pair : {0, 1}) {
    const nlohmann::json& p = cyl["pairs"][pair];
    const C from(p["from_theta_z"][0].get<double>(), p["from_theta_z"][1].get<double>());
    const C to(p["to_theta_z"][0].get<double>(), p["to_theta_z"][1].get<double>());
    const double exact = p["AG_MC"].get<double>();
    const std::vector<C> sources{from};
    const auto field = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(grid, mc, sources);
    typename T::Path path;
    const auto res = AG::trace_anisotropic_geodesic_path(field, mc, sources, to, std::back_inserter(path));
    ASSERT_TRUE(res.reached) << "pair " << pair << ": " << res.reason;
    // The source reached, unwrapped: theta0 + 2 pi k continuous with the path (the second pair
    // crosses the seam upwards: 5.983 -> 0.2 + 2 pi).
    const C image(to[0] - p["wrapped_dtheta"].get<double>(), from[1]);
    EXPECT_NEAR(path.back()[0], image[0], 1e-9) << "pair " << pair;
    EXPECT_NEAR(path.back()[1], image[1], 1e-12) << "pair " << pair;
    // Unwrapped output: consecutive points never jump by a period.
    for(std::size_t i = 1; i < path.size(); ++i)
      ASSERT_LT(std::abs(double(path[i][0] - path[i - 1][0])), 0.5) << "pair " << pair << " point " << i;
    if(pair == 1) {
      EXPECT_GT(path.back()[0], 2 * pi);  // it did cross the seam (theta = 2 pi)
    }
    // The helix is the parameter-space segment; allow one cell of deviation (h ~ 0.05).
    const double dev = max_deviation_from_segment(path, image, to);
    std::cout << "cylinder pair " << pair << ": ag_length " << res.ag_length << " (exact " << exact << ", g_target "
              << res.g_target << "), deviation " << dev << ", " << res.number_of_steps << " steps\n";
    EXPECT_LT(dev, 0.05) << "pair " << pair;
    // Path cost vs the closed form: the solve's error at ~4:1 anisotropy per cell is ~1%.
    EXPECT_NEAR(res.ag_length, exact, 0.02 * exact) << "pair " << pair;
    EXPECT_NEAR(res.ag_length, res.g_target, 0.01 * exact) << "pair " << pair;
    // The 3D length of the helix, sqrt((r dtheta)^2 + dz^2), is the isotropic distance of the
    // JSON (the cylinder is developable); chords of half-cell steps are within O(h^2) of it.
    std::vector<typename Traits::Point_3> pts;
    const double length_3d = AG::parametric_path_to_3d(surface, path.begin(), path.end(), std::back_inserter(pts));
    ASSERT_EQ(pts.size(), path.size());
    const double helix = p["isotropic"].get<double>();
    EXPECT_NEAR(length_3d, helix, 0.01 * helix) << "pair " << pair;
    // Wrapped evaluation: the 3D end point is the seed's 3D point.
    const auto seed3 = surface.point(from[0], from[1]);
    EXPECT_LT(std::sqrt(CGAL::to_double(CGAL::squared_distance(pts.back(), seed3))), 1e-9);
  }
}

// ------------------------------------------------------------------ torus with MC

// Torus (R, r) = (2, 1), MC, delta = 0.1. The top circle v = pi/2 is the AG geodesic between its
// points (torus.top_circle_AG): g = sqrt(delta) R du. The path must ride it and its cost converge
// to the closed form; at a generic target the cost must match the field.
template <class K>
struct Torus_case
{
  typedef Types<K> T;
  typedef AG::Torus<typename T::Traits> Surface;
  typedef AG::Curvature_tensor_metric<Surface> Metric;
};

TYPED_TEST(Paths, TorusPathCostMatchesFieldAndConverges)
{
  AG_REQUIRE_REFERENCE();
  typedef Types<TypeParam> T;
  typedef typename T::Coordinates C;
  typedef typename Torus_case<TypeParam>::Surface Surface;
  typedef typename Torus_case<TypeParam>::Metric Metric;
  const nlohmann::json& tor = ref["torus"];
  const double R = tor["R"].get<double>(), r = tor["r"].get<double>(), delta = tor["delta"].get<double>();
  ASSERT_TRUE(tor["top_circle_AG"]["condition_holds"].get<bool>());
  const nlohmann::json& top = tor["top_circle_AG"]["values"][1];  // du = pi/2
  const double du = top["du"].get<double>(), exact = top["AG_MC"].get<double>();
  const Surface torus(R, r);
  const Metric mc(torus, delta);

  std::vector<double> h, err, gap;
  for(int n : {48, 96, 192}) {
    const typename T::Grid grid({2 * n, n}, {2 * pi / (2 * n), 2 * pi / n}, C(0, 0), {true, true});
    const std::vector<C> sources{C(0, pi / 2)};
    const auto field = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(grid, mc, sources);

    typename T::Path path;
    const auto res = AG::trace_anisotropic_geodesic_path(field, mc, sources, C(du, pi / 2), std::back_inserter(path));
    ASSERT_TRUE(res.reached) << "n = " << n << ": " << res.reason;
    // It rides the top circle (the V-shaped minimum of the u-cost): within a few cells of v = pi/2.
    double dv = 0;
    for(const C& p : path) dv = std::max(dv, std::abs(double(p[1]) - pi / 2));
    EXPECT_LT(dv, 3 * (2 * pi / n)) << "n = " << n;
    h.push_back(2 * pi / n);
    err.push_back(std::abs(double(res.ag_length) - exact) / exact);

    // A generic target (off every symmetry line): the path's own cost equals the field value
    // there within the discretization error (both first order: a few % at n = 48, shrinking).
    const C generic(1.0, 2.3);
    typename T::Path p2;
    const auto r2 = AG::trace_anisotropic_geodesic_path(field, mc, sources, generic, std::back_inserter(p2));
    ASSERT_TRUE(r2.reached) << "n = " << n << ": " << r2.reason;
    std::cout << "torus n = " << n << ": top circle ag_length " << res.ag_length << " (exact " << exact
              << ", rel error " << err.back() << ", max |v - pi/2| " << dv << "); generic target ag_length "
              << r2.ag_length << " vs g_target " << r2.g_target << "\n";
    EXPECT_NEAR(r2.ag_length, r2.g_target, (n == 48 ? 0.05 : 0.03) * r2.g_target) << "n = " << n;
    gap.push_back(std::abs(double(r2.ag_length - r2.g_target)));
  }
  // Observed order of the path-cost error over three grids; first-order fields give ~1, the brief
  // asks for > 0.5 (the kink of |cos v| on the top circle slows the solver's convergence).
  const double order1 = std::log(err[0] / err[1]) / std::log(h[0] / h[1]);
  const double order2 = std::log(err[1] / err[2]) / std::log(h[1] / h[2]);
  const double order = std::log(err[0] / err[2]) / std::log(h[0] / h[2]);
  std::cout << "torus top circle: observed orders " << order1 << ", " << order2 << " (overall " << order << ")\n";
  EXPECT_GT(order, 0.5) << "errors " << err[0] << " " << err[1] << " " << err[2] << " orders " << order1 << " "
                        << order2;
  EXPECT_LT(err[2], 0.02) << "finest grid relative error";
  // At the generic target the gap between the path's cost and the field value closes at the
  // field's first order (the path cost, an upper bound of the true distance with an O(dev^2)
  // excess, is stable to 0.2% over the three grids; g_target converges down to it).
  const double gap_order = std::log(gap[0] / gap[2]) / std::log(h[0] / h[2]);
  std::cout << "torus generic target: |ag_length - g_target| " << gap[0] << " " << gap[1] << " " << gap[2]
            << ", order " << gap_order << "\n";
  EXPECT_GT(gap_order, 0.5);
}

// ------------------------------------------------------------------ thin barriers

// Largest step of a path, in cells along any axis.
template <class Path>
double largest_step_in_cells(const Path& path, double h)
{
  double worst = 0;
  for(std::size_t i = 1; i < path.size(); ++i)
    worst = std::max(worst, double((path[i] - path[i - 1]).template lpNorm<Eigen::Infinity>()) / h);
  return worst;
}

// A barrier two nodes thick: M = I except M = eps I on the rows y = 0 and y = 0.02 (the band
// -0.01 < y < 0.03 of the functor), eps = 1e-6, so that a slow cell costs h / sqrt(eps) = 20
// against 0.02 for a fast one: the tensor drops by six orders of magnitude from one node to the
// next, as the difference-curvature metric does across a change of curvature. The solver's
// 16-neighbour stencil jumps over the last slow row (the node at y = 0.04 is reached from y = 0
// with its own fast M), so that the row y = 0.02 is a ridge of g and the interpolated field has a
// valley just above it which the characteristic flow cannot leave: the tracer must step across.
// Reference: the exact cost T of the step-function metric (slow for -0.01 < y < 0.03), the
// minimum over the crossing abscissae of a broken line (a convex function, ternary searches).
TYPED_TEST(Paths, ThinBarrierIsCrossedAtItsCost)
{
  typedef Types<TypeParam> T;
  typedef typename T::Traits Traits;
  typedef typename T::Coordinates C;
  const double eps = 1e-6, lo = -0.01, hi = 0.03, h = 0.02, slow = 1 / std::sqrt(eps);
  const double slow_cell = h * slow;  // 20
  auto band = [=](const C& x) {
    Eigen::Matrix<double, 2, 2> m = Eigen::Matrix<double, 2, 2>::Identity();
    if(x[1] > lo && x[1] < hi) m *= eps;
    return m;
  };
  const auto metric = AG::make_tensor_field<Traits, 2>(band);
  const typename T::Grid grid({101, 101}, {h, h}, C(-1, -1));
  const std::vector<C> sources{C(0, -0.6)};
  const auto field = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(grid, metric, sources);

  auto ternary = [](auto f, double a, double b) {
    for(int i = 0; i < 200; ++i) {
      const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
      if(f(m1) < f(m2)) b = m2; else a = m1;
    }
    return f((a + b) / 2);
  };
  for(const C& target : {C(0, 0.6), C(0.5, 0.6)}) {
    const C s = sources[0];
    auto cost = [&](double a, double b) {
      return std::hypot(a - s[0], lo - s[1]) + slow * std::hypot(b - a, hi - lo) +
             std::hypot(target[0] - b, target[1] - hi);
    };
    const double exact =
      ternary([&](double a) { return ternary([&](double b) { return cost(a, b); }, -1, 1); }, -1, 1);
    typename T::Path path;
    const auto r = AG::trace_anisotropic_geodesic_path(field, metric, sources, target, std::back_inserter(path));
    std::cout << "thin barrier, target (" << target[0] << ", " << target[1] << "): ag_length " << r.ag_length
              << ", g_target " << r.g_target << ", exact step-metric cost " << exact << ", " << r.number_of_steps
              << " steps (" << r.number_of_discrete_steps << " discrete)\n";
    ASSERT_TRUE(r.reached) << r.reason;
    EXPECT_EQ(path.back(), sources[0]);
    // The solver's jump over the last slow row saves one slow cell (~1% of a cell otherwise).
    EXPECT_NEAR(r.g_target, exact - slow_cell, 0.02 * exact);
    // No step jumps the barrier: the integration moves at most half a cell (each of its stages
    // at most 2 cells), the discrete step and the straight finish 2.5 cells.
    EXPECT_LE(largest_step_in_cells(path, h), 2.5 + 1e-9);
    // The path crosses both slow rows, whose cell costs one slow cell whatever the interpolation;
    // in the two cells straddling the band edges the interpolated metric is ambiguous: from ~0
    // (M interpolated: the fast node dominates) to 2/3 of a slow cell each (M^-1 interpolated),
    // against 1/2 for the step metric. So a perpendicular crossing costs between
    // exact - slow_cell and exact + slow_cell / 3; the discrete step crosses the slow rows
    // obliquely (up to 2 cells sideways), hence slow_cell / 2 (measured: +0.33 and +0.42 slow
    // cells with M^-1 interpolated), and 2% for the fast parts (first-order field).
    // A tracer that skipped through the barrier (an RK stage on the fast side throwing the
    // step across) cost 3.2 here, and one stuck in the valley never arrived.
    EXPECT_GT(r.ag_length, exact - slow_cell - 0.02 * exact);
    EXPECT_LT(r.ag_length, exact + slow_cell / 2 + 0.02 * exact);
    EXPECT_GT(r.ag_length, 0.98 * r.g_target);  // never cheaper than the field (beyond its error)
  }
}

// The difference-curvature metric MDC (delta = delta_DC = 0.1) on the compound cylinder
// (1, 2, 4) at 160 x 161 nodes: its barriers at the ends of the junction (v = 1.5 and 2.5) are
// two nodes thick where M_vv drops from 10 to 7e-6, and the solver's wide stencil jumps the
// second one, leaving a valley of g above each. The tracer used to crawl in the valley at
// v = 2.52 until its step cap (4210 steps, ag_length 3.05 for g = 46.8); on the face-like
// surface (200 x 200) it circled in a pit (5000 steps, ag_length 64 for g = 19.8).
TYPED_TEST(Paths, DifferenceCurvatureBarriersAreCrossed)
{
  typedef Types<TypeParam> T;
  typedef typename T::Traits Traits;
  typedef typename T::Coordinates C;
  auto check = [](const auto& surface, int nu, int nv, const C& seed, const std::vector<C>& targets,
                  const char* name) {
    typedef std::decay_t<decltype(surface)> Surface;
    const typename T::Grid grid = AG::make_parameter_grid(surface, nu, nv);
    const AG::Difference_curvature_tensor_metric<Surface, typename T::Grid> mdc(surface, grid, 0.1, 0.1);
    const std::vector<C> sources{seed};
    const auto field = AG::compute_anisotropic_geodesic_distances<CGAL::Sequential_tag>(grid, mdc, sources);
    for(const C& target : targets) {
      typename T::Path path;
      const auto r = AG::trace_anisotropic_geodesic_path(field, mdc, sources, target, std::back_inserter(path));
      std::cout << name << ", target (" << target[0] << ", " << target[1] << "): ag_length " << r.ag_length
                << ", g_target " << r.g_target << ", " << r.number_of_steps << " steps ("
                << r.number_of_discrete_steps << " discrete)\n";
      ASSERT_TRUE(r.reached) << name << ": " << r.reason;
      // About 2 steps per cell along a path of at most ~2 grid diagonals.
      EXPECT_LT(r.number_of_steps, std::size_t(2 * (nu + nv)));
      EXPECT_GT(r.ag_length, 0.98 * r.g_target);  // not cheaper than the field (beyond its error)
      // Each barrier crossed costs up to a slow cell more than the field says (see
      // ThinBarrierIsCrossedAtItsCost); here about 10 on the compound cylinder, whose two
      // barriers are 20% of g each: a path that circles costs far more.
      EXPECT_LT(r.ag_length, 2 * r.g_target);
    }
  };
  check(AG::Compound_cylinder<Traits>(1, 2, 4), 160, 161, C(0, 0.6), {C(2.6, 3.4), C(0, 3.6)},
        "compound cylinder");
  check(AG::Face_like_surface<Traits>(1.0), 200, 200, C(0, 0.75), {C(0, -0.75)}, "face");
}

// ------------------------------------------------------------------ stops and validation

TYPED_TEST(Paths, StepCapAndStallAreReported)
{
  AG_REQUIRE_REFERENCE();
  typedef Types<TypeParam> T;
  Constant_case<TypeParam> c(ref["path_tests"]);
  const std::vector<typename T::Coordinates> sources{c.source};
  typename T::Path path;
  const auto r = AG::trace_anisotropic_geodesic_path(c.field, c.metric, sources, c.target, std::back_inserter(path),
                                                     CGAL::parameters::number_of_iterations(5));
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.status, AG::Path_status::MAX_STEPS);
  EXPECT_THAT(r.reason, ::testing::HasSubstr("5 steps"));
  EXPECT_EQ(r.number_of_steps, 5u);
  EXPECT_EQ(path.size(), 6u);  // the target and one point per step
  EXPECT_EQ(r.source_index, -1);

  // A list of sources that misses the field's real source: the path descends to (0, 0), where
  // g is ~0 but no listed source is near, and the tracer must stop instead of looping.
  const std::vector<typename T::Coordinates> wrong{typename T::Coordinates(-0.9, 0.9)};
  path.clear();
  const auto s = AG::trace_anisotropic_geodesic_path(c.field, c.metric, wrong, c.target, std::back_inserter(path));
  EXPECT_FALSE(s.reached);
  EXPECT_NE(s.status, AG::Path_status::REACHED_SOURCE);
  EXPECT_FALSE(s.reason.empty());
  // It stopped near the real source (within a few cells), where g vanishes.
  EXPECT_LT(double(path.back().norm()), 0.1);
}

TYPED_TEST(Paths, InvalidInputNamesThePoint)
{
  AG_REQUIRE_REFERENCE();
  typedef Types<TypeParam> T;
  typedef typename T::Coordinates C;
  Constant_case<TypeParam> c(ref["path_tests"]);
  const std::vector<C> sources{c.source};
  typename T::Path path;
  auto out = std::back_inserter(path);
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path(c.field, c.metric, sources, C(1.5, 0.25), out),
                    "target (1.5, 0.25) is outside the domain");
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path(c.field, c.metric, sources,
                                                        C(std::numeric_limits<double>::quiet_NaN(), 0), out),
                    "non-finite");
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path(c.field, c.metric, std::vector<C>{}, c.target, out),
                    "no source");
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path(c.field, c.metric, std::vector<C>{C(3, 0)}, c.target, out),
                    "source 0 (3, 0) is outside the domain");
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path(c.field, c.metric, sources, c.target, out,
                                                        AG::parameters::path_step(-1.0)),
                    "path_step");
  // A field solved with a stop distance leaves the far corner unreached.
  AG::Fast_iterative_method<typename T::Grid, typename T::Constant, CGAL::Sequential_tag> fim(c.grid, c.metric);
  fim.add_source(c.source);
  AG::Fim_options<double> o;
  o.stop_distance = 0.5;
  const auto near_field = fim.solve(o);
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path(near_field, c.metric, sources, c.target, out),
                    "not reached at the target (0.69999");
}

} // namespace
