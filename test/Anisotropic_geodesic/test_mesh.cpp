// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the native mesh domain: Triangle_mesh_domain, its Hopf-Lax update, the mesh
// curvature metrics and the free function.
//  (a) isotropic distances against CGAL's exact Surface_mesh_shortest_path, side by side with
//      CGAL's Heat_method_3, on an icosphere, a torus grid mesh and (if present) cactus.off;
//  (b) the sphere with the curvature metric MC: closed form R * angle * sqrt(delta + 1/R)
//      (reference_cases.json, closed_form_distances.sphere), observed order over 3 levels; the
//      torus with MC against the parametric solver on a fine grid, observed order;
//  (c) bad meshes rejected with the element named; two components;
//  (d) the same values for Sequential_tag and Parallel_tag;
//  (e) paths traced face to face: straight on a plane (isotropic), the helix on a cylinder (MC)
//      with its observed order, AG length against the distance, an unreached target;
//  (f) geometry images of a mesh sampled from a Gaussian bump: curvatures and MC distances
//      against the analytic height field, errors falling under refinement; non-disk meshes.
// Every numeric comparison states beside it why its tolerance is what it is.

// The umbrella header is not included: it carries headers of work in progress elsewhere.
#include <CGAL/Anisotropic_geodesic/Metric/Constant_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Triangle_mesh_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/compute_anisotropic_geodesic_distances_on_mesh.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path_on_mesh.h>
#include <CGAL/Anisotropic_geodesic/Domain/Geometry_image_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Height_field_surface.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <boost/property_map/function_property_map.hpp>

#include <gmock/gmock.h>
#include "heat_method_reference.h"

#include <gtest/gtest.h>
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;
const double pi = 3.14159265358979323846;
const double inf = std::numeric_limits<double>::infinity();

template <class K>
using Mesh = CGAL::Surface_mesh<typename K::Point_3>;

// Icosahedron, Loop-subdivided `levels` times, vertices projected to the sphere of radius R.
template <class K>
Mesh<K> icosphere(int levels, double R)
{
  Mesh<K> m;
  CGAL::make_icosahedron(m, typename K::Point_3(0, 0, 0), 1.0);
  if(levels > 0) CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
  for(auto v : m.vertices()) {
    const auto& p = m.point(v);
    const double r = std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()));
    m.point(v) = typename K::Point_3(R * p.x() / r, R * p.y() / r, R * p.z() / r);
  }
  return m;
}

// Torus (R, r) sampled on an nu x nv periodic grid, each quad split along a diagonal.
template <class K>
Mesh<K> torus(int nu, int nv, double R, double r)
{
  Mesh<K> m;
  std::vector<typename Mesh<K>::Vertex_index> id(std::size_t(nu) * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      id[std::size_t(i) * nv + j] = m.add_vertex(
          typename K::Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  auto at = [&](int i, int j) { return id[std::size_t((i + nu) % nu) * nv + (j + nv) % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

struct Error_stats
{
  double mean = 0, max = 0;
  std::size_t count = 0;
};

// Relative errors against `exact` over the vertices at least `min_distance` from the source
// (near the source relative errors measure the source treatment, not the scheme).
template <class Mesh_, class Values>
Error_stats relative_errors(const Mesh_& m, const Values& approx, const Values& exact, double min_distance)
{
  Error_stats s;
  for(auto v : m.vertices()) {
    const double e = exact[v.idx()];
    if(!(e >= min_distance)) continue;
    const double r = std::abs(approx[v.idx()] - e) / e;
    s.mean += r;
    s.max = (std::max)(s.max, r);
    ++s.count;
  }
  if(s.count) s.mean /= double(s.count);
  return s;
}

template <class K>
double mean_edge_length(const Mesh<K>& m)
{
  double s = 0;
  for(auto e : m.edges()) s += std::sqrt(CGAL::to_double(CGAL::squared_distance(m.point(m.source(m.halfedge(e))),
                                                                                 m.point(m.target(m.halfedge(e))))));
  return s / double(m.number_of_edges());
}

// FIM distances from vertex `src`; with `ball` > 0 the vertices within Euclidean distance `ball`
// of the source get their straight-line distance (the solver's point-source initialisation).
template <class K, class Tag = CGAL::Sequential_tag>
std::vector<double> fim_isotropic(const Mesh<K>& m, typename Mesh<K>::Vertex_index src, double ball = 0)
{
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  Domain d(m);
  AG::Isotropic_mesh_metric<typename Domain::Traits> iso;
  std::vector<double> out(m.number_of_vertices(), inf);
  AG::Fast_iterative_method<Domain, AG::Isotropic_mesh_metric<typename Domain::Traits>, Tag> fim(d, iso);
  AG::Fim_options<double> o;
  if(ball > 0) {
    o.initialization_radius = ball;
    fim.add_source(d.coordinates(d.node(src)));
  } else {
    fim.add_source_node(d.node(src));
  }
  auto f = fim.solve(o);
  for(auto v : m.vertices()) out[v.idx()] = f.value(d.node(v));
  return out;
}

template <class K>
std::vector<double> exact_distances(const Mesh<K>& m, typename Mesh<K>::Vertex_index src)
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh<K>> SP_traits;
  CGAL::Surface_mesh_shortest_path<SP_traits> sp(m);
  sp.add_source_point(src);
  sp.build_sequence_tree();
  std::vector<double> out(m.number_of_vertices());
  for(auto v : m.vertices()) out[v.idx()] = CGAL::to_double(sp.shortest_distance_to_source_points(v).first);
  return out;
}

template <class K>
std::vector<double> heat_distances(const Mesh<K>& m, typename Mesh<K>::Vertex_index src)
{
  return ag_test::heat_method_distances<K>(m, src);
}

template <class K>
void compare_isotropic(const std::string& name, const Mesh<K>& m, typename Mesh<K>::Vertex_index src,
                       double bound_mean, double bound_max)
{
  const double h = mean_edge_length<K>(m);
  const std::vector<double> exact = exact_distances<K>(m, src);
  const std::vector<double> fim0 = fim_isotropic<K>(m, src);
  // The source ball: straight-line distances are exact to a relative (r k)^2 / 24 for curvature
  // k, so the radius is 4 edges, at most 1 / |k|max (4% at its border, less than the error the
  // scheme accumulates from a single-vertex source over those 4 edges, measured).
  double ball = 4 * h, kmax = 0;
  {
    AG::Triangle_mesh_domain<Mesh<K>> d(m);
    const auto c = AG::compute_mesh_principal_curvatures(d)[d.node(src)];
    kmax = (std::max)(std::abs(c.k1), std::abs(c.k2));
    ball = (std::min)(ball, 1 / kmax);
  }
  const std::vector<double> fim = fim_isotropic<K>(m, src, ball);
  const std::vector<double> heat = heat_distances<K>(m, src);
  const Error_stats ef0 = relative_errors(m, fim0, exact, 3 * h);
  const Error_stats ef = relative_errors(m, fim, exact, 3 * h);
  const Error_stats eh = relative_errors(m, heat, exact, 3 * h);
  std::printf("[mesh] %-10s %6zu vertices, h = %.4f: relative error vs exact geodesics (d >= 3h, %zu vertices): "
              "FIM (vertex source) mean %.3e max %.3e | FIM (ball %.1fh) mean %.3e max %.3e | "
              "heat method mean %.3e max %.3e (|k|max at the source %.2f)\n",
              name.c_str(), std::size_t(m.number_of_vertices()), h, ef.count, ef0.mean, ef0.max, ball / h, ef.mean, ef.max,
              eh.mean, eh.max, kmax);
  ASSERT_GT(ef.count, std::size_t(0));
  EXPECT_LE(ef.mean, eh.mean) << name << ": the FIM must be at least as accurate as the heat method (mean)";
  EXPECT_LT(ef.mean, bound_mean) << name;
  EXPECT_LT(ef.max, bound_max) << name;
}

template <class K>
class Mesh_test : public ::testing::Test
{};
typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(Mesh_test, Kernels);

// ------------------------------------------------------------------ (a) isotropic vs exact

TYPED_TEST(Mesh_test, IsotropicAgainstExactGeodesicsAndHeatMethod)
{
  typedef TypeParam K;
  // Bounds: about twice the measured figures (printed): the scheme is first order, so these
  // catch a loss of accuracy of the order of the error itself, not rounding changes.
  {
    Mesh<K> m = icosphere<K>(4, 1.0);  // measured: mean 0.5%, max 1.3%
    compare_isotropic<K>("icosphere", m, *m.vertices().begin(), 0.01, 0.03);
  }
  {
    Mesh<K> m = torus<K>(96, 36, 2.0, 0.7);  // measured: mean 0.9%, max 2.9%
    compare_isotropic<K>("torus", m, *m.vertices().begin(), 0.02, 0.06);
  }
  const std::string cactus = std::string(AG_SOURCE_DIR) + "/data/cache/meshes/cactus.off";
  Mesh<K> m;
  if(!std::ifstream(cactus) || !CGAL::IO::read_polygon_mesh(cactus, m)) {
    std::printf("[mesh] %s absent: real-mesh comparison skipped (run scripts/fetch_data.sh; the file is "
                "CGAL's data/meshes/cactus.off)\n", cactus.c_str());
    return;
  }
  compare_isotropic<K>("cactus", m, *m.vertices().begin(), 0.05, 0.2);  // measured: mean 2.8%, max 9.9%
}

// ------------------------------------------------------------------ (b) sphere with MC

// The vertex of `m` nearest to the direction (theta, phi).
template <class K>
typename Mesh<K>::Vertex_index nearest_vertex(const Mesh<K>& m, double theta, double phi)
{
  const double x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi), z = std::cos(theta);
  typename Mesh<K>::Vertex_index best;
  double bd = inf;
  for(auto v : m.vertices()) {
    const auto& p = m.point(v);
    const double r = std::sqrt(CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()));
    const double d = 1 - (CGAL::to_double(p.x()) * x + CGAL::to_double(p.y()) * y + CGAL::to_double(p.z()) * z) / r;
    if(d < bd) { bd = d; best = v; }
  }
  return best;
}

template <class K>
double central_angle(const Mesh<K>& m, typename Mesh<K>::Vertex_index a, typename Mesh<K>::Vertex_index b)
{
  const auto& p = m.point(a);
  const auto& q = m.point(b);
  const double pq = CGAL::to_double(p.x() * q.x() + p.y() * q.y() + p.z() * q.z());
  const double pp = CGAL::to_double(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
  const double qq = CGAL::to_double(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  return std::acos((std::max)(-1.0, (std::min)(1.0, pq / std::sqrt(pp * qq))));
}

TYPED_TEST(Mesh_test, SphereCurvatureMetricConvergesToClosedForm)
{
  typedef TypeParam K;
  AG_REQUIRE_REFERENCE();
  const auto& sph = ref.at("closed_form_distances").at("sphere");
  const double R = sph.at("R").get<double>(), delta = sph.at("delta").get<double>();
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  // Per level: the largest relative error over the reference pairs (source and target snapped
  // to the nearest vertices, the closed form evaluated at the snapped vertices' angle).
  std::vector<double> errors, hs;
  for(int level = 3; level <= 5; ++level) {
    Mesh<K> m = icosphere<K>(level, R);
    Domain d(m);
    // Curvatures: jet fits of points on the exact sphere; the quadratic fit's error is O(h^2).
    const auto curv = AG::compute_mesh_principal_curvatures(d);
    double kerr = 0;
    for(const auto& c : curv) kerr = (std::max)({kerr, std::abs(c.k1 * R - 1), std::abs(c.k2 * R - 1)});
    // 642 vertices: h/R ~ 0.08, so a few percent; the normal orientation makes k positive.
    EXPECT_LT(kerr, 0.05) << "level " << level;
    AG::Mesh_curvature_tensor_metric<Domain> mc(curv, delta);
    double worst = 0;
    for(const auto& pair : sph.at("pairs")) {
      const auto a = nearest_vertex<K>(m, pair.at("from_theta_phi")[0].get<double>(), pair.at("from_theta_phi")[1].get<double>());
      const auto b = nearest_vertex<K>(m, pair.at("to_theta_phi")[0].get<double>(), pair.at("to_theta_phi")[1].get<double>());
      // The closed form of the JSON at its own angle reproduces its value (10 digits).
      const double angle_ref = pair.at("central_angle").get<double>();
      EXPECT_NEAR(R * angle_ref * std::sqrt(delta + 1 / R), pair.at("AG_MC").get<double>(), 1e-8);
      const double exact = R * central_angle<K>(m, a, b) * std::sqrt(delta + 1 / R);
      AG::Fast_iterative_method<Domain, AG::Mesh_curvature_tensor_metric<Domain>, CGAL::Sequential_tag> fim(d, mc);
      fim.add_source_node(d.node(a));
      const auto f = fim.solve();
      worst = (std::max)(worst, std::abs(f.value(d.node(b)) - exact) / exact);
    }
    errors.push_back(worst);
    hs.push_back(mean_edge_length<K>(m));
  }
  const double order1 = std::log(errors[0] / errors[1]) / std::log(hs[0] / hs[1]);
  const double order2 = std::log(errors[1] / errors[2]) / std::log(hs[1] / hs[2]);
  std::printf("[mesh] sphere MC, max relative error over the pairs: %.3e %.3e %.3e (h = %.4f %.4f %.4f), "
              "observed orders %.2f %.2f\n", errors[0], errors[1], errors[2], hs[0], hs[1], hs[2], order1, order2);
  // A first-order scheme from a single-vertex source: the error falls like h log(1/h) (method
  // notes, section 5: observed orders about 0.7); 0.5 leaves room for the snapping of the
  // pairs to vertices, and the finest level must be within 2% (about 100 vertices per unit angle).
  EXPECT_GT(order1, 0.5);
  EXPECT_GT(order2, 0.5);
  EXPECT_LT(errors[2], 0.02);
}

// The torus (R = 2, r = 1) with MC (delta = 0.1): the mesh solver against the parametric solver
// (exact curvatures, parameter-domain tensor, 16-neighbour stencil) on a 768 x 384 grid whose
// nodes include every mesh vertex. The two discretize the same metric (parameterization
// invariance, paper section 4.1), so their difference is the mesh scheme's error plus the fine
// grid's (about 0.1%, a sixteenth of the coarsest mesh's spacing). Targets on the outer and inner
// equators and on the top circle.
TYPED_TEST(Mesh_test, TorusCurvatureMetricApproachesTheParametricSolver)
{
  typedef TypeParam K;
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Torus<Traits> Surface;
  typedef AG::Regular_grid<Traits, 2> Grid;
  const double R = 2, r = 1, delta = 0.1;
  const Surface surface(R, r);
  const Grid grid = AG::make_parameter_grid(surface, 768, 384);
  const AG::Curvature_tensor_metric<Surface> pmc(surface, delta);
  AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<Surface>, CGAL::Parallel_if_available_tag> pfim(grid, pmc);
  pfim.add_source_node(grid.node({0, 0}));
  const auto pf = pfim.solve();
  // Targets as fractions (i / 8 of the u turn, j / 8 of the v turn).
  const int targets[4][2] = {{2, 0}, {4, 4}, {1, 2}, {6, 3}};
  std::vector<double> errors, hs;
  for(int nu : {48, 96, 192}) {
    const int nv = nu / 2;
    Mesh<K> m = torus<K>(nu, nv, R, r);
    const Domain d(m);
    const AG::Mesh_curvature_tensor_metric<Domain> mc(d, delta);
    AG::Fast_iterative_method<Domain, AG::Mesh_curvature_tensor_metric<Domain>, CGAL::Parallel_if_available_tag> fim(d, mc);
    auto vertex = [&](int i, int j) { return typename Mesh<K>::Vertex_index(std::uint32_t(i * nv + j)); };
    fim.add_source_node(d.node(vertex(0, 0)));
    const auto f = fim.solve();
    double worst = 0;
    for(const auto& t : targets) {
      const int i = t[0] * nu / 8, j = t[1] * nv / 8;
      // The mesh vertex is the surface point of the grid node (same parameterization).
      const auto gn = grid.node({i * 768 / nu, j * 384 / nv});
      const auto S = surface.jet(grid.coordinates(gn)[0], grid.coordinates(gn)[1]).S;
      const auto& q = m.point(vertex(i, j));
      ASSERT_NEAR(CGAL::to_double(q.x()), CGAL::to_double(S[0]), 1e-12);
      ASSERT_NEAR(CGAL::to_double(q.z()), CGAL::to_double(S[2]), 1e-12);
      const double g = CGAL::to_double(pf.value(gn));
      worst = (std::max)(worst, std::abs(CGAL::to_double(f.value(d.node(vertex(i, j)))) - g) / g);
    }
    errors.push_back(worst);
    hs.push_back(2 * pi * R / nu);
  }
  const double order = std::log(errors[0] / errors[2]) / std::log(hs[0] / hs[2]);
  std::printf("[mesh] torus MC against the parametric solver: max relative difference %.3e %.3e %.3e, "
              "observed order %.2f\n", errors[0], errors[1], errors[2], order);
  // First order from a single-vertex source (h log(1/h), method notes section 5): the difference
  // falls at each refinement with an order of at least 0.5 over the three levels, and the finest
  // mesh (192 x 96) is within 2%.
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_GT(order, 0.5);
  EXPECT_LT(errors[2], 0.02);
}

// ------------------------------------------------------------------ (c) bad meshes

TYPED_TEST(Mesh_test, BadMeshesAreRejectedWithTheElementNamed)
{
  typedef TypeParam K;
  typedef typename K::Point_3 P;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  {
    Mesh<K> m;
    auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(1, 1, 0)),
         e = m.add_vertex(P(0, 1, 0));
    m.add_face(a, b, c, e);
    AG_EXPECT_INVALID(Domain(m), "face 0 has 4 vertices");
  }
  {
    Mesh<K> m;
    auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(0, 1, 0));
    m.add_face(a, b, c);
    m.add_vertex(P(5, 5, 5));
    AG_EXPECT_INVALID(Domain(m), "vertex 3 is isolated");
  }
  {
    Mesh<K> m;
    auto a = m.add_vertex(P(0, 0, 0)), b = m.add_vertex(P(1, 0, 0)), c = m.add_vertex(P(2, 0, 0)),
         e = m.add_vertex(P(0, 1, 0));
    m.add_face(a, b, e);
    m.add_face(b, c, e);
    m.add_face(a, c, b);  // collinear
    AG_EXPECT_INVALID(Domain(m), "face 2 is degenerate");
  }
  {
    // Two triangles that share only vertex 0.
    Mesh<K> m;
    auto o = m.add_vertex(P(0, 0, 0));
    auto a = m.add_vertex(P(1, 0, 0)), b = m.add_vertex(P(0, 1, 0));
    auto c = m.add_vertex(P(-1, 0, 0.5)), e = m.add_vertex(P(0, -1, 0.5));
    ASSERT_NE(m.add_face(o, a, b), Mesh<K>::null_face());
    ASSERT_NE(m.add_face(o, c, e), Mesh<K>::null_face());
    AG_EXPECT_INVALID(Domain(m), "vertex 0 is non-manifold");
  }
  {
    // A fan of 40 triangles: valence 40 > 32, rejected by the update (the domain accepts it).
    Mesh<K> m;
    auto o = m.add_vertex(P(0, 0, 1));
    std::vector<typename Mesh<K>::Vertex_index> r;
    for(int i = 0; i < 40; ++i) r.push_back(m.add_vertex(P(std::cos(2 * pi * i / 40), std::sin(2 * pi * i / 40), 0)));
    for(int i = 0; i < 40; ++i) m.add_face(o, r[i], r[(i + 1) % 40]);
    Domain d(m);
    AG::Isotropic_mesh_metric<typename Domain::Traits> iso;
    AG_EXPECT_INVALID((AG::Fast_iterative_method<Domain, AG::Isotropic_mesh_metric<typename Domain::Traits>>(d, iso)),
                      "vertex 0 (0, 0, 1) has 40 neighbours");
  }
  {
    // A user tensor that is not positive definite at one vertex.
    Mesh<K> m = icosphere<K>(1, 1.0);
    Domain d(m);
    typedef Eigen::Matrix<double, 3, 3> M3;
    std::vector<M3> t(m.number_of_vertices(), M3::Identity());
    t[5](2, 2) = -1;
    auto map = boost::make_function_property_map<typename Mesh<K>::Vertex_index>(
        [&](typename Mesh<K>::Vertex_index v) { return t[v.idx()]; });
    typedef AG::Mesh_vertex_tensor_metric<Domain, decltype(map)> User;
    User user(d, map);
    AG_EXPECT_INVALID((AG::Fast_iterative_method<Domain, User>(d, user)), "vertex 5 ");
  }
}

TYPED_TEST(Mesh_test, SeveralComponentsLeaveTheOthersUnreached)
{
  typedef TypeParam K;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  Mesh<K> m = icosphere<K>(3, 1.0);
  Mesh<K> other = icosphere<K>(2, 0.5);
  for(auto v : other.vertices()) {
    const auto& p = other.point(v);
    other.point(v) = typename K::Point_3(p.x() + 3, p.y(), p.z());
  }
  CGAL::copy_face_graph(other, m);
  Domain d(m);
  AG::Isotropic_mesh_metric<typename Domain::Traits> iso;
  auto dist = m.template add_property_map<typename Mesh<K>::Vertex_index, double>("v:d", -1).first;
  std::vector<typename Mesh<K>::Vertex_index> src{*m.vertices().begin()};
  const auto f = AG::compute_anisotropic_geodesic_distances_on_mesh<CGAL::Sequential_tag>(d, iso, src, dist);
  EXPECT_TRUE(f.statistics().converged);
  EXPECT_EQ(f.statistics().reached_nodes, std::size_t(642));  // the first sphere only
  std::size_t unreached = 0;
  for(auto v : m.vertices()) {
    EXPECT_EQ(dist[v], f.value(d.node(v)));  // the map holds the field's values
    if(std::isinf(dist[v])) ++unreached;
  }
  EXPECT_EQ(unreached, std::size_t(162));
}

// ------------------------------------------------------------------ (d) threads, interpolation

TYPED_TEST(Mesh_test, ThreadCountDoesNotChangeTheValues)
{
  typedef TypeParam K;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  Mesh<K> m = icosphere<K>(5, 2.0);
  Domain d(m);
  AG::Mesh_curvature_tensor_metric<Domain> mc(d, 0.1);
  AG::Fast_iterative_method<Domain, AG::Mesh_curvature_tensor_metric<Domain>, CGAL::Sequential_tag> seq(d, mc);
  AG::Fast_iterative_method<Domain, AG::Mesh_curvature_tensor_metric<Domain>, CGAL::Parallel_tag> par(d, mc);
  for(int s = 0; s < 3; ++s) {
    const auto p = d.coordinates(typename Domain::Node_index(1000 * s + 7));
    seq.add_source(p, s);
    par.add_source(p, s);
  }
  AG::Fim_options<double> o;
  o.number_of_threads = 2;
  const auto a = seq.solve(o);
  const auto b = par.solve(o);
  EXPECT_EQ(a.statistics().reached_nodes, d.number_of_nodes());
  // The solver's result is a pure function of the state at each iteration: identical bits.
  EXPECT_EQ(a.values(), b.values());
  EXPECT_EQ(a.labels(), b.labels());
}

TYPED_TEST(Mesh_test, InterpolationReproducesLinearFunctions)
{
  typedef TypeParam K;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  Mesh<K> m = torus<K>(24, 12, 2.0, 0.7);
  Domain d(m);
  // A linear function of the position is reproduced exactly by barycentric interpolation on a
  // face, and its gradient is the tangential part of (1, 2, 3) in the face's plane.
  const Eigen::Vector3d c(1, 2, 3);
  std::vector<double> values(d.number_of_slots(), inf);
  for(std::uint32_t n = 0; n < d.number_of_nodes(); ++n) values[n] = c.dot(d.coordinates(n));
  AG::Distance_field<Domain> f(d, values, std::vector<std::int32_t>(d.number_of_slots(), 0), AG::Fim_statistics());
  for(auto face : m.faces()) {
    auto h = m.halfedge(face);
    const Eigen::Vector3d x0 = d.coordinates(d.node(m.source(h))), x1 = d.coordinates(d.node(m.target(h))),
                          x2 = d.coordinates(d.node(m.target(m.next(h))));
    const Eigen::Vector3d p = 0.2 * x0 + 0.3 * x1 + 0.5 * x2, nrm = (x1 - x0).cross(x2 - x0).normalized();
    double v;
    Eigen::Vector3d g;
    ASSERT_TRUE(f.interpolate(p, v, g));
    EXPECT_NEAR(v, c.dot(p), 1e-12);  // rounding only
    EXPECT_LT((g - (c - nrm * nrm.dot(c))).norm(), 1e-10);
  }
  EXPECT_FALSE(d.contains(Eigen::Vector3d(0, 0, 0)));  // the torus's hole
  double v;
  Eigen::Vector3d g;
  EXPECT_FALSE(f.interpolate(Eigen::Vector3d(0, 0, 5), v, g));
}


// ------------------------------------------------------------------ (e) paths

// The unit square [0, 1]^2 in the plane z = 0, n x n quads, diagonals alternating (so that no
// direction is favoured).
template <class K>
Mesh<K> planar_grid(int n)
{
  Mesh<K> m;
  std::vector<typename Mesh<K>::Vertex_index> id;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) id.push_back(m.add_vertex(typename K::Point_3(double(i) / n, double(j) / n, 0)));
  auto at = [&](int i, int j) { return id[std::size_t(j) * (n + 1) + i]; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      if((i + j) % 2 == 0) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return m;
}

// The cylinder of radius r around z, nu vertices around, z in [z0, z0 + (nz - 1) dz].
template <class K>
Mesh<K> cylinder(int nu, int nz, double r, double z0, double dz)
{
  Mesh<K> m;
  std::vector<typename Mesh<K>::Vertex_index> id;
  for(int j = 0; j < nz; ++j)
    for(int i = 0; i < nu; ++i) {
      const double t = 2 * pi * i / nu;
      id.push_back(m.add_vertex(typename K::Point_3(r * std::cos(t), r * std::sin(t), z0 + j * dz)));
    }
  auto at = [&](int i, int j) { return id[std::size_t(j) * nu + (i + nu) % nu]; };
  for(int j = 0; j + 1 < nz; ++j)
    for(int i = 0; i < nu; ++i) {
      if((i + j) % 2 == 0) {
        m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return m;
}

template <class K>
typename Mesh<K>::Vertex_index nearest_vertex_to(const Mesh<K>& m, const Eigen::Vector3d& p)
{
  typename Mesh<K>::Vertex_index best;
  double bd = inf;
  for(auto v : m.vertices()) {
    const auto& q = m.point(v);
    const double d = (Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())) - p).norm();
    if(d < bd) { bd = d; best = v; }
  }
  return best;
}

// Distance from p to the segment [a, b].
double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double t = (std::max)(0.0, (std::min)(1.0, (p - a).dot(b - a) / (b - a).squaredNorm()));
  return (p - a - t * (b - a)).norm();
}

TYPED_TEST(Mesh_test, PathOnAPlaneIsTheStraightSegment)
{
  typedef TypeParam K;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Isotropic_mesh_metric<typename Domain::Traits> Iso;
  std::vector<double> errors, hs;
  for(int n : {20, 40, 80}) {
    Mesh<K> m = planar_grid<K>(n);
    Domain d(m);
    Iso iso;
    const Eigen::Vector3d s = d.coordinates(d.node(nearest_vertex_to<K>(m, Eigen::Vector3d(0.15, 0.2, 0))));
    const Eigen::Vector3d t(0.83, 0.71, 0);  // inside a face, off the grid lines
    AG::Fast_iterative_method<Domain, Iso, CGAL::Sequential_tag> fim(d, iso);
    fim.add_source(s);
    AG::Fim_options<double> o;
    o.initialization_radius = 3.0 / n;  // exact distances in a ball: removes the log(1/h) source error
    const auto f = fim.solve(o);
    std::vector<Eigen::Vector3d> path;
    const auto r = AG::trace_anisotropic_geodesic_path_on_mesh(f, iso, std::vector<Eigen::Vector3d>{s}, t,
                                                               std::back_inserter(path));
    ASSERT_TRUE(r.reached) << r.reason;
    EXPECT_EQ(r.source_index, 0);
    EXPECT_EQ(path.front(), t);
    EXPECT_EQ(path.back(), s);
    EXPECT_EQ(r.number_of_points, path.size());
    double dev = 0;
    for(const auto& p : path) {
      EXPECT_NEAR(p[2], 0.0, 1e-15);  // on the plane: every point is a barycentric combination
      dev = (std::max)(dev, distance_to_segment(p, s, t));
    }
    const double exact = (t - s).norm();
    std::printf("[mesh] plane path n = %d: %zu points, %zu discrete steps, max deviation from the segment %.3e "
                "(h = %.4f), 3D length %.6f, AG length %.6f, g(target) %.6f, exact %.6f\n", n, path.size(),
                r.number_of_discrete_steps, dev, 1.0 / n, r.coordinate_length, r.ag_length, r.g_target, exact);
    // Isotropic metric: the AG length is the 3D length (same quadrature of a constant tensor).
    EXPECT_NEAR(r.ag_length, r.coordinate_length, 1e-12);
    // A polyline between the true endpoints is at least as long as the segment; it exceeds it by
    // the square of its angular deviation, O(h^2) on a first-order field.
    EXPECT_GE(r.coordinate_length, exact * (1 - 1e-12));
    EXPECT_LT(r.coordinate_length, exact * (1 + 0.01));
    // The path's own cost against the field at the target: both carry the scheme's O(h) error.
    EXPECT_LT(std::abs(r.ag_length - r.g_target) / exact, 0.02);
    errors.push_back(dev);
    hs.push_back(1.0 / n);
  }
  const double order = std::log(errors[0] / errors[2]) / std::log(hs[0] / hs[2]);
  std::printf("[mesh] plane path deviation %.3e %.3e %.3e, observed order %.2f\n", errors[0], errors[1], errors[2],
              order);
  // The path follows the gradient of the piecewise-linear interpolant of a first-order field,
  // whose direction is off by 2-5% on these grids and converges slowly (measured separately at
  // points of the segment: 3-6% at n = 20 and 40, 2.5-4% at 80, 1-2.7% at 160); the path
  // deviates accordingly (measured 1.7e-2, 1.9e-2, 1.1e-2 for a path of length 0.85). The bounds:
  // the finest path within 2% of the length of the segment, and closer than the coarsest.
  EXPECT_LT(errors[2], 0.02 * (Eigen::Vector3d(0.83, 0.71, 0) - Eigen::Vector3d(0.15, 0.2, 0)).norm());
  EXPECT_LT(errors[2], 0.8 * errors[0]);
}

TYPED_TEST(Mesh_test, PathOnACylinderWithTheCurvatureMetricApproachesTheHelix)
{
  typedef TypeParam K;
  AG_REQUIRE_REFERENCE();
  const auto& cyl = ref.at("closed_form_distances").at("cylinder");
  const double r = cyl.at("r").get<double>(), delta = cyl.at("delta").get<double>();
  const auto& pair = cyl.at("pairs")[0];  // (0, 0) -> (pi / 2, 1)
  const double th1 = pair.at("to_theta_z")[0].get<double>(), z1 = pair.at("to_theta_z")[1].get<double>();
  const double ag_exact = pair.at("AG_MC").get<double>();
  ASSERT_NEAR(th1, pi / 2, 1e-9);
  ASSERT_NEAR(z1, 1.0, 1e-12);
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Mesh_curvature_tensor_metric<Domain> MC;
  std::vector<double> errors, hs, ag_errors;
  for(int nu : {48, 96, 192}) {
    // nu / 4 steps to theta = pi / 2; z nodes at multiples of dz = 8 / nu, so z = 0 and z = 1 are nodes.
    const double dz = 8.0 / nu;
    const int k0 = nu / 16;  // z = 0.5 / dz
    Mesh<K> m = cylinder<K>(nu, 4 * k0 + 1, r, -0.5, dz);
    Domain d(m);
    MC mc(d, delta);
    const Eigen::Vector3d s(r, 0, 0), t(0, r, 1);
    AG::Fast_iterative_method<Domain, MC, CGAL::Sequential_tag> fim(d, mc);
    fim.add_source_node(d.node(nearest_vertex_to<K>(m, s)));
    const auto f = fim.solve();
    std::vector<Eigen::Vector3d> path;
    const auto res = AG::trace_anisotropic_geodesic_path_on_mesh(f, mc, std::vector<Eigen::Vector3d>{s}, t,
                                                                 std::back_inserter(path));
    ASSERT_TRUE(res.reached) << res.reason;
    // The helix, unrolled: (r theta, z) runs straight from (0, 0) to (r pi / 2, 1).
    const Eigen::Vector3d a(0, 0, 0), b(r * pi / 2, 1, 0);
    double dev = 0;
    for(const auto& p : path) {
      const Eigen::Vector3d q(r * std::atan2(p[1], p[0]), p[2], 0);
      dev = (std::max)(dev, distance_to_segment(q, a, b));
    }
    const double h = 2 * pi * r / nu;
    std::printf("[mesh] cylinder MC path nu = %d: %zu points, %zu discrete steps, max deviation from the helix %.3e "
                "(h = %.4f), AG length %.6f, g(target) %.6f, exact %.6f\n", nu, path.size(),
                res.number_of_discrete_steps, dev, h, res.ag_length, res.g_target, ag_exact);
    errors.push_back(dev);
    hs.push_back(h);
    ag_errors.push_back(std::abs(res.ag_length - ag_exact) / ag_exact);
    // The path's own cost against the field at the target, within the scheme's error (the field
    // itself is within a few percent of the closed form at these resolutions).
    EXPECT_LT(std::abs(res.ag_length - res.g_target) / res.g_target, 0.03) << "nu = " << nu;
  }
  const double order1 = std::log(errors[0] / errors[1]) / std::log(hs[0] / hs[1]);
  const double order2 = std::log(errors[1] / errors[2]) / std::log(hs[1] / hs[2]);
  std::printf("[mesh] cylinder MC path: deviation %.3e %.3e %.3e, orders %.2f %.2f; AG length relative error "
              "%.3e %.3e %.3e\n", errors[0], errors[1], errors[2], order1, order2, ag_errors[0], ag_errors[1],
              ag_errors[2]);
  // Observed order over the three levels (least-squares slope of log(deviation) against
  // log(h)): measured 2.2 (3.8 then 0.5: at nu = 48 the coarse field's gradient bends the path by
  // 0.4 h). A first-order field gives at least order 0.5; each refinement must improve.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for(int i = 0; i < 3; ++i) {
    const double lx = std::log(hs[std::size_t(i)]), ly = std::log(errors[std::size_t(i)]);
    sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
  }
  const double slope = (3 * sxy - sx * sy) / (3 * sxx - sx * sx);
  std::printf("[mesh] cylinder MC path: least-squares order %.2f\n", slope);
  EXPECT_GT(slope, 0.5);
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  // The finest path within 0.1 edge length of the helix, and its cost within 0.1% of the closed
  // form (measured 3.8e-3 = 0.08 h and 1.6e-4).
  EXPECT_LT(errors[2], 0.1 * hs[2] * 1.5);
  EXPECT_LT(ag_errors[2], 1e-3);
  EXPECT_LT(ag_errors[2], ag_errors[0]);
}

TYPED_TEST(Mesh_test, PathToAnUnreachedTargetIsAClearError)
{
  typedef TypeParam K;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Isotropic_mesh_metric<typename Domain::Traits> Iso;
  Mesh<K> m = icosphere<K>(2, 1.0);
  Mesh<K> other = icosphere<K>(2, 0.5);
  for(auto v : other.vertices()) {
    const auto& p = other.point(v);
    other.point(v) = typename K::Point_3(p.x() + 3, p.y(), p.z());
  }
  CGAL::copy_face_graph(other, m);
  Domain d(m);
  Iso iso;
  AG::Fast_iterative_method<Domain, Iso, CGAL::Sequential_tag> fim(d, iso);
  const Eigen::Vector3d s = d.coordinates(d.node(*m.vertices().begin()));
  fim.add_source(s);
  const auto f = fim.solve();
  std::vector<Eigen::Vector3d> path;
  const std::vector<Eigen::Vector3d> src{s};
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path_on_mesh(f, iso, src, Eigen::Vector3d(3.5, 0, 0),
                                                                std::back_inserter(path)),
                    "the field is not reached at the target");
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path_on_mesh(f, iso, src, Eigen::Vector3d(0, 0, 0),
                                                                std::back_inserter(path)),
                    "target (0, 0, 0) is not on the mesh");
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path_on_mesh(f, iso, std::vector<Eigen::Vector3d>{},
                                                                Eigen::Vector3d(1, 0, 0), std::back_inserter(path)),
                    "no source was given");
  AG_EXPECT_INVALID(AG::trace_anisotropic_geodesic_path_on_mesh(f, iso, src, s, std::back_inserter(path),
                                                                AG::parameters::path_step(-1.0)),
                    "path_step");
  // A target on the source's own component is reached.
  const auto r = AG::trace_anisotropic_geodesic_path_on_mesh(f, iso, src, Eigen::Vector3d(-s), std::back_inserter(path));
  EXPECT_TRUE(r.reached) << r.reason;
}


// ------------------------------------------------------------------ (f) geometry images

// The Gaussian bump h = a exp(-(x^2 + y^2) / (2 sigma^2)), a = 0.5, sigma = 0.5, over [-1, 1]^2.
struct Gaussian_bump
{
  template <class T>
  T operator()(const T& x, const T& y) const
  {
    using std::exp;
    return 0.5 * exp(-(x * x + y * y) * 2.0);
  }
};

// The bump sampled on an n x n grid of [-1, 1]^2, diagonals alternating.
template <class K>
Mesh<K> bump_mesh(int n)
{
  Mesh<K> m = planar_grid<K>(n);
  for(auto v : m.vertices()) {
    const auto& p = m.point(v);
    const double x = 2 * CGAL::to_double(p.x()) - 1, y = 2 * CGAL::to_double(p.y()) - 1;
    m.point(v) = typename K::Point_3(x, y, Gaussian_bump()(x, y));
  }
  return m;
}

TYPED_TEST(Mesh_test, GeometryImageCurvaturesAndDistancesApproachTheAnalyticSurface)
{
  typedef TypeParam K;
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Geometry_image_surface<Traits> GI;
  const auto bump = AG::make_height_field_surface<Traits>(Gaussian_bump());
  typedef std::remove_const_t<decltype(bump)> Bump;
  typedef AG::Regular_grid_2<Traits> Grid;
  const double delta = 0.5;
  // (mesh cells, image samples, FIM nodes per axis): the image a few times coarser than the mesh
  // (see the class documentation: the samples' O(h_mesh^2) offsets are amplified by 1 / h_image^2).
  const int levels[3][3] = {{16, 9, 41}, {48, 17, 81}, {128, 33, 161}};
  std::vector<double> kerr, gerr;
  for(const auto& level : levels) {
    const int n = level[0], N = level[1], m = level[2];
    Mesh<K> mesh = bump_mesh<K>(n);
    const GI gi(mesh, N);
    EXPECT_EQ(gi.resolution(), N);
    // The spline passes through the samples (interpolating fit), which lie on the mesh.
    double through = 0;
    for(int j = 0; j < N; ++j)
      for(int i = 0; i < N; ++i) {
        const auto p = gi.point(double(i) / (N - 1), double(j) / (N - 1));
        through = (std::max)(through, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, gi.sample(i, j)))));
      }
    EXPECT_LT(through, 1e-12);  // rounding of the tridiagonal solves only
    // Curvatures on a lattice of the parameter square, away from the border (the conformal map
    // with a square border is distorted near the corners), against the bump's at the same (x, y).
    double ke = 0;
    for(int j = 0; j <= 10; ++j)
      for(int i = 0; i <= 10; ++i) {
        const double u = 0.2 + 0.06 * i, v = 0.2 + 0.06 * j;
        const auto g = AG::compute_parametric_geometry(gi, u, v);
        const auto a = AG::compute_parametric_geometry(bump, g.point[0], g.point[1]);
        double k1 = g.k1, k2 = g.k2;
        if(g.normal.dot(a.normal) < 0) { k1 = -g.k2; k2 = -g.k1; }  // the opposite orientation
        ke = (std::max)({ke, std::abs(k1 - a.k1), std::abs(k2 - a.k2)});
      }
    kerr.push_back(ke);
    // MC distance between two mesh vertices, (-0.5, -0.5) -> (0.5, 0.25), on both surfaces.
    const auto sv = nearest_vertex_to<K>(mesh, Eigen::Vector3d(-0.5, -0.5, Gaussian_bump()(-0.5, -0.5)));
    const auto tv = nearest_vertex_to<K>(mesh, Eigen::Vector3d(0.5, 0.25, Gaussian_bump()(0.5, 0.25)));
    const auto& su = gi.vertex_parameters()[sv.idx()];
    const auto& tu = gi.vertex_parameters()[tv.idx()];
    Grid ggrid({m, m}, {1.0 / (m - 1), 1.0 / (m - 1)}, typename Grid::Coordinates(0, 0));
    AG::Curvature_tensor_metric<GI> gmc(gi, delta);
    AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<GI>, CGAL::Sequential_tag> gfim(ggrid, gmc);
    gfim.add_source(typename Grid::Coordinates(su[0], su[1]));
    const double g_gi = gfim.solve().value_at(typename Grid::Coordinates(tu[0], tu[1]));
    Grid bgrid({m, m}, {2.0 / (m - 1), 2.0 / (m - 1)}, typename Grid::Coordinates(-1, -1));
    AG::Curvature_tensor_metric<Bump> bmc(bump, delta);
    AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<Bump>, CGAL::Sequential_tag> bfim(bgrid, bmc);
    bfim.add_source(typename Grid::Coordinates(-0.5, -0.5));
    const double g_an = bfim.solve().value_at(typename Grid::Coordinates(0.5, 0.25));
    gerr.push_back(std::abs(g_gi - g_an) / g_an);
    std::printf("[mesh] geometry image: mesh %dx%d, image %dx%d, FIM %dx%d: max curvature error %.3e "
                "(|k| <= 2), MC distance %.6f vs analytic %.6f (relative difference %.3e)\n",
                n, n, N, N, m, m, ke, g_gi, g_an, gerr.back());
  }
  // Observed orders against the image spacing (measured: curvature errors 0.51, 0.24, 0.049,
  // orders 1.2 and 2.4; distance differences 1.4e-3, 9.1e-4, 5.7e-4).
  const double hk = std::log(kerr[0] / kerr[2]) / std::log(32.0 / 8.0);
  std::printf("[mesh] geometry image: curvature error order %.2f over the three levels\n", hk);
  // Both errors must fall at each refinement, the curvature error at order >= 1 in h_image, and
  // the finest levels must be close: curvatures within 5% of the largest curvature (2); the two
  // first-order solves on different parameterizations within 0.2% (twice the measured 0.057%).
  EXPECT_LT(kerr[1], kerr[0]);
  EXPECT_LT(kerr[2], kerr[1]);
  EXPECT_GT(hk, 1.0);
  EXPECT_LT(kerr[2], 0.1);
  EXPECT_LT(gerr[1], gerr[0]);
  EXPECT_LT(gerr[2], gerr[1]);
  EXPECT_LT(gerr[2], 0.002);
}

// A rectangular patch triangulated with all diagonals the same way has corner triangles whose
// three vertices lie on the border. With the square's corners at arc-length quarters of the
// border, such a triangle could fall on one side of the square and flatten (NaN samples); the
// corners are taken at the four sharpest border vertices instead: the image's corner samples are
// the patch's corners, exactly (the parameterization fixes them, the sample interpolates).
TYPED_TEST(Mesh_test, GeometryImageCornersAreThePatchCorners)
{
  typedef TypeParam K;
  typedef AG::Geometry_image_surface<AG::Anisotropic_geodesic_traits<K>> GI;
  const int n = 24;
  Mesh<K> m;
  std::vector<typename Mesh<K>::Vertex_index> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      v.push_back(m.add_vertex(typename K::Point_3(x, y, Gaussian_bump()(x, y))));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      m.add_face(v[a], v[a + 1], v[a + n + 2]);
      m.add_face(v[a], v[a + n + 2], v[a + n + 1]);
    }
  const GI gi(m, 9);
  for(int cj : {0, 8})
    for(int ci : {0, 8}) {
      const auto p = gi.sample(ci, cj);
      double nearest = 1e300;
      for(int c : {0, n, n * (n + 1), n * (n + 1) + n})
        nearest = (std::min)(nearest, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, m.point(v[c])))));
      EXPECT_LT(nearest, 1e-12) << "sample (" << ci << ", " << cj << ")";
    }
}

TYPED_TEST(Mesh_test, GeometryImageRejectsMeshesThatAreNotDisks)
{
  typedef TypeParam K;
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Geometry_image_surface<Traits> GI;
  AG_EXPECT_INVALID(GI(icosphere<K>(1, 1.0), 9), "closed (no border)");
  AG_EXPECT_INVALID(GI(Mesh<K>(), 9), "empty");
  AG_EXPECT_INVALID(GI(planar_grid<K>(4), 3), "resolution 3 must be at least 4");
  {
    // An annulus: two border cycles.
    Mesh<K> m = cylinder<K>(12, 3, 1.0, 0.0, 0.5);
    AG_EXPECT_INVALID(GI(m, 9), "2 border cycles");
  }
  {
    // Two disks: two border cycles as well.
    Mesh<K> m = planar_grid<K>(3);
    Mesh<K> other = planar_grid<K>(3);
    for(auto v : other.vertices()) other.point(v) = other.point(v) + typename K::Vector_3(5, 0, 0);
    CGAL::copy_face_graph(other, m);
    AG_EXPECT_INVALID(GI(m, 9), "2 border cycles");
  }
  {
    // A torus with one hole cut: one border, Euler characteristic -1.
    Mesh<K> m = torus<K>(12, 8, 2.0, 0.7);
    CGAL::Euler::remove_face(m.halfedge(*m.faces().begin()), m);
    AG_EXPECT_INVALID(GI(m, 9), "Euler characteristic -1");
  }
  {
    Mesh<K> m;
    auto a = m.add_vertex(typename K::Point_3(0, 0, 0)), b = m.add_vertex(typename K::Point_3(1, 0, 0)),
         c = m.add_vertex(typename K::Point_3(1, 1, 0)), e = m.add_vertex(typename K::Point_3(0, 1, 0));
    m.add_face(a, b, c, e);
    AG_EXPECT_INVALID(GI(m, 9), "not a triangle");
  }
}

} // namespace
