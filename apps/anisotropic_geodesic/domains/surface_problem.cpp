// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "domains/surface_problem.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "domains/surface_support.h"
#include "render/surface_picture.h"
#include "run/pipeline.h"
#include "run/solve.h"
#include "run/solver_output.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef Surface_grid Grid;
typedef Grid::Coordinates UV;
typedef Surface_field Field;
typedef AG::Isotropic_surface_metric<Any_surface> Iso_metric;
typedef AG::Curvature_tensor_metric<Any_surface> MC_metric;
typedef AG::Difference_curvature_tensor_metric<Any_surface, Grid> MDC_metric;

template <class M>
Json matrix_json(const M& m)
{
  Json rows = Json::array();
  for(int i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for(int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

Vec3 vec3_of(const Eigen::Vector3d& x) { return Vec3{x[0], x[1], x[2]}; }

Raster parameter_raster(const Surface_problem& p, const Field& f)
{
  const Grid& g = f.discretization();
  const double u0 = p.surface.u_min(), u1 = p.surface.u_max(), v0 = p.surface.v_min(), v1 = p.surface.v_max();
  const double eu = u1 - u0, ev = v1 - v0;
  Raster r;
  const int long_side = 640, short_min = 160;
  r.width = eu >= ev ? long_side : std::max(short_min, int(std::lround(long_side * eu / ev)));
  r.height = ev >= eu ? long_side : std::max(short_min, int(std::lround(long_side * ev / eu)));
  r.value.resize(std::size_t(r.width) * r.height);
  r.label.resize(r.value.size());
  for(int y = 0; y < r.height; ++y)
    for(int x = 0; x < r.width; ++x) {
      const UV q(u0 + (x + 0.5) / r.width * eu, v1 - (y + 0.5) / r.height * ev);
      const std::size_t i = std::size_t(y) * r.width + x;
      r.value[i] = f.value_at(q);
      const auto n = nearest_node(g, q);
      r.label[i] = n == Grid::null_node ? -1 : int(f.label(n));
    }
  for(const auto& s : p.seeds) r.marks.push_back({(s[0] - u0) / eu * r.width, (v1 - s[1]) / ev * r.height});
  return r;
}

// A parametric surface in the run pipeline (run/pipeline.h): the (u, v) grid of the surface, the
// isotropic, MC and MDC metrics, paths traced in (u, v) and mapped to 3D.
class Surface_adapter
{
public:
  typedef Surface_field Field;
  typedef Surface_metric_spec Metric_spec;
  static constexpr bool traces_paths = true;

  explicit Surface_adapter(const Surface_problem& p)
    : p_(p), start_(std::chrono::steady_clock::now()), grid_(AG::make_parameter_grid(p.surface, p.grid[0], p.grid[1])),
      diagonal_(bounding_box_diagonal(p.surface, grid_))
  {
    for(const auto& s : p.seeds) sources_.push_back(UV(s[0], s[1]));
    setup_seconds_ = seconds_since(start_);
  }

  const Metric_spec& metric() const { return p_.metric; }
  const std::vector<Metric_spec>& compare() const { return p_.compare; }

  Solution<Field> solve(const Metric_spec& m) const
  {
    const double delta = effective_delta(m, diagonal_);
    Json info = metric_json(m, delta, diagonal_);
    if(m.type == "isotropic") return solve_with(Iso_metric(p_.surface), info);
    if(m.type == "curvature") return solve_with(MC_metric(p_.surface, delta, m.exponent), info);
    const auto mode = m.mode == "paper" ? AG::Difference_curvature_mode::PAPER_LITERAL
                                        : AG::Difference_curvature_mode::NORMALISED;
    return solve_with(MDC_metric(p_.surface, grid_, delta, m.delta_dc, mode, m.exponent), info);
  }

  void write_field(const Solution<Field>& s, const Output_target& out, const std::string& subcommand, Json& files) const
  {
    AG::IO::write_vtk_image(join_path(out.directory, "distance.vti"), *s.field);
    write_panel_ply(join_path(out.directory, "surface.ply"), surface_panel(p_.surface, grid_, s.field.get()),
                    "anisotropic_geodesic " + subcommand + " on " + p_.surface_spec + ", metric " + p_.metric.text);
    files.push_back("distance.vti");
    files.push_back("surface.ply");
  }

  Json write_pictures(const Solution<Field>& s, const Output_target& out, const std::string&, Json& files) const
  {
    if(!pictures_available()) return Json::object();
    Surface_panel q = panel(s);
    q.title = out.title.empty() ? p_.surface_spec + ", metric " + p_.metric.text : out.title;
    const Picture_info info = write_surface_png({q}, join_path(out.directory, "distance.png"));
    Raster r = parameter_raster(p_, *s.field);
    r.title = q.title + " (parameter domain)";
    write_distance_png(r, join_path(out.directory, "distance_uv.png"));
    files.push_back("distance.png");
    files.push_back("distance_uv.png");
    return {{"surface", "distance.png"}, {"parameter_domain", "distance_uv.png"},
            {"isoline_step", info.isoline_step}, {"max_distance", info.max_value}};
  }

  // The sampled surface coloured by `s`, with the seeds, the targets and the paths.
  Surface_panel panel(const Solution<Field>& s) const
  {
    Surface_panel q = surface_panel(p_.surface, grid_, s.field.get());
    for(const auto& x : p_.seeds) q.marks.push_back(vec3_of(point_of(p_.surface, x[0], x[1])));
    for(const auto& x : p_.targets) q.marks.push_back(vec3_of(point_of(p_.surface, x[0], x[1])));
    for(const Traced_path& tp : s.paths) q.paths.push_back(tp.points);
    return q;
  }

  View view() const { return View(); }

  void describe(Json& j, const Solution<Field>& s) const
  {
    const Surface_model& m = p_.surface.model();
    j["domain"] = {{"type", "parametric"},
                   {"surface", m.name},
                   {"spec", p_.surface_spec},
                   {"parameters", m.parameters},
                   {"description", m.description},
                   {"u", {p_.surface.u_min(), p_.surface.u_max()}},
                   {"v", {p_.surface.v_min(), p_.surface.v_max()}},
                   {"periodic", {p_.surface.is_periodic(0), p_.surface.is_periodic(1)}},
                   {"bounding_box_diagonal", diagonal_}};
    j["grid"] = grid_json(grid_);
    j["metric"] = s.metric;
    j["solver"] = s.solver;
  }

  void add_points(Json& j, const Solution<Field>& s) const
  {
    Json seeds = Json::array();
    for(std::size_t i = 0; i < p_.seeds.size(); ++i) {
      Json q = at_json(p_.surface, p_.seeds[i]);
      q["label"] = int(i);
      seeds.push_back(q);
    }
    j["seeds"] = seeds;
    j["probes"] = probes_json(*s.field);
  }

  Json targets_json(const Solution<Field>&) const
  {
    Json targets = Json::array();
    for(const auto& t : p_.targets) targets.push_back(at_json(p_.surface, t));
    return targets;
  }

  Json path_start(const Json& target, const Traced_path&) const { return target; }
  std::optional<std::string> path_direction() const { return p_.path_direction; }

  Json comparison_entry(const Solution<Field>& c) const
  {
    return {{"metric", c.metric}, {"solver", c.solver}, {"probes", probes_json(*c.field)}};
  }

  void add_pictures(Json& j, const Json& pictures) const { add_surface_pictures(j, pictures); }

  void add_timings(Json& j, const Solution<Field>& s, double output_seconds) const
  {
    // "solve": from the grid to the paths.
    j["timings"] = {{"solve_seconds", setup_seconds_ + s.seconds + s.path_seconds}, {"output_seconds", output_seconds}};
  }

private:
  template <class Metric>
  Solution<Field> solve_with(const Metric& metric, Json info) const
  {
    typedef AG::Fast_iterative_method<Grid, Metric, CGAL::Parallel_if_available_tag> Solver;
    const auto t0 = std::chrono::steady_clock::now();
    const typename Solver::Stencil stencil = stencil_by_name<2, Solver>(p_.solver.stencil);
    Solver solver(grid_, metric, stencil);
    add_sources(solver, sources_);
    Solution<Field> s = solve_with_settings(solver, p_.solver, std::move(info), stencil.name, t0);
    const auto t1 = std::chrono::steady_clock::now();
    const auto direction = p_.path_direction == "steepest" ? AG::Path_direction::STEEPEST_DESCENT
                                                           : AG::Path_direction::CHARACTERISTIC;
    for(const auto& t : p_.targets) {
      std::vector<UV> uv;
      const AG::Path_result<double> r = AG::trace_anisotropic_geodesic_path(
          *s.field, metric, sources_, UV(t[0], t[1]), std::back_inserter(uv), CGAL::parameters::algorithm(direction));
      std::vector<Any_surface::Point_3> xyz;
      const double length_3d = AG::parametric_path_to_3d(p_.surface, uv.begin(), uv.end(), std::back_inserter(xyz));
      std::vector<Vec3> points;
      for(const auto& q : xyz) points.push_back(Vec3{q.x(), q.y(), q.z()});
      Traced_path tp = traced_path(r, std::move(points), length_3d);
      for(const UV& q : uv) tp.points_uv.push_back({q[0], q[1]});
      s.paths.push_back(std::move(tp));
    }
    s.path_seconds = seconds_since(t1);
    return s;
  }

  Json probes_json(const Field& f) const
  {
    Json probes = Json::array();
    for(const auto& q : p_.probes) {
      Json j = at_json(p_.surface, q);
      double v;
      UV grad;
      j["distance"] = nullptr;
      if(f.interpolate(UV(q[0], q[1]), v, grad)) {
        j["distance"] = v;
        j["gradient_uv"] = {grad[0], grad[1]};
      }
      const auto n = nearest_node(f.discretization(), UV(q[0], q[1]));
      j["label"] = n == Grid::null_node ? -1 : int(f.label(n));
      probes.push_back(j);
    }
    return probes;
  }

  const Surface_problem& p_;
  const std::chrono::steady_clock::time_point start_;
  const Grid grid_;
  const double diagonal_;
  std::vector<UV> sources_;
  double setup_seconds_ = 0;
};

} // namespace

Json run_surface_problem(const Surface_problem& p, const Output_target& out, const std::string& subcommand)
{
  validate(p);
  Surface_adapter a(p);
  return run_pipeline(a, out, subcommand);
}

Json surface_curvature(const Any_surface& s, const std::array<double, 2>& uv, const Surface_metric_spec& m,
                       const std::array<int, 2>& grid_sizes)
{
  const auto g = AG::compute_parametric_geometry(s, uv[0], uv[1]);
  const Grid grid = AG::make_parameter_grid(s, grid_sizes[0], grid_sizes[1]);
  const double diagonal = bounding_box_diagonal(s, grid);
  const double delta = effective_delta(m, diagonal);
  Json j = at_json(s, uv);
  j["normal"] = vec3_json(g.normal);
  j["k1"] = g.k1;
  j["k2"] = g.k2;
  j["direction1"] = vec3_json(g.e1);
  j["direction2"] = vec3_json(g.e2);
  j["direction1_uv"] = {g.a1[0], g.a1[1]};
  j["direction2_uv"] = {g.a2[0], g.a2[1]};
  j["gaussian_curvature"] = g.gaussian_curvature;
  j["mean_curvature"] = g.mean_curvature;
  j["umbilic"] = g.umbilic;
  j["G"] = matrix_json(g.G);
  j["B"] = matrix_json(g.B);
  j["delta"] = delta;
  j["exponent"] = m.exponent;
  j["MC"] = {{"tangent", matrix_json(AG::curvature_tangent_tensor(g, delta, m.exponent))},
             {"uv", matrix_json(AG::curvature_parameter_tensor(g, delta, m.exponent))}};
  const auto mode = m.mode == "paper" ? AG::Difference_curvature_mode::PAPER_LITERAL
                                      : AG::Difference_curvature_mode::NORMALISED;
  const MDC_metric mdc(s, grid, delta, m.delta_dc, mode, m.exponent);
  const auto n = nearest_node(grid, UV(uv[0], uv[1]));
  const UV x = grid.coordinates(n);
  const auto l = mdc.differences(n);
  const auto ge = mdc.eigenvalues(n);
  j["MDC"] = {{"node", {x[0], x[1]}},
              {"grid", {grid_sizes[0], grid_sizes[1]}},
              {"mode", m.mode},
              {"delta_dc", m.delta_dc},
              {"differences", {l[0], l[1], l[2], l[3]}},
              {"eigenvalues", {ge[0], ge[1]}},
              {"tangent", matrix_json(mdc.tangent_tensor(n))},
              {"uv", matrix_json(mdc(n, x))}};
  return j;
}

} // namespace ag_cli
