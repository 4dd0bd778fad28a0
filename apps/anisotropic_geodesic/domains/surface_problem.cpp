// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "domains/surface_problem.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "run/solver_output.h"
#include "render/surface_picture.h"
#include "domains/surface_support.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Geometry/Parametric_geometry.h>
#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_polyline.h>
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

std::string uv_text(const std::array<double, 2>& p)
{
  std::ostringstream s;
  s << p[0] << "," << p[1];
  return s.str();
}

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

struct Traced_path
{
  std::array<double, 2> target;
  std::vector<UV> uv;
  std::vector<Eigen::Vector3d> xyz;
  AG::Path_result<double> result;
  double length_3d = 0;
};

struct Solved
{
  std::unique_ptr<Field> field;
  std::vector<Traced_path> paths;
  Json metric;
  std::string stencil;
  AG::Fim_options<double> options;
};

template <class Metric>
Solved solve_with(const Surface_problem& p, const Grid& grid, const Metric& metric, Json metric_info)
{
  typedef AG::Fast_iterative_method<Grid, Metric, CGAL::Parallel_if_available_tag> Solver;
  typename Solver::Stencil stencil = Solver::Local_update::default_stencil();
  if(!p.solver.stencil.empty()) {
    try {
      stencil = AG::grid_stencil_by_name<2>(p.solver.stencil);
    } catch(const AG::Invalid_input& e) {
      throw Usage_error(bad_argument("stencil", p.solver.stencil, e.what()));
    }
  }
  Solver solver(grid, metric, stencil);
  std::vector<UV> sources;
  for(std::size_t i = 0; i < p.seeds.size(); ++i) {
    sources.push_back(UV(p.seeds[i][0], p.seeds[i][1]));
    solver.add_source(sources.back(), int(i));
  }
  Solved s;
  s.options = make_options(p.solver);
  s.field = std::make_unique<Field>(solver.solve(s.options));
  s.metric = std::move(metric_info);
  s.stencil = stencil.name;
  for(const auto& t : p.targets) {
    Traced_path tp;
    tp.target = t;
    const auto direction = p.path_direction == "steepest" ? AG::Path_direction::STEEPEST_DESCENT
                                                          : AG::Path_direction::CHARACTERISTIC;
    tp.result = AG::trace_anisotropic_geodesic_path(*s.field, metric, sources, UV(t[0], t[1]),
                                                    std::back_inserter(tp.uv),
                                                    CGAL::parameters::algorithm(direction));
    std::vector<Any_surface::Point_3> pts;
    tp.length_3d = AG::parametric_path_to_3d(p.surface, tp.uv.begin(), tp.uv.end(), std::back_inserter(pts));
    for(const auto& q : pts) tp.xyz.push_back(Eigen::Vector3d(q.x(), q.y(), q.z()));
    s.paths.push_back(std::move(tp));
  }
  return s;
}

Solved solve(const Surface_problem& p, const Grid& grid, const Surface_metric_spec& m, double diagonal)
{
  const double delta = effective_delta(m, diagonal);
  Json info = metric_json(m, delta, diagonal);
  if(m.type == "isotropic") return solve_with(p, grid, Iso_metric(p.surface), info);
  if(m.type == "curvature") return solve_with(p, grid, MC_metric(p.surface, delta, m.exponent), info);
  const auto mode = m.mode == "paper" ? AG::Difference_curvature_mode::paper_literal
                                      : AG::Difference_curvature_mode::normalised;
  return solve_with(p, grid, MDC_metric(p.surface, grid, delta, m.delta_dc, mode, m.exponent), info);
}

Json path_json(const Traced_path& tp, const Any_surface& s)
{
  Json pts = Json::array(), uv = Json::array();
  for(const auto& q : tp.xyz) pts.push_back(vec3_json(q));
  for(const auto& q : tp.uv) uv.push_back({q[0], q[1]});
  Json j = at_json(s, tp.target);
  j["reached"] = tp.result.reached;
  if(!tp.result.reached) j["reason"] = tp.result.reason;
  j["source"] = tp.result.source_index;
  j["g_target"] = tp.result.g_target;
  j["ag_length"] = tp.result.ag_length;
  j["length_3d"] = tp.length_3d;
  j["steps"] = tp.result.number_of_steps;
  j["points"] = pts;
  j["points_uv"] = uv;
  return j;
}

void add_marks_and_paths(Surface_panel& panel, const Surface_problem& p, const Solved& s)
{
  for(const auto& q : p.seeds) {
    const Eigen::Vector3d x = point_of(p.surface, q[0], q[1]);
    panel.marks.push_back(Vec3{x[0], x[1], x[2]});
  }
  for(const auto& q : p.targets) {
    const Eigen::Vector3d x = point_of(p.surface, q[0], q[1]);
    panel.marks.push_back(Vec3{x[0], x[1], x[2]});
  }
  for(const auto& tp : s.paths) {
    std::vector<Vec3> line;
    for(const auto& q : tp.xyz) line.push_back(Vec3{q[0], q[1], q[2]});
    panel.paths.push_back(line);
  }
}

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

Json probes_json(const Surface_problem& p, const Field& f)
{
  Json probes = Json::array();
  for(const auto& q : p.probes) {
    Json j = at_json(p.surface, q);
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

} // namespace

Surface_metric_spec parse_surface_metric(const std::string& metric, const std::optional<std::string>& delta,
                                         const std::optional<std::string>& delta_relative)
{
  Surface_metric_spec m;
  m.text = metric;
  const std::size_t colon = metric.find(':');
  m.type = metric.substr(0, colon);
  if(m.type != "isotropic" && m.type != "curvature" && m.type != "difference")
    throw Usage_error(bad_argument("metric", metric, "a surface takes the metric isotropic, curvature or difference"));
  if(colon != std::string::npos) {
    std::stringstream items(metric.substr(colon + 1));
    std::string item;
    while(std::getline(items, item, ',')) {
      const std::size_t eq = item.find('=');
      const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
      if(key == "p" && m.type != "isotropic") {
        m.exponent = parse_number("metric", value);
      } else if(key == "delta_dc" && m.type == "difference") {
        m.delta_dc = parse_number("metric", value);
      } else if(key == "mode" && m.type == "difference") {
        if(value != "normalised" && value != "paper")
          throw Usage_error(bad_argument("metric", metric, "mode is normalised or paper"));
        m.mode = value;
      } else {
        throw Usage_error(bad_argument("metric", metric, "unknown setting '" + key + "' (curvature: p; difference: p, "
                                                         "delta_dc, mode=normalised|paper)"));
      }
    }
  }
  if(delta && delta_relative)
    throw Usage_error("--delta and --delta-relative exclude each other: give one");
  if(delta) m.delta = parse_number("delta", *delta);
  if(delta_relative) m.delta_relative = parse_number("delta-relative", *delta_relative);
  return m;
}

void validate(const Surface_problem& p)
{
  if(p.seeds.empty()) throw Usage_error("missing --seed: give at least one seed point u,v");
  auto check = [&](const char* option, const std::array<double, 2>& x) {
    for(int a = 0; a < 2; ++a) {
      if(!std::isfinite(x[a])) throw Usage_error(bad_argument(option, uv_text(x), "not a finite point"));
      if(p.surface.is_periodic(a)) continue;
      const double lo = p.surface.parameter_min(a), hi = p.surface.parameter_max(a);
      if(x[a] < lo || x[a] > hi) {
        std::ostringstream s;
        s << "outside the parameter domain: " << (a == 0 ? "u" : "v") << " must lie in [" << lo << ", " << hi << "]";
        throw Usage_error(bad_argument(option, uv_text(x), s.str()));
      }
    }
  };
  for(const auto& s : p.seeds) check("seed", s);
  for(const auto& s : p.probes) check("probe", s);
  for(const auto& s : p.targets) check("target", s);
}

Json run_surface_problem(const Surface_problem& p, const Output_target& out, const std::string& subcommand)
{
  validate(p);
  const auto t0 = std::chrono::steady_clock::now();
  const Grid grid = AG::make_parameter_grid(p.surface, p.grid[0], p.grid[1]);
  const double diagonal = bounding_box_diagonal(p.surface, grid);
  prepare_output_directory(out.directory);
  const Solved s = solve(p, grid, p.metric, diagonal);
  const double solve_seconds = seconds_since(t0);
  const Field& field = *s.field;

  const auto t1 = std::chrono::steady_clock::now();
  Json files = {"summary.json", "distance.vti", "surface.ply"};
  AG::IO::write_vtk_image(join_path(out.directory, "distance.vti"), field);
  Surface_panel panel = surface_panel(p.surface, grid, &field);
  {
    std::vector<Surface_traits::Point_3> pts;
    for(const Vec3& q : panel.vertices) pts.emplace_back(q[0], q[1], q[2]);
    AG::IO::Ply_distance_options po;
    for(const Rgb8& c : vertex_colours(panel.value)) po.colours.push_back(CGAL::IO::Color(c[0], c[1], c[2]));
    po.comments = "anisotropic_geodesic " + subcommand + " on " + p.surface_spec + ", metric " + p.metric.text;
    AG::IO::write_distance_PLY(join_path(out.directory, "surface.ply"), pts, panel.triangles, panel.value, po);
  }
  Json paths = Json::array();
  for(const auto& tp : s.paths) paths.push_back(path_json(tp, p.surface));
  if(!s.paths.empty()) {
    std::vector<std::vector<Surface_traits::Point_3>> lines;
    for(const auto& tp : s.paths) {
      std::vector<Surface_traits::Point_3> line;
      for(const auto& q : tp.xyz) line.emplace_back(q[0], q[1], q[2]);
      lines.push_back(line);
    }
    AG::IO::write_vtk_polylines(join_path(out.directory, "path.vtp"), lines);
    files.push_back("path.vtp");
  }
  Json pictures = Json::object();
  if(pictures_available()) {
    add_marks_and_paths(panel, p, s);
    panel.title = out.title.empty() ? p.surface_spec + ", metric " + p.metric.text : out.title;
    const Picture_info info = write_surface_png({panel}, join_path(out.directory, "distance.png"));
    Raster r = parameter_raster(p, field);
    r.title = panel.title + " (parameter domain)";
    write_distance_png(r, join_path(out.directory, "distance_uv.png"));
    files.push_back("distance.png");
    files.push_back("distance_uv.png");
    pictures = {{"surface", "distance.png"}, {"parameter_domain", "distance_uv.png"},
                {"isoline_step", info.isoline_step}, {"max_distance", info.max_value}};
  }
  Json comparison = Json::array();
  if(!p.compare.empty()) {
    std::vector<Surface_panel> panels;
    for(const Surface_metric_spec& m : p.compare) {
      const Solved c = solve(p, grid, m, diagonal);
      Json paths_c = Json::array();
      for(const auto& tp : c.paths) {
        Json q = path_json(tp, p.surface);
        q.erase("points");
        q.erase("points_uv");
        paths_c.push_back(q);
      }
      comparison.push_back({{"metric", c.metric},
                            {"solver", solver_json(c.field->statistics(), c.stencil, c.options)},
                            {"probes", probes_json(p, *c.field)},
                            {"paths", paths_c}});
      Surface_panel q = surface_panel(p.surface, grid, c.field.get());
      add_marks_and_paths(q, p, c);
      q.title = m.text;
      panels.push_back(std::move(q));
    }
    if(pictures_available()) {
      write_surface_png(panels, join_path(out.directory, "compare.png"));
      files.push_back("compare.png");
      pictures["comparison"] = "compare.png";
    }
  }

  Json seeds = Json::array();
  for(std::size_t i = 0; i < p.seeds.size(); ++i) {
    Json j = at_json(p.surface, p.seeds[i]);
    j["label"] = int(i);
    seeds.push_back(j);
  }
  Json targets = Json::array();
  for(const auto& t : p.targets) targets.push_back(at_json(p.surface, t));

  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", subcommand}};
  j["command"] = out.command_line;
  const Surface_model& m = p.surface.model();
  j["domain"] = {{"type", "parametric"},
                 {"surface", m.name},
                 {"spec", p.surface_spec},
                 {"parameters", m.parameters},
                 {"description", m.description},
                 {"u", {p.surface.u_min(), p.surface.u_max()}},
                 {"v", {p.surface.v_min(), p.surface.v_max()}},
                 {"periodic", {p.surface.is_periodic(0), p.surface.is_periodic(1)}},
                 {"bounding_box_diagonal", diagonal}};
  j["grid"] = grid_json(grid);
  j["metric"] = s.metric;
  j["solver"] = solver_json(field.statistics(), s.stencil, s.options);
  j["seeds"] = seeds;
  j["probes"] = probes_json(p, field);
  if(subcommand == "path") {
    j["targets"] = targets;
    j["path_direction"] = p.path_direction;
    j["paths"] = paths;
    if(!paths.empty()) j["path"] = paths[0];
  }
  if(!comparison.empty()) j["comparison"] = comparison;
  j["pictures"] = pictures;
  if(pictures.contains("surface"))
    j["picture"] = {{"file", pictures.contains("comparison") ? "compare.png" : "distance.png"}};
  j["files"] = files;
  j["timings"] = {{"solve_seconds", solve_seconds}, {"output_seconds", seconds_since(t1)}};
  write_json(join_path(out.directory, "summary.json"), j);
  return j;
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
  const auto mode = m.mode == "paper" ? AG::Difference_curvature_mode::paper_literal
                                      : AG::Difference_curvature_mode::normalised;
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
