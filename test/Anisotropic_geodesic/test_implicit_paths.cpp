// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Paths on the narrow band of an anisotropic implicit surface (paper Fig. 11): on the torus
// (R, r) = (2, 1) the traced MV path's own cost against the closed form of the outer equator, the
// solved distance g(target) against the same closed form (the band's first-order error, which is
// why the path costs less than g(target)), and the MV path against the isotropic one between
// points where the curvature steers: they differ by a measured Hausdorff distance.

#include <CGAL/Simple_cartesian.h>

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Implicit_band.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Metric/Implicit_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <limits>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef Eigen::Vector3d V;
typedef AG::Implicit_torus<Traits> Torus;
typedef AG::Regular_grid_3<Traits> Grid;
typedef AG::Implicit_curvature_tensor_metric<Torus> MV;

const double pi = 3.14159265358979323846;
const double R = 2, r = 1, delta = 0.1;

// The surface-isotropic metric of the band, P + eps n n^T (P the tangent projector), with the
// normal slow as for MV (eps = 0.1): its distances are geodesic lengths on the surface.
struct Isotropic_band_metric
{
  typedef double FT;
  typedef Eigen::Matrix3d Matrix;
  typedef V Coordinates;
  static constexpr bool is_constant = false;
  const Torus* t;
  template <class Node_index>
  Matrix operator()(Node_index, const Coordinates& x) const
  {
    // grad of (sqrt(x^2 + y^2) - R)^2 + z^2 - r^2 up to a factor: the direction away from the tube's axis.
    const double rho = std::hypot(x[0], x[1]);
    const V c(R * x[0] / rho, R * x[1] / rho, 0);
    const V n = (x - c).normalized();
    return Matrix::Identity() - 0.9 * n * n.transpose();
  }
};

V project(const Torus& t, const V& x)
{
  return AG::project_onto_iso_surface(t, x);
}

struct Traced
{
  double g_target = 0, cost = 0;
  bool reached = false;
  std::vector<V> points;
};

template <class Metric>
Traced solve_and_trace(const Grid& band, const Torus& t, const Metric& m, const V& seed, const V& target)
{
  AG::Fast_iterative_method<Grid, Metric, CGAL::Sequential_tag> fim(band, m);
  fim.add_source(seed);
  const auto field = fim.solve();
  Traced out;
  std::vector<V> seeds{seed};
  const auto res = AG::trace_anisotropic_geodesic_path(field, m, seeds, target, std::back_inserter(out.points),
                                                       CGAL::parameters::projection_functor([&](const V& x) {
                                                         return project(t, x);
                                                       }));
  out.g_target = res.g_target;
  out.cost = res.ag_length;
  out.reached = res.reached;
  return out;
}

double to_polyline(const V& q, const std::vector<V>& l)
{
  double best = std::numeric_limits<double>::infinity();
  for(std::size_t k = 0; k + 1 < l.size(); ++k) {
    const V d = l[k + 1] - l[k];
    const double s = d.squaredNorm() > 0 ? std::clamp((q - l[k]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (q - l[k] - s * d).norm());
  }
  return best;
}

double hausdorff(const std::vector<V>& a, const std::vector<V>& b)
{
  double h = 0;
  for(const V& q : a) h = std::max(h, to_polyline(q, b));
  for(const V& q : b) h = std::max(h, to_polyline(q, a));
  return h;
}

// The outer equator from angle 0 to pi/4 is a minimising MV geodesic (reference_cases.json,
// torus.outer_equator, within the cut point): cost 3 (pi/4) sqrt(delta + 1/3) = 1.5510. The
// traced path's cost is the integral of the metric along the path itself, so it has no band error:
// measured 0.5% above the closed form at N = 97 (the path is a chord polyline projected onto the
// surface, and the tensors are interpolated); allowed 1.5%. g(target) carries the band's
// first-order error (test_implicit: SphereBandConvergence, TorusMeridian): measured +11.7% at
// N = 97 and +8.2% at N = 161, so the path costs less than g(target) by that error, not by a
// fault of the tracer. Allowed here: g within +5% .. +16% at N = 97.
TEST(ImplicitPaths, TorusEquatorPathCostMatchesClosedForm)
{
  const Torus t(R, r, AG::Implicit_function_form::Signed_distance);
  const Grid band = AG::make_implicit_band(t, 97);
  const MV mv(t, delta);
  const V seed(R + r, 0, 0), target((R + r) * std::cos(pi / 4), (R + r) * std::sin(pi / 4), 0);
  const Traced p = solve_and_trace(band, t, mv, seed, target);
  const double exact = (R + r) * (pi / 4) * std::sqrt(delta + 1 / (R + r));
  std::cout << "MV equator: path cost " << p.cost << ", g(target) " << p.g_target << ", exact " << exact << "\n";
  ASSERT_TRUE(p.reached);
  EXPECT_NEAR(p.cost, exact, 0.015 * exact);
  EXPECT_GT(p.g_target, 1.05 * exact);
  EXPECT_LT(p.g_target, 1.16 * exact);
  // The path stays on the equator: every point within a cell of z = 0 (h = 6.6 / 96; measured
  // at most half a cell, 0.034, from the trilinear interpolation of the field).
  for(const V& q : p.points) EXPECT_LT(std::abs(q[2]), 6.6 / 96);
}

// From the outer equator (3, 0, 0) to the top circle at a quarter turn, (0, 2, 1). The isotropic
// geodesic climbs over the tube directly; MV makes moving along the tube's meridians (|k| = 1)
// dear and along the parallels of the upper half (|k| small) cheap, so its path turns along the
// tube first. Measured at N = 97: Hausdorff distance 0.232 between the paths (3.4 cells), allowed
// above 0.15 (two cells); the MV path's cost 2.452 against g 2.588, the isotropic path's 4.073
// against 4.143 (both below g by the band's positive error, see above; each at most g + 2%);
// 3D lengths 4.120 (MV) and 4.072 (isotropic): the geodesic is the shorter, by 1.2%.
TEST(ImplicitPaths, TorusMVPathDiffersFromIsotropic)
{
  const Torus t(R, r, AG::Implicit_function_form::Signed_distance);
  const Grid band = AG::make_implicit_band(t, 97);
  const MV mv(t, delta);
  const Isotropic_band_metric iso{&t};
  const V seed(R + r, 0, 0), target = project(t, V(0, R, r));
  const Traced a = solve_and_trace(band, t, mv, seed, target);
  const Traced b = solve_and_trace(band, t, iso, seed, target);
  ASSERT_TRUE(a.reached);
  ASSERT_TRUE(b.reached);
  double la = 0, lb = 0;
  for(std::size_t k = 1; k < a.points.size(); ++k) la += (a.points[k] - a.points[k - 1]).norm();
  for(std::size_t k = 1; k < b.points.size(); ++k) lb += (b.points[k] - b.points[k - 1]).norm();
  const double h = hausdorff(a.points, b.points);
  std::cout << "MV path: cost " << a.cost << ", g " << a.g_target << ", 3D length " << la << "; isotropic path: cost "
            << b.cost << ", g " << b.g_target << ", 3D length " << lb << "; Hausdorff " << h << "\n";
  EXPECT_GT(h, 0.15);
  EXPECT_LT(a.cost, 1.02 * a.g_target);
  EXPECT_LT(b.cost, 1.02 * b.g_target);
  EXPECT_GT(la, lb);
}

} // namespace
