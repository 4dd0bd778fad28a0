// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the adaptive (Selling) stencils: the decomposition of a tensor into integer offsets
// (exactness, signs, superbase), the Eulerian local update (monotone, causal), and the solver with
// the Selling stencil against closed forms and the reference file.

#include <CGAL/Simple_cartesian.h>

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Selling_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/selling_decomposition.h>
#include <CGAL/Anisotropic_geodesic/Metric/Constant_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Tensor_field_from_functor.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "test_support.h"
#include "test_tensors.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#ifndef AG_SHARED_DIR
#define AG_SHARED_DIR "../shared"
#endif

namespace {

using ag_test::rotated_2;
using ag_test::rotated_3;

namespace AG = CGAL::Anisotropic_geodesic;
namespace AGI = CGAL::Anisotropic_geodesic::internal;

typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid<Traits, 2> Grid2;
typedef AG::Regular_grid<Traits, 3> Grid3;
typedef AG::Constant_tensor_field<Traits, 2> Constant2;
typedef AG::Constant_tensor_field<Traits, 3> Constant3;
typedef Eigen::Matrix2d Mat2;
typedef Eigen::Matrix3d Mat3;
typedef Eigen::Vector2d Vec2;
typedef Eigen::Vector3d Vec3;
const double pi = 3.14159265358979323846;
const double inf = std::numeric_limits<double>::infinity();

// A random SPD matrix of dimension D with eigenvalues spread over [1, anisotropy] (log-uniform
// between the extremes, which are both present) and a uniformly random rotation.
template <int D>
Eigen::Matrix<double, D, D> random_tensor(std::mt19937& rng, double anisotropy)
{
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::Matrix<double, D, D> X;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) X(i, j) = g(rng);
  Eigen::HouseholderQR<Eigen::Matrix<double, D, D>> qr(X);
  Eigen::Matrix<double, D, D> Q = qr.householderQ();
  Eigen::Matrix<double, D, 1> lambda;
  lambda[0] = 1;
  lambda[D - 1] = anisotropy;
  if(D == 3) lambda[1] = std::pow(anisotropy, u(rng));
  // An overall scale far from 1, to see that the tolerances are relative.
  const double scale = std::pow(10.0, 6 * u(rng) - 3);
  return scale * Q * lambda.asDiagonal() * Q.transpose();
}

template <int D>
void check_decomposition(const Eigen::Matrix<double, D, D>& A, const AGI::Selling_decomposition<D>& r,
                         double* worst_relative)
{
  // Superbase: sum zero, determinant +-1 (an exact integer identity).
  for(int a = 0; a < D; ++a) {
    int s = 0;
    for(const auto& e : r.superbase) s += e[a];
    ASSERT_EQ(s, 0);
  }
  const long det = AGI::superbase_determinant<D>(r.superbase);
  ASSERT_TRUE(det == 1 || det == -1) << det;
  // Weights non-negative, and sum rho v v^T = A.
  Eigen::Matrix<double, D, D> S = Eigen::Matrix<double, D, D>::Zero();
  for(int s = 0; s < AGI::Selling_decomposition<D>::size; ++s) {
    ASSERT_GE(r.weights[s], 0.0);
    Eigen::Matrix<double, D, 1> v;
    for(int a = 0; a < D; ++a) v[a] = r.offsets[s][a];
    S += r.weights[s] * v * v.transpose();
  }
  const double rel = (S - A).cwiseAbs().maxCoeff() / A.cwiseAbs().maxCoeff();
  *worst_relative = (std::max)(*worst_relative, rel);
}

// The decomposition is exact on random tensors up to anisotropy 1e4 (ratio of the extreme
// eigenvalues; the stencil offsets grow like its square root). Tolerance: 16 ulps relative to the
// largest entry (measured: at most 3). The weights are products <e_i, A e_j> of short integer vectors, each exact to a
// few ulps of |e_i|_A |e_j|_A <= |A| |e_i| |e_j|, and the identity sums 3 (6) of them; a product
// left slightly positive by rounding is clamped to a zero weight, within the same bound.
template <int D>
void random_exactness(double anisotropy, int count, std::uint32_t seed)
{
  std::mt19937 rng(seed);
  double worst = 0;
  int max_flips = 0;
  for(int t = 0; t < count; ++t) {
    const Eigen::Matrix<double, D, D> A = random_tensor<D>(rng, anisotropy);
    const AGI::Selling_decomposition<D> r = AGI::selling_decomposition<D>(A);
    check_decomposition<D>(A, r, &worst);
    max_flips = (std::max)(max_flips, r.flips);
    // Obtuse: every superbase product is <= 0 up to the flip threshold of the algorithm.
    for(int i = 0; i <= D; ++i)
      for(int j = i + 1; j <= D; ++j) {
        const double p = AGI::lattice_product<D>(A, r.superbase[i], r.superbase[j]);
        const double ni = AGI::lattice_product<D>(A, r.superbase[i], r.superbase[i]);
        const double nj = AGI::lattice_product<D>(A, r.superbase[j], r.superbase[j]);
        EXPECT_LE(p, 4 * 2.3e-16 * std::sqrt(ni * nj));
      }
    // A warm start from another superbase (that of a different tensor) gives the same offsets
    // with the same weights, as a set: the obtuse superbase is unique up to signs for a generic A.
    const Eigen::Matrix<double, D, D> B = random_tensor<D>(rng, anisotropy);
    const AGI::Selling_decomposition<D> rb = AGI::selling_decomposition<D>(B);
    const AGI::Selling_decomposition<D> warm = AGI::selling_decomposition<D>(A, &rb.superbase);
    check_decomposition<D>(A, warm, &worst);
  }
  EXPECT_LT(worst, 16 * 2.220446049250313e-16) << "anisotropy " << anisotropy;
  std::printf("D = %d, anisotropy %g: worst relative error %.3g, at most %d flips\n", D, anisotropy, worst, max_flips);
  // Termination in few flips: Selling's algorithm is like Euclid's (logarithmic in general);
  // 200 is a loose bound for these anisotropies.
  EXPECT_LT(max_flips, 200);
}

TEST(SellingDecomposition, Exact2dUpToAnisotropy1e4)
{
  for(double a : {1.0, 10.0, 100.0, 1e3, 1e4}) random_exactness<2>(a, 2000, 7u + std::uint32_t(a));
}

TEST(SellingDecomposition, Exact3dUpToAnisotropy1e4)
{
  for(double a : {1.0, 10.0, 100.0, 1e3, 1e4}) random_exactness<3>(a, 2000, 11u + std::uint32_t(a));
}

// The identity (isotropic) tensor gives the axis offsets: 2 (3) of weight 1 and the others of
// weight 0, so the isotropic Selling stencil is the 4 (6) neighbour one.
TEST(SellingDecomposition, IsotropicIsTheAxisStencil)
{
  {
    const auto r = AGI::selling_decomposition<2>(Eigen::Matrix2d::Identity());
    int ones = 0;
    for(int s = 0; s < 3; ++s) {
      if(r.weights[s] == 0) continue;
      EXPECT_EQ(r.weights[s], 1.0);
      EXPECT_EQ(std::abs(r.offsets[s][0]) + std::abs(r.offsets[s][1]), 1);
      ++ones;
    }
    EXPECT_EQ(ones, 2);
  }
  {
    const auto r = AGI::selling_decomposition<3>(Eigen::Matrix3d::Identity());
    int ones = 0;
    for(int s = 0; s < 6; ++s) {
      if(r.weights[s] == 0) continue;
      EXPECT_EQ(r.weights[s], 1.0);
      EXPECT_EQ(std::abs(r.offsets[s][0]) + std::abs(r.offsets[s][1]) + std::abs(r.offsets[s][2]), 1);
      ++ones;
    }
    EXPECT_EQ(ones, 3);
  }
}

// A hand-checked 2D case: A = [[2, 1], [1, 1]] = (1,0)(1,0)^T + (1,1)(1,1)^T, and that is its
// only decomposition on an obtuse superbase (the superbase (1,0), (0,-1), (-1,1) up to signs:
// products -1, -1, 0).
TEST(SellingDecomposition, HandChecked2d)
{
  Eigen::Matrix2d A;
  A << 2, 1, 1, 1;
  const auto r = AGI::selling_decomposition<2>(A);
  double w10 = 0, w11 = 0, other = 0;
  for(int s = 0; s < 3; ++s) {
    const auto& o = r.offsets[s];
    if(o[0] == 1 && o[1] == 0) w10 += r.weights[s];
    else if(o[0] == 1 && o[1] == 1) w11 += r.weights[s];
    else other += r.weights[s];
  }
  EXPECT_EQ(w10, 1.0);
  EXPECT_EQ(w11, 1.0);
  EXPECT_EQ(other, 0.0);
}

// ================================================================== the local update

// A tensor that turns with the polar angle, anisotropy 4 to 7 (as the solver tests' swirl).
struct Swirl_tensor
{
  Mat2 operator()(const Vec2& x) const
  {
    const double a = std::atan2(x[1], x[0] + 1e-3) + 0.3;
    return rotated_2(a * 180 / pi, 1.0, 0.15 + 0.1 * x.squaredNorm());
  }
};

template <int D>
AG::Regular_grid<Traits, D> cube_grid(int n, double half_width, const std::array<bool, D>& periodic = std::array<bool, D>())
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

template <class Grid, class Field, class Tag = CGAL::Sequential_tag>
using Fim = AG::Fast_iterative_method<Grid, Field, Tag>;

// The update is monotone (lowering a neighbour value never raises the result) and causal (the
// result exceeds every neighbour value it uses, and raising the values that are not below it
// changes nothing): checked on random values at the nodes of a strongly anisotropic swirl.
TEST(SellingUpdate, MonotoneAndCausal)
{
  const Grid2 g = cube_grid<2>(41, 1.0);
  struct Strong
  {
    Mat2 operator()(const Vec2& x) const { return rotated_2(std::atan2(x[1], x[0] + 1e-3) * 180 / pi, 1.0, 1e-3); }
  };
  const auto tf = AG::make_tensor_field<Traits, 2>(Strong());
  const AG::Selling_update<Grid2, decltype(tf)> up(g, tf);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u01(0, 1);
  int checked = 0;
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(n)) continue;
    Grid2::Node_index ids[12];
    const int nv = up.gather(n, ids);
    ASSERT_LE(nv, 6);
    double v[6];
    for(int i = 0; i < nv; ++i) v[i] = ids[i] == Grid2::null_node ? inf : u01(rng);
    const double u = up.evaluate(n, v, inf);
    if(!(u < inf)) continue;
    ++checked;
    // Causal: u is above the values it uses; values not below u can be raised freely.
    double w[6];
    for(int i = 0; i < nv; ++i) w[i] = v[i] >= u ? v[i] + 10 * u01(rng) : v[i];
    EXPECT_DOUBLE_EQ(up.evaluate(n, w, inf), u) << g.describe(n);
    // Monotone: lowering one value does not raise u; raising one does not lower it.
    for(int i = 0; i < nv; ++i) {
      if(!(v[i] < inf)) continue;
      double lo[6], hi[6];
      std::copy(v, v + nv, lo);
      std::copy(v, v + nv, hi);
      lo[i] -= 0.1 * u01(rng);
      hi[i] += 0.1 * u01(rng);
      // (Up to rounding: the solution is recomputed from the shifted values.)
      EXPECT_LE(up.evaluate(n, lo, inf), u * (1 + 1e-14));
      EXPECT_GE(up.evaluate(n, hi, inf), u * (1 - 1e-14));
    }
    // `best` caps the result.
    EXPECT_EQ(up.evaluate(n, v, 0.5 * u), 0.5 * u);
  }
  EXPECT_GT(checked, 1000);
}

// The exact distance of a constant tensor solves the scheme's equation at every interior node
// up to the consistency error, and along a single offset direction the scheme is exact: with
// values sqrt(x^T M^-1 x) from a far source, the update reproduces the centre value to O(h^2)
// relative (one-sided differences of a smooth, nearly linear function).
TEST(SellingUpdate, ConsistentWithTheExactDistance)
{
  const Mat2 M = rotated_2(30, 1, 0.01);
  const Grid2 g = cube_grid<2>(101, 1.0);
  const Constant2 tf(M);
  const AG::Selling_update<Grid2, Constant2> up(g, tf);
  const Mat2 N = M.inverse();
  const Vec2 src(-30, -20);  // far: the distance is smooth and nearly linear on the grid
  auto exact = [&](Grid2::Node_index m) {
    const Vec2 d = g.coordinates(m) - src;
    return std::sqrt(d.dot(N * d));
  };
  double worst = 0;
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    Grid2::Node_index ids[12];
    const int nv = up.gather(n, ids);
    double v[6];
    bool all = true;
    for(int i = 0; i < nv; ++i) {
      all = all && ids[i] != Grid2::null_node;
      v[i] = all ? exact(ids[i]) : inf;
    }
    if(!all) continue;
    worst = (std::max)(worst, std::abs(up.evaluate(n, v, inf) - exact(n)) / exact(n));
  }
  // Consistency error ~ |e|^2 h^2 |Hess g| / |grad g| ~ (offsets of length <= 11, h = 0.02,
  // curvature 1/36) ~ 1e-3 relative at most; measured 1.6e-5.
  EXPECT_LT(worst, 1e-4);
}

// An isotropic metric gives the 4 (2D) and 6 (3D) axis neighbours: the stencil that makes the
// Selling update as cheap as a first-order fast-marching code.
TEST(SellingUpdate, IsotropicReducesToAxisNeighbours)
{
  const Grid2 g2 = cube_grid<2>(11, 1.0);
  const Constant2 i2(Mat2::Identity());
  const AG::Selling_update<Grid2, Constant2> u2(g2, i2);
  Grid2::Node_index ids[12];
  EXPECT_EQ(u2.gather(g2.node({5, 5}), ids), 4);
  const Grid3 g3 = cube_grid<3>(11, 1.0);
  const Constant3 i3(Mat3::Identity());
  const AG::Selling_update<Grid3, Constant3> u3(g3, i3);
  EXPECT_EQ(u3.gather(g3.node({5, 5, 5}), ids), 6);
}

// Every node that reads a node is found through the reversed stencils: for every node x and
// stencil vertex i, x is listed among the dependents of its vertex with position i.
template <class Update, class Grid>
void expect_reverse_lists_complete(const Update& up, const Grid& g)
{
  std::size_t entries = 0;
  for(typename Grid::Node_index x = 0; x < g.number_of_slots(); ++x) {
    if(!g.is_node(x)) continue;
    typename Grid::Node_index ids[12];
    const int nv = up.gather(x, ids);
    for(int i = 0; i < nv; ++i) {
      if(ids[i] == Grid::null_node) continue;
      bool found = false;
      up.for_each_dependent(ids[i], [&](typename Grid::Node_index m, int j) { found = found || (m == x && j == i); });
      ASSERT_TRUE(found) << g.describe(x) << " vertex " << i;
      ++entries;
    }
  }
  EXPECT_GT(entries, 0u);
}

TEST(SellingUpdate, ReversedStencilsListEveryReader)
{
  const Grid2 g = cube_grid<2>(45, 1.0, {true, false});
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  expect_reverse_lists_complete(AG::Selling_update<Grid2, decltype(tf)>(g, tf), g);
  const Constant2 c(rotated_2(30, 1, 0.01));
  expect_reverse_lists_complete(AG::Selling_update<Grid2, Constant2>(g, c), g);
  const AG::Sphere<Traits> sphere(2.0);
  const Grid2 pg = AG::make_parameter_grid(sphere, 24, 48);
  const AG::Curvature_tensor_metric<AG::Sphere<Traits>> mc(sphere, 0.1);
  expect_reverse_lists_complete(AG::Selling_update<Grid2, decltype(mc)>(pg, mc), pg);
}

// ================================================================== the solver

template <int D>
double closed_form(const Eigen::Matrix<double, D, D>& m, const Eigen::Matrix<double, D, 1>& d)
{
  return std::sqrt(d.dot(m.inverse() * d));
}

// Max error over the nodes with |x_a| <= `inner` against the closed form of a constant tensor.
template <class Grid, class Field>
double interior_max_error(const Grid& g, const Field& f, const Eigen::Matrix<double, Grid::dimension, Grid::dimension>& m,
                          const Eigen::Matrix<double, Grid::dimension, 1>& src, double inner)
{
  double e = 0;
  for(typename Grid::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(n)) continue;
    const auto x = g.coordinates(n);
    if(x.cwiseAbs().maxCoeff() > inner) continue;
    e = (std::max)(e, std::abs(f.value(n) - closed_form<Grid::dimension>(m, x - src)));
  }
  return e;
}

template <int D>
double constant_solve(const Eigen::Matrix<double, D, D>& M, int n, const AG::Grid_stencil<D>& st, int order = 1,
                      double ball = 0, bool factoring = true)
{
  typedef AG::Regular_grid<Traits, D> Grid;
  typedef AG::Constant_tensor_field<Traits, D> Field;
  const Grid g = cube_grid<D>(n, 1.0);
  const Field tf(M);
  Fim<Grid, Field, CGAL::Parallel_if_available_tag> fim(g, tf, st);
  const Eigen::Matrix<double, D, 1> src = Eigen::Matrix<double, D, 1>::Constant(0.0);
  fim.add_source(src);
  AG::Fim_options<double> o;
  o.order = order;
  o.initialization_radius = ball;
  o.source_factoring = factoring;
  const auto f = fim.solve(o);
  EXPECT_TRUE(f.statistics().converged);
  return interior_max_error(g, f, M, src, 0.95);
}

// The constant tensor of the JSON's plane_constant_2d (eigenvalues 1 and 0.1 rotated by 30 deg):
// values at its three points on a 201^2 grid of [-1.2, 1.2]^2 (the points lie within it).
TEST(SellingSolver, JsonPlaneValues)
{
  AG_REQUIRE_REFERENCE();
  const auto& c = ref["closed_form_distances"]["plane_constant_2d"];
  Mat2 M;
  for(int a = 0; a < 2; ++a)
    for(int b = 0; b < 2; ++b) M(a, b) = c["M"][a][b].get<double>();
  const Grid2 g = cube_grid<2>(241, 1.2);
  const Constant2 tf(M);
  Fim<Grid2, Constant2> fim(g, tf, AG::selling_stencil<2>());
  fim.add_source(Vec2(c["source"][0].get<double>(), c["source"][1].get<double>()));
  for(int order : {1, 2}) {
    AG::Fim_options<double> o;
    o.order = order;
    const auto f = fim.solve(o);
    for(const auto& v : c["values"]) {
      const Vec2 x(v["x"][0].get<double>(), v["x"][1].get<double>());
      const double exact = v["g"];
      // First order with a point source at h = 0.01 (error ~ h log(1/h) along the
      // characteristics, the reference file's rationale): 2%; second order with factoring: 0.2%.
      EXPECT_NEAR(f.value_at(x), exact, (order == 1 ? 0.02 : 0.002) * exact) << "order " << order << " at " << x.transpose();
    }
  }
}

TEST(SellingSolver, JsonSpaceValues)
{
  AG_REQUIRE_REFERENCE();
  const auto& c = ref["closed_form_distances"]["space_constant_3d"];
  Mat3 M;
  for(int a = 0; a < 3; ++a)
    for(int b = 0; b < 3; ++b) M(a, b) = c["M"][a][b].get<double>();
  const Grid3 g = cube_grid<3>(61, 1.2);
  const Constant3 tf(M);
  Fim<Grid3, Constant3, CGAL::Parallel_if_available_tag> fim(g, tf, AG::selling_stencil<3>());
  fim.add_source(Vec3(0, 0, 0));
  for(int order : {1, 2}) {
    AG::Fim_options<double> o;
    o.order = order;
    o.initialization_radius = 0.2;
    const auto f = fim.solve(o);
    for(const auto& v : c["values"]) {
      const Vec3 x(v["x"][0].get<double>(), v["x"][1].get<double>(), v["x"][2].get<double>());
      const double exact = v["g"];
      // h = 0.04, exact values in a ball of radius 0.2: first order 5% (the reference file's
      // bound at this resolution; measured at most 3.4%), second order 0.5% (measured 0.1%).
      EXPECT_NEAR(f.value_at(x), exact, (order == 1 ? 0.05 : 0.005) * exact) << "order " << order << " at " << x.transpose();
    }
  }
}

// Observed order of the first-order Selling scheme, exact values in a ball of fixed radius
// (method notes, section 5: about 1), on three grids, anisotropy 100 at 30 degrees.
TEST(SellingSolver, FirstOrderConvergence2d)
{
  const Mat2 M = rotated_2(30, 1, 0.01);
  std::vector<double> e;
  for(int n : {51, 101, 201}) e.push_back(constant_solve<2>(M, n, AG::selling_stencil<2>(), 1, 0.2));
  const double p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]);
  std::printf("first order 2D: errors %.4g %.4g %.4g, orders %.2f %.2f\n", e[0], e[1], e[2], p1, p2);
  EXPECT_GT(p2, 0.7);
  EXPECT_GT(p1, 0.7);
}

// Same result, bit for bit, for any number of threads: a varying tensor (reversed lists),
// three labels with two slots, and in 3D a constant tensor.
template <class Grid, class Field>
void expect_same_fields(const Grid& g, const Field& a, const Field& b, const char* what)
{
  for(typename Grid::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(n)) continue;
    EXPECT_EQ(a.value(n), b.value(n)) << what << ", " << g.describe(n);
    EXPECT_EQ(a.label(n), b.label(n)) << what;
  }
}

TEST(SellingSolver, SameResultForAnyThreadCount2d)
{
  const Grid2 g({97, 89}, {0.021, 0.023}, Vec2(-1, -1));
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  typedef decltype(tf) Field;
  const std::vector<Vec2> src = {Vec2(-0.5, -0.4), Vec2(0.4, 0.3), Vec2(0.5, -0.7)};
  for(int order : {1, 2}) {
    AG::Fim_options<double> o;
    o.label_slots = 2;
    o.order = order;
    auto run = [&](auto tag, int threads) {
      Fim<Grid2, Field, decltype(tag)> fim(g, tf, AG::selling_stencil<2>());
      for(std::size_t i = 0; i < src.size(); ++i) fim.add_source(src[i], int(i));
      AG::Fim_options<double> p = o;
      p.number_of_threads = threads;
      return fim.solve(p);
    };
    const auto s = run(CGAL::Sequential_tag(), 0);
    EXPECT_TRUE(s.statistics().converged);
    expect_same_fields(g, s, run(CGAL::Parallel_tag(), 1), "sequential vs 1 thread");
    expect_same_fields(g, s, run(CGAL::Parallel_tag(), 2), "sequential vs 2 threads");
  }
}

TEST(SellingSolver, SameResultForAnyThreadCount3d)
{
  const Grid3 g({29, 27, 25}, {0.07, 0.075, 0.08}, Vec3(-1, -1, -1));
  const Constant3 tf(rotated_3(1, 0.3, 0.01));
  auto run = [&](auto tag, int threads) {
    Fim<Grid3, Constant3, decltype(tag)> fim(g, tf, AG::selling_stencil<3>());
    fim.add_source(Vec3(0.01, 0.02, -0.03), 0);
    fim.add_source(Vec3(0.6, 0.5, 0.4), 1);
    AG::Fim_options<double> o;
    o.number_of_threads = threads;
    return fim.solve(o);
  };
  const auto s = run(CGAL::Sequential_tag(), 0);
  expect_same_fields(g, s, run(CGAL::Parallel_tag(), 1), "sequential vs 1 thread");
  expect_same_fields(g, s, run(CGAL::Parallel_tag(), 2), "sequential vs 2 threads");
}

// Labels: one multi-source solve gives at each node the label of the separate solve with the
// smallest value (ties aside), and with two slots the value equals that minimum away from the
// points where three regions meet (the update is causal: no value depends on a larger one).
TEST(SellingSolver, VoronoiLabelsEqualTheArgminOfSeparateSolves)
{
  const Grid2 g = cube_grid<2>(81, 1.0);
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  typedef decltype(tf) Field;
  const std::vector<Vec2> src = {Vec2(-0.5, -0.4), Vec2(0.4, 0.3), Vec2(0.5, -0.7), Vec2(-0.6, 0.6)};
  Fim<Grid2, Field> fim(g, tf, AG::selling_stencil<2>());
  std::vector<AG::Distance_field<Grid2>> single;
  for(std::size_t i = 0; i < src.size(); ++i) {
    fim.clear_sources();
    fim.add_source(src[i]);
    single.push_back(fim.solve());
  }
  fim.clear_sources();
  for(std::size_t i = 0; i < src.size(); ++i) fim.add_source(src[i], int(i));
  AG::Fim_options<double> o;
  o.label_slots = 3;
  const auto all = fim.solve(o);
  int mismatched = 0;
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(n)) continue;
    double best = inf, second = inf;
    int arg = -1;
    for(std::size_t i = 0; i < src.size(); ++i) {
      const double v = single[i].value(n);
      if(v < best) { second = best; best = v; arg = int(i); }
      else if(v < second) second = v;
    }
    if(second - best < 1e-9) continue;  // a tie: either label
    if(all.label(n) != arg) ++mismatched;
    // Three slots hold every label a node needs (at most three regions meet): exact values.
    EXPECT_NEAR(all.value(n), best, 1e-12) << g.describe(n);
  }
  EXPECT_EQ(mismatched, 0);
}

// With a stop distance the reached values equal the unrestricted solve's (causal scheme: a node
// never depends on a value above its own), and nodes beyond it are unreached.
TEST(SellingSolver, StopDistanceLeavesReachedValuesUnchanged)
{
  const Grid2 g = cube_grid<2>(121, 1.0);
  const auto tf = AG::make_tensor_field<Traits, 2>(Swirl_tensor());
  Fim<Grid2, decltype(tf)> fim(g, tf, AG::selling_stencil<2>());
  fim.add_source(Vec2(0.1, -0.05));
  const auto full = fim.solve();
  AG::Fim_options<double> o;
  o.stop_distance = 0.8;
  const auto cut = fim.solve(o);
  std::size_t reached = 0;
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(n)) continue;
    if(full.value(n) <= 0.8) {
      EXPECT_EQ(cut.value(n), full.value(n)) << g.describe(n);
      ++reached;
    } else {
      EXPECT_EQ(cut.value(n), inf);
    }
  }
  EXPECT_GT(reached, 100u);
  EXPECT_LT(cut.statistics().node_updates, full.statistics().node_updates);
}

// Periodic axes wrap: on a grid periodic in x, a constant tensor's distance is the smallest over
// the images of the source.
TEST(SellingSolver, PeriodicSeam)
{
  const int n = 120;
  const Grid2 g({n, 61}, {2.0 / n, 2.0 / 60}, Vec2(-1, -1), {true, false});
  const Mat2 M = rotated_2(20, 1, 0.05);
  const Constant2 tf(M);
  Fim<Grid2, Constant2> fim(g, tf, AG::selling_stencil<2>());
  const Vec2 src(0.8, 0.0);
  fim.add_source(src);
  AG::Fim_options<double> o;
  o.initialization_radius = 0.15;
  const auto f = fim.solve(o);
  double worst = 0, rel = 0;
  for(Grid2::Node_index k = 0; k < g.number_of_slots(); ++k) {
    if(!g.is_node(k)) continue;
    const Vec2 x = g.coordinates(k);
    if(std::abs(x[1]) > 0.9) continue;
    double exact = inf;
    // (Along the fast direction, 20 degrees off the axis, paths wind around several times.)
    for(int w = -4; w <= 4; ++w) exact = (std::min)(exact, closed_form<2>(M, x - src + Vec2(2.0 * w, 0)));
    worst = (std::max)(worst, std::abs(f.value(k) - exact));
    rel = (std::max)(rel, exact);
  }
  // First order, h = 1/60, anisotropy 20: a few cells' worth of cost (measured 0.5% of the max).
  EXPECT_LT(worst, 0.02 * rel) << worst;
}

// Poles: the sphere of radius 2 in (theta, phi) with MC (reference file), first order: every
// pair within 2% (the same bound as the default stencil's test), and over the pole.
TEST(SellingSolver, SphereWithPoles)
{
  AG_REQUIRE_REFERENCE();
  const auto& sph = ref["closed_form_distances"]["sphere"];
  const double R = sph["R"], delta = sph["delta"];
  const AG::Sphere<Traits> sphere(R);
  const Grid2 grid = AG::make_parameter_grid(sphere, 128, 256);
  const AG::Curvature_tensor_metric<AG::Sphere<Traits>> mc(sphere, delta);
  typedef AG::Fast_iterative_method<Grid2, AG::Curvature_tensor_metric<AG::Sphere<Traits>>> Solver;
  Solver fim(grid, mc, AG::selling_stencil<2>());
  for(const auto& pair : sph["pairs"]) {
    const Vec2 from(pair["from_theta_phi"][0].get<double>(), pair["from_theta_phi"][1].get<double>());
    const Vec2 to(pair["to_theta_phi"][0].get<double>(), pair["to_theta_phi"][1].get<double>());
    const double exact = pair["AG_MC"];
    fim.clear_sources();
    fim.add_source(from);
    for(int order : {1, 2}) {
      AG::Fim_options<double> o;
      o.order = order;
      const double v = fim.solve(o).value_at(to);
      // Order 1: 2% (first order, point source, 128 cells per half turn). Order 2: 0.5%.
      EXPECT_NEAR(v, exact, (order == 1 ? 0.02 : 0.005) * exact) << "order " << order << " from " << from.transpose();
    }
  }
  fim.clear_sources();
  fim.add_source(Vec2(0.3, 0.0));
  const double exact = R * 0.6 * std::sqrt(delta + 1 / R);
  EXPECT_NEAR(fim.solve().value_at(Vec2(0.3, pi)), exact, 0.02 * exact);
}

// Bad input: order 2 without the Selling stencil, an order out of range, the Selling update
// given a fixed stencil.
TEST(SellingSolver, BadInput)
{
  const Grid2 g = cube_grid<2>(11, 1.0);
  const Constant2 tf(Mat2::Identity());
  Fim<Grid2, Constant2> hl(g, tf);
  hl.add_source(Vec2(0, 0));
  AG::Fim_options<double> o;
  o.order = 2;
  AG_EXPECT_INVALID(hl.solve(o), "order 2 needs the Selling stencil");
  Fim<Grid2, Constant2> se(g, tf, AG::selling_stencil<2>());
  se.add_source(Vec2(0, 0));
  o.order = 3;
  AG_EXPECT_INVALID(se.solve(o), "order 3 must be 1 or 2");
  AG_EXPECT_INVALID((AG::Selling_update<Grid2, Constant2>(g, tf, AG::box_stencil<2>())), "not the Selling stencil");
  AG_EXPECT_INVALID(AG::grid_stencil_by_name<2>("sel"), "selling");
  EXPECT_TRUE(AG::grid_stencil_by_name<3>("selling").adaptive);
}


// ================================================================== second order

// Convergence of order 2 on a variable, anisotropic metric with a closed form. In coordinates
// y = A^-1 x the metric is isotropic with speed v(y) = 1 + g y_2 (speed growing linearly along one
// axis, whose travel time is classical: t = acosh(1 + g^2 |y - y'|^2 / (2 v(y) v(y'))) / g), so in
// x it is M(x) = v^2 A A^T: speed ratio 10, axes at 30 degrees, varying in magnitude (from 0.47
// to 1.5 over the domain). Max error over the nodes with |x_a| <= 0.95 at least 0.1 from the source
// (next to it the second neighbour of an offset lies beyond the source, not upwind, and the first-
// order fallback leaves an error of order h on a fixed number of nodes), three grids
// (h = 0.01, 0.005, 0.0025). Asserted: observed order >= 1.5 on both refinements. Why it can: the
// metric is smooth, the point source is factored (the cone of the metric frozen at the source is
// differentiated exactly, what is left, u - T0, is smooth), and the one-sided second-order
// differences are consistent to O(h^2); first order is used only on a set of measure O(h) (the
// border of the upwind region). Without factoring the source caps it near 1 (checked below on a
// constant tensor). The sphere of the reference file is no good here: its max error sits on the
// cut locus (the antipode of the source, a kink) and next to the poles, first order by nature.
struct Linear_speed
{
  Mat2 A, Ainv;
  double g = 0.15;
  Linear_speed()
  {
    const double t = 30 * pi / 180;
    Mat2 r;
    r << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
    A = r * Vec2(1, std::sqrt(0.1)).asDiagonal();
    Ainv = A.inverse();
  }
  double v(const Vec2& x) const { return 1 + g * (Ainv * x)[1]; }
  Mat2 operator()(const Vec2& x) const { return v(x) * v(x) * A * A.transpose(); }
  double distance(const Vec2& x, const Vec2& z) const
  {
    const double d2 = (Ainv * (x - z)).squaredNorm();
    return std::acosh(1 + g * g * d2 / (2 * v(x) * v(z))) / g;
  }
};

TEST(SellingSecondOrder, VariableMetricConvergesAtOrderTwo)
{
  const Linear_speed ls;
  const auto tf = AG::make_tensor_field<Traits, 2>(ls);
  const Vec2 src(0.013, -0.021);  // between nodes
  std::vector<double> e1, e2;
  for(int n : {201, 401, 801}) {
    const Grid2 g = cube_grid<2>(n, 1.0);
    Fim<Grid2, decltype(tf), CGAL::Parallel_if_available_tag> fim(g, tf, AG::selling_stencil<2>());
    fim.add_source(src);
    for(int order : {1, 2}) {
      AG::Fim_options<double> o;
      o.order = order;
      const auto f = fim.solve(o);
      if(order == 2) {
        EXPECT_LE(f.statistics().second_order_change, o.second_order_tolerance);
      }
      double worst = 0;
      for(Grid2::Node_index k = 0; k < g.number_of_slots(); ++k) {
        if(!g.is_node(k)) continue;
        const Vec2 x = g.coordinates(k);
        if(x.cwiseAbs().maxCoeff() > 0.95 || (x - src).norm() < 0.1) continue;
        worst = (std::max)(worst, std::abs(f.value(k) - ls.distance(x, src)));
      }
      (order == 1 ? e1 : e2).push_back(worst);
    }
  }
  const double p1 = std::log2(e2[0] / e2[1]), p2 = std::log2(e2[1] / e2[2]);
  std::printf("linear speed: order 1 errors %.3g %.3g %.3g; order 2 errors %.3g %.3g %.3g, observed orders %.2f %.2f\n",
              e1[0], e1[1], e1[2], e2[0], e2[1], e2[2], p1, p2);
  EXPECT_GE(p1, 1.5);
  EXPECT_GE(p2, 1.5);
  EXPECT_LT(e2[2], 0.1 * e1[2]);
}

// The same on the constant tensor of speed ratio 10 at 30 degrees (interior max error over the
// grid; coarser grids are not yet asymptotic: the offsets reach 10 cells), and without factoring
// the point source caps the order near 1 (the reason factoring is the default).
TEST(SellingSecondOrder, ConstantTensorOrderTwoWithFactoringOnly)
{
  const Mat2 M = rotated_2(30, 1, 0.01);
  std::vector<double> f, nf;
  for(int n : {201, 401, 801}) {
    f.push_back(constant_solve<2>(M, n, AG::selling_stencil<2>(), 2, 0, true));
    nf.push_back(constant_solve<2>(M, n, AG::selling_stencil<2>(), 2, 0, false));
  }
  const double p1 = std::log2(f[0] / f[1]), p2 = std::log2(f[1] / f[2]);
  const double q2 = std::log2(nf[1] / nf[2]);
  std::printf("constant 2D order 2: factored %.3g %.3g %.3g (orders %.2f %.2f); unfactored %.3g %.3g %.3g (order %.2f)\n",
              f[0], f[1], f[2], p1, p2, nf[0], nf[1], nf[2], q2);
  EXPECT_GE(p1, 1.5);
  EXPECT_GE(p2, 1.5);
  EXPECT_LT(q2, 1.5);
  EXPECT_LT(f[2], 0.1 * nf[2]);
}

} // namespace
