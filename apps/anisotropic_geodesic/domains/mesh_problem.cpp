// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "domains/mesh_problem.h"
#include "domains/mesh_domain.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "render/surface_picture.h"
#include "run/pipeline.h"
#include "run/solve.h"
#include "run/solver_output.h"

#include <CGAL/Anisotropic_geodesic/IO/read_triangle_mesh.h>
#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path_on_mesh.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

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

P3 to_p3(const std::array<double, 3>& v) { return P3(v[0], v[1], v[2]); }

std::string mesh_error(const std::string& file, const std::string& problem)
{
  return bad_argument("mesh", file, problem);
}

} // namespace

// ---------------------------------------------------------------- the mesh

Loaded_mesh::Loaded_mesh(const std::string& file, int subdivisions) : file_(file), subdivisions_(subdivisions)
{
  std::error_code ec;
  if(!std::filesystem::is_regular_file(file, ec)) throw Usage_error(mesh_error(file, "no such file"));
  try {
    // Read as a checked polygon soup, then built: no bad index reaches CGAL::Euler::add_face.
    AG::IO::read_triangle_mesh(file, mesh_);
  } catch(const AG::Invalid_input& e) {
    throw Usage_error(mesh_error(file, e.what()));
  }
  mesh_.collect_garbage();  // vertex i of the file is index i
  if(subdivisions > 0) {
    // Each Loop subdivision multiplies the faces by 4: estimated before it runs (a Surface_mesh
    // face with its halfedges, vertices and the solve's per-vertex data: about 400 bytes).
    const double faces = double(mesh_.number_of_faces()) * std::pow(4.0, subdivisions);
    std::ostringstream what;
    what << "--subdivide " << subdivisions << " of " << mesh_.number_of_faces() << " faces (" << faces << " faces)";
    AG::internal::check_memory_estimate(what.str(), faces * 400.0);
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

// ---------------------------------------------------------------- the adapter

namespace {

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

double polyline_length(const std::vector<Vec3>& pts)
{
  double s = 0;
  for(std::size_t i = 1; i < pts.size(); ++i) s += (to_p3(pts[i]) - to_p3(pts[i - 1])).norm();
  return s;
}

// A triangle mesh in the run pipeline (run/pipeline.h): the mesh's vertices, the isotropic, MC
// and MDC metrics from jet-fitted curvatures, paths traced face to face.
class Mesh_adapter
{
public:
  typedef ag_cli::Field Field;
  typedef Mesh_metric_spec Metric_spec;
  static constexpr bool traces_paths = true;

  explicit Mesh_adapter(const Mesh_problem& p)
    : p_(p), start_(std::chrono::steady_clock::now()), lm_(p.file, p.subdivisions), d_(lm_.impl().domain),
      load_seconds_(seconds_since(start_)), cache_(d_)
  {
    for(const auto& q : p.seeds) seeds_.push_back(lm_.locate("seed", q));
    for(const auto& q : p.probes) probes_.push_back(lm_.locate("probe", q));
    for(const auto& q : p.targets) targets_.push_back(lm_.locate("target", q));
  }

  const Metric_spec& metric() const { return p_.metric; }
  const std::vector<Metric_spec>& compare() const { return p_.compare; }

  Solution<Field> solve(const Metric_spec& m)
  {
    const auto t0 = std::chrono::steady_clock::now();
    Json info = {{"type", m.type}, {"spec", m.text}};
    if(m.type == "isotropic") {
      info["tensor"] = "identity (geodesic distance on the mesh)";
      return solve_with(Iso_metric(), info, t0);
    }
    const double delta = effective_delta(m, lm_.bounding_box_diagonal());
    info["tensor"] = m.type == "curvature"
                       ? "M3 = s(k1) d1 d1^T + s(k2) d2 d2^T + max(s1, s2) n n^T, s = 1/(delta + |k|)^p "
                         "(MC; curvatures from Monge jet fitting)"
                       : "MDC3 = (delta_DC I + C)^-1 on the tangent plane, C = 2 <A_i, A_j> of the least-squares "
                         "derivatives of the transported MC tensor over the 1-ring";
    info["delta"] = delta;
    info["delta_given"] = m.delta ? Json{{"absolute", *m.delta}}
                                  : Json{{"relative", m.delta_relative},
                                         {"bounding_box_diagonal", lm_.bounding_box_diagonal()}};
    info["exponent"] = m.exponent;
    info["jet_fitting"] = m.radius > 0 ? Json{{"radius", m.radius}} : Json{{"rings", m.rings}};
    if(m.type == "difference") {
      info["delta_dc"] = m.delta_dc;
      info["mode"] = m.mode;
      const MDC_metric mdc(d_, cache_.get(m.rings, m.radius), delta, m.delta_dc,
                           m.mode == "paper" ? AG::Difference_curvature_mode::PAPER_LITERAL
                                             : AG::Difference_curvature_mode::NORMALISED,
                           m.exponent);
      return solve_with(mdc, info, t0);
    }
    const MC_metric mc(cache_.get(m.rings, m.radius), delta, m.exponent);
    return solve_with(mc, info, t0);
  }

  // The mesh with the distance, colour and label of every vertex.
  void write_field(const Solution<Field>& s, const Output_target& out, const std::string& subcommand, Json& files) const
  {
    const Field& field = *s.field;
    const Cli_mesh& mesh = lm_.mesh();
    const std::vector<Rgb8> colours = vertex_colours(std::vector<double>(field.values().begin(), field.values().end()));
    // The field is indexed by node (a Hilbert order); the PLY by vertex.
    AG::IO::Ply_distance_options po;
    po.colours.resize(mesh.number_of_vertices());
    po.labels.resize(mesh.number_of_vertices());
    std::vector<double> dist(mesh.number_of_vertices());
    for(auto v : mesh.vertices()) {
      const auto n = d_.node(v);
      const Rgb8& c = colours[n];
      po.colours[std::size_t(v)] = CGAL::IO::Color(c[0], c[1], c[2]);
      po.labels[std::size_t(v)] = int(field.label(n));
      dist[std::size_t(v)] = field.value(n);
    }
    po.comments = "anisotropic_geodesic " + subcommand + " on " + p_.file + ", metric " + p_.metric.text;
    AG::IO::write_distance_PLY(join_path(out.directory, "surface.ply"), mesh,
                               boost::make_function_property_map<Cli_mesh::Vertex_index, double>(
                                   [&dist](Cli_mesh::Vertex_index v) { return dist[std::size_t(v)]; }),
                               po);
    files.push_back("surface.ply");
  }

  // distance.png, unless the demo shows compare.png only.
  Json write_pictures(const Solution<Field>& s, const Output_target& out, const std::string&, Json& files) const
  {
    if(!pictures_available() || !(p_.single_picture || p_.compare.empty())) return Json::object();
    Surface_panel q = panel(s);
    q.title = out.title.empty() ? std::filesystem::path(p_.file).filename().string() + ", metric " + p_.metric.text
                                : out.title;
    const Picture_info info = write_surface_png({q}, join_path(out.directory, "distance.png"), view());
    files.push_back("distance.png");
    return {{"surface", "distance.png"}, {"isoline_step", info.isoline_step}, {"max_distance", info.max_value}};
  }

  // The mesh coloured by `s` (vertex i of the mesh is vertex i of the panel), with the seeds, the
  // targets and the paths, the axis up_axis drawn upwards.
  Surface_panel panel(const Solution<Field>& s) const
  {
    const Cli_mesh& m = d_.mesh();
    Surface_panel q = mesh_panel_geometry(m, p_.up_axis);
    q.value.reserve(m.number_of_vertices());
    for(auto v : m.vertices()) q.value.push_back(s.field->value(d_.node(v)));
    for(const auto& l : seeds_) q.marks.push_back(view_point(to_p3(l.point), p_.up_axis));
    for(const auto& l : targets_) q.marks.push_back(view_point(to_p3(l.point), p_.up_axis));
    for(const Traced_path& tp : s.paths) {
      std::vector<Vec3> line;
      for(const Vec3& x : tp.points) line.push_back(view_point(to_p3(x), p_.up_axis));
      q.paths.push_back(line);
    }
    return q;
  }

  View view() const { return camera_view(p_.azimuth, p_.elevation); }

  void describe(Json& j, const Solution<Field>& s) const
  {
    j["domain"] = lm_.domain_json();
    j["metric"] = s.metric;
    j["solver"] = s.solver;
    j["unreached_vertices"] = s.field->statistics().nodes - s.field->statistics().reached_nodes;
  }

  void add_points(Json& j, const Solution<Field>& s) const
  {
    Json seeds = Json::array();
    for(std::size_t i = 0; i < seeds_.size(); ++i) {
      Json q = location_json(seeds_[i], p_.seeds[i]);
      q["label"] = int(i);
      seeds.push_back(q);
    }
    j["seeds"] = seeds;
    j["probes"] = probes_json(*s.field);
  }

  Json targets_json(const Solution<Field>& s) const
  {
    Json targets = Json::array();
    for(std::size_t i = 0; i < targets_.size(); ++i) {
      Json q = location_json(targets_[i], p_.targets[i]);
      q["distance"] = null_if_not_finite(field_at(*s.field, targets_[i]));
      targets.push_back(q);
    }
    return targets;
  }

  Json path_start(const Json& target, const Traced_path&) const { return target; }
  std::optional<std::string> path_direction() const { return p_.path_direction; }

  Json comparison_entry(const Solution<Field>& c) const
  {
    return {{"metric", c.metric}, {"solver", c.solver}, {"seconds", c.seconds}, {"probes", probes_json(*c.field)}};
  }

  void add_pictures(Json& j, const Json& pictures) const { add_surface_pictures(j, pictures); }

  void add_timings(Json& j, const Solution<Field>& s, double output_seconds) const
  {
    j["timings"] = {{"load_seconds", load_seconds_},
                    {"solve_seconds", s.seconds},
                    {"path_seconds", s.path_seconds},
                    {"output_seconds", output_seconds}};
  }

private:
  // A point source at a vertex is that vertex's source, or with --init-radius the centre of the
  // initialised ball, as for any other point.
  P3 source_point(const Mesh_location& l) const
  {
    return l.is_vertex ? d_.coordinates(d_.node(vertex_of(l.nearest_vertex))) : to_p3(l.point);
  }

  template <class Metric>
  Solution<Field> solve_with(const Metric& metric, Json info, std::chrono::steady_clock::time_point t0) const
  {
    typedef AG::Fast_iterative_method<Domain, Metric, CGAL::Parallel_if_available_tag> Solver;
    Solver solver(d_, metric);
    std::vector<P3> sources;
    for(const Mesh_location& l : seeds_) sources.push_back(source_point(l));
    add_sources(solver, sources);
    Solution<Field> s = solve_with_settings(solver, p_.solver, std::move(info), "1-ring", t0);
    const auto t1 = std::chrono::steady_clock::now();
    const auto direction = p_.path_direction == "steepest" ? AG::Path_direction::STEEPEST_DESCENT
                                                           : AG::Path_direction::CHARACTERISTIC;
    for(const Mesh_location& t : targets_) {
      std::vector<P3> points;
      const AG::Path_result<double> r = AG::trace_anisotropic_geodesic_path_on_mesh(
          *s.field, metric, sources, source_point(t), std::back_inserter(points), CGAL::parameters::algorithm(direction));
      std::vector<Vec3> xyz;
      for(const P3& q : points) xyz.push_back(Vec3{q[0], q[1], q[2]});
      const double length = polyline_length(xyz);
      Traced_path tp = traced_path(r, std::move(xyz), length);
      tp.discrete_steps = r.number_of_discrete_steps;
      s.paths.push_back(std::move(tp));
    }
    s.path_seconds = seconds_since(t1);
    return s;
  }

  double field_at(const Field& f, const Mesh_location& l) const
  {
    if(l.is_vertex) return f.value(d_.node(vertex_of(l.nearest_vertex)));
    return f.value_at(to_p3(l.point));
  }

  Json probes_json(const Field& f) const
  {
    Json out = Json::array();
    for(std::size_t i = 0; i < probes_.size(); ++i) {
      Json j = location_json(probes_[i], p_.probes[i]);
      j["distance"] = null_if_not_finite(field_at(f, probes_[i]));
      j["label"] = int(f.label(d_.node(vertex_of(probes_[i].nearest_vertex))));
      out.push_back(j);
    }
    return out;
  }

  const Mesh_problem& p_;
  const std::chrono::steady_clock::time_point start_;
  const Loaded_mesh lm_;
  const Domain& d_;
  const double load_seconds_;
  Curvature_cache cache_;
  std::vector<Mesh_location> seeds_, probes_, targets_;
};

} // namespace

Json run_mesh_problem(const Mesh_problem& p, const Output_target& out, const std::string& subcommand)
{
  if(p.seeds.empty()) throw Usage_error("missing --seed: give at least one seed, a vertex v:I or a point x,y,z");
  if(p.solver.order != 1)
    throw Usage_error(bad_argument("order", std::to_string(p.solver.order), "order 2 is for grids (a mesh has first order only)"));
  if(!p.solver.stencil.empty())
    throw Usage_error(bad_argument("stencil", p.solver.stencil, "a mesh has no stencil choice (the 1-ring of each vertex)"));
  Mesh_adapter a(p);
  return run_pipeline(a, out, subcommand);
}

} // namespace ag_cli
