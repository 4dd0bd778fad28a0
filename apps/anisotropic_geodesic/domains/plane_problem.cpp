// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The plane's adapter of the run pipeline: grid, constant metric, seeds -> solve -> summary.json
// (with the errors against the closed form), VTI, PNG. Everything that depends on the dimension
// is a template on D, instantiated for 2 and 3 by run_plane_problem().

#include "domains/plane_problem.h"

#include "commands/cli_error.h"
#include "output/output.h"
#include "run/pipeline.h"
#include "run/solve.h"
#include "run/solver_output.h"

#include <CGAL/Simple_cartesian.h>

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Constant_tensor_field.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;

template <int D>
struct Types
{
  typedef AG::Regular_grid<Traits, D> Grid;
  typedef AG::Constant_tensor_field<Traits, D> Metric;
  typedef AG::Fast_iterative_method<Grid, Metric, CGAL::Parallel_if_available_tag> Solver;
  typedef typename Solver::Field Field;
  typedef typename Grid::Coordinates Point;
  typedef Eigen::Matrix<double, D, D> Tensor;
};

std::string extent_text(const std::vector<std::array<double, 2>>& e)
{
  std::ostringstream s;
  for(std::size_t a = 0; a < e.size(); ++a) s << (a ? "x" : "") << "[" << e[a][0] << "," << e[a][1] << "]";
  return s.str();
}

// Node spacing: the end points are nodes on an ordinary axis; on a periodic axis max is the
// image of min, so n nodes cover the period.
double spacing_of(const Plane_problem& p, int a)
{
  const double length = p.extent[a][1] - p.extent[a][0];
  return p.periodic[a] ? length / p.sizes[a] : length / (p.sizes[a] - 1);
}

template <int D>
typename Types<D>::Point to_point(const std::vector<double>& v)
{
  typename Types<D>::Point p;
  for(int a = 0; a < D; ++a) p[a] = v[a];
  return p;
}

template <int D>
typename Types<D>::Tensor to_tensor(const Matrix& m)
{
  typename Types<D>::Tensor t;
  for(int i = 0; i < D; ++i)
    for(int j = 0; j < D; ++j) t(i, j) = m[i][j];
  return t;
}

template <int D>
typename Types<D>::Grid make_grid(const Plane_problem& p)
{
  typename Types<D>::Grid::Grid_index sizes;
  std::array<double, D> spacing;
  std::array<bool, D> periodic;
  typename Types<D>::Point origin;
  for(int a = 0; a < D; ++a) {
    sizes[a] = p.sizes[a];
    spacing[a] = spacing_of(p, a);
    periodic[a] = p.periodic[a];
    origin[a] = p.extent[a][0];
  }
  return typename Types<D>::Grid(sizes, spacing, origin, periodic);
}

// The closed form of a constant metric: the minimum over the seeds, and on periodic axes over
// their images (the flat torus' distance), of sqrt(d^T M^-1 d).
template <int D>
struct Closed_form
{
  typename Types<D>::Tensor inverse;
  std::vector<typename Types<D>::Point> seeds;

  explicit Closed_form(const Plane_problem& p) : inverse(to_tensor<D>(p.metric).inverse())
  {
    // Images within two periods: enough unless the metric's anisotropy exceeds the number of
    // periods the domain is long.
    std::vector<typename Types<D>::Point> shifts(1, Types<D>::Point::Zero());
    for(int a = 0; a < D; ++a) {
      if(!p.periodic[a]) continue;
      std::vector<typename Types<D>::Point> more;
      for(const auto& sh : shifts)
        for(int k = -2; k <= 2; ++k) {
          typename Types<D>::Point t = sh;
          t[a] += k * (p.extent[a][1] - p.extent[a][0]);
          more.push_back(t);
        }
      shifts.swap(more);
    }
    for(const auto& s : p.seeds)
      for(const auto& sh : shifts) seeds.push_back(to_point<D>(s) + sh);
  }

  double operator()(const typename Types<D>::Point& x) const
  {
    double best = std::numeric_limits<double>::infinity();
    for(const auto& s : seeds) {
      const typename Types<D>::Point d = x - s;
      best = std::min(best, std::sqrt(d.dot(inverse * d)));
    }
    return best;
  }
};

template <int D>
Json grid_json(const typename Types<D>::Grid& g)
{
  Json sizes = Json::array(), spacing = Json::array(), origin = Json::array(), periodic = Json::array();
  for(int a = 0; a < D; ++a) {
    sizes.push_back(g.sizes()[a]);
    spacing.push_back(g.spacing()[a]);
    origin.push_back(g.origin()[a]);
    periodic.push_back(g.is_periodic(a));
  }
  return {{"sizes", sizes}, {"spacing", spacing}, {"origin", origin}, {"periodic", periodic},
          {"nodes", g.number_of_nodes()}};
}

template <int D>
Json metric_json(const Plane_problem& p)
{
  const typename Types<D>::Tensor m = to_tensor<D>(p.metric);
  Eigen::SelfAdjointEigenSolver<typename Types<D>::Tensor> es(m, Eigen::EigenvaluesOnly);
  Json ev = Json::array();
  for(int i = 0; i < D; ++i) ev.push_back(es.eigenvalues()(i));
  // Unit-cost ellipse axis ratio: cost along an eigenvector of eigenvalue l is 1/sqrt(l).
  const double ratio = std::sqrt(es.eigenvalues()(D - 1) / es.eigenvalues()(0));
  return {{"type", "constant"}, {"spec", p.metric_spec}, {"tensor", p.metric}, {"eigenvalues", ev},
          {"anisotropy_ratio", ratio}};
}

template <int D>
int label_at(const typename Types<D>::Field& f, const typename Types<D>::Point& x)
{
  const auto n = nearest_node(f.discretization(), x);
  return n == Types<D>::Grid::null_node ? -1 : int(f.label(n));
}

template <int D>
Json probes_json(const Plane_problem& p, const typename Types<D>::Field& f, const Closed_form<D>& exact)
{
  Json probes = Json::array();
  for(const auto& q : p.probes) {
    const typename Types<D>::Point x = to_point<D>(q);
    double v;
    typename Types<D>::Point g;
    Json j = {{"at", q}, {"distance", nullptr}, {"gradient", nullptr}, {"label", label_at<D>(f, x)}};
    if(f.interpolate(x, v, g)) {
      j["distance"] = v;
      j["gradient"] = std::vector<double>(g.data(), g.data() + D);
    }
    j["exact"] = exact(x);
    probes.push_back(j);
  }
  return probes;
}

// Errors at the nodes against the closed form: what the stencil and the grid cost.
template <int D>
Json accuracy_json(const typename Types<D>::Field& f, const Closed_form<D>& exact)
{
  const auto& g = f.discretization();
  double max_error = 0, sum = 0, sum2 = 0;
  std::size_t count = 0;
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    const auto node = typename Types<D>::Grid::Node_index(n);
    if(!g.is_node(node) || !f.is_reached(node)) continue;
    const double e = std::abs(f.value(node) - exact(g.coordinates(node)));
    max_error = std::max(max_error, e);
    sum += e;
    sum2 += e * e;
    ++count;
  }
  return {{"reference", "closed form sqrt((x - s)^T M^-1 (x - s)), s the nearest seed (or periodic image)"},
          {"nodes", count},
          {"max_abs_error", max_error},
          {"mean_abs_error", count ? sum / count : 0.0},
          {"rms_error", count ? std::sqrt(sum2 / count) : 0.0}};
}

// The picture: the field sampled on a pixel raster with the library's interpolation, the
// domain's aspect ratio kept; in 3D the z slice through the first seed's nearest node plane.
template <int D>
Raster make_raster(const Plane_problem& p, const typename Types<D>::Field& f, double& slice_z)
{
  const auto& g = f.discretization();
  const double ex = p.extent[0][1] - p.extent[0][0], ey = p.extent[1][1] - p.extent[1][0];
  const int long_side = 640, short_min = 120;
  Raster r;
  r.width = ex >= ey ? long_side : std::max(short_min, int(std::lround(long_side * ex / ey)));
  r.height = ey >= ex ? long_side : std::max(short_min, int(std::lround(long_side * ey / ex)));
  slice_z = 0;
  if constexpr(D == 3)
    slice_z = g.origin()[2] + g.spacing()[2] * std::lround((p.seeds[0][2] - g.origin()[2]) / g.spacing()[2]);
  r.value.resize(std::size_t(r.width) * r.height);
  r.label.resize(r.value.size());
  for(int y = 0; y < r.height; ++y)
    for(int x = 0; x < r.width; ++x) {
      typename Types<D>::Point q;
      q[0] = p.extent[0][0] + (x + 0.5) / r.width * ex;
      q[1] = p.extent[1][1] - (y + 0.5) / r.height * ey;
      if constexpr(D == 3) q[2] = slice_z;
      const std::size_t i = std::size_t(y) * r.width + x;
      r.value[i] = f.value_at(q);
      r.label[i] = label_at<D>(f, q);
    }
  for(const auto& s : p.seeds) {
    if(D == 3 && std::abs(s[D - 1] - slice_z) > 0.5 * g.spacing()[D - 1]) continue;
    r.marks.push_back({(s[0] - p.extent[0][0]) / ex * r.width, (p.extent[1][1] - s[1]) / ey * r.height});
  }
  return r;
}

template <int D>
Json write_picture(const Plane_problem& p, const typename Types<D>::Field& f, const Output_target& out,
                   const std::string& name)
{
  double slice_z = 0;
  Raster r = make_raster<D>(p, f, slice_z);
  r.title = out.title;
  const Picture_info info = write_distance_png(r, join_path(out.directory, name));
  Json j = {{"file", name},
            {"width", r.width},
            {"height", r.height},
            {"isoline_step", info.isoline_step},
            {"max_distance", info.max_value}};
  if(D == 3) j["slice"] = {{"axis", "z"}, {"at", slice_z}};
  return j;
}

// The plane in the run pipeline (run/pipeline.h): no targets, no compared metrics.
template <int D>
class Plane_adapter
{
public:
  typedef Types<D> T;
  typedef typename T::Field Field;
  typedef Matrix Metric_spec;
  static constexpr bool traces_paths = false;

  // The solver is made here, before the output folder: its constructor checks the tensor (SPD)
  // and add_source() the seeds.
  explicit Plane_adapter(const Plane_problem& p)
    : p_(p), start_(std::chrono::steady_clock::now()), grid_(make_grid<D>(p)), metric_(to_tensor<D>(p.metric)),
      stencil_(stencil_by_name<D, typename T::Solver>(p.solver.stencil)), solver_(grid_, metric_, stencil_),
      exact_(p)
  {
    std::vector<typename T::Point> seeds;
    for(const auto& s : p.seeds) seeds.push_back(to_point<D>(s));
    add_sources(solver_, seeds);
    setup_seconds_ = seconds_since(start_);
  }
  Plane_adapter(const Plane_adapter&) = delete;
  Plane_adapter& operator=(const Plane_adapter&) = delete;

  const Metric_spec& metric() const { return p_.metric; }

  Solution<Field> solve(const Metric_spec&)
  {
    return solve_with_settings(solver_, p_.solver, metric_json<D>(p_), stencil_.name, std::chrono::steady_clock::now());
  }

  void write_field(const Solution<Field>& s, const Output_target& out, const std::string&, Json& files) const
  {
    try {
      AG::IO::write_vtk_image(join_path(out.directory, "distance.vti"), *s.field);
    } catch(const AG::Invalid_input& e) {
      throw std::runtime_error(e.what()); // the directory was writable: a failure now is not the input's fault
    }
    files.push_back("distance.vti");
  }

  Json write_pictures(const Solution<Field>& s, const Output_target& out, const std::string&, Json& files) const
  {
    if(!pictures_available()) return Json();
    const Json picture = write_picture<D>(p_, *s.field, out, D == 2 ? "distance.png" : "distance_slice.png");
    files.push_back(picture["file"]);
    return picture;
  }

  void describe(Json& j, const Solution<Field>& s) const
  {
    Json extent = Json::array();
    for(const auto& e : p_.extent) extent.push_back({e[0], e[1]});
    j["domain"] = {{"type", "plane"}, {"dimension", D}, {"extent", extent}, {"periodic", p_.periodic}};
    j["grid"] = grid_json<D>(grid_);
    j["metric"] = s.metric;
    j["solver"] = s.solver;
  }

  void add_points(Json& j, const Solution<Field>& s) const
  {
    Json seeds = Json::array();
    for(std::size_t i = 0; i < p_.seeds.size(); ++i) seeds.push_back({{"at", p_.seeds[i]}, {"label", int(i)}});
    j["seeds"] = seeds;
    j["probes"] = probes_json<D>(p_, *s.field, exact_);
    j["accuracy"] = accuracy_json<D>(*s.field, exact_);
  }

  void add_pictures(Json& j, const Json& picture) const { j["picture"] = picture; }

  void add_timings(Json& j, const Solution<Field>& s, double output_seconds) const
  {
    j["timings"] = {{"setup_seconds", setup_seconds_}, {"solve_seconds", s.seconds}, {"output_seconds", output_seconds}};
  }

private:
  const Plane_problem& p_;
  const std::chrono::steady_clock::time_point start_;
  typename T::Grid grid_;
  typename T::Metric metric_;
  typename T::Solver::Stencil stencil_;
  typename T::Solver solver_;
  Closed_form<D> exact_;
  double setup_seconds_ = 0;
};

template <int D>
Json run(const Plane_problem& p, const Output_target& out)
{
  Plane_adapter<D> a(p);
  return run_pipeline(a, out, "distance");
}

} // namespace

void validate(const Plane_problem& p)
{
  if(p.seeds.empty()) throw Usage_error("missing --seed: give at least one seed point");
  auto inside = [&](const std::vector<double>& x) {
    for(int a = 0; a < p.dimension; ++a)
      if(x[a] < p.extent[a][0] || x[a] > p.extent[a][1]) return false;
    return true;
  };
  const std::string outside = "the point is outside the domain " + extent_text(p.extent);
  for(const auto& s : p.seeds)
    if(!inside(s)) throw Usage_error(bad_argument("seed", point_text(s), outside));
  for(const auto& q : p.probes)
    if(!inside(q)) throw Usage_error(bad_argument("probe", point_text(q), outside));
}

Json run_plane_problem(const Plane_problem& p, const Output_target& out)
{
  validate(p);
  return p.dimension == 2 ? run<2>(p, out) : run<3>(p, out);
}

} // namespace ag_cli
