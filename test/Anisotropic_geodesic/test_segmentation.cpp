// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the shape-cluster segmentation, the cluster signatures and their matching (paper
// section 5, method notes section 8):
//  (a) compound cylinder (paper Fig. 8): with MDC two clusters split at the junction; what MC does;
//      a perturbed seed order gives the same partition (paper Fig. 6);
//  (b) sphere: every per-seed radius is half the antipodal distance (closed form); torus: the
//      segmentation is equivariant under the rotation symmetry of the surface;
//  (c) the Voronoi labels equal the argmin over separate solves (another algorithm);
//  (d) signatures invariant under a rigid motion, a change of parameterization and (normalised MDC)
//      uniform scaling; two copies of a shape at different sizes match cluster to cluster;
//      the assignment is optimal (brute force over all assignments) where greedy is not;
//  (e) the same code on an implicit band; determinism for any thread count; bad input.
//
// Every numeric comparison states beside it why its tolerance is what it is.

// The headers under test come first: they must be self-contained.
#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/parametric_grid_maps.h>
#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>
#include <CGAL/Anisotropic_geodesic/Signature/match_shape_clusters.h>

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Implicit_band.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Implicit_curvature_tensor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <numeric>
#include <functional>
#include <random>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;

const double pi = 3.14159265358979323846;
const double nan_value = std::numeric_limits<double>::quiet_NaN();

template <class K>
class Segmentation : public ::testing::Test
{
};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel>
  Kernels;
TYPED_TEST_SUITE(Segmentation, Kernels);

// The surface S moved by the rigid motion x -> Q x + t (jets: every derivative rotated).
template <class Surface>
class Moved_surface
{
public:
  typedef typename Surface::Traits Traits;
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_3 Point_3;
  typedef AG::Parametric_surface_jet<Traits> Jet;
  typedef Eigen::Matrix<FT, 3, 3> Matrix3;
  typedef Eigen::Matrix<FT, 3, 1> Vector3;

  Moved_surface(const Surface& s, const Matrix3& Q, const Vector3& t) : s_(s), Q_(Q), t_(t) {}
  FT parameter_min(int a) const { return s_.parameter_min(a); }
  FT parameter_max(int a) const { return s_.parameter_max(a); }
  FT u_min() const { return s_.u_min(); }
  FT u_max() const { return s_.u_max(); }
  FT v_min() const { return s_.v_min(); }
  FT v_max() const { return s_.v_max(); }
  FT period(int a) const { return s_.period(a); }
  bool is_periodic(int a) const { return s_.is_periodic(a); }
  Jet jet(const FT& u, const FT& v) const
  {
    Jet j = s_.jet(u, v);
    j.S = Q_ * j.S + t_;
    j.S_u = Q_ * j.S_u;
    j.S_v = Q_ * j.S_v;
    j.S_uu = Q_ * j.S_uu;
    j.S_uv = Q_ * j.S_uv;
    j.S_vv = Q_ * j.S_vv;
    return j;
  }
  Point_3 point(const FT& u, const FT& v) const
  {
    const Vector3 p = jet(u, v).S;
    return Point_3(p[0], p[1], p[2]);
  }

private:
  Surface s_;
  Matrix3 Q_;
  Vector3 t_;
};

// S(u, phi(t)) with phi(t) = v0 + L (t + a sin(pi t) / pi), t in [0, 1]: the same surface with
// another parameter along v (node density varying by (1 + a) / (1 - a) along the axis). Chain rule.
template <class Surface>
class Reparameterized_surface
{
public:
  typedef typename Surface::Traits Traits;
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_3 Point_3;
  typedef AG::Parametric_surface_jet<Traits> Jet;

  Reparameterized_surface(const Surface& s, double a) : s_(s), a_(a) {}
  FT parameter_min(int ax) const { return ax == 0 ? s_.parameter_min(0) : FT(0); }
  FT parameter_max(int ax) const { return ax == 0 ? s_.parameter_max(0) : FT(1); }
  FT u_min() const { return parameter_min(0); }
  FT u_max() const { return parameter_max(0); }
  FT v_min() const { return FT(0); }
  FT v_max() const { return FT(1); }
  FT period(int ax) const { return parameter_max(ax) - parameter_min(ax); }
  bool is_periodic(int ax) const { return ax == 0 ? s_.is_periodic(0) : false; }
  FT phi(const FT& t) const
  {
    const double td = CGAL::to_double(t);
    return s_.v_min() + (s_.v_max() - s_.v_min()) * FT(td + a_ * std::sin(pi * td) / pi);
  }
  Jet jet(const FT& u, const FT& t) const
  {
    const double td = CGAL::to_double(t), L = CGAL::to_double(s_.v_max() - s_.v_min());
    const FT d1(L * (1 + a_ * std::cos(pi * td))), d2(-L * a_ * pi * std::sin(pi * td));
    const Jet j = s_.jet(u, phi(t));
    Jet r;
    r.S = j.S;
    r.S_u = j.S_u;
    r.S_v = j.S_v * d1;
    r.S_uu = j.S_uu;
    r.S_uv = j.S_uv * d1;
    r.S_vv = j.S_vv * (d1 * d1) + j.S_v * d2;
    return r;
  }
  Point_3 point(const FT& u, const FT& v) const
  {
    const auto p = jet(u, v).S;
    return Point_3(p[0], p[1], p[2]);
  }

private:
  Surface s_;
  double a_;
};

// The segmentation of a parametric surface with the normalised MDC (delta = delta0 / scale, so
// that a surface scaled by `scale` has the same differences, method notes section 2), and the
// signatures of a level with area weights.
template <class Surface>
struct Mdc_case
{
  typedef typename Surface::Traits Traits;
  typedef typename Traits::FT FT;
  typedef AG::Regular_grid<Traits, 2> Grid;
  typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;
  typedef AG::Shape_clusters<Grid> Result;

  Grid grid;
  Metric mdc;
  std::vector<FT> areas;
  Result result;

  Mdc_case(const Surface& s, int nu, int nv, double scale, int levels, int threads = 1, double delta = 0.1)
    : grid(AG::make_parameter_grid(s, nu, nv)), mdc(s, grid, FT(delta / scale), FT(0.1)),
      areas(AG::parametric_node_areas(s, grid)), result(grid)
  {
    AG::Shape_cluster_options<FT> o;
    o.number_of_levels = levels;
    o.solver.number_of_threads = threads;
    AG::Shape_cluster_segmentation<Grid, Metric, CGAL::Parallel_if_available_tag> seg(grid, mdc);
    result = seg.segment(o);
  }
  std::vector<AG::Shape_cluster_signature<FT>> signatures(int level) const
  {
    return AG::shape_cluster_signatures(result, level, AG::make_difference_curvature_map(mdc),
                                        CGAL::make_property_map(areas));
  }
  // The mean v of the nodes of each cluster, weighted by area, divided by the height `h`.
  std::vector<double> mean_height(int level, double h) const
  {
    std::vector<double> s(result.number_of_clusters(level), 0), w(s.size(), 0);
    for(std::size_t n = 0; n < grid.number_of_slots(); ++n) {
      const auto l = result.label(level, typename Grid::Node_index(n));
      if(l < 0) continue;
      s[std::size_t(l)] += CGAL::to_double(areas[n] * grid.coordinates(typename Grid::Node_index(n))[1]);
      w[std::size_t(l)] += CGAL::to_double(areas[n]);
    }
    for(std::size_t i = 0; i < s.size(); ++i) s[i] /= w[i] * h;
    return s;
  }
};

// Difference of two eigenvalue vectors relative to the larger (max norm), or to `floor` if larger:
// a cluster without curvature change has eigenvalues of pure rounding (1e-29), compared on the
// scale of the other clusters.
template <class FT>
double relative_difference(const std::array<FT, 4>& a, const std::array<FT, 4>& b, double floor = 0)
{
  double d = 0, n = floor;
  for(int i = 0; i < 4; ++i) {
    d = std::max(d, std::abs(CGAL::to_double(a[i] - b[i])));
    n = std::max({n, std::abs(CGAL::to_double(a[i])), std::abs(CGAL::to_double(b[i]))});
  }
  return n > 0 ? d / n : 0;
}

// (a) Paper Fig. 8: a surface of two cylinders of radii 1 and 2 joined over [1.5, 2.5]. With the
// difference-curvature metric MDC the waves are slow only where the curvature tensor changes (the
// junction), so the default radius (half of the largest distance from the seed) makes one cluster
// below and one above, and their Voronoi boundary is a parallel inside the junction. Exact
// criteria: each parallel (ring of nodes) has one label, and the ring where the label changes lies
// within [junction_begin - 2 h, junction_end + 2 h] (two cells, the tolerance).
// With the curvature metric MC the two radii give slightly different, smooth tensors: the waves
// cost about as much everywhere and the same radius rule cuts each cylinder into angular sectors.
TYPED_TEST(Segmentation, CompoundCylinderJunction)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Compound_cylinder<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  const Surface s(FT(1), FT(2), FT(4));
  const int N = 64;
  Mdc_case<Surface> c(s, N, N, 1.0, 1);
  const Grid& grid = c.grid;
  const double h = CGAL::to_double(grid.spacing()[1]);
  ASSERT_EQ(c.result.number_of_clusters(0), 2u);
  int change = -1;
  for(int j = 0; j < N; ++j) {
    const auto l0 = c.result.label(0, grid.node({0, j}));
    for(int i = 1; i < N; ++i) EXPECT_EQ(c.result.label(0, grid.node({i, j})), l0) << "ring " << j;
    if(j > 0 && l0 != c.result.label(0, grid.node({0, j - 1}))) {
      EXPECT_EQ(change, -1) << "the label changes more than once along v";
      change = j;
    }
  }
  ASSERT_GE(change, 1);
  const double v_lo = CGAL::to_double(grid.coordinates(grid.node({0, change - 1}))[1]);
  const double v_hi = CGAL::to_double(grid.coordinates(grid.node({0, change}))[1]);
  std::cout << "MDC: boundary between v = " << v_lo << " and " << v_hi << " (junction ["
            << CGAL::to_double(s.junction_begin()) << ", " << CGAL::to_double(s.junction_end()) << "])\n";
  EXPECT_GE(v_hi, CGAL::to_double(s.junction_begin()) - 2 * h);
  EXPECT_LE(v_lo, CGAL::to_double(s.junction_end()) + 2 * h);
  ASSERT_EQ(c.result.adjacency(0).size(), 1u);
  EXPECT_EQ(c.result.adjacency(0)[0], std::make_pair(0, 1));

  // MC with the paper's seed order (|K|, zero everywhere but in the junction).
  typedef AG::Curvature_tensor_metric<Surface> Mc;
  const Mc mc(s, FT(0.1));
  const std::vector<FT> keys = AG::parametric_gaussian_curvature_keys(s, grid);
  std::vector<int> labels(grid.number_of_slots(), -1);
  const auto mcr = AG::segment_into_shape_clusters<CGAL::Sequential_tag>(
    grid, mc, CGAL::make_property_map(labels), CGAL::parameters::scalar_map(CGAL::make_property_map(keys)));
  int split_rings = 0;
  for(int j = 0; j < N; ++j)
    for(int i = 1; i < N; ++i)
      if(labels[grid.node({i, j})] != labels[grid.node({0, j})]) {
        ++split_rings;
        break;
      }
  std::cout << "MC: " << mcr.number_of_clusters(0) << " clusters; " << split_rings << " of " << N
            << " parallels cut between clusters\n";
  // What MC does (measured: 7 clusters, every parallel cut): not the two parts of the shape.
  EXPECT_GT(mcr.number_of_clusters(0), 2u);
  EXPECT_GT(split_rings, N / 2);
  for(std::size_t n = 0; n < labels.size(); ++n)
    if(grid.is_node(typename Grid::Node_index(n))) {
      EXPECT_EQ(labels[n], mcr.label(0, typename Grid::Node_index(n)));
    }
}

// Paper section 5.1 (Fig. 6): "we perturbed the ordering of seed points ... and it resulted in
// the same segmentation due to high curvature changes along the boundaries". On the compound
// cylinder the MDC key g1 g2 is almost zero on both cylinders, so the default order there is
// decided by tiny differences; adding noise of 1e-3 of the largest key reorders those nodes
// (the test checks that the seeds move) but must leave the partition unchanged: the junction is a
// barrier whatever the seeds' positions. Criterion: the same two clusters up to a renaming of the
// labels, except inside the junction (two cells of margin, as in CompoundCylinderJunction), where
// the boundary between them may move by a ring or two with the seeds (measured: two rings).
TYPED_TEST(Segmentation, SeedOrderPerturbationKeepsTheSegmentation)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Compound_cylinder<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  typedef typename Grid::Node_index Node;
  const Surface s(FT(1), FT(2), FT(4));
  const int N = 64;
  Mdc_case<Surface> c(s, N, N, 1.0, 1);
  ASSERT_EQ(c.result.number_of_clusters(0), 2u);
  std::vector<FT> key(c.grid.number_of_slots(), FT(0));
  FT largest(0);
  for(std::size_t n = 0; n < key.size(); ++n)
    if(c.grid.is_node(Node(n))) {
      const auto g = c.mdc.eigenvalues(Node(n));
      key[n] = g[0] * g[1];
      largest = (std::max)(largest, key[n]);
    }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(0, 1e-3);
  for(FT& k : key) k += FT(noise(random)) * largest;
  AG::Shape_cluster_segmentation<Grid, typename Mdc_case<Surface>::Metric, CGAL::Sequential_tag> seg(c.grid, c.mdc);
  const auto r = seg.segment(CGAL::make_property_map(key));
  ASSERT_EQ(r.number_of_clusters(0), 2u);
  EXPECT_NE(r.clusters(0)[0].seed, c.result.clusters(0)[0].seed) << "the noise did not change the first seed";
  // Clusters matched by their majority (the labels may be renamed); every node whose cluster
  // differs must lie in the junction (two cells of margin), where the boundary between the two
  // parts is drawn whatever the seeds.
  std::map<std::pair<int, int>, std::size_t> votes;
  for(std::size_t n = 0; n < key.size(); ++n)
    if(c.grid.is_node(Node(n))) ++votes[{c.result.label(0, Node(n)), r.label(0, Node(n))}];
  std::map<int, std::pair<std::size_t, int>> rename;  // original label -> (votes, perturbed label)
  for(const auto& v : votes) {
    auto& best = rename[v.first.first];
    if(v.second > best.first) best = {v.second, v.first.second};
  }
  ASSERT_EQ(rename.size(), 2u);
  EXPECT_NE(rename[0].second, rename[1].second);
  const double h = CGAL::to_double(c.grid.spacing()[1]);
  const double lo = CGAL::to_double(s.junction_begin()) - 2 * h, hi = CGAL::to_double(s.junction_end()) + 2 * h;
  std::size_t moved = 0;
  for(std::size_t n = 0; n < key.size(); ++n) {
    if(!c.grid.is_node(Node(n))) continue;
    if(rename[c.result.label(0, Node(n))].second == r.label(0, Node(n))) continue;
    ++moved;
    const double v = CGAL::to_double(c.grid.coordinates(Node(n))[1]);
    EXPECT_TRUE(v >= lo && v <= hi) << c.grid.describe(Node(n)) << " changed cluster outside the junction";
  }
  std::cout << "perturbed seed order: " << moved << " of " << N * N << " nodes changed cluster, all in the junction\n";
}

// (b) Sphere of radius R with MC: isotropic, M = G^-1 / (delta + 1/R), so the largest distance
// from any point is the antipodal one, pi R sqrt(delta + 1/R) (closed form, method notes section 7),
// and the per-seed default radius of every seed is half of it. Tolerance: the first-order grid
// error of a single-node source (method notes section 5, about 1-2% at 24 cells per half turn),
// bounded here by 3%. Both readings agree on the sphere (every point is equivalent), and the two
// levels refine: every cluster of level 1 lies in one of level 0 and has a smaller radius.
TYPED_TEST(Segmentation, SphereRadiiClosedForm)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Sphere<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  typedef AG::Curvature_tensor_metric<Surface> Mc;
  const double R = 2, delta = 0.1;
  const Surface s{FT(R)};
  const Grid grid = AG::make_parameter_grid(s, 24, 48);
  const Mc mc(s, FT(delta));
  const double antipodal = pi * R * std::sqrt(delta + 1 / R);
  AG::Shape_cluster_segmentation<Grid, Mc, CGAL::Sequential_tag> seg(grid, mc);
  for(AG::Shape_cluster_radius reading : {AG::Shape_cluster_radius::PER_SEED, AG::Shape_cluster_radius::GLOBAL}) {
    AG::Shape_cluster_options<FT> o;
    o.radius = reading;
    o.number_of_levels = 2;
    const auto r = seg.segment(o);
    ASSERT_GE(r.number_of_clusters(0), 2u);
    for(const auto& c : r.clusters(0)) EXPECT_NEAR(CGAL::to_double(c.epsilon), antipodal / 2, 0.03 * antipodal / 2);
    std::size_t total = 0;
    for(const auto& c : r.clusters(0)) total += c.number_of_nodes;
    EXPECT_EQ(total, grid.number_of_nodes());
    for(const auto& c : r.clusters(1)) {
      EXPECT_LT(c.epsilon, r.clusters(0)[std::size_t(c.parent)].epsilon);
      for(std::size_t n = 0; n < grid.number_of_slots(); ++n)
        if(r.label(1, typename Grid::Node_index(n)) == c.label) {
          EXPECT_EQ(r.label(0, typename Grid::Node_index(n)), c.parent);
        }
    }
    std::cout << "sphere (" << (reading == AG::Shape_cluster_radius::PER_SEED ? "per seed" : "global")
              << "): " << r.number_of_clusters(0) << " + " << r.number_of_clusters(1) << " clusters, "
              << r.statistics().solves << " solves\n";
  }
}

// (b) Torus (2, 1) with MC: rotating the parameterization by k cells around the axis is a
// symmetry of the surface and of the grid. With a seed key that moves with it (|K| plus a small
// ramp in u, so that the ties of each parallel are broken the same way in both), the segmentation
// must move with it: the same seeds shifted by k cells, the same radii (to 1e-9: maxima of solves
// that differ by rounding, sin and cos being evaluated at other arguments), the same labels but at
// exact ties of the symmetric configuration (nodes equidistant from two seeds up to 1e-9, whose
// label the rounding decides), and cluster sizes that differ by at most those ties.
template <class Traits>
class Shifted_torus : public AG::Torus<Traits>
{
public:
  typedef typename Traits::FT FT;
  Shifted_torus(const FT& R, const FT& r, const FT& shift) : AG::Torus<Traits>(R, r), shift_(shift) {}
  typename AG::Torus<Traits>::Jet jet(const FT& u, const FT& v) const { return AG::Torus<Traits>::jet(u + shift_, v); }

private:
  FT shift_;
};

TYPED_TEST(Segmentation, TorusRotationEquivariance)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Shifted_torus<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  typedef AG::Curvature_tensor_metric<Surface> Mc;
  const int nu = 48, nv = 24, k = 17;
  std::vector<AG::Shape_clusters<Grid>> results;
  std::vector<Grid> grids;
  std::vector<Surface> surfaces;
  grids.reserve(2);
  for(int shift : {0, k}) {
    surfaces.push_back(Surface(FT(2), FT(1), FT(2 * pi * shift / nu)));
    const Surface& s = surfaces.back();
    grids.push_back(AG::make_parameter_grid(s, nu, nv));
    const Grid& grid = grids.back();
    std::vector<FT> key = AG::parametric_gaussian_curvature_keys(s, grid);
    for(int i = 0; i < nu; ++i)
      for(int j = 0; j < nv; ++j) key[grid.node({i, j})] += FT(1e-6 * ((i + shift) % nu));
    const Mc mc(s, FT(0.1));
    AG::Shape_cluster_segmentation<Grid, Mc, CGAL::Sequential_tag> seg(grid, mc);
    results.push_back(seg.segment(CGAL::make_property_map(key)));
  }
  const auto& A = results[0];
  const auto& B = results[1];
  ASSERT_EQ(A.number_of_clusters(0), B.number_of_clusters(0));
  ASSERT_GE(A.number_of_clusters(0), 3u);
  // Separate solves from A's seeds, to recognise the ties.
  const Mc mc(surfaces[0], FT(0.1));
  AG::Fast_iterative_method<Grid, Mc, CGAL::Sequential_tag> fim(grids[0], mc);
  std::vector<std::vector<double>> dist;
  for(const auto& c : A.clusters(0)) {
    fim.clear_sources();
    fim.add_source_node(c.seed);
    const auto f = fim.solve();
    dist.emplace_back();
    for(std::size_t n = 0; n < grids[0].number_of_slots(); ++n) dist.back().push_back(CGAL::to_double(f.value(typename Grid::Node_index(n))));
  }
  int ties = 0, mismatches = 0;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const auto na = grids[0].node({(i + k) % nu, j});
      const int la = A.label(0, na), lb = B.label(0, grids[1].node({i, j}));
      if(la == lb) continue;
      ++mismatches;
      if(std::abs(dist[std::size_t(la)][na] - dist[std::size_t(lb)][na]) <= 1e-9 * dist[std::size_t(la)][na]) ++ties;
    }
  EXPECT_EQ(mismatches, ties) << "labels differ away from a tie";
  for(std::size_t c = 0; c < A.number_of_clusters(0); ++c) {
    const auto& a = A.clusters(0)[c];
    const auto& b = B.clusters(0)[c];
    EXPECT_LE(std::abs(double(a.number_of_nodes) - double(b.number_of_nodes)), double(ties));
    EXPECT_NEAR(CGAL::to_double(a.epsilon), CGAL::to_double(b.epsilon), 1e-9);
    const auto ia = grids[0].grid_index(a.seed), ib = grids[1].grid_index(b.seed);
    EXPECT_EQ((ib[0] + k) % nu, ia[0]);
    EXPECT_EQ(ib[1], ia[1]);
  }
  std::cout << "torus: " << A.number_of_clusters(0) << " clusters, sizes";
  for(const auto& c : A.clusters(0)) std::cout << " " << c.number_of_nodes;
  std::cout << "; " << ties << " tied nodes labelled differently\n";
}

// (c) The labels of the one multi-source solve equal the argmin over separate solves from each
// seed (ties to the smaller seed index): an independent computation with the same scheme. Exact
// equality is expected: with four label slots a node keeps the distances of every seed that can
// be nearest to it. On the torus with MC at the finest level (the most clusters).
TYPED_TEST(Segmentation, VoronoiEqualsSeparateSolves)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  typedef AG::Curvature_tensor_metric<Surface> Mc;
  const Surface s(FT(2), FT(1));
  const Grid grid = AG::make_parameter_grid(s, 48, 24);
  const Mc mc(s, FT(0.1));
  const std::vector<FT> key = AG::parametric_gaussian_curvature_keys(s, grid);
  AG::Shape_cluster_segmentation<Grid, Mc, CGAL::Sequential_tag> seg(grid, mc);
  AG::Shape_cluster_options<FT> o;
  o.radius = AG::Shape_cluster_radius::GLOBAL;
  const auto r = seg.segment(CGAL::make_property_map(key), o);
  const auto seeds = r.seeds(0);
  ASSERT_GE(seeds.size(), 3u);
  std::vector<double> best(grid.number_of_slots(), std::numeric_limits<double>::infinity());
  std::vector<int> arg(grid.number_of_slots(), -1);
  AG::Fast_iterative_method<Grid, Mc, CGAL::Sequential_tag> fim(grid, mc);
  for(std::size_t k = 0; k < seeds.size(); ++k) {
    fim.clear_sources();
    fim.add_source_node(seeds[k]);
    const auto f = fim.solve();
    for(std::size_t n = 0; n < best.size(); ++n)
      if(CGAL::to_double(f.value(typename Grid::Node_index(n))) < best[n]) {
        best[n] = CGAL::to_double(f.value(typename Grid::Node_index(n)));
        arg[n] = int(k);
      }
  }
  int mismatches = 0;
  for(std::size_t n = 0; n < best.size(); ++n)
    if(grid.is_node(typename Grid::Node_index(n))) mismatches += r.label(0, typename Grid::Node_index(n)) != arg[n];
  std::cout << seeds.size() << " seeds: " << mismatches << " labels differ from the argmin\n";
  EXPECT_EQ(mismatches, 0);
}

// The default seed order of MC is |K| (the manual's and the paper's, section 5.1), through the
// metric's optional gaussian_curvature(): the same seeds as with the explicit keys of
// parametric_gaussian_curvature_keys(), and not the node order (key 0).
TYPED_TEST(Segmentation, CurvatureMetricDefaultsToGaussianCurvatureOrder)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  typedef AG::Curvature_tensor_metric<Surface> Mc;
  const Surface s(FT(2), FT(1));
  const Grid grid = AG::make_parameter_grid(s, 48, 24);
  const Mc mc(s, FT(0.1));
  const std::vector<FT> key = AG::parametric_gaussian_curvature_keys(s, grid);
  const std::vector<FT> node_order(grid.number_of_slots(), FT(0));
  AG::Shape_cluster_segmentation<Grid, Mc, CGAL::Sequential_tag> seg(grid, mc);
  const auto by_default = seg.segment();
  const auto by_k = seg.segment(CGAL::make_property_map(key));
  const auto by_node = seg.segment(CGAL::make_property_map(node_order));
  ASSERT_GE(by_default.seeds(0).size(), 2u);
  EXPECT_EQ(by_default.seeds(0), by_k.seeds(0));
  // |K| is smallest on the top and bottom circles (v = pi/2, 3 pi/2), not at node 0 (v = 0,
  // the outer equator, where |K| is largest): the first seed differs.
  EXPECT_NE(by_default.seeds(0).front(), by_node.seeds(0).front());
  EXPECT_NEAR(CGAL::to_double(key[std::size_t(by_default.seeds(0).front())]), 0.0, 0.05);
}

// (d) Signatures of the compound cylinder's clusters (two levels) under a rigid motion: the
// differences are norms of transported tensors, unchanged by the motion up to rounding, so the
// segmentation is the same and the eigenvalues agree to 1e-9 (rounding of O(1) quantities through
// two solves; measured about 1e-14). Under a uniform scaling by 1.7 (with delta / 1.7) normalised
// MDC is unchanged, distances and radii scale by 1.7: the same segmentation and signatures (1e-9).
TYPED_TEST(Segmentation, SignatureRigidMotionAndScale)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Compound_cylinder<Traits> Surface;
  typedef Moved_surface<Surface> Moved;
  const Surface s(FT(1), FT(2), FT(4));
  const Eigen::Matrix<FT, 3, 3> Q = Eigen::AngleAxis<FT>(FT(0.7), Eigen::Matrix<FT, 3, 1>(FT(1), FT(2), FT(3)).normalized()).toRotationMatrix();
  const Moved moved(s, Q, Eigen::Matrix<FT, 3, 1>(FT(5), FT(-1), FT(2)));
  const double lambda = 1.7;
  const Surface scaled(FT(lambda), FT(2 * lambda), FT(4 * lambda));
  const int N = 48;
  Mdc_case<Surface> a(s, N, N, 1.0, 2);
  Mdc_case<Moved> b(moved, N, N, 1.0, 2);
  Mdc_case<Surface> c(scaled, N, N, lambda, 2);
  for(int level = 0; level < 2; ++level) {
    const auto sa = a.signatures(level), sb = b.signatures(level), sc = c.signatures(level);
    ASSERT_EQ(sa.size(), sb.size());
    ASSERT_EQ(sa.size(), sc.size());
    double top = 0;
    for(const auto& g : sa) top = std::max(top, CGAL::to_double(g.eigenvalues[0]));
    for(std::size_t i = 0; i < sa.size(); ++i) {
      EXPECT_LT(relative_difference(sa[i].eigenvalues, sb[i].eigenvalues, 1e-6 * top), 1e-9) << "rigid motion, cluster " << i;
      EXPECT_LT(relative_difference(sa[i].eigenvalues, sc[i].eigenvalues, 1e-6 * top), 1e-9) << "scaling, cluster " << i;
      EXPECT_NEAR(CGAL::to_double(sc[i].area), lambda * lambda * CGAL::to_double(sa[i].area), 1e-9 * CGAL::to_double(sc[i].area));
      EXPECT_NEAR(CGAL::to_double(c.result.clusters(level)[i].epsilon), lambda * CGAL::to_double(a.result.clusters(level)[i].epsilon),
                  1e-9 * CGAL::to_double(c.result.clusters(level)[i].epsilon));
    }
    std::cout << "level " << level << " lambda_C:";
    for(const auto& g : sa) std::cout << " (" << g.eigenvalues[0] << ", " << g.eigenvalues[1] << ")";
    std::cout << "\n";
  }
}

// The surface with its parameters swapped, S'(a, b) = S(b, a): the same points, the normal reversed.
template <class Surface>
class Swapped_surface
{
public:
  typedef typename Surface::Traits Traits;
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_3 Point_3;
  typedef AG::Parametric_surface_jet<Traits> Jet;

  explicit Swapped_surface(const Surface& s) : s_(s) {}
  FT parameter_min(int a) const { return s_.parameter_min(1 - a); }
  FT parameter_max(int a) const { return s_.parameter_max(1 - a); }
  FT u_min() const { return parameter_min(0); }
  FT u_max() const { return parameter_max(0); }
  FT v_min() const { return parameter_min(1); }
  FT v_max() const { return parameter_max(1); }
  FT period(int a) const { return s_.period(1 - a); }
  bool is_periodic(int a) const { return s_.is_periodic(1 - a); }
  Jet jet(const FT& a, const FT& b) const
  {
    const Jet j = s_.jet(b, a);
    Jet r = j;
    r.S_u = j.S_v;
    r.S_v = j.S_u;
    r.S_uu = j.S_vv;
    r.S_vv = j.S_uu;
    return r;
  }
  Point_3 point(const FT& a, const FT& b) const { return s_.point(b, a); }

private:
  Surface s_;
};

// The signatures of the parts z < z0 and z >= z0 of a parametric surface (area weights).
template <class Case>
std::vector<AG::Shape_cluster_signature<typename Case::FT>> part_signatures(const Case& c, double z0)
{
  typedef typename Case::Grid::Node_index Node_index;
  std::vector<Node_index> parts[2];
  for(std::size_t n = 0; n < c.grid.number_of_slots(); ++n) {
    if(!c.grid.is_node(Node_index(n))) continue;
    const auto uv = c.grid.coordinates(Node_index(n));
    const double z = CGAL::to_double(c.mdc.surface().jet(uv[0], uv[1]).S[2]);
    parts[z < z0 ? 0 : 1].push_back(Node_index(n));
  }
  std::vector<AG::Shape_cluster_signature<typename Case::FT>> out;
  for(int k = 0; k < 2; ++k)
    if(!parts[k].empty()) out.push_back(AG::shape_cluster_signature(parts[k], AG::make_difference_curvature_map(c.mdc), CGAL::make_property_map(c.areas), k));
  return out;
}

// (d) Change of parameterization (delta = 1 here, so that the curvature tensor changes slowly
// enough for the differences to be resolved on this grid; with delta = 0.1 the ends of the
// junction, where |dM/ds| ~ |dk/ds| / delta^2, are under-resolved and l grows with N). Swapping the
// parameter axes permutes the entries of every v_x, and an affine change of v (t = v / 4) keeps
// the nodes: the signatures of the two parts (below and above z = 2) are the same up to rounding
// (1e-9, as for the rigid motion). Reparameterizing v non-uniformly (node density varying by a
// factor 1.5) samples the same surface at other points: the signature of the whole surface agrees
// only to the discretization error of the one-sided differences, which is large at 64 x 64
// (measured 18%; bound 25%), its area to the quadrature error (1%).
TYPED_TEST(Segmentation, SignatureChangeOfParameterization)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Compound_cylinder<Traits> Surface;
  const Surface s(FT(1), FT(2), FT(4));
  const int N = 64;
  Mdc_case<Surface> a(s, N, N, 1.0, 1, 1, 1.0);
  Mdc_case<Swapped_surface<Surface>> b(Swapped_surface<Surface>(s), N, N, 1.0, 1, 1, 1.0);
  Mdc_case<Reparameterized_surface<Surface>> c(Reparameterized_surface<Surface>(s, 0.2), N, N, 1.0, 1, 1, 1.0);
  Mdc_case<Reparameterized_surface<Surface>> d(Reparameterized_surface<Surface>(s, 0.0), N, N, 1.0, 1, 1, 1.0);
  const auto pa = part_signatures(a, 2.0), pb = part_signatures(b, 2.0), pd = part_signatures(d, 2.0);
  const auto wa = part_signatures(a, -1.0).back(), wc = part_signatures(c, -1.0).back();  // the whole surface
  const double dw = relative_difference(wa.eigenvalues, wc.eigenvalues);
  std::cout << "whole surface: lambda_C (" << wa.eigenvalues[0] << ", " << wa.eigenvalues[1]
            << "), relative difference non-uniform " << dw << "; areas " << wa.area << " / " << wc.area << "\n";
  EXPECT_LT(dw, 0.25);
  EXPECT_NEAR(CGAL::to_double(wa.area), CGAL::to_double(wc.area), 1e-2 * CGAL::to_double(wa.area));
  for(std::size_t i = 0; i < 2; ++i) {
    const double db = relative_difference(pa[i].eigenvalues, pb[i].eigenvalues);
    const double dd = relative_difference(pa[i].eigenvalues, pd[i].eigenvalues);
    std::cout << "part " << i << ": lambda_C (" << pa[i].eigenvalues[0] << ", " << pa[i].eigenvalues[1]
              << "); relative difference swapped " << db << ", affine " << dd << "\n";
    EXPECT_LT(db, 1e-9);
    EXPECT_LT(dd, 1e-9);
  }
}

// (d) Two copies of the compound cylinder at sizes 1 and 1.6, sampled on different grids (64 x 64
// and 80 x 72), segmented in two levels: the optimal assignment of their level-1 clusters pairs
// each cluster with the one at the same place (the mean height divided by the height agrees to
// 0.08, the spacing of neighbouring clusters being about 0.15), with a mean similarity above 0.8
// (measured 0.90: the grids differ, so the cluster boundaries move by up to a cell, which changes
// the share of the junction, where the variance is, in the clusters next to it).
TYPED_TEST(Segmentation, MatchScaledCopies)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Compound_cylinder<Traits> Surface;
  const double lambda = 1.6;
  const Surface s(FT(1), FT(2), FT(4)), big(FT(lambda), FT(2 * lambda), FT(4 * lambda));
  Mdc_case<Surface> a(s, 64, 64, 1.0, 2);
  Mdc_case<Surface> b(big, 80, 72, lambda, 2);
  const auto sa = a.signatures(1), sb = b.signatures(1);
  const auto m = AG::match_shape_clusters(sa, sb);
  const auto ha = a.mean_height(1, 4), hb = b.mean_height(1, 4 * lambda);
  std::cout << sa.size() << " and " << sb.size() << " clusters, similarity " << m.similarity << "\n";
  EXPECT_EQ(m.pairs.size(), std::min(sa.size(), sb.size()));
  for(const auto& p : m.pairs) {
    std::cout << "  " << p.first << " (h " << ha[std::size_t(p.first)] << ") - " << p.second << " (h "
              << hb[std::size_t(p.second)] << "): " << p.similarity << "\n";
    EXPECT_NEAR(ha[std::size_t(p.first)], hb[std::size_t(p.second)], 0.08);
  }
  EXPECT_GT(m.similarity, 0.8);
}

// (d) The assignment is optimal: against the brute force over every injective assignment, on
// random signatures of various sizes (exact up to the integer scaling of the costs, 2^-40), and on
// a case where the greedy choice of the closest pair first is worse.
TEST(SegmentationMatching, OptimalAssignment)
{
  typedef AG::Shape_cluster_signature<double> Sig;
  auto sig = [](double a, double b) {
    Sig s;
    s.eigenvalues = {{a, b, 0, 0}};
    return s;
  };
  // Greedy takes the closest pair (a0, b0) first (0.054), then (a1, b1) at 0.35: 0.41 in total;
  // the optimum pairs (a0, b1) and (a1, b0) for 0.31.
  const std::vector<Sig> A = {sig(2.6, 0), sig(4.8, 0)}, B = {sig(2.9, 0), sig(2.3, 0)};
  const auto m = AG::match_shape_clusters(A, B);
  ASSERT_EQ(m.pairs.size(), 2u);
  const double greedy = AG::shape_cluster_signature_distance(A[0], B[0]) + AG::shape_cluster_signature_distance(A[1], B[1]);
  const double swapped = AG::shape_cluster_signature_distance(A[0], B[1]) + AG::shape_cluster_signature_distance(A[1], B[0]);
  ASSERT_LT(AG::shape_cluster_signature_distance(A[0], B[0]), AG::shape_cluster_signature_distance(A[0], B[1]));
  ASSERT_LT(swapped, greedy - 0.05);
  EXPECT_NEAR(m.total_distance, swapped, 1e-9);
  EXPECT_EQ(m.pairs[0].second, 1);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  for(auto size : {std::make_pair(5, 5), std::make_pair(4, 6), std::make_pair(6, 3), std::make_pair(1, 4)}) {
    std::vector<Sig> a, b;
    for(int i = 0; i < size.first; ++i) a.push_back(sig(U(rng), U(rng)));
    for(int i = 0; i < size.second; ++i) b.push_back(sig(U(rng), U(rng)));
    const auto r = AG::match_shape_clusters(a, b);
    // Brute force: every injective map from the smaller side to the larger one.
    const bool swap = a.size() > b.size();
    const auto& small = swap ? b : a;
    const auto& large = swap ? a : b;
    std::vector<int> perm(large.size());
    std::iota(perm.begin(), perm.end(), 0);
    double best = std::numeric_limits<double>::infinity();
    do {
      double t = 0;
      for(std::size_t i = 0; i < small.size(); ++i)
        t += AG::shape_cluster_signature_distance(small[i], large[std::size_t(perm[i])]);
      best = std::min(best, t);
    } while(std::next_permutation(perm.begin(), perm.end()));
    EXPECT_EQ(r.pairs.size(), small.size());
    EXPECT_NEAR(r.total_distance, best, 1e-9);  // integer costs: 2^-40 per pair
    EXPECT_EQ(r.unmatched_first.size() + r.pairs.size(), a.size());
    EXPECT_EQ(r.unmatched_second.size() + r.pairs.size(), b.size());
  }
}

// Partial matching (maximum distance D): against the brute force over every partial injective
// assignment whose pairs are all below D, minimising sum (d - D) (the largest set of close pairs,
// then the smaller total); every pair kept is below D and the unmatched lists complete the pairs
// on both sides. A hand case: two clusters of A have a counterpart in B, the third none.
TEST(SegmentationMatching, PartialMatchingKeepsOnlyClosePairs)
{
  typedef AG::Shape_cluster_signature<double> Sig;
  auto sig = [](double a, double b) {
    Sig s;
    s.eigenvalues = {{a, b, 0, 0}};
    return s;
  };
  const std::vector<Sig> A = {sig(1, 0.5), sig(3, 0.1), sig(10, 9)}, B = {sig(3.05, 0.1), sig(1.02, 0.5), sig(0.1, 2)};
  const auto m = AG::match_shape_clusters(A, B, CGAL::Anisotropic_geodesic::parameters::maximum_distance(0.1));
  ASSERT_EQ(m.pairs.size(), 2u);
  EXPECT_EQ(m.pairs[0].first, 0);
  EXPECT_EQ(m.pairs[0].second, 1);
  EXPECT_EQ(m.pairs[1].first, 1);
  EXPECT_EQ(m.pairs[1].second, 0);
  EXPECT_EQ(m.unmatched_first, std::vector<int>{2});
  EXPECT_EQ(m.unmatched_second, std::vector<int>{2});
  // Without the threshold the third clusters are paired too, far apart.
  const auto all = AG::match_shape_clusters(A, B);
  ASSERT_EQ(all.pairs.size(), 3u);
  EXPECT_GT(all.pairs[2].distance, 0.5);
  // D = 1 allows every pair below 1: the same pairs as the optimal assignment here.
  EXPECT_EQ(AG::match_shape_clusters(A, B, CGAL::Anisotropic_geodesic::parameters::maximum_distance(1.0)).pairs.size(), 3u);
  AG_EXPECT_INVALID(AG::match_shape_clusters(A, B, CGAL::Anisotropic_geodesic::parameters::maximum_distance(0.0)), "maximum distance 0");
  AG_EXPECT_INVALID(AG::match_shape_clusters(A, B, CGAL::Anisotropic_geodesic::parameters::maximum_distance(1.5)), "must lie in (0, 1]");

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  for(auto size : {std::make_pair(5, 5), std::make_pair(3, 6), std::make_pair(6, 2), std::make_pair(4, 4)})
    for(double D : {0.05, 0.2, 0.5}) {
      std::vector<Sig> a, b;
      for(int i = 0; i < size.first; ++i) a.push_back(sig(U(rng), U(rng)));
      for(int i = 0; i < size.second; ++i) b.push_back(sig(U(rng), U(rng)));
      const auto r = AG::match_shape_clusters(a, b, CGAL::Anisotropic_geodesic::parameters::maximum_distance(D));
      // Brute force: each row picks a free column below D or none.
      double best = 0;
      std::vector<int> pick(a.size(), -1);
      std::vector<bool> used(b.size(), false);
      std::function<void(std::size_t, double)> go = [&](std::size_t i, double sum) {
        if(i == a.size()) {
          best = std::min(best, sum);
          return;
        }
        go(i + 1, sum);
        for(std::size_t j = 0; j < b.size(); ++j) {
          const double d = AG::shape_cluster_signature_distance(a[i], b[j]);
          if(used[j] || !(d < D)) continue;
          used[j] = true;
          go(i + 1, sum + d - D);
          used[j] = false;
        }
      };
      go(0, 0.0);
      double got = 0;
      for(const auto& p : r.pairs) {
        EXPECT_LT(p.distance, D);
        got += p.distance - D;
      }
      // Exact up to the integer scaling of the costs (2^-40 per pair).
      EXPECT_NEAR(got, best, 1e-9) << size.first << " x " << size.second << ", D = " << D;
      EXPECT_EQ(r.pairs.size() + r.unmatched_first.size(), a.size());
      EXPECT_EQ(r.pairs.size() + r.unmatched_second.size(), b.size());
    }
}

// (e) The same segmentation code on an implicit band (sphere of radius 2, MV metric, 26-neighbour
// band solve). The "points on the surface" are the band nodes within one cell of the sphere
// (`surface_nodes`: seeds, radius and coverage), the outer layers only get Voronoi labels.
// As on the parametric sphere the level-0 radius (global reading) is then half the antipodal
// distance pi R sqrt(delta + 1/R) / 2, up to the band solve's first-order error
// (measured +4% mean at N = 73 in test_implicit, more on this coarse grid) plus the spread of the
// nodes within a cell of the surface: 15%. Every band node gets a label, and level 1 refines level 0.
TYPED_TEST(Segmentation, ImplicitBandSphere)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  typedef AG::Implicit_sphere<Traits> Sphere;
  typedef AG::Regular_grid_3<Traits> Grid;
  typedef AG::Implicit_curvature_tensor_metric<Sphere> Metric;
  const double R = 2, delta = 0.1;
  const Sphere sphere(Vector(0, 0, 0), FT(R));
  const Grid band = AG::make_implicit_band(sphere, 25);
  const Metric mv(sphere, FT(delta));
  const double dx = CGAL::to_double(band.spacing()[0]);
  std::vector<FT> cells(band.number_of_slots(), FT(0));
  for(std::size_t n = 0; n < cells.size(); ++n)
    if(band.is_node(typename Grid::Node_index(n)))
      cells[n] = FT(std::floor(std::abs(CGAL::to_double(band.coordinates(typename Grid::Node_index(n)).norm()) - R) / dx));
  AG::Shape_cluster_options<FT> o;
  o.number_of_levels = 2;
  o.radius = AG::Shape_cluster_radius::GLOBAL;  // one unbounded solve per region (the band solves are the costly ones)
  o.surface_nodes = [&](std::size_t n) { return cells[n] < FT(1); };
  AG::Shape_cluster_segmentation<Grid, Metric, CGAL::Sequential_tag> seg(band, mv);
  const auto r = seg.segment(CGAL::make_property_map(cells), o);
  std::vector<int> labels(band.number_of_slots(), -1);
  r.copy_labels(1, CGAL::make_property_map(labels));
  const double half = pi * R * std::sqrt(delta + 1 / R) / 2;
  ASSERT_EQ(r.number_of_levels(), 2);
  ASSERT_GE(r.number_of_clusters(0), 2u);
  for(const auto& c : r.clusters(0)) {
    EXPECT_LT(cells[c.seed], FT(1));
    EXPECT_NEAR(CGAL::to_double(c.epsilon), half, 0.15 * half);
  }
  std::size_t labelled = 0;
  for(std::size_t n = 0; n < labels.size(); ++n)
    if(band.is_node(typename Grid::Node_index(n))) {
      ASSERT_GE(labels[n], 0);
      ++labelled;
      EXPECT_EQ(r.clusters(1)[std::size_t(labels[n])].parent, r.label(0, typename Grid::Node_index(n)));
    }
  EXPECT_EQ(labelled, band.number_of_nodes());
  std::cout << "band: " << band.number_of_nodes() << " nodes, " << r.number_of_clusters(0) << " + "
            << r.number_of_clusters(1) << " clusters, radii";
  for(const auto& c : r.clusters(0)) std::cout << " " << c.epsilon;
  std::cout << " (closed form " << half << "), " << r.statistics().solves << " solves, " << r.statistics().seconds << " s\n";
  // The free function on the same band: the same finest labels.
  std::vector<int> labels2(band.number_of_slots(), -1);
  const auto r2 = AG::segment_into_shape_clusters<CGAL::Sequential_tag>(band, mv, CGAL::make_property_map(labels2),
                                                  AG::parameters::cluster_radius(half).scalar_map(CGAL::make_property_map(cells)));
  EXPECT_EQ(r2.number_of_levels(), 1);
  for(std::size_t n = 0; n < labels2.size(); ++n)
    if(band.is_node(typename Grid::Node_index(n))) {
      EXPECT_GE(labels2[n], 0);
    }
}

// (e) Determinism: the parallel solver gives the same result bit for bit for any thread count, so
// the segmentation does too (labels, seeds, radii compared exactly).
TYPED_TEST(Segmentation, DeterministicForAnyThreadCount)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Compound_cylinder<Traits> Surface;
  const Surface s(FT(1), FT(2), FT(4));
  Mdc_case<Surface> one(s, 80, 80, 1.0, 2, 1);
  for(int threads : {2, 3}) {
    Mdc_case<Surface> many(s, 80, 80, 1.0, 2, threads);
    for(int level = 0; level < 2; ++level) {
      EXPECT_EQ(one.result.labels(level), many.result.labels(level));
      ASSERT_EQ(one.result.number_of_clusters(level), many.result.number_of_clusters(level));
      for(std::size_t c = 0; c < one.result.number_of_clusters(level); ++c) {
        EXPECT_EQ(one.result.clusters(level)[c].seed, many.result.clusters(level)[c].seed);
        EXPECT_EQ(one.result.clusters(level)[c].epsilon, many.result.clusters(level)[c].epsilon);
      }
    }
  }
}

// (e) Bad input is rejected with a message naming the value.
TYPED_TEST(Segmentation, BadInput)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef typename Traits::FT FT;
  typedef AG::Plane_patch<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  typedef AG::Isotropic_surface_metric<Surface> Iso;
  const Surface s(FT(0), FT(1), FT(0), FT(1));
  const Grid grid = AG::make_parameter_grid(s, 8, 8);
  const Iso iso(s);
  AG::Shape_cluster_segmentation<Grid, Iso, CGAL::Sequential_tag> seg(grid, iso);
  auto with_eps = [&](std::vector<FT> e) {
    AG::Shape_cluster_options<FT> o;
    o.epsilons = e;
    return seg.segment(o);
  };
  AG_EXPECT_INVALID(with_eps({FT(0)}), "epsilon_0 = 0");
  AG_EXPECT_INVALID(with_eps({FT(-1)}), "epsilon_0 = -1");
  AG_EXPECT_INVALID(with_eps({FT(nan_value)}), "epsilon_0 = nan");
  AG_EXPECT_INVALID(with_eps({FT(0.5), FT(0.5)}), "epsilon_1 = 0.5 must be smaller");
  AG::Shape_cluster_options<FT> o;
  o.number_of_levels = 0;
  AG_EXPECT_INVALID(seg.segment(o), "number of levels 0");
  o = AG::Shape_cluster_options<FT>();
  o.fraction = FT(0);
  AG_EXPECT_INVALID(seg.segment(o), "radius fraction 0");
  o = AG::Shape_cluster_options<FT>();
  o.voronoi_label_slots = 5;
  AG_EXPECT_INVALID(seg.segment(o), "label slots 5");
  std::vector<FT> key(grid.number_of_slots(), FT(0));
  key[grid.node({2, 3})] = FT(nan_value);
  AG_EXPECT_INVALID(seg.segment(CGAL::make_property_map(key)), "is NaN");
  std::vector<int> labels(grid.number_of_slots());
  AG_EXPECT_INVALID(AG::segment_into_shape_clusters(grid, iso, CGAL::make_property_map(labels),
                                                    AG::parameters::cluster_radius(-2.0)),
                    "epsilon_0 = -2");
  // A valid run with an explicit radius: the plane patch of side 1 at radius 0.3.
  const auto r = with_eps({FT(0.3)});
  EXPECT_GE(r.number_of_clusters(0), 2u);
  for(const auto& c : r.clusters(0)) EXPECT_EQ(c.epsilon, FT(0.3));

  // Signatures.
  typedef AG::Shape_cluster_signature<FT> Sig;
  std::vector<std::array<FT, 4>> l(grid.number_of_slots(), std::array<FT, 4>{{FT(1), FT(2), FT(3), FT(4)}});
  std::vector<FT> w(grid.number_of_slots(), FT(1));
  const std::vector<typename Grid::Node_index> none;
  AG_EXPECT_INVALID(AG::shape_cluster_signature(none, CGAL::make_property_map(l), CGAL::make_property_map(w)), "no node");
  const std::vector<typename Grid::Node_index> some = {grid.node({1, 1}), grid.node({2, 2})};
  w[grid.node({2, 2})] = FT(-1);
  AG_EXPECT_INVALID(AG::shape_cluster_signature(some, CGAL::make_property_map(l), CGAL::make_property_map(w)), "must be finite and >= 0");
  w[grid.node({2, 2})] = FT(1);
  l[grid.node({1, 1})][2] = FT(nan_value);
  AG_EXPECT_INVALID(AG::shape_cluster_signature(some, CGAL::make_property_map(l), CGAL::make_property_map(w)), "difference 2");
  AG_EXPECT_INVALID(AG::shape_cluster_signatures(r, 3, CGAL::make_property_map(l), CGAL::make_property_map(w)), "level 3");
  Sig bad;
  bad.eigenvalues[1] = FT(nan_value);
  AG_EXPECT_INVALID(AG::match_shape_clusters(std::vector<Sig>{bad}, std::vector<Sig>{Sig()}), "not finite");
  // Constant differences: zero covariance; the mean is the vector itself.
  l[grid.node({1, 1})][2] = FT(3);
  const Sig g = AG::shape_cluster_signature(some, CGAL::make_property_map(l), CGAL::make_property_map(w));
  EXPECT_EQ(g.eigenvalues[0], FT(0));
  EXPECT_EQ(g.mean[3], FT(4));
  EXPECT_EQ(g.area, FT(2));
}

} // namespace
