// AG distances on parametric surfaces solved on their (u, v) grids, against the closed forms of
// the reference file (method notes, section 7): sphere (staggered grid with poles), cylinder
// (wrap-around), torus (meridian, outer equator, top circle, inner equator), with observed
// convergence orders, the invariance under a change of parameterization (paper section 4.1) and
// the errors on bad input.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <gtest/gtest.h>

#include "test_support.h"

#include <cmath>
#include <iostream>
#include <iterator>
#include <limits>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid_2<Traits> Grid;
typedef Grid::Coordinates UV;

template <class Surface, class Metric>
AG::Distance_field<Grid> solve(const Grid& grid, const Metric& metric, const UV& seed)
{
  AG::Fast_iterative_method<Grid, Metric> fim(grid, metric);
  fim.add_source(seed);
  return fim.solve();
}

double observed_order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

// ---------------------------------------------------------------- sphere

// The sphere of radius 2 in (theta, phi) on a staggered grid with poles: every pair of the
// reference file, and a pair whose geodesic runs over the north pole.
TEST(ParametricDistances, SphereCurvatureMetricMatchesClosedFormOnStaggeredGrid)
{
  AG_REQUIRE_REFERENCE();
  const auto& sph = ref["closed_form_distances"]["sphere"];
  const double R = sph["R"], delta = sph["delta"];
  const AG::Sphere<Traits> sphere(R);
  const Grid grid = AG::make_parameter_grid(sphere, 128, 256);
  ASSERT_TRUE(grid.has_poles());
  EXPECT_NEAR(grid.origin()[0], M_PI / 256, 1e-15);  // half a cell away from the pole
  const AG::Curvature_tensor_metric<AG::Sphere<Traits>> mc(sphere, delta);
  for(const auto& pair : sph["pairs"]) {
    const UV from(pair["from_theta_phi"][0].get<double>(), pair["from_theta_phi"][1].get<double>());
    const UV to(pair["to_theta_phi"][0].get<double>(), pair["to_theta_phi"][1].get<double>());
    const double exact = pair["AG_MC"];
    const auto field = solve<AG::Sphere<Traits>>(grid, mc, from);
    // First order at 128 cells per half turn, point source (error ~ h log(1/h)): 2% (tolerance
    // rationale of the reference file).
    EXPECT_NEAR(field.value_at(to), exact, 0.02 * exact) << "from " << from.transpose() << " to " << to.transpose();
  }
  // Over the pole: theta = 0.3 at phi = 0 and at phi = pi are 0.6 apart on the great circle.
  const auto field = solve<AG::Sphere<Traits>>(grid, mc, UV(0.3, 0.0));
  const double exact = R * 0.6 * std::sqrt(delta + 1 / R);
  EXPECT_NEAR(field.value_at(UV(0.3, M_PI)), exact, 0.02 * exact);
  // Between the pole and the first row (the reflected cell) the field is still interpolated.
  EXPECT_NEAR(field.value_at(UV(0.001, 1.0)), R * 0.3 * std::sqrt(delta + 1 / R), 0.03 * exact);
}

// The error at a fixed pair falls as the staggered grid is refined (observed order > 0.5 on
// three grids: a first-order scheme with a point source, method notes section 5). The pair is
// oblique to the grid and its geodesic passes 0.25 rad from the pole.
TEST(ParametricDistances, SphereConvergesOverThreeGrids)
{
  const double R = 2, delta = 0.1;
  const AG::Sphere<Traits> sphere(R);
  const AG::Curvature_tensor_metric<AG::Sphere<Traits>> mc(sphere, delta);
  const UV from(0.5, 0.1), to(0.7, 2.6);
  const double c = std::acos(std::cos(from[0]) * std::cos(to[0]) +
                             std::sin(from[0]) * std::sin(to[0]) * std::cos(to[1] - from[1]));
  const double exact = R * c * std::sqrt(delta + 1 / R);
  std::vector<double> err;
  for(int n : {32, 64, 128}) {
    const Grid grid = AG::make_parameter_grid(sphere, n, 2 * n);
    err.push_back(std::abs(solve<AG::Sphere<Traits>>(grid, mc, from).value_at(to) - exact));
  }
  EXPECT_LT(err[2], err[1]);
  EXPECT_LT(err[1], err[0]);
  EXPECT_GT(observed_order(err[0], err[2]) / 2, 0.5) << err[0] << " " << err[1] << " " << err[2];
}

// The stencil of a grid with poles stays symmetric: for every node n and vertex i of its
// stencil, n is vertex reverse_index(n, i) of node ids[i] (what the solver relies on to find the
// dependents of a changed node), for every stencil, across both poles.
TEST(ParametricDistances, PoleGridStencilIsSymmetric)
{
  const AG::Sphere<Traits> sphere(1.0);
  const Grid grid = AG::make_parameter_grid(sphere, 6, 12);
  const AG::Isotropic_surface_metric<AG::Sphere<Traits>> iso(sphere);
  typedef AG::Hopf_lax_update<Grid, AG::Isotropic_surface_metric<AG::Sphere<Traits>>> Update;
  for(const char* name : {"4", "8", "16"}) {
    const Update up(grid, iso, AG::grid_stencil_by_name<2>(name));
    int crossings = 0;
    for(std::size_t s = 0; s < grid.number_of_slots(); ++s) {
      const auto n = Grid::Node_index(s);
      if(!grid.is_node(n)) continue;
      Grid::Node_index ids[Update::max_vertices], back[Update::max_vertices];
      const int nv = up.gather(n, ids);
      for(int i = 0; i < nv; ++i) {
        ASSERT_NE(ids[i], Grid::null_node) << "stencil " << name << ": a sphere grid has no border";
        up.gather(ids[i], back);
        EXPECT_EQ(back[up.reverse_index(n, i)], n) << "stencil " << name << ", " << grid.describe(n) << ", vertex " << i;
        crossings += grid.crosses_pole(n, up.stencil().vertices[i]) ? 1 : 0;
      }
    }
    EXPECT_GT(crossings, 0);
  }
  // Across the north pole, (0, i) is next to (0, i + 6).
  EXPECT_EQ(grid.neighbor(grid.node({0, 1}), {-1, 0}), grid.node({0, 7}));
  EXPECT_EQ(grid.neighbor(grid.node({5, 2}), {1, 0}), grid.node({5, 8}));
  EXPECT_EQ(grid.neighbor(grid.node({0, 1}), {-2, 1}), grid.node({1, 8}));
}

// A path traced across the pole: the tracer continues in the reflected chart, and the path's own
// cost equals the closed-form distance (first order: 2%), while its 3D length is the great-circle arc.
TEST(ParametricDistances, PathGoesOverThePole)
{
  const double R = 1, delta = 0.1;
  const AG::Sphere<Traits> sphere(R);
  const Grid grid = AG::make_parameter_grid(sphere, 96, 192);
  const AG::Curvature_tensor_metric<AG::Sphere<Traits>> mc(sphere, delta);
  const std::vector<UV> seeds = {UV(0.35, 0.0)};
  const auto field = solve<AG::Sphere<Traits>>(grid, mc, seeds[0]);
  const UV target(0.35, 3.0);
  const double c = std::acos(std::cos(0.35) * std::cos(0.35) + std::sin(0.35) * std::sin(0.35) * std::cos(3.0));
  const double exact = R * c * std::sqrt(delta + 1 / R);
  std::vector<UV> path;
  const auto r = AG::trace_anisotropic_geodesic_path(field, mc, seeds, target, std::back_inserter(path));
  ASSERT_TRUE(r.reached) << r.reason;
  EXPECT_NEAR(r.ag_length, exact, 0.02 * exact) << "g(target) " << r.g_target << ", steps " << r.number_of_steps;
  std::vector<Traits::Point_3> xyz;
  const double length_3d = AG::parametric_path_to_3d(sphere, path.begin(), path.end(), std::back_inserter(xyz));
  EXPECT_NEAR(length_3d, R * c, 0.02 * R * c);
  double closest = 10;  // the great circle passes within 0.35 - c/2 of the pole
  for(const auto& p : xyz) closest = std::min(closest, std::acos(std::min(1.0, p.z() / R)));
  EXPECT_LT(closest, 0.1);
}

// An unstaggered grid puts nodes on the poles, where G is singular: the metric must say where.
TEST(ParametricDistances, NodeOnAPoleIsReportedAsSingularG)
{
  const AG::Sphere<Traits> sphere(1.0);
  const Grid grid({9, 16}, {M_PI / 8, 2 * M_PI / 16}, UV(0, 0), {false, true});
  const AG::Isotropic_surface_metric<AG::Sphere<Traits>> iso(sphere);
  typedef AG::Fast_iterative_method<Grid, AG::Isotropic_surface_metric<AG::Sphere<Traits>>> Fim;
  AG_EXPECT_INVALID(Fim(grid, iso), "singular");
}

// ---------------------------------------------------------------- cylinder

template <class K>
class CylinderDistances : public ::testing::Test {};
typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(CylinderDistances, Kernels);

// The cylinder of radius 1.5 with the MC metric, around and along the axis, including a pair
// whose shortest way crosses the seam of the periodic angle.
TYPED_TEST(CylinderDistances, CurvatureMetricMatchesClosedFormWithWrapAround)
{
  AG_REQUIRE_REFERENCE();
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Tr;
  typedef AG::Regular_grid_2<Tr> G;
  typedef typename G::Coordinates P;
  const auto& cyl = ref["closed_form_distances"]["cylinder"];
  const double r = cyl["r"], delta = cyl["delta"];
  const AG::Cylinder<Tr> surface(r, 4.0);
  const G grid = AG::make_parameter_grid(surface, 192, 161);  // z in [0, 4]: h = 0.025
  const AG::Curvature_tensor_metric<AG::Cylinder<Tr>> mc(surface, delta);
  for(const auto& pair : cyl["pairs"]) {
    // Shifted along the axis by 1 so that z = -0.5 lies inside [0, 4].
    const P from(pair["from_theta_z"][0].get<double>(), pair["from_theta_z"][1].get<double>() + 1);
    const P to(pair["to_theta_z"][0].get<double>(), pair["to_theta_z"][1].get<double>() + 1);
    const double exact = pair["AG_MC"];
    AG::Fast_iterative_method<G, AG::Curvature_tensor_metric<AG::Cylinder<Tr>>> fim(grid, mc);
    fim.add_source(from);
    const auto field = fim.solve();
    // Speed ratio sqrt(10 / 1.3) = 2.8 along the axes of the grid; first order: 2%.
    EXPECT_NEAR(field.value_at(to), exact, 0.02 * exact) << "to " << to.transpose();
  }
}

// ---------------------------------------------------------------- torus

struct Torus_case
{
  const char* what;
  UV from, to;
  double exact;
};

// The torus (R, r) = (2, 1) with MC: meridian, outer equator within its cut point, the top
// circle (a parabolic line where the AG distance is sqrt(delta) R du), and the inner equator of
// the isotropic metric.
TEST(ParametricDistances, TorusClosedForms)
{
  AG_REQUIRE_REFERENCE();
  const auto& tor = ref["torus"];
  const double R = tor["R"], r = tor["r"], delta = tor["delta"];
  const AG::Torus<Traits> torus(R, r);
  const Grid grid = AG::make_parameter_grid(torus, 256, 128);
  const AG::Curvature_tensor_metric<AG::Torus<Traits>> mc(torus, delta);
  const AG::Isotropic_surface_metric<AG::Torus<Traits>> iso(torus);
  std::vector<Torus_case> ag_cases, iso_cases;
  for(const auto& v : tor["meridian"]["values"])
    ag_cases.push_back({"meridian", UV(0.3, 0.2), UV(0.3, 0.2 + v["dv"].get<double>()), v["AG_MC"]});
  for(const auto& v : tor["outer_equator"]["safe_values"])
    if(v["du"].get<double>() <= 1.9)
      ag_cases.push_back({"outer equator", UV(0, 0), UV(v["du"].get<double>(), 0), v["AG_MC"]});
  for(const auto& v : tor["top_circle_AG"]["values"])
    ag_cases.push_back({"top circle", UV(0, M_PI / 2), UV(v["du"].get<double>(), M_PI / 2), v["AG_MC"]});
  for(const auto& v : tor["inner_equator_isotropic"]["values"])
    iso_cases.push_back({"inner equator", UV(0, M_PI), UV(v["du"].get<double>(), M_PI), v["isotropic"]});
  ASSERT_GE(ag_cases.size(), 8u);
  for(const auto& c : ag_cases) {
    const double g = solve<AG::Torus<Traits>>(grid, mc, c.from).value_at(c.to);
    // First order, 256 x 128 cells; the top circle is a V-shaped valley of the metric, where
    // the grid resolves the minimum only to about a cell: 3%.
    EXPECT_NEAR(g, c.exact, 0.03 * c.exact) << c.what << " to " << c.to.transpose();
  }
  for(const auto& c : iso_cases) {
    const double g = solve<AG::Torus<Traits>>(grid, iso, c.from).value_at(c.to);
    EXPECT_NEAR(g, c.exact, 0.02 * c.exact) << c.what << " to " << c.to.transpose();
  }
}

// On the cylinder the error of an oblique pair (a helix, not aligned with the grid) falls with
// the order of a first-order scheme over three grids.
TEST(ParametricDistances, CylinderConvergesOverThreeGrids)
{
  const double r = 1.5, delta = 0.1;
  const AG::Cylinder<Traits> cyl(r, 2.0);
  const AG::Curvature_tensor_metric<AG::Cylinder<Traits>> mc(cyl, delta);
  const UV from(0.05, 0.3), to(1.3, 1.45);
  const double s = r * (to[0] - from[0]), z = to[1] - from[1];
  const double exact = std::sqrt(s * s * (delta + 1 / r) + z * z * delta);
  std::vector<double> err;
  for(int n : {24, 48, 96}) {
    const Grid grid = AG::make_parameter_grid(cyl, 2 * n, n + 1);
    err.push_back(std::abs(solve<AG::Cylinder<Traits>>(grid, mc, from).value_at(to) - exact));
  }
  EXPECT_LT(err[2], err[1]);
  EXPECT_LT(err[1], err[0]);
  EXPECT_GT(observed_order(err[0], err[2]) / 2, 0.5) << err[0] << " " << err[1] << " " << err[2];
}

// ---------------------------------------------------------------- parameterization invariance

// The torus with its u axis reparameterized by u = t + a sin t (a diffeomorphism of the circle):
// the same surface, the same 3D points, another chart. Written here with the chain rule so that
// the test does not share code with the models it checks.
class Reparameterized_torus
{
public:
  typedef ::Traits Traits;
  typedef Traits::FT FT;
  typedef Traits::Point_3 Point_3;
  typedef AG::Parametric_surface_jet<Traits> Jet;

  Reparameterized_torus(double R, double r, double a) : t_(R, r), a_(a) {}
  FT u_min() const { return 0; }
  FT u_max() const { return 2 * M_PI; }
  FT v_min() const { return 0; }
  FT v_max() const { return 2 * M_PI; }
  FT parameter_min(int) const { return 0; }
  FT parameter_max(int) const { return 2 * M_PI; }
  FT period(int) const { return 2 * M_PI; }
  bool is_periodic(int) const { return true; }
  double u_of(double t) const { return t + a_ * std::sin(t); }
  Jet jet(const FT& t, const FT& v) const
  {
    const Jet j = t_.jet(u_of(t), v);
    const double d1 = 1 + a_ * std::cos(t), d2 = -a_ * std::sin(t);
    Jet k = j;
    k.S_u = j.S_u * d1;
    k.S_uu = j.S_uu * d1 * d1 + j.S_u * d2;
    k.S_uv = j.S_uv * d1;
    return k;
  }
  Point_3 point(const FT& t, const FT& v) const { return t_.point(u_of(t), v); }

private:
  AG::Torus<Traits> t_;
  double a_;
};

// Paper section 4.1: the AG distance is a property of the surface, not of its parameterization.
// Both charts are solved on grids of the same size; the two distances agree to the
// discretization error of either (about 1%), while the parameter-space displacements differ by
// up to 40%.
TEST(ParametricDistances, DistanceDoesNotDependOnTheParameterization)
{
  const double R = 2, r = 1, delta = 0.1, a = 0.4;
  const AG::Torus<Traits> torus(R, r);
  const Reparameterized_torus other(R, r, a);
  const Grid g1 = AG::make_parameter_grid(torus, 256, 128);
  const Grid g2 = AG::make_parameter_grid(other, 256, 128);
  const AG::Curvature_tensor_metric<AG::Torus<Traits>> m1(torus, delta);
  const AG::Curvature_tensor_metric<Reparameterized_torus> m2(other, delta);
  const double t0 = 0.5, v0 = 0.3;
  const auto f1 = solve<AG::Torus<Traits>>(g1, m1, UV(other.u_of(t0), v0));
  const auto f2 = solve<Reparameterized_torus>(g2, m2, UV(t0, v0));
  int checked = 0;
  for(double t : {1.5, 2.5, 4.0, 5.5})
    for(double v : {0.0, 1.2, 2.8, 4.5}) {
      const double d1 = f1.value_at(UV(other.u_of(t), v)), d2 = f2.value_at(UV(t, v));
      ASSERT_TRUE(std::isfinite(d1) && std::isfinite(d2));
      EXPECT_NEAR(d1, d2, 0.015 * d1 + 0.01) << "t = " << t << ", v = " << v;
      ++checked;
    }
  EXPECT_EQ(checked, 16);
}

// ---------------------------------------------------------------- bad input

TEST(ParametricDistances, BadInputIsReported)
{
  const AG::Cylinder<Traits> cyl(1.0, 2.0);
  const Grid grid = AG::make_parameter_grid(cyl, 32, 17);
  const AG::Curvature_tensor_metric<AG::Cylinder<Traits>> mc(cyl, 0.1);
  AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<AG::Cylinder<Traits>>> fim(grid, mc);
  // z = 2.5 is beyond the cylinder's height (the angle is periodic: any value is inside).
  AG_EXPECT_INVALID(fim.add_source(UV(0.5, 2.5)), "2.5");
  AG_EXPECT_INVALID(AG::Curvature_tensor_metric<AG::Cylinder<Traits>>(cyl, std::nan("")), "nan");
  AG_EXPECT_INVALID(AG::make_parameter_grid(cyl, 2, 17), "at least 3");
  const AG::Sphere<Traits> sphere(1.0);
  AG_EXPECT_INVALID(AG::make_parameter_grid(sphere, 16, 31), "even");
}

} // namespace
