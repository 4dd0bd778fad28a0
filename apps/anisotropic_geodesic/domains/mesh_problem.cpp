// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "domains/mesh_problem.h"
#include "domains/mesh_domain.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "run/solver_output.h"
#include "render/surface_picture.h"

#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_polyline.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path_on_mesh.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/subdivision_method_3.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>

namespace ag_cli {

typedef Surface_traits::Point_3 Point;
typedef Cli_mesh_domain Domain;
typedef Domain::Coordinates P3;
typedef AG::Distance_field<Domain> Field;
typedef AG::Isotropic_mesh_metric<Domain::Traits> Iso_metric;
typedef AG::Mesh_curvature_tensor_metric<Domain> MC_metric;
typedef AG::Mesh_difference_curvature_tensor_metric<Domain> MDC_metric;

namespace {

Json vec3_json(const std::array<double, 3>& v) { return Json::array({v[0], v[1], v[2]}); }
Json vec3_json(const P3& v) { return Json::array({v[0], v[1], v[2]}); }
P3 to_p3(const std::array<double, 3>& v) { return P3(v[0], v[1], v[2]); }

std::string mesh_error(const std::string& file, const std::string& problem)
{
  return bad_argument("mesh", file, problem);
}

} // namespace

// ---------------------------------------------------------------- parsing

Mesh_point_spec parse_mesh_point(const std::string& option, const std::string& text)
{
  Mesh_point_spec p;
  p.text = text;
  if(text.rfind("v:", 0) == 0) {
    const std::string index = text.substr(2);
    if(index.empty() || index.size() > 12 || index.find_first_not_of("0123456789") != std::string::npos)
      throw Usage_error(bad_argument(option, text, "a vertex is v:I, I a vertex index (0, 1, 2, ...)"));
    p.vertex = std::size_t(std::stoull(index));
    return p;
  }
  const std::vector<double> x = parse_point(option, text, 3);
  p.point = {x[0], x[1], x[2]};
  return p;
}

Mesh_metric_spec parse_mesh_metric(const std::string& metric, const std::optional<std::string>& delta,
                                   const std::optional<std::string>& delta_relative)
{
  Mesh_metric_spec m;
  m.text = metric;
  const std::size_t colon = metric.find(':');
  m.type = metric.substr(0, colon);
  if(m.type != "isotropic" && m.type != "curvature" && m.type != "difference")
    throw Usage_error(bad_argument("metric", metric, "a mesh takes the metric isotropic, curvature[:p=..,rings=..,radius=..] "
                                                     "or difference[:p=..,rings=..,radius=..,delta_dc=..,mode=..]"));
  if(colon != std::string::npos) {
    std::stringstream items(metric.substr(colon + 1));
    std::string item;
    while(std::getline(items, item, ',')) {
      const std::size_t eq = item.find('=');
      const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
      const bool curved = m.type != "isotropic";
      if(key == "p" && curved) {
        m.exponent = parse_number("metric", value);
      } else if(key == "rings" && curved) {
        m.rings = parse_count("metric", value);
        if(m.rings < 1) throw Usage_error(bad_argument("metric", metric, "rings must be at least 1"));
      } else if(key == "radius" && curved) {
        m.radius = parse_number("metric", value);
        if(!(m.radius >= 0)) throw Usage_error(bad_argument("metric", metric, "radius must be >= 0"));
      } else if(key == "delta_dc" && m.type == "difference") {
        m.delta_dc = parse_number("metric", value);
        if(!(m.delta_dc > 0)) throw Usage_error(bad_argument("metric", metric, "delta_dc must be positive"));
      } else if(key == "mode" && m.type == "difference") {
        if(value != "normalised" && value != "paper")
          throw Usage_error(bad_argument("metric", metric, "mode is normalised or paper"));
        m.mode = value;
      } else {
        throw Usage_error(bad_argument("metric", metric, "unknown setting '" + key + "' (curvature: p, rings, radius; "
                                                         "difference: also delta_dc, mode)"));
      }
    }
  }
  if(delta && delta_relative) throw Usage_error("--delta and --delta-relative exclude each other: give one");
  if(delta) m.delta = parse_number("delta", *delta);
  if(delta_relative) m.delta_relative = parse_number("delta-relative", *delta_relative);
  if(m.delta && !(*m.delta > 0)) throw Usage_error(bad_argument("delta", *delta, "must be positive"));
  if(!(m.delta_relative > 0)) throw Usage_error(bad_argument("delta-relative", *delta_relative, "must be positive"));
  if(!(m.exponent > 0)) throw Usage_error(bad_argument("metric", metric, "p must be positive"));
  return m;
}

// ---------------------------------------------------------------- the mesh

Loaded_mesh::Loaded_mesh(const std::string& file, int subdivisions) : file_(file), subdivisions_(subdivisions)
{
  std::error_code ec;
  if(!std::filesystem::is_regular_file(file, ec)) throw Usage_error(mesh_error(file, "no such file"));
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_mesh(file, mesh_, CGAL::parameters::verbose(false));
  } catch(const std::exception& e) {
    throw Usage_error(mesh_error(file, std::string("cannot read the mesh: ") + e.what()));
  }
  if(!ok)
    throw Usage_error(mesh_error(file, "cannot read a polygon mesh from it (formats: OFF, PLY, OBJ, STL, ...; "
                                       "the polygons must form an orientable surface)"));
  if(mesh_.number_of_faces() == 0) throw Usage_error(mesh_error(file, "the mesh has no face"));
  mesh_.collect_garbage();  // vertex i of the file is index i
  for(auto f : mesh_.faces()) {
    const std::size_t deg = CGAL::halfedges_around_face(mesh_.halfedge(f), mesh_).size();
    if(deg != 3) {
      std::ostringstream s;
      s << "face " << std::size_t(f) << " has " << deg << " vertices; only triangle meshes are supported "
        << "(triangulate it first, for instance with CGAL::Polygon_mesh_processing::triangulate_faces)";
      throw Usage_error(mesh_error(file, s.str()));
    }
  }
  if(subdivisions > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh_, CGAL::parameters::number_of_iterations(subdivisions));
  try {
    impl_ = std::make_unique<Impl>(mesh_);
  } catch(const AG::Invalid_input& e) {
    throw Usage_error(mesh_error(file, e.what()));
  }
  auto fcc = mesh_.add_property_map<Cli_mesh::Face_index, std::size_t>("f:cc", 0).first;
  impl_->components = PMP::connected_components(mesh_, fcc);
  mesh_.remove_property_map(fcc);
  double sum = 0;
  for(auto e : mesh_.edges()) {
    sum += std::sqrt(CGAL::squared_distance(mesh_.point(mesh_.vertex(e, 0)), mesh_.point(mesh_.vertex(e, 1))));
    if(mesh_.is_border(e)) ++impl_->border_edges;
  }
  mean_edge_ = sum / double(std::max<std::size_t>(1, mesh_.number_of_edges()));
  const CGAL::Bbox_3 b = CGAL::bbox_3(mesh_.points().begin(), mesh_.points().end());
  diagonal_ = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                        CGAL::square(b.zmax() - b.zmin()));
}

Loaded_mesh::~Loaded_mesh() = default;

Json Loaded_mesh::domain_json() const
{
  return {{"type", "mesh"},
          {"file", file_},
          {"subdivisions", subdivisions_},
          {"vertices", mesh_.number_of_vertices()},
          {"faces", mesh_.number_of_faces()},
          {"edges", mesh_.number_of_edges()},
          {"border_edges", impl_->border_edges},
          {"connected_components", impl_->components},
          {"bounding_box_diagonal", diagonal_},
          {"mean_edge_length", mean_edge_}};
}

Mesh_location Loaded_mesh::locate(const std::string& option, const Mesh_point_spec& p) const
{
  Mesh_location loc;
  const std::size_t nv = mesh_.number_of_vertices();
  if(p.vertex) {
    if(*p.vertex >= nv) {
      std::ostringstream s;
      s << "vertex index out of range: the mesh has " << nv << " vertices (v:0 to v:" << nv - 1 << ")";
      throw Usage_error(bad_argument(option, p.text, s.str()));
    }
    const Cli_mesh::Vertex_index v(static_cast<Cli_mesh::size_type>(*p.vertex));
    const Point& x = mesh_.point(v);
    loc.is_vertex = true;
    loc.nearest_vertex = *p.vertex;
    loc.point = {x.x(), x.y(), x.z()};
    const auto h = mesh_.halfedge(v);
    const auto f = mesh_.face(mesh_.is_border(h) ? mesh_.opposite(mesh_.next(h)) : h);
    loc.face = std::size_t(f);
    return loc;
  }
  const Point q(p.point[0], p.point[1], p.point[2]);
  const auto fl = PMP::locate_with_AABB_tree(q, impl_->tree, mesh_);
  const Point on = PMP::construct_point(fl, mesh_);
  loc.face = std::size_t(fl.first);
  loc.point = {on.x(), on.y(), on.z()};
  loc.offset = std::sqrt(CGAL::squared_distance(q, on));
  if(loc.offset > 0.25 * diagonal_) {
    std::ostringstream s;
    s << "the point is " << loc.offset << " from the mesh (its bounding-box diagonal is " << diagonal_
      << "): give a point on or near the surface, or a vertex v:I";
    throw Usage_error(bad_argument(option, p.text, s.str()));
  }
  const auto h = mesh_.halfedge(fl.first);
  // Barycentric coordinates refer to source(h), target(h), target(next(h)) (PMP::locate).
  const Cli_mesh::Vertex_index vs[3] = {mesh_.source(h), mesh_.target(h), mesh_.target(mesh_.next(h))};
  int best = 0;
  for(int i = 0; i < 3; ++i) {
    loc.face_vertices[i] = std::size_t(vs[i]);
    loc.weights[i] = fl.second[i];
    if(fl.second[i] > fl.second[best]) best = i;
  }
  loc.nearest_vertex = std::size_t(vs[best]);
  return loc;
}

// ---------------------------------------------------------------- solve

namespace {

struct Traced_path
{
  std::vector<P3> points;
  AG::Path_result<double> result;
};

struct Solved
{
  std::unique_ptr<Field> field;
  std::vector<Traced_path> paths;
  Json metric;
  AG::Fim_options<double> options;
  double seconds = 0;        // metric preparation and solve
  double path_seconds = 0;
};

// The curvatures of one jet-fitting neighbourhood, computed once for all metrics that use it.
class Curvature_cache
{
public:
  explicit Curvature_cache(const Domain& d) : d_(&d) {}
  const std::vector<AG::Mesh_principal_curvatures<double>>& get(int rings, double radius)
  {
    auto key = std::make_pair(rings, radius);
    auto it = cache_.find(key);
    if(it == cache_.end()) {
      try {
        it = cache_.emplace(key, AG::compute_mesh_principal_curvatures(*d_, rings, radius)).first;
      } catch(const AG::Invalid_input& e) {
        throw Usage_error(std::string("--mesh: ") + e.what());
      }
    }
    return it->second;
  }

private:
  const Domain* d_;
  std::map<std::pair<int, double>, std::vector<AG::Mesh_principal_curvatures<double>>> cache_;
};

template <class Metric>
Solved solve_with(const Domain& d, const Metric& metric, const std::vector<Mesh_location>& seeds,
                  const std::vector<Mesh_location>& targets, const Mesh_problem& p, Json info,
                  std::chrono::steady_clock::time_point t0)
{
  typedef AG::Fast_iterative_method<Domain, Metric, CGAL::Parallel_if_available_tag> Solver;
  Solver solver(d, metric);
  std::vector<P3> sources;
  for(std::size_t i = 0; i < seeds.size(); ++i) {
    // A point source at a vertex is that vertex's source, or with --init-radius the centre of the
    // initialised ball, as for any other point.
    sources.push_back(seeds[i].is_vertex ? d.coordinates(d.node(vertex_of(seeds[i].nearest_vertex)))
                                         : to_p3(seeds[i].point));
    solver.add_source(sources.back(), int(i));
  }
  Solved s;
  s.options = make_options(p.solver);
  s.field = std::make_unique<Field>(solver.solve(s.options));
  s.seconds = seconds_since(t0);
  s.metric = std::move(info);
  const auto t1 = std::chrono::steady_clock::now();
  const auto direction = p.path_direction == "steepest" ? AG::Path_direction::STEEPEST_DESCENT
                                                        : AG::Path_direction::CHARACTERISTIC;
  for(const Mesh_location& t : targets) {
    Traced_path tp;
    const P3 start = t.is_vertex ? d.coordinates(d.node(vertex_of(t.nearest_vertex))) : to_p3(t.point);
    tp.result = AG::trace_anisotropic_geodesic_path_on_mesh(*s.field, metric, sources, start,
                                                            std::back_inserter(tp.points),
                                                            CGAL::parameters::algorithm(direction));
    s.paths.push_back(std::move(tp));
  }
  s.path_seconds = seconds_since(t1);
  return s;
}

Solved solve(const Loaded_mesh& lm, Curvature_cache& cache, const Mesh_metric_spec& m,
             const std::vector<Mesh_location>& seeds, const std::vector<Mesh_location>& targets,
             const Mesh_problem& p)
{
  const Domain& d = lm.impl().domain;
  const auto t0 = std::chrono::steady_clock::now();
  Json info = {{"type", m.type}, {"spec", m.text}};
  if(m.type == "isotropic") {
    info["tensor"] = "identity (geodesic distance on the mesh)";
    return solve_with(d, Iso_metric(), seeds, targets, p, info, t0);
  }
  const double delta = effective_delta(m, lm.bounding_box_diagonal());
  info["tensor"] = m.type == "curvature"
                     ? "M3 = s(k1) d1 d1^T + s(k2) d2 d2^T + max(s1, s2) n n^T, s = 1/(delta + |k|)^p "
                       "(MC; curvatures from Monge jet fitting)"
                     : "MDC3 = (delta_DC I + C)^-1 on the tangent plane, C = 2 <A_i, A_j> of the least-squares "
                       "derivatives of the transported MC tensor over the 1-ring";
  info["delta"] = delta;
  info["delta_given"] = m.delta ? Json{{"absolute", *m.delta}}
                                : Json{{"relative", m.delta_relative},
                                       {"bounding_box_diagonal", lm.bounding_box_diagonal()}};
  info["exponent"] = m.exponent;
  info["jet_fitting"] = m.radius > 0 ? Json{{"radius", m.radius}} : Json{{"rings", m.rings}};
  if(m.type == "difference") {
    info["delta_dc"] = m.delta_dc;
    info["mode"] = m.mode;
    const MDC_metric mdc(d, cache.get(m.rings, m.radius), delta, m.delta_dc,
                         m.mode == "paper" ? AG::Difference_curvature_mode::paper_literal
                                           : AG::Difference_curvature_mode::normalised,
                         m.exponent);
    return solve_with(d, mdc, seeds, targets, p, info, t0);
  }
  const MC_metric mc(cache.get(m.rings, m.radius), delta, m.exponent);
  return solve_with(d, mc, seeds, targets, p, info, t0);
}

// ---------------------------------------------------------------- output

Json location_json(const Mesh_location& l, const Mesh_point_spec& spec)
{
  Json j;
  if(spec.vertex) j["at"] = spec.text;
  else j["at"] = vec3_json(spec.point);
  j["point"] = vec3_json(l.point);
  if(l.is_vertex) {
    j["vertex"] = l.nearest_vertex;
  } else {
    j["face"] = l.face;
    j["barycentric"] = vec3_json(l.weights);
    j["nearest_vertex"] = l.nearest_vertex;
    j["offset"] = l.offset;
  }
  return j;
}

double field_at(const Domain& d, const Field& f, const Mesh_location& l)
{
  if(l.is_vertex) return f.value(d.node(vertex_of(l.nearest_vertex)));
  return f.value_at(to_p3(l.point));
}

int label_at(const Domain& d, const Field& f, const Mesh_location& l)
{
  return int(f.label(d.node(vertex_of(l.nearest_vertex))));
}

double polyline_length(const std::vector<P3>& pts)
{
  double s = 0;
  for(std::size_t i = 1; i < pts.size(); ++i) s += (pts[i] - pts[i - 1]).norm();
  return s;
}

Json path_json(const Traced_path& tp, const Json& target, bool with_points)
{
  Json j = target;
  j["reached"] = tp.result.reached;
  if(!tp.result.reached) j["reason"] = tp.result.reason;
  j["source"] = tp.result.source_index;
  j["g_target"] = tp.result.g_target;
  j["ag_length"] = tp.result.ag_length;
  j["length_3d"] = polyline_length(tp.points);
  j["steps"] = tp.result.number_of_steps;
  j["discrete_steps"] = tp.result.number_of_discrete_steps;
  if(with_points) {
    Json pts = Json::array();
    for(const P3& q : tp.points) pts.push_back(vec3_json(q));
    j["points"] = pts;
  }
  return j;
}

Json probes_json(const Domain& d, const Field& f, const Mesh_problem& p, const std::vector<Mesh_location>& probes)
{
  Json out = Json::array();
  for(std::size_t i = 0; i < probes.size(); ++i) {
    Json j = location_json(probes[i], p.probes[i]);
    j["distance"] = null_if_not_finite(field_at(d, f, probes[i]));
    j["label"] = label_at(d, f, probes[i]);
    out.push_back(j);
  }
  return out;
}

Surface_panel mesh_panel(const Mesh_problem& p, const Domain& d, const Solved& s,
                         const std::vector<Mesh_location>& seeds, const std::vector<Mesh_location>& targets)
{
  const Cli_mesh& m = d.mesh();
  Surface_panel panel = mesh_panel_geometry(m, p.up_axis);
  panel.value.reserve(m.number_of_vertices());
  for(auto v : m.vertices()) panel.value.push_back(s.field->value(d.node(v)));
  for(const auto& l : seeds) panel.marks.push_back(view_point(to_p3(l.point), p.up_axis));
  for(const auto& l : targets) panel.marks.push_back(view_point(to_p3(l.point), p.up_axis));
  for(const auto& tp : s.paths) {
    std::vector<Vec3> line;
    for(const P3& q : tp.points) line.push_back(view_point(q, p.up_axis));
    panel.paths.push_back(line);
  }
  return panel;
}

View mesh_view(const Mesh_problem& p)
{
  View v;
  v.azimuth = p.azimuth;
  v.elevation = p.elevation;
  return v;
}

} // namespace

Json run_mesh_problem(const Mesh_problem& p, const Output_target& out, const std::string& subcommand)
{
  if(p.seeds.empty()) throw Usage_error("missing --seed: give at least one seed, a vertex v:I or a point x,y,z");
  if(!p.solver.stencil.empty())
    throw Usage_error(bad_argument("stencil", p.solver.stencil, "a mesh has no stencil choice (the 1-ring of each vertex)"));
  const auto t0 = std::chrono::steady_clock::now();
  const Loaded_mesh lm(p.file, p.subdivisions);
  const double load_seconds = seconds_since(t0);
  const Domain& d = lm.impl().domain;
  std::vector<Mesh_location> seeds, probes, targets;
  for(const auto& q : p.seeds) seeds.push_back(lm.locate("seed", q));
  for(const auto& q : p.probes) probes.push_back(lm.locate("probe", q));
  for(const auto& q : p.targets) targets.push_back(lm.locate("target", q));
  prepare_output_directory(out.directory);

  Curvature_cache cache(d);
  const Solved s = solve(lm, cache, p.metric, seeds, targets, p);
  const Field& field = *s.field;

  const auto t1 = std::chrono::steady_clock::now();
  Json files = {"summary.json", "surface.ply"};
  std::vector<Rgb8> colours = vertex_colours(std::vector<double>(field.values().begin(), field.values().end()));
  {
    // The field is indexed by node (a Hilbert order); the PLY by vertex.
    AG::IO::Ply_distance_options po;
    po.colours.resize(lm.mesh().number_of_vertices());
    po.labels.resize(lm.mesh().number_of_vertices());
    std::vector<double> dist(lm.mesh().number_of_vertices());
    for(auto v : lm.mesh().vertices()) {
      const auto n = d.node(v);
      const Rgb8& c = colours[n];
      po.colours[std::size_t(v)] = CGAL::IO::Color(c[0], c[1], c[2]);
      po.labels[std::size_t(v)] = int(field.label(n));
      dist[std::size_t(v)] = field.value(n);
    }
    po.comments = "anisotropic_geodesic " + subcommand + " on " + p.file + ", metric " + p.metric.text;
    AG::IO::write_distance_PLY(join_path(out.directory, "surface.ply"), lm.mesh(),
                               boost::make_function_property_map<Cli_mesh::Vertex_index, double>(
                                   [&dist](Cli_mesh::Vertex_index v) { return dist[std::size_t(v)]; }),
                               po);
  }
  Json target_json = Json::array();
  for(std::size_t i = 0; i < targets.size(); ++i) {
    Json j = location_json(targets[i], p.targets[i]);
    j["distance"] = null_if_not_finite(field_at(d, field, targets[i]));
    target_json.push_back(j);
  }
  Json paths = Json::array();
  for(std::size_t i = 0; i < s.paths.size(); ++i) paths.push_back(path_json(s.paths[i], target_json[i], true));
  if(!s.paths.empty()) {
    std::vector<std::vector<Point>> lines;
    for(const auto& tp : s.paths) {
      std::vector<Point> line;
      for(const P3& q : tp.points) line.emplace_back(q[0], q[1], q[2]);
      lines.push_back(line);
    }
    AG::IO::write_vtk_polylines(join_path(out.directory, "path.vtp"), lines);
    files.push_back("path.vtp");
  }
  Json pictures = Json::object();
  if(pictures_available() && (p.single_picture || p.compare.empty())) {
    Surface_panel panel = mesh_panel(p, d, s, seeds, targets);
    panel.title = out.title.empty() ? std::filesystem::path(p.file).filename().string() + ", metric " + p.metric.text
                                    : out.title;
    const Picture_info info = write_surface_png({panel}, join_path(out.directory, "distance.png"), mesh_view(p));
    files.push_back("distance.png");
    pictures = {{"surface", "distance.png"}, {"isoline_step", info.isoline_step}, {"max_distance", info.max_value}};
  }
  Json comparison = Json::array();
  if(!p.compare.empty()) {
    std::vector<Surface_panel> panels;
    for(const Mesh_metric_spec& m : p.compare) {
      // The main metric is solved already: its panel reuses that solve.
      Solved other;
      if(m.text != p.metric.text) other = solve(lm, cache, m, seeds, targets, p);
      const Solved& c = m.text != p.metric.text ? other : s;
      Json paths_c = Json::array();
      for(std::size_t i = 0; i < c.paths.size(); ++i) paths_c.push_back(path_json(c.paths[i], target_json[i], false));
      comparison.push_back({{"metric", c.metric},
                            {"solver", solver_json(c.field->statistics(), "1-ring", c.options)},
                            {"seconds", c.seconds},
                            {"probes", probes_json(d, *c.field, p, probes)},
                            {"paths", paths_c}});
      if(pictures_available()) {
        Surface_panel q = mesh_panel(p, d, c, seeds, targets);
        q.title = m.text;
        panels.push_back(std::move(q));
      }
    }
    if(pictures_available()) {
      write_surface_png(panels, join_path(out.directory, "compare.png"), mesh_view(p));
      files.push_back("compare.png");
      pictures["comparison"] = "compare.png";
    }
  }

  Json seeds_json = Json::array();
  for(std::size_t i = 0; i < seeds.size(); ++i) {
    Json j = location_json(seeds[i], p.seeds[i]);
    j["label"] = int(i);
    seeds_json.push_back(j);
  }

  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", subcommand}};
  j["command"] = out.command_line;
  j["domain"] = lm.domain_json();
  j["metric"] = s.metric;
  j["solver"] = solver_json(field.statistics(), "1-ring", s.options);
  j["unreached_vertices"] = field.statistics().nodes - field.statistics().reached_nodes;
  j["seeds"] = seeds_json;
  j["probes"] = probes_json(d, field, p, probes);
  if(subcommand == "path") {
    j["targets"] = target_json;
    j["path_direction"] = p.path_direction;
    j["paths"] = paths;
    if(!paths.empty()) j["path"] = paths[0];
  }
  if(!comparison.empty()) j["comparison"] = comparison;
  j["pictures"] = pictures;
  if(pictures.contains("surface") || pictures.contains("comparison"))
    j["picture"] = {{"file", pictures.contains("comparison") ? "compare.png" : "distance.png"}};
  j["files"] = files;
  j["timings"] = {{"load_seconds", load_seconds},
                  {"solve_seconds", s.seconds},
                  {"path_seconds", s.path_seconds},
                  {"output_seconds", seconds_since(t1)}};
  write_json(join_path(out.directory, "summary.json"), j);
  return j;
}

} // namespace ag_cli
