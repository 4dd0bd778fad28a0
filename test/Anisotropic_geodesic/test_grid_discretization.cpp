// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the grid discretization: Regular_grid (full, periodic, sparse), the stencils, the
// Hopf-Lax local update on a grid (against the Godunov formulas of method notes section 4 and
// a brute-force minimisation of the Hopf-Lax formula), Distance_field interpolation, and the
// sparse narrow-band grid (memory and solve).
//
// Every numeric comparison states beside it why its tolerance is what it is.

// The package header comes first on purpose: every public header must compile on its own,
// without the user including a CGAL kernel before it.
#include <CGAL/Anisotropic_geodesic.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"
#include "test_tensors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

using ag_test::rotated_2;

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
const double nan_value = std::numeric_limits<double>::quiet_NaN();

// A random SPD matrix with eigenvalues in [lo, hi].
template <int D>
Eigen::Matrix<double, D, D> random_spd(std::mt19937& rng, double lo, double hi)
{
  std::uniform_real_distribution<double> u(-1, 1), e(lo, hi), angle(0, 2 * pi);
  Eigen::Matrix<double, D, D> q;
  if constexpr(D == 2) {
    const double t = angle(rng);
    q << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  } else {
    const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
    q = Eigen::AngleAxisd(angle(rng), axis).toRotationMatrix();
  }
  Eigen::Matrix<double, D, 1> ev;
  for(int i = 0; i < D; ++i) ev[i] = e(rng);
  return q * ev.asDiagonal() * q.transpose();
}



// ================================================================== grid structure

TEST(RegularGrid, FullGrid2dIndexing)
{
  const Grid2 g({37, 21}, {0.1, 0.2}, Vec2(-1, 2));
  EXPECT_EQ(g.number_of_nodes(), 37u * 21u);
  EXPECT_GE(g.number_of_slots(), g.number_of_nodes());
  EXPECT_EQ(g.number_of_slots(), g.number_of_blocks() * Grid2::block_size);
  // Every brick of the bounding grid holds a node of a full grid.
  const std::size_t bs2 = Grid2::block_side;
  EXPECT_EQ(g.number_of_blocks(), ((37 + bs2 - 1) / bs2) * ((21 + bs2 - 1) / bs2));
  std::set<Grid2::Node_index> seen;
  for(int i = 0; i < 37; ++i)
    for(int j = 0; j < 21; ++j) {
      const Grid2::Node_index n = g.node({i, j});
      ASSERT_NE(n, Grid2::null_node);
      EXPECT_TRUE(g.is_node(n));
      EXPECT_TRUE(seen.insert(n).second);
      EXPECT_EQ(g.grid_index(n), (Grid2::Grid_index{i, j}));
      // Coordinates are origin + index * spacing: exact in floating point up to one rounding.
      EXPECT_NEAR(g.coordinates(n)[0], -1 + i * 0.1, 1e-15);
      EXPECT_NEAR(g.coordinates(n)[1], 2 + j * 0.2, 1e-15);
    }
  std::size_t nodes = 0;
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) nodes += g.is_node(Grid2::Node_index(n));
  EXPECT_EQ(nodes, g.number_of_nodes());
  EXPECT_EQ(g.node({-1, 0}), Grid2::null_node);
  EXPECT_EQ(g.node({37, 0}), Grid2::null_node);
  EXPECT_EQ(g.node({0, 21}), Grid2::null_node);
  EXPECT_FALSE(g.is_node(Grid2::null_node));
  // Non-periodic neighbours stop at the border.
  EXPECT_EQ(g.neighbor(g.node({0, 5}), {-1, 0}), Grid2::null_node);
  EXPECT_EQ(g.neighbor(g.node({36, 5}), {1, 1}), Grid2::null_node);
  EXPECT_EQ(g.neighbor(g.node({15, 5}), {1, 0}), g.node({16, 5}));  // across a brick border
  EXPECT_EQ(g.neighbor(g.node({15, 15}), {2, 1}), g.node({17, 16}));
  EXPECT_THAT(g.describe(g.node({3, 4})), ::testing::HasSubstr("node (3, 4)"));
  EXPECT_FALSE(g.is_periodic(0));
}

TEST(RegularGrid, ContainsAndPeriodicWrap)
{
  const Grid2 g({10, 7}, {0.5, 1.0}, Vec2(0, 0), {true, false});
  EXPECT_TRUE(g.is_periodic(0));
  EXPECT_FALSE(g.is_periodic(1));
  EXPECT_DOUBLE_EQ(g.period(0), 5.0);
  // Periodic axis: any value; other axis: [0, 6].
  EXPECT_TRUE(g.contains(Vec2(-12.3, 0)));
  EXPECT_TRUE(g.contains(Vec2(4.9, 6)));
  EXPECT_FALSE(g.contains(Vec2(1, 6.000001)));
  EXPECT_FALSE(g.contains(Vec2(1, -1e-9)));
  EXPECT_FALSE(g.contains(Vec2(nan_value, 1)));
  EXPECT_FALSE(g.contains(Vec2(inf, 1)));
  // Wrap of neighbours, no duplicated seam node.
  EXPECT_EQ(g.neighbor(g.node({9, 3}), {1, 0}), g.node({0, 3}));
  EXPECT_EQ(g.neighbor(g.node({0, 3}), {-2, 1}), g.node({8, 4}));
  EXPECT_EQ(g.neighbor(g.node({9, 6}), {1, 1}), Grid2::null_node);
  // node() does not wrap.
  EXPECT_EQ(g.node({10, 3}), Grid2::null_node);
  // Displacement takes the shortest image: node 9 is 0.5 left of x = 0 ... via the seam.
  const Vec2 d = g.displacement(Vec2(0.1, 2), g.node({9, 2}));
  EXPECT_NEAR(d[0], -0.6, 1e-14);  // x_9 = 4.5 = -0.5 (mod 5)
  EXPECT_NEAR(d[1], 0.0, 1e-14);
}

TEST(RegularGrid, FullGrid3dIndexingAndWrap)
{
  const Grid3 g({9, 10, 11}, {0.1, 0.2, 0.3}, Vec3(1, 2, 3), {false, true, true});
  EXPECT_EQ(g.number_of_nodes(), 990u);
  const std::size_t bs3 = Grid3::block_side;
  EXPECT_EQ(g.number_of_blocks(), ((9 + bs3 - 1) / bs3) * ((10 + bs3 - 1) / bs3) * ((11 + bs3 - 1) / bs3));
  for(int i = 0; i < 9; ++i)
    for(int j = 0; j < 10; ++j)
      for(int k = 0; k < 11; ++k) {
        const auto n = g.node({i, j, k});
        ASSERT_NE(n, Grid3::null_node);
        EXPECT_EQ(g.grid_index(n), (Grid3::Grid_index{i, j, k}));
        // Wrap on the periodic axes 1 and 2 only.
        EXPECT_EQ(g.neighbor(n, {0, 1, 0}), g.node({i, (j + 1) % 10, k}));
        EXPECT_EQ(g.neighbor(n, {0, 0, -1}), g.node({i, j, (k + 10) % 11}));
        EXPECT_EQ(g.neighbor(n, {1, 0, 0}), i + 1 < 9 ? g.node({i + 1, j, k}) : Grid3::null_node);
      }
  EXPECT_DOUBLE_EQ(g.period(2), 3.3);
}

TEST(RegularGrid, SparseSubset)
{
  // Keep a disc of radius 20 in a 64 x 64 box.
  auto keep = [](const Grid2::Grid_index& i) { return (i[0] - 31.5) * (i[0] - 31.5) + (i[1] - 31.5) * (i[1] - 31.5) <= 400; };
  const Grid2 g({64, 64}, {1.0, 1.0}, Vec2(0, 0), {false, false}, keep);
  std::size_t expected = 0;
  for(int i = 0; i < 64; ++i)
    for(int j = 0; j < 64; ++j) {
      const bool k = keep({i, j});
      expected += k;
      EXPECT_EQ(g.node({i, j}) != Grid2::null_node, k) << i << ", " << j;
      if(k) {
        EXPECT_EQ(g.grid_index(g.node({i, j})), (Grid2::Grid_index{i, j}));
      }
    }
  EXPECT_EQ(g.number_of_nodes(), expected);
  // Only the bricks that hold a node of the disc are allocated.
  const int bs = Grid2::block_side;
  std::size_t bricks = 0;
  for(int bi = 0; bi < 64; bi += bs)
    for(int bj = 0; bj < 64; bj += bs) {
      bool any = false;
      for(int i = bi; i < (std::min)(bi + bs, 64); ++i)
        for(int j = bj; j < (std::min)(bj + bs, 64); ++j) any = any || keep({i, j});
      bricks += any;
    }
  EXPECT_EQ(g.number_of_blocks(), bricks);
  EXPECT_EQ(g.number_of_slots(), bricks * Grid2::block_size);
  // Neighbours outside the subset are missing.
  // Column 31: (31 - 31.5)^2 + (j - 31.5)^2 <= 400 first holds at j = 12.
  EXPECT_EQ(g.node({31, 11}), Grid2::null_node);
  ASSERT_NE(g.node({31, 12}), Grid2::null_node);
  EXPECT_EQ(g.neighbor(g.node({31, 12}), {0, -1}), Grid2::null_node);
  EXPECT_EQ(g.neighbor(g.node({31, 13}), {0, -1}), g.node({31, 12}));
  EXPECT_FALSE(g.is_node(Grid2::Node_index(g.number_of_slots())));
}

// A thin spherical shell in a 128^3 box: storage is proportional to the band, not the box.
struct Shell_keep
{
  double c, r_mid, half_width;
  bool operator()(const Grid3::Grid_index& i) const
  {
    const double r = std::sqrt((i[0] - c) * (i[0] - c) + (i[1] - c) * (i[1] - c) + (i[2] - c) * (i[2] - c));
    return std::abs(r - r_mid) <= half_width;
  }
};

TEST(SparseGrid, ThinShellIn128CubeIsSmall)
{
  const int n = 128;
  const Shell_keep keep{63.5, 50.0, 1.5};  // in cells: radius 50, 3 cells thick
  const double h = 1.0 / (n - 1);
  const Grid3 g({n, n, n}, {h, h, h}, Vec3(0, 0, 0), {false, false, false}, keep);
  std::size_t expected = 0;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k) expected += keep({i, j, k});
  EXPECT_EQ(g.number_of_nodes(), expected);
  // Shell volume 4 pi R^2 * 3 cells = 94000 nodes (the count is within 5% of it).
  EXPECT_NEAR(double(expected), 4 * pi * 50 * 50 * 3, 0.05 * 4 * pi * 50 * 50 * 3);
  const double box = double(n) * n * n;
  // Slots: whole 8^3 bricks crossed by the shell. A shell of radius 50 cells crosses about
  // 4 pi 50^2 / 8^2 ~ 500 bricks times a factor 1-2 for the orientation: far below the 4096
  // bricks of the box. Bound: a quarter of the box.
  EXPECT_LT(double(g.number_of_slots()), 0.25 * box) << g.number_of_blocks() << " blocks";
  EXPECT_EQ(g.number_of_slots(), g.number_of_blocks() * Grid3::block_size);
  std::cout << "[ shell 128^3 ] " << g.number_of_nodes() << " nodes, " << g.number_of_slots() << " slots ("
            << 100.0 * g.number_of_slots() / box << "% of the box)\n";
}

// A solve on the thin band runs and reaches the whole (connected) band; isotropic metric, so
// every value is at least the Euclidean distance (a path in the band is a path in space, and
// Hopf-Lax values of a convex distance from above never undershoot it) and about the great-
// circle distance on the mid-sphere.
TEST(SparseGrid, SolveOnThinShellIn128Cube)
{
  const int n = 128;
  const Shell_keep keep{63.5, 50.0, 1.5};
  const double h = 1.0 / (n - 1);
  const Grid3 g({n, n, n}, {h, h, h}, Vec3(0, 0, 0), {false, false, false}, keep);
  const Constant3 tf(Mat3::Identity());
  Fim<Grid3, Constant3, CGAL::Parallel_if_available_tag> fim(g, tf);
  const Vec3 centre = Vec3::Constant(63.5 * h);
  const double radius = 50 * h;
  const Vec3 src = centre + Vec3(radius, 0, 0);
  fim.add_source(src);
  const auto f = fim.solve();
  EXPECT_TRUE(f.statistics().converged);
  EXPECT_EQ(f.statistics().reached_nodes, g.number_of_nodes());
  double worst = 0;
  for(Grid3::Node_index m = 0; m < g.number_of_slots(); ++m) {
    if(!g.is_node(m)) continue;
    const Vec3 x = g.coordinates(m);
    const double v = f.value(m);
    EXPECT_GE(v, (x - src).norm() - 1e-12) << g.describe(m);
    // The great circle on the mid-sphere through the node's direction: the band lets paths cut
    // 1.5 cells inwards (at most 3% shorter at this radius) and the first-order error of the
    // 26-neighbour stencil on a 3-cell band adds a few percent: 8% relative beyond 10 cells.
    const Vec3 dir = (x - centre).normalized();
    const double angle = std::acos((std::max)(-1.0, (std::min)(1.0, dir[0])));
    const double arc = radius * angle;
    if(arc > 10 * h) {
      worst = (std::max)(worst, std::abs(v - arc) / arc);
      EXPECT_NEAR(v, arc, 0.08 * arc) << g.describe(m);
    }
  }
  std::cout << "[ shell 128^3 ] worst relative deviation from the great-circle distance " << worst << "\n";
}

// Band against full grid on 41^3 (shell radius 0.6, 5 cells thick): the band restricts paths,
// so band values are never below the full-grid ones, and equal them near the source where the
// whole numerical domain of dependence lies inside the band.
TEST(SparseGrid, BandMatchesFullGridNearSourceAndBoundsItElsewhere)
{
  const int n = 41;
  const double h = 0.05;
  const Vec3 origin(-1, -1, -1);
  auto keep = [&](const Grid3::Grid_index& i) {
    const Vec3 x = origin + h * Vec3(i[0], i[1], i[2]);
    return std::abs(x.norm() - 0.6) <= 0.125;
  };
  const Grid3 band({n, n, n}, {h, h, h}, origin, {false, false, false}, keep);
  const Grid3 full({n, n, n}, {h, h, h}, origin);
  EXPECT_LT(band.number_of_nodes(), full.number_of_nodes() / 3);
  const Mat3 m = Vec3(1.0, 0.6, 0.3).asDiagonal();
  const Constant3 tf(m);
  const Vec3 src(0.6 / std::sqrt(3.0), 0.6 / std::sqrt(3.0), 0.6 / std::sqrt(3.0));
  for(const auto& s : {AG::box_stencil<3>(), AG::axis_stencil<3>()}) {
    SCOPED_TRACE("stencil " + s.name);
    Fim<Grid3, Constant3, CGAL::Parallel_if_available_tag> fb(band, tf, s), ff(full, tf, s);
    fb.add_source(src);
    ff.add_source(src);
    const auto vb = fb.solve();
    const auto vf = ff.solve();
    std::size_t near = 0;
    for(Grid3::Node_index b = 0; b < band.number_of_slots(); ++b) {
      if(!band.is_node(b)) continue;
      const Grid3::Node_index a = full.node(band.grid_index(b));
      ASSERT_NE(a, Grid3::null_node);
      // Restricting the paths can only raise values; 1e-10 for two fixed points reached to
      // the solver tolerance.
      EXPECT_GE(vb.value(b), vf.value(a) - 1e-10) << band.describe(b);
      // Within 0.1 of the source (the band is 0.125 thick on each side of the source), the
      // box between the source and the node, which holds the nodes an update depends on, is
      // inside the band: same value.
      if((band.coordinates(b) - src).norm() <= 0.1) {
        ++near;
        EXPECT_NEAR(vb.value(b), vf.value(a), 1e-10) << band.describe(b);
      }
    }
    EXPECT_GT(near, 20u);
  }
}

// ================================================================== stencils

template <int D>
void expect_symmetric(const AG::Grid_stencil<D>& s)
{
  for(const auto& o : s.vertices) {
    std::array<int, D> neg;
    for(int a = 0; a < D; ++a) neg[a] = -o[a];
    EXPECT_NE(std::find(s.vertices.begin(), s.vertices.end(), neg), s.vertices.end());
  }
  std::set<std::array<int, D>> unique(s.vertices.begin(), s.vertices.end());
  EXPECT_EQ(unique.size(), s.vertices.size());
}

TEST(Stencils, SizesNamesSymmetry)
{
  const auto a2 = AG::axis_stencil<2>();
  EXPECT_EQ(a2.name, "4");
  EXPECT_EQ(a2.vertices.size(), 4u);
  EXPECT_EQ(a2.pairs.size(), 4u);
  EXPECT_EQ(a2.radius, 1);
  expect_symmetric(a2);
  const auto b2 = AG::box_stencil<2>();
  EXPECT_EQ(b2.name, "8");
  EXPECT_EQ(b2.vertices.size(), 8u);
  EXPECT_EQ(b2.pairs.size(), 8u);
  expect_symmetric(b2);
  const auto w2 = AG::wide_stencil_2();
  EXPECT_EQ(w2.name, "16");
  EXPECT_EQ(w2.vertices.size(), 16u);
  EXPECT_EQ(w2.pairs.size(), 16u);
  EXPECT_EQ(w2.radius, 2);
  expect_symmetric(w2);
  // Consecutive fan vertices span at most 26.6 degrees (atan(1/2)) in the wide stencil.
  for(const auto& p : w2.pairs) {
    const auto& u = w2.vertices[p[0]];
    const auto& v = w2.vertices[p[1]];
    const double c = (u[0] * v[0] + u[1] * v[1]) / std::hypot(u[0], u[1]) / std::hypot(v[0], v[1]);
    EXPECT_GE(c, std::cos(std::atan(0.5)) - 1e-12);
  }
  const auto a3 = AG::axis_stencil<3>();
  EXPECT_EQ(a3.name, "6");
  EXPECT_EQ(a3.vertices.size(), 6u);
  EXPECT_EQ(a3.triples.size(), 8u);
  EXPECT_EQ(a3.pairs.size(), 12u);
  expect_symmetric(a3);
  const auto b3 = AG::box_stencil<3>();
  EXPECT_EQ(b3.name, "26");
  EXPECT_EQ(b3.vertices.size(), 26u);
  EXPECT_EQ(b3.triples.size(), 48u);
  EXPECT_EQ(b3.pairs.size(), 72u);
  expect_symmetric(b3);
}

TEST(Stencils, ByName)
{
  EXPECT_EQ(AG::grid_stencil_by_name<2>("4").vertices, AG::axis_stencil<2>().vertices);
  EXPECT_EQ(AG::grid_stencil_by_name<2>("8").vertices, AG::box_stencil<2>().vertices);
  EXPECT_EQ(AG::grid_stencil_by_name<2>("16").vertices, AG::wide_stencil_2().vertices);
  EXPECT_EQ(AG::grid_stencil_by_name<3>("6").vertices, AG::axis_stencil<3>().vertices);
  EXPECT_EQ(AG::grid_stencil_by_name<3>("26").vertices, AG::box_stencil<3>().vertices);
  AG_EXPECT_INVALID(AG::grid_stencil_by_name<2>("5"), "'5'");
  AG_EXPECT_INVALID(AG::grid_stencil_by_name<2>("26"), "'26'");
  AG_EXPECT_INVALID(AG::grid_stencil_by_name<3>("8"), "'8'");
  AG_EXPECT_INVALID(AG::grid_stencil_by_name<3>("wide"), "'wide'");
  AG_EXPECT_INVALID(AG::grid_stencil_by_name<2>(""), "''");
}

TEST(Stencils, InvalidStencilsRejected)
{
  const Grid2 g({20, 20}, {0.1, 0.1}, Vec2(0, 0));
  const Constant2 tf(Mat2::Identity());
  typedef AG::Hopf_lax_update<Grid2, Constant2> Update;
  AG::Grid_stencil<2> s = AG::axis_stencil<2>();
  s.vertices.pop_back();  // (0, -1) missing: not symmetric
  s.pairs.pop_back();
  AG_EXPECT_INVALID(Update(g, tf, s), "not symmetric");
  AG::Grid_stencil<2> e;
  AG_EXPECT_INVALID(Update(g, tf, e), "stencil");
  AG::Grid_stencil<2> w;
  w.vertices = {{Grid2::block_side, 0}, {-Grid2::block_side, 0}};
  w.radius = Grid2::block_side;
  AG_EXPECT_INVALID(Update(g, tf, w), "too wide");
}

// ================================================================== the local update

// gather() writes, for each stencil vertex, the node the grid's neighbor() finds (wrapped on
// periodic axes, null outside the grid or the subset). Sizes deliberately not multiples of the
// block side.
template <class Grid, class Field>
void expect_gather_matches_neighbor(const Grid& g, const Field& tf, const typename Fim<Grid, Field>::Stencil& s)
{
  const AG::Hopf_lax_update<Grid, Field> up(g, tf, s);
  typename Grid::Node_index ids[64];
  std::size_t bad = 0;
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    if(!g.is_node(typename Grid::Node_index(n))) continue;
    const int nv = up.gather(typename Grid::Node_index(n), ids);
    ASSERT_EQ(nv, int(s.vertices.size()));
    for(int i = 0; i < nv; ++i) {
      const auto expected = g.neighbor(typename Grid::Node_index(n), s.vertices[i]);
      if(ids[i] != expected && ++bad <= 5) {
        ADD_FAILURE() << "gather at " << g.describe(typename Grid::Node_index(n)) << ", stencil vertex (" << s.vertices[i][0]
                      << ", " << s.vertices[i][1] << (Grid::dimension == 3 ? ", " + std::to_string(s.vertices[i][Grid::dimension - 1]) : std::string())
                      << "): got " << (ids[i] == Grid::null_node ? std::string("no node") : g.describe(ids[i]))
                      << ", expected " << (expected == Grid::null_node ? std::string("no node") : g.describe(expected));
      }
    }
  }
  EXPECT_EQ(bad, 0u) << "stencil " << s.name;
}

TEST(HopfLaxUpdate, GatherMatchesNeighborOnPeriodicGrids)
{
  const Constant2 tf2(Mat2::Identity());
  const Constant3 tf3(Mat3::Identity());
  const Grid2 torus({24, 12}, {0.1, 0.2}, Vec2(0, 0), {true, true});
  const Grid2 cyl({50, 21}, {0.1, 0.1}, Vec2(0, 0), {true, false});
  for(const auto& s : {AG::axis_stencil<2>(), AG::box_stencil<2>(), AG::wide_stencil_2()}) {
    expect_gather_matches_neighbor(torus, tf2, s);
    expect_gather_matches_neighbor(cyl, tf2, s);
  }
  const Grid3 g3({13, 11, 19}, {0.1, 0.1, 0.1}, Vec3(0, 0, 0), {false, false, true});
  for(const auto& s : {AG::axis_stencil<3>(), AG::box_stencil<3>()}) expect_gather_matches_neighbor(g3, tf3, s);
}

TEST(HopfLaxUpdate, GatherMatchesNeighborOnFullAndSparseGrids)
{
  const Constant2 tf2(Mat2::Identity());
  const Constant3 tf3(Mat3::Identity());
  const Grid2 full({37, 40}, {0.1, 0.1}, Vec2(0, 0));
  const Grid2 sparse({40, 40}, {0.1, 0.1}, Vec2(0, 0), {false, false},
                     [](const Grid2::Grid_index& i) { return (i[0] + 2 * i[1]) % 7 != 0; });
  for(const auto& s : {AG::axis_stencil<2>(), AG::box_stencil<2>(), AG::wide_stencil_2()}) {
    expect_gather_matches_neighbor(full, tf2, s);
    expect_gather_matches_neighbor(sparse, tf2, s);
  }
  const Grid3 sparse3({20, 17, 18}, {0.1, 0.1, 0.1}, Vec3(0, 0, 0), {false, false, false},
                      [](const Grid3::Grid_index& i) { return (i[0] * i[1] + i[2]) % 5 != 1; });
  for(const auto& s : {AG::axis_stencil<3>(), AG::box_stencil<3>()}) expect_gather_matches_neighbor(sparse3, tf3, s);
}

// method.md section 4, the 2-D Godunov quadrant update written out from the notes: neighbours
// a = g(i+su, j), b = g(i, j+sv), c = su sv m12, larger root, accepted if m11 P + c Q >= 0 and
// c P + m22 Q >= 0; 1-D fallbacks a + hu sqrt((M^-1)_11). The result is the min over the four
// quadrants and the four 1-D candidates.
double godunov_2d(const Mat2& m, double hu, double hv, double xp, double xm, double yp, double ym)
{
  const Mat2 n = m.inverse();
  double best = inf;
  for(double a : {xp, xm})
    if(a < inf) best = (std::min)(best, a + hu * std::sqrt(n(0, 0)));
  for(double b : {yp, ym})
    if(b < inf) best = (std::min)(best, b + hv * std::sqrt(n(1, 1)));
  for(int su : {1, -1})
    for(int sv : {1, -1}) {
      const double a = su > 0 ? xp : xm, b = sv > 0 ? yp : ym;
      if(!(a < inf && b < inf)) continue;
      const double c = su * sv * m(0, 1);
      const double m11 = m(0, 0), m22 = m(1, 1);
      // Subtract min(a, b) first (method notes), solve in t = g - min.
      const double base = (std::min)(a, b);
      const double a0 = a - base, b0 = b - base;
      const double A = m11 / (hu * hu) + 2 * c / (hu * hv) + m22 / (hv * hv);
      const double B = -2 * (m11 * a0 / (hu * hu) + c * (a0 + b0) / (hu * hv) + m22 * b0 / (hv * hv));
      const double C = m11 * a0 * a0 / (hu * hu) + 2 * c * a0 * b0 / (hu * hv) + m22 * b0 * b0 / (hv * hv) - 1;
      const double disc = B * B - 4 * A * C;
      if(disc < 0) continue;
      const double t = (-B + std::sqrt(disc)) / (2 * A);
      const double P = (t - a0) / hu, Q = (t - b0) / hv;
      // Acceptance up to rounding (1e-12 relative to the terms).
      const double tolp = 1e-12 * (std::abs(m11 * P) + std::abs(c * Q) + 1e-300);
      const double tolq = 1e-12 * (std::abs(c * P) + std::abs(m22 * Q) + 1e-300);
      if(m11 * P + c * Q >= -tolp && c * P + m22 * Q >= -tolq) best = (std::min)(best, base + t);
    }
  return best;
}

TEST(HopfLaxUpdate, AxisStencilIsTheGodunovUpdate2d)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> val(0, 1), sp(0.05, 0.3), coin(0, 1);
  int compared = 0, accepted_quadrant = 0;
  for(int trial = 0; trial < 400; ++trial) {
    const Mat2 m = random_spd<2>(rng, 0.02, 2.0);
    const double hu = sp(rng), hv = sp(rng);
    const Grid2 g({5, 5}, {hu, hv}, Vec2(0, 0));
    const Constant2 tf(m);
    const AG::Hopf_lax_update<Grid2, Constant2> up(g, tf, AG::axis_stencil<2>());
    const auto& verts = up.stencil().vertices;
    double v[4], xp = inf, xm = inf, yp = inf, ym = inf;
    for(int i = 0; i < 4; ++i) {
      v[i] = coin(rng) < 0.15 ? inf : val(rng);
      if(verts[i] == std::array<int, 2>{1, 0}) xp = v[i];
      if(verts[i] == std::array<int, 2>{-1, 0}) xm = v[i];
      if(verts[i] == std::array<int, 2>{0, 1}) yp = v[i];
      if(verts[i] == std::array<int, 2>{0, -1}) ym = v[i];
    }
    const double expected = godunov_2d(m, hu, hv, xp, xm, yp, ym);
    const double got = up.evaluate(g.node({2, 2}), v, inf);
    if(!(expected < inf)) {
      EXPECT_EQ(got, inf);
      continue;
    }
    ++compared;
    // Same formula, different algebra (inverse Gram matrix of the dual tensor): rounding only,
    // 1e-12 relative.
    EXPECT_NEAR(got, expected, 1e-12 * (1 + expected)) << "trial " << trial;
    double one_d = inf;
    for(double a : {xp, xm}) one_d = (std::min)(one_d, a + hu * std::sqrt(m.inverse()(0, 0)));
    for(double b : {yp, ym}) one_d = (std::min)(one_d, b + hv * std::sqrt(m.inverse()(1, 1)));
    accepted_quadrant += expected < one_d - 1e-12;
  }
  EXPECT_GT(compared, 300);
  EXPECT_GT(accepted_quadrant, 100);  // the quadratic case is exercised, not only 1-D ones
  // `best` caps the result.
  const Grid2 g({5, 5}, {0.1, 0.1}, Vec2(0, 0));
  const Constant2 tf(Mat2::Identity());
  const AG::Hopf_lax_update<Grid2, Constant2> up(g, tf, AG::axis_stencil<2>());
  const double v[4] = {0.5, 0.5, 0.5, 0.5};
  EXPECT_EQ(up.evaluate(g.node({2, 2}), v, 0.3), 0.3);
  // Isotropic, equal neighbours: the quadrant root of 2 (g - a)^2 = h^2 (rounding: 1e-15).
  EXPECT_NEAR(up.evaluate(g.node({2, 2}), v, inf), 0.5 + 0.1 / std::sqrt(2.0), 1e-15);
  const double v1[4] = {0.5, inf, inf, inf};  // one neighbour: 1-D a + h
  EXPECT_NEAR(up.evaluate(g.node({2, 2}), v1, inf), 0.6, 1e-15);
}

// The documented Hopf-Lax formula by brute force: the min over the stencil's simplices (and
// their faces) of  sum lambda_i v_i + | sum lambda_i y_i |_N  over lambda in the simplex,
// N = M^-1. The function is convex in lambda: nested golden-section searches give it to about
// 1e-13.
double golden(const std::function<double(double)>& f)
{
  double lo = 0, hi = 1;
  const double r = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo), f1 = f(x1), f2 = f(x2);
  for(int it = 0; it < 80; ++it) {
    if(f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - r * (hi - lo); f1 = f(x1); }
    else { lo = x1; x1 = x2; f1 = f2; x2 = lo + r * (hi - lo); f2 = f(x2); }
  }
  return (std::min)({f(lo), f(hi), f1, f2});
}

// Only the simplices (and single vertices) for which `counts(vertex ids)` holds are minimised over.
template <int D>
double brute_force_hopf_lax(const AG::Grid_stencil<D>& s, const std::array<double, D>& h,
                            const Eigen::Matrix<double, D, D>& m, const std::vector<double>& v,
                            const std::function<bool(std::initializer_list<int>)>& counts =
                                [](std::initializer_list<int>) { return true; })
{
  double best = inf;
  typedef Eigen::Matrix<double, D, 1> V;
  const Eigen::Matrix<double, D, D> n = m.inverse();
  auto y = [&](int i) {
    V r;
    for(int a = 0; a < D; ++a) r[a] = s.vertices[i][a] * h[a];
    return r;
  };
  auto cost = [&](const V& d) { return std::sqrt(d.dot(n * d)); };
  for(std::size_t i = 0; i < s.vertices.size(); ++i)
    if(v[i] < inf && counts({int(i)})) best = (std::min)(best, v[i] + cost(y(int(i))));
  for(const auto& p : s.pairs) {
    if(!(v[p[0]] < inf && v[p[1]] < inf) || !counts({p[0], p[1]})) continue;
    best = (std::min)(best, golden([&](double t) {
      return (1 - t) * v[p[0]] + t * v[p[1]] + cost((1 - t) * y(p[0]) + t * y(p[1]));
    }));
  }
  if constexpr(D == 3) {
    for(const auto& t3 : s.triples) {
      if(!(v[t3[0]] < inf && v[t3[1]] < inf && v[t3[2]] < inf) || !counts({t3[0], t3[1], t3[2]})) continue;
      // lambda = (1 - s, s (1 - t), s t): the triangle as a square, convex in t for fixed s
      // and its minimum over t convex in s.
      best = (std::min)(best, golden([&](double a) {
        return golden([&](double b) {
          const double l0 = 1 - a, l1 = a * (1 - b), l2 = a * b;
          return l0 * v[t3[0]] + l1 * v[t3[1]] + l2 * v[t3[2]] + cost(l0 * y(t3[0]) + l1 * y(t3[1]) + l2 * y(t3[2]));
        });
      }));
    }
  }
  return best;
}

// The same tensor through a constant field (precomputed simplex tables) and through a functor
// field (per-node tensors: Gram entries, their distance bounds and the skip filters of 3D).
// Every fourth trial uses a metric that is slow along a grid axis (the case of the implicit
// metric across level sets, where the bounds from the cube's face planes prune most), and
// half the trials pass a subset of changed vertices with a `best` that accounts for the other
// simplices (the contract of `evaluate`) and is capped further.
template <int D>
void check_against_brute_force(const AG::Grid_stencil<D>& s, int trials, unsigned seed)
{
  SCOPED_TRACE("stencil " + s.name);
  typedef AG::Regular_grid<Traits, D> G;
  typedef AG::Constant_tensor_field<Traits, D> F;
  typedef Eigen::Matrix<double, D, D> Mat;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> val(0, 1), sp(0.05, 0.2), coin(0, 1);
  for(int trial = 0; trial < trials; ++trial) {
    Mat m = random_spd<D>(rng, 0.05, 2.0);
    if(trial % 4 == 3) {
      const Mat r = random_spd<D>(rng, 0.9, 1.1);  // a slight tilt of the axes
      Eigen::Matrix<double, D, 1> ev = Eigen::Matrix<double, D, 1>::Constant(1.0);
      ev[trial % D] = 0.01;
      m = r * Mat(ev.asDiagonal()) * r.transpose();
    }
    std::array<double, D> h;
    typename G::Grid_index sizes, centre;
    for(int a = 0; a < D; ++a) { h[a] = sp(rng); sizes[a] = 7; centre[a] = 3; }
    const G g(sizes, h, Eigen::Matrix<double, D, 1>::Zero());
    const F tf(m);
    const AG::Hopf_lax_update<G, F> up(g, tf, s);
    // Values of a smooth field around the node plus noise, some missing: realistic inputs
    // with all kinds of minimisers (vertex, edge, interior).
    const Eigen::Matrix<double, D, 1> w = Eigen::Matrix<double, D, 1>::Random();
    std::vector<double> v(s.vertices.size());
    for(std::size_t i = 0; i < v.size(); ++i) {
      double lin = 1;
      for(int a = 0; a < D; ++a) lin += w[a] * s.vertices[i][a] * h[a];
      v[i] = coin(rng) < 0.1 ? inf : lin + 0.05 * val(rng);
    }
    const auto field = AG::make_tensor_field<Traits, D>([m](const Eigen::Matrix<double, D, 1>&) { return m; });
    const AG::Hopf_lax_update<G, decltype(field)> upf(g, field, s);
    const double expected = brute_force_hopf_lax<D>(s, h, m, v);
    // The closed-form simplex solve against a numerical minimisation converged to ~1e-13 in
    // lambda (the value is flat at the minimum: error ~1e-14): 1e-10 absolute.
    EXPECT_NEAR(up.evaluate(g.node(centre), v.data(), inf), expected, 1e-10) << "trial " << trial;
    EXPECT_NEAR(upf.evaluate(g.node(centre), v.data(), inf), expected, 1e-10) << "trial " << trial;
    if(trial % 2 == 1) {
      // A random half of the vertices changed; `best`: the simplices without a changed vertex,
      // capped at a value between the smallest vertex value and the full result (or above it).
      std::uint32_t changed = 0;
      for(std::size_t i = 0; i < v.size(); ++i)
        if(coin(rng) < 0.5) changed |= std::uint32_t(1) << i;
      const double vmin = *std::min_element(v.begin(), v.end());
      const double cap = vmin + (0.5 + 0.6 * val(rng)) * (expected - vmin);
      const double best = (std::min)(cap, brute_force_hopf_lax<D>(s, h, m, v, [&](std::initializer_list<int> ids) {
        for(int i : ids)
          if((changed >> i) & 1u) return false;
        return true;
      }));
      const double part = (std::min)(cap, expected);
      EXPECT_NEAR(up.evaluate(g.node(centre), v.data(), best, changed), part, 1e-10) << "trial " << trial;
      EXPECT_NEAR(upf.evaluate(g.node(centre), v.data(), best, changed), part, 1e-10) << "trial " << trial;
    }
  }
}

TEST(HopfLaxUpdate, MatchesBruteForceHopfLax2d)
{
  check_against_brute_force<2>(AG::axis_stencil<2>(), 200, 1);
  check_against_brute_force<2>(AG::box_stencil<2>(), 200, 2);
  check_against_brute_force<2>(AG::wide_stencil_2(), 200, 3);
}

TEST(HopfLaxUpdate, MatchesBruteForceHopfLax3d)
{
  check_against_brute_force<3>(AG::axis_stencil<3>(), 60, 4);
  check_against_brute_force<3>(AG::box_stencil<3>(), 24, 5);
}

// `may_depend_downwind(n, j)` must hold whenever vertex j of n lies in a simplex that is not
// causal for N(n) (an off-diagonal entry of the inverse Gram matrix is positive), computed here
// by brute force from the dual tensor. The field is strongly anisotropic (ratio 1e4, a tilted slow
// direction: in 3D every vertex is non-causal, as with the implicit metric) on one side of a plane
// and isotropic on the other, where most vertices are causal: the update may give a block all the
// vertices once a run of its nodes has them all (the 3D case here), never fewer than the exact set.
template <int D>
void check_downwind_masks(const AG::Grid_stencil<D>& s, int n)
{
  SCOPED_TRACE("stencil " + s.name);
  typedef AG::Regular_grid<Traits, D> G;
  typedef Eigen::Matrix<double, D, D> Mat;
  typedef Eigen::Matrix<double, D, 1> V;
  typename G::Grid_index sizes;
  std::array<double, D> h;
  for(int a = 0; a < D; ++a) { sizes[a] = n; h[a] = 1.0 / (n - 1); }
  const G g(sizes, h, V::Zero());
  V slow;  // (a generic direction: no Gram entry vanishes by symmetry)
  for(int a = 0; a < D; ++a) slow[a] = std::array<double, 3>{0.31, 0.67, 1.0}[std::size_t(a)];
  slow.normalize();
  const auto field = AG::make_tensor_field<Traits, D>([slow](const V& x) {
    if(x.sum() > 0.55 * D) return Mat(Mat::Identity());
    return Mat(Mat::Identity() - (1 - 1e-4) * slow * slow.transpose());
  });
  const AG::Hopf_lax_update<G, decltype(field)> up(g, field, s);
  auto y = [&](int i) {
    V r;
    for(int a = 0; a < D; ++a) r[a] = s.vertices[i][a] * h[a];
    return r;
  };
  std::size_t noncausal = 0, causal = 0;
  for(std::size_t k = 0; k < g.number_of_slots(); ++k) {
    const typename G::Node_index m(k);
    if(!g.is_node(m)) continue;
    const Mat N = up.dual_tensor(m);
    std::vector<bool> exact(s.vertices.size(), false);
    auto test_simplex = [&](const int* ids, int size) {
      Eigen::MatrixXd gram(size, size);
      for(int i = 0; i < size; ++i)
        for(int j = 0; j < size; ++j) gram(i, j) = y(ids[i]).dot(N * y(ids[j]));
      const Eigen::MatrixXd q = gram.inverse();
      // (Entries that vanish exactly, by symmetry, come out as +-1e-12 relative: a margin of
      // 1e-8 leaves those to either answer.)
      bool obtuse = false;
      for(int i = 0; i < size; ++i)
        for(int j = 0; j < size; ++j) obtuse = obtuse || (i != j && q(i, j) > 1e-8 * q.cwiseAbs().maxCoeff());
      if(obtuse)
        for(int i = 0; i < size; ++i) exact[std::size_t(ids[i])] = true;
    };
    for(const auto& p : s.pairs) test_simplex(p.data(), 2);
    if constexpr(D == 3)
      for(const auto& t : s.triples) test_simplex(t.data(), 3);
    for(std::size_t j = 0; j < exact.size(); ++j) {
      if(!exact[j]) {
        ++causal;
        continue;
      }
      ++noncausal;
      EXPECT_TRUE(up.may_depend_downwind(m, int(j))) << g.describe(m) << ", vertex " << j;
    }
  }
  // Both kinds occur, so the check is not empty.
  EXPECT_GT(noncausal, 0u);
  EXPECT_GT(causal, 0u);
}

TEST(HopfLaxUpdate, DownwindMasksCoverNonCausalSimplices)
{
  check_downwind_masks<2>(AG::wide_stencil_2(), 40);
  check_downwind_masks<2>(AG::box_stencil<2>(), 40);
  check_downwind_masks<3>(AG::box_stencil<3>(), 20);
}

TEST(HopfLaxUpdate, DualTensorAndDistance)
{
  const Mat2 m = rotated_2(30, 1, 0.1);
  const Grid2 g({5, 5}, {0.1, 0.1}, Vec2(0, 0));
  const Constant2 tf(m);
  const AG::Hopf_lax_update<Grid2, Constant2> up(g, tf);
  // The dual tensor is M^-1 (symmetrised inverse: rounding, 1e-13).
  EXPECT_LT((up.dual_tensor(g.node({1, 1})) - m.inverse()).cwiseAbs().maxCoeff(), 1e-13);
  const Vec2 d(0.3, -0.2);
  EXPECT_NEAR(up.distance(g.node({1, 1}), d), std::sqrt(d.dot(m.inverse() * d)), 1e-15);
  // Functor field: per node.
  auto f = [](const Vec2& x) { return Mat2(Vec2(1 + x[0], 2 + x[1]).asDiagonal()); };
  const auto tff = AG::make_tensor_field<Traits, 2>(f);
  const AG::Hopf_lax_update<Grid2, decltype(tff)> upf(g, tff);
  EXPECT_NEAR(upf.dual_tensor(g.node({3, 2}))(0, 0), 1 / 1.3, 1e-15);
  EXPECT_NEAR(upf.dual_tensor(g.node({3, 2}))(1, 1), 1 / 2.2, 1e-15);
}

// ================================================================== distance field interpolation

// A field built from node values of a multilinear function: multilinear interpolation
// reproduces it and its gradient exactly (to rounding) anywhere in the domain.
TEST(DistanceField, ReproducesMultilinearFunctions2d)
{
  const Grid2 g({23, 17}, {0.1, 0.15}, Vec2(-1, 0.5));
  auto fn = [](const Vec2& x) { return 0.3 + 1.7 * x[0] - 0.4 * x[1] + 0.9 * x[0] * x[1]; };
  auto grad = [](const Vec2& x) { return Vec2(1.7 + 0.9 * x[1], -0.4 + 0.9 * x[0]); };
  std::vector<double> values(g.number_of_slots(), inf);
  std::vector<std::int32_t> labels(g.number_of_slots(), -1);
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n)
    if(g.is_node(n)) { values[n] = fn(g.coordinates(n)); labels[n] = 0; }
  const AG::Distance_field<Grid2> f(g, values, labels, AG::Fim_statistics());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-1, 1.2), uy(0.5, 2.9);
  for(int k = 0; k < 500; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    double v = 0;
    Vec2 gr;
    ASSERT_TRUE(f.interpolate(p, v, gr)) << p.transpose();
    // Exact reproduction up to rounding of O(10) operations on O(1) values: 1e-13.
    EXPECT_NEAR(v, fn(p), 1e-13);
    EXPECT_NEAR(gr[0], grad(p)[0], 1e-12);  // divided by h: 1e-12
    EXPECT_NEAR(gr[1], grad(p)[1], 1e-12);
    EXPECT_NEAR(f.value_at(p), fn(p), 1e-13);
  }
  // At nodes: the node value, exactly or to rounding.
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n) {
    if(g.is_node(n)) {
      EXPECT_NEAR(f.value_at(g.coordinates(n)), values[n], 1e-14);
    }
  }
  // Domain corners and edges are inside.
  EXPECT_NEAR(f.value_at(Vec2(1.2, 2.9)), fn(Vec2(1.2, 2.9)), 1e-13);
  EXPECT_NEAR(f.value_at(Vec2(-1, 0.5)), fn(Vec2(-1, 0.5)), 1e-13);
  // Outside: false and +infinity, outputs untouched.
  double v = 42;
  Vec2 gr(1, 2);
  EXPECT_FALSE(f.interpolate(Vec2(1.21, 1), v, gr));
  EXPECT_EQ(v, 42);
  EXPECT_EQ(gr, Vec2(1, 2));
  EXPECT_EQ(f.value_at(Vec2(0, 0.4)), inf);
  EXPECT_EQ(f.value_at(Vec2(nan_value, 1)), inf);
}

TEST(DistanceField, ReproducesTrilinearFunctions3d)
{
  const Grid3 g({9, 10, 11}, {0.2, 0.1, 0.3}, Vec3(0, -1, 1), {false, false, false});
  auto fn = [](const Vec3& x) { return 1 + x[0] - 2 * x[1] + 0.5 * x[2] + x[0] * x[1] * x[2] - 0.3 * x[1] * x[2]; };
  auto grad = [](const Vec3& x) {
    return Vec3(1 + x[1] * x[2], -2 + x[0] * x[2] - 0.3 * x[2], 0.5 + x[0] * x[1] - 0.3 * x[1]);
  };
  std::vector<double> values(g.number_of_slots(), inf);
  std::vector<std::int32_t> labels(g.number_of_slots(), -1);
  for(Grid3::Node_index n = 0; n < g.number_of_slots(); ++n)
    if(g.is_node(n)) { values[n] = fn(g.coordinates(n)); labels[n] = 1; }
  const AG::Distance_field<Grid3> f(g, values, labels, AG::Fim_statistics());
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> ux(0, 1.6), uy(-1, -0.1), uz(1, 4);
  for(int k = 0; k < 300; ++k) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    double v = 0;
    Vec3 gr;
    ASSERT_TRUE(f.interpolate(p, v, gr));
    // Exact reproduction up to rounding (values up to ~10): 1e-12.
    EXPECT_NEAR(v, fn(p), 1e-12);
    EXPECT_LT((gr - grad(p)).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(DistanceField, PeriodicSeamAndMissingNodes)
{
  // x periodic with 10 nodes of spacing 0.5 (period 5): between node 9 (x = 4.5) and node 0
  // (x = 5 = 0) the interpolation uses both.
  const Grid2 g({10, 4}, {0.5, 1.0}, Vec2(0, 0), {true, false});
  std::vector<double> values(g.number_of_slots(), inf);
  std::vector<std::int32_t> labels(g.number_of_slots(), -1);
  for(Grid2::Node_index n = 0; n < g.number_of_slots(); ++n)
    if(g.is_node(n)) { values[n] = std::cos(2 * pi * g.coordinates(n)[0] / 5) + g.coordinates(n)[1]; labels[n] = 0; }
  const double unreached_row = 3;  // make node (4, 3) unreached
  values[g.node({4, 3})] = inf;
  const AG::Distance_field<Grid2> f(g, values, labels, AG::Fim_statistics());
  const double v9 = values[g.node({9, 1})], v0 = values[g.node({0, 1})];
  // Linear between the seam nodes: rounding only.
  EXPECT_NEAR(f.value_at(Vec2(4.75, 1)), 0.5 * (v9 + v0), 1e-14);
  EXPECT_NEAR(f.value_at(Vec2(-0.25, 1)), 0.5 * (v9 + v0), 1e-14);
  EXPECT_NEAR(f.value_at(Vec2(4.75 + 5 * 3, 1)), 0.5 * (v9 + v0), 1e-13);
  double v;
  Vec2 gr;
  ASSERT_TRUE(f.interpolate(Vec2(4.6, 1), v, gr));
  EXPECT_NEAR(gr[0], (v0 - v9) / 0.5, 1e-13);
  // A cell with an unreached corner cannot be interpolated.
  EXPECT_EQ(f.value_at(Vec2(2.2, 2.5)), inf);
  EXPECT_FALSE(f.interpolate(Vec2(1.8, unreached_row - 0.1), v, gr));
  EXPECT_TRUE(f.interpolate(Vec2(1.4, 2.5), v, gr));
}

// The solver's field at cell midpoints against the closed form of a constant tensor, and its
// gradient against the exact gradient N x / g, away from the source (first-order scheme).
TEST(DistanceField, SolvedFieldAtMidpointsAndGradient)
{
  const int n = 81;
  const double h = 2.0 / (n - 1);
  const Grid2 g({n, n}, {h, h}, Vec2(-1, -1));
  const Mat2 m = rotated_2(30, 1, 0.1);
  const Mat2 ni = m.inverse();
  const Constant2 tf(m);
  Fim<Grid2, Constant2> fim(g, tf);
  fim.add_source(Vec2(0, 0));
  AG::Fim_options<double> o;
  o.initialization_radius = 0.2;
  const auto f = fim.solve(o);
  // Node errors first (the reference for the midpoint bound).
  double node_err = 0;
  for(Grid2::Node_index k = 0; k < g.number_of_slots(); ++k)
    if(g.is_node(k)) {
      const Vec2 x = g.coordinates(k);
      node_err = (std::max)(node_err, std::abs(f.value(k) - std::sqrt(x.dot(ni * x))));
    }
  double worst_grad = 0;
  for(int i = 0; i + 1 < n; ++i)
    for(int j = 0; j + 1 < n; ++j) {
      const Vec2 p = Vec2(-1 + (i + 0.5) * h, -1 + (j + 0.5) * h);
      const double exact = std::sqrt(p.dot(ni * p));
      double v;
      Vec2 gr;
      ASSERT_TRUE(f.interpolate(p, v, gr));
      // Midpoint value = mean of the 4 corners: node error plus the interpolation error of a
      // convex function, at most h^2/8 times its largest second derivative, which for
      // g = |x|_N has the Hessian (N - N x x^T N / g^2) / g, of trace at most tr(N) / g: the
      // mean of the corners exceeds the midpoint value by at most h^2 tr(N) / (8 g).
      const double trace_n = 11.0;  // eigenvalues of N: 1 and 10
      EXPECT_NEAR(v, exact, node_err + h * h * trace_n / (8 * exact) + 1e-12) << p.transpose();
      if(p.norm() > 0.4) {
        // Gradient: exact N p / g; the interpolated gradient is a difference quotient of
        // first-order values: relative error below 15% (measured worst about 5%); and the
        // eikonal residual sqrt(grad^T M grad) - 1 below 10%.
        const Vec2 ge = ni * p / exact;
        worst_grad = (std::max)(worst_grad, (gr - ge).norm() / ge.norm());
        EXPECT_LT((gr - ge).norm(), 0.15 * ge.norm()) << p.transpose();
        EXPECT_NEAR(std::sqrt(gr.dot(m * gr)), 1.0, 0.10) << p.transpose();
      }
    }
  std::cout << "[ midpoint ] node Linf " << node_err << ", worst relative gradient error " << worst_grad << "\n";
}

// ================================================================== invalid grids

TEST(InvalidInput, GridSizes)
{
  AG_EXPECT_INVALID(Grid2({1, 5}, {0.1, 0.1}, Vec2(0, 0)), "axis 0 has 1 nodes");
  AG_EXPECT_INVALID(Grid2({5, 0}, {0.1, 0.1}, Vec2(0, 0)), "axis 1 has 0 nodes");
  AG_EXPECT_INVALID(Grid2({5, -3}, {0.1, 0.1}, Vec2(0, 0)), "-3");
  AG_EXPECT_INVALID(Grid2({2, 5}, {0.1, 0.1}, Vec2(0, 0), {true, false}), "periodic");
  AG_EXPECT_INVALID(Grid3({4, 4, 1}, {0.1, 0.1, 0.1}, Vec3(0, 0, 0)), "axis 2 has 1 nodes");
  EXPECT_NO_THROW(Grid2({2, 2}, {0.1, 0.1}, Vec2(0, 0)));
  EXPECT_NO_THROW(Grid2({3, 2}, {0.1, 0.1}, Vec2(0, 0), {true, false}));
}

TEST(InvalidInput, GridSpacingAndOrigin)
{
  AG_EXPECT_INVALID(Grid2({5, 5}, {0.1, 0.0}, Vec2(0, 0)), "spacing along axis 1 is 0");
  AG_EXPECT_INVALID(Grid2({5, 5}, {-0.25, 0.1}, Vec2(0, 0)), "spacing along axis 0 is -0.25");
  AG_EXPECT_INVALID(Grid2({5, 5}, {nan_value, 0.1}, Vec2(0, 0)), "nan");
  AG_EXPECT_INVALID(Grid2({5, 5}, {0.1, inf}, Vec2(0, 0)), "inf");
  AG_EXPECT_INVALID(Grid3({5, 5, 5}, {0.1, 0.1, -1.5}, Vec3(0, 0, 0)), "-1.5");
  AG_EXPECT_INVALID(Grid2({5, 5}, {0.1, 0.1}, Vec2(0, nan_value)), "origin coordinate 1");
  AG_EXPECT_INVALID(Grid3({5, 5, 5}, {0.1, 0.1, 0.1}, Vec3(-inf, 0, 0)), "origin coordinate 0");
}

TEST(InvalidInput, EmptySubset)
{
  auto none2 = [](const Grid2::Grid_index&) { return false; };
  AG_EXPECT_INVALID(Grid2({5, 5}, {0.1, 0.1}, Vec2(0, 0), {false, false}, none2), "empty");
  auto none3 = [](const Grid3::Grid_index&) { return false; };
  AG_EXPECT_INVALID(Grid3({9, 9, 9}, {0.1, 0.1, 0.1}, Vec3(0, 0, 0), {false, false, false}, none3), "no node kept");
  // The subset checks come after the size checks.
  AG_EXPECT_INVALID(Grid2({1, 5}, {0.1, 0.1}, Vec2(0, 0), {false, false}, none2), "axis 0 has 1 nodes");
}

// ================================================================== kernel genericity

template <class K>
class GridKernelGeneric : public ::testing::Test
{};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(GridKernelGeneric, Kernels);

TYPED_TEST(GridKernelGeneric, GridStencilUpdateAndInterpolation)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Tr;
  typedef typename Tr::FT FT;
  typedef AG::Regular_grid<Tr, 3> G;
  typedef typename G::Coordinates C;
  const G g({6, 7, 8}, {FT(0.5), FT(0.25), FT(0.125)}, C(FT(0), FT(0), FT(0)), {false, true, false});
  EXPECT_EQ(g.number_of_nodes(), 336u);
  EXPECT_EQ(g.neighbor(g.node({2, 6, 3}), {0, 1, 0}), g.node({2, 0, 3}));
  // Linear function: reproduced exactly by the interpolation (rounding: 1e-13).
  std::vector<FT> values(g.number_of_slots(), std::numeric_limits<FT>::infinity());
  std::vector<std::int32_t> labels(g.number_of_slots(), -1);
  for(typename G::Node_index n = 0; n < g.number_of_slots(); ++n)
    if(g.is_node(n)) {
      const C x = g.coordinates(n);
      values[n] = FT(2) * x[0] - x[2] + FT(1);
      labels[n] = 0;
    }
  const AG::Distance_field<G> f(g, values, labels, AG::Fim_statistics());
  FT v;
  C gr;
  ASSERT_TRUE(f.interpolate(C(FT(1.3), FT(0.6), FT(0.4)), v, gr));
  EXPECT_NEAR(CGAL::to_double(v), 2 * 1.3 - 0.4 + 1, 1e-13);
  EXPECT_NEAR(CGAL::to_double(gr[0]), 2.0, 1e-13);
  EXPECT_NEAR(CGAL::to_double(gr[1]), 0.0, 1e-13);
  EXPECT_NEAR(CGAL::to_double(gr[2]), -1.0, 1e-13);
  // The local update: 1-D value a + h sqrt(N_ii) for a diagonal tensor.
  typedef AG::Constant_tensor_field<Tr, 3> F;
  typename Tr::template Matrix<3> m = Tr::template Matrix<3>::Zero();
  m(0, 0) = FT(4);
  m(1, 1) = FT(1);
  m(2, 2) = FT(0.25);
  const F tf(m);
  const AG::Hopf_lax_update<G, F> up(g, tf, AG::axis_stencil<3>());
  std::vector<FT> vals(6, std::numeric_limits<FT>::infinity());
  for(int i = 0; i < 6; ++i)
    if(up.stencil().vertices[i] == std::array<int, 3>{0, 0, 1}) vals[i] = FT(1);
  // 1 + h_z sqrt(1 / 0.25) = 1 + 0.125 * 2 (exact in binary).
  EXPECT_EQ(CGAL::to_double(up.evaluate(g.node({2, 2, 2}), vals.data(), std::numeric_limits<FT>::infinity())), 1.25);
}

} // namespace
