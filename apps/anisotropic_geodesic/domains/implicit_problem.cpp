// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// CImg first: nifti1.h (through read_volume_image.h) defines DT_UNKNOWN and other macros that
// break <dirent.h>, which CImg includes.
#ifdef AG_HAVE_CIMG
#ifndef cimg_display
#define cimg_display 0
#endif
#include <CImg.h>
#endif

#include "domains/implicit_problem.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "run/solver_output.h"
#include "domains/surface_model.h"
#include "render/surface_picture.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Implicit_band.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Bspline_volume_oracle.h>
#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>
#include <CGAL/Anisotropic_geodesic/IO/read_volume_image.h>
#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_polyline.h>
#include <CGAL/Anisotropic_geodesic/Metric/Implicit_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Tensor_field_from_functor.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef Surface_traits Traits;
typedef AG::Regular_grid_3<Traits> Grid;
typedef Grid::Coordinates P3;
typedef AG::Distance_field<Grid> Field;

std::string point_text(const std::array<double, 3>& p)
{
  std::ostringstream s;
  s << p[0] << "," << p[1] << "," << p[2];
  return s.str();
}

Json vec3_json(const P3& v) { return Json::array({v[0], v[1], v[2]}); }

// Peak resident memory of the process (Linux VmHWM), in MB; 0 if unknown.
double peak_memory_mb()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

// "sphere:2", "torus:R=2,r=1", "ellipsoid:3,2,1": values positional or key=value.
std::vector<double> implicit_values(const std::string& spec, const std::vector<std::string>& keys,
                                    const std::vector<double>& defaults)
{
  std::vector<double> v = defaults;
  const std::size_t colon = spec.find(':');
  if(colon == std::string::npos) return v;
  std::stringstream items(spec.substr(colon + 1));
  std::string item;
  std::size_t position = 0;
  while(std::getline(items, item, ',')) {
    const std::size_t eq = item.find('=');
    std::size_t k = position++;
    std::string value = item;
    if(eq != std::string::npos) {
      const std::string key = item.substr(0, eq);
      value = item.substr(eq + 1);
      k = std::size_t(std::find(keys.begin(), keys.end(), key) - keys.begin());
      if(k == keys.size())
        throw Usage_error(bad_argument("implicit", spec, "unknown value '" + key + "'"));
    }
    if(k >= keys.size()) throw Usage_error(bad_argument("implicit", spec, "too many values"));
    v[k] = parse_number("implicit", value);
  }
  return v;
}

// The surface-isotropic tensor P + eps n n^T (P the tangent projector): the surface geodesic
// distance in the band, with the same normal factor 0.1 as MV (method notes, section 3). The
// plain 3D identity would measure the Euclidean distance through the band instead.
template <class Oracle>
struct Surface_isotropic_tensor
{
  const Oracle* oracle;
  double normal_factor = 0.1;
  Eigen::Matrix3d operator()(const P3& x) const
  {
    double f;
    P3 g;
    Eigen::Matrix3d H;
    oracle->derivatives(x, f, g, H);
    const double gn = g.norm();
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
    if(gn > 0 && std::isfinite(gn)) {
      const P3 n = g / gn;
      M -= (1 - normal_factor) * n * n.transpose();
    }
    return M;
  }
};

template <class Oracle>
P3 newton_projection(const Oracle& o, const P3& x)
{
  P3 p = x;
  for(int it = 0; it < 2; ++it) {
    double f;
    P3 g;
    Eigen::Matrix3d H;
    o.derivatives(p, f, g, H);
    const double g2 = g.squaredNorm();
    if(!(g2 > 0) || !std::isfinite(g2) || !std::isfinite(f)) return p;
    p -= ((f - o.iso_value()) / g2) * g;
  }
  return p;
}

struct Traced_path
{
  P3 target;
  std::vector<P3> points;
  AG::Path_result<double> result;
};

struct Solved
{
  std::unique_ptr<Field> field;
  std::vector<Traced_path> paths;
  Json metric;
  std::string stencil;
  AG::Fim_options<double> options;
  double seconds = 0;
  double path_seconds = 0;
};

template <class Oracle, class Metric>
Solved solve_with(const Oracle& o, const Grid& band, const Metric& metric, const std::vector<P3>& sources,
                  const std::vector<P3>& targets, const Solver_settings& settings, Json info)
{
  typedef AG::Fast_iterative_method<Grid, Metric, CGAL::Parallel_if_available_tag> Solver;
  typename Solver::Stencil stencil = Solver::Local_update::default_stencil();
  if(!settings.stencil.empty()) {
    try {
      stencil = AG::grid_stencil_by_name<3>(settings.stencil);
    } catch(const AG::Invalid_input& e) {
      throw Usage_error(bad_argument("stencil", settings.stencil, e.what()));
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  Solver solver(band, metric, stencil);
  for(std::size_t i = 0; i < sources.size(); ++i) solver.add_source(sources[i], int(i));
  Solved s;
  s.options = make_options(settings);
  s.field = std::make_unique<Field>(solver.solve(s.options));
  s.seconds = seconds_since(t0);
  s.metric = std::move(info);
  s.stencil = stencil.name;
  const auto t1 = std::chrono::steady_clock::now();
  // One Newton step per integration step keeps the path on the surface (method notes, section 6).
  auto projection = [&o](const P3& x) { return newton_projection(o, x); };
  for(const P3& t : targets) {
    Traced_path tp;
    tp.target = t;
    tp.result = AG::trace_anisotropic_geodesic_path(*s.field, metric, sources, t, std::back_inserter(tp.points),
                                                    CGAL::parameters::projection_functor(projection));
    s.paths.push_back(std::move(tp));
  }
  s.path_seconds = seconds_since(t1);
  return s;
}

template <class Oracle>
Solved solve(const Oracle& o, const Grid& band, const Implicit_metric_spec& m, const std::vector<P3>& sources,
             const std::vector<P3>& targets, const Solver_settings& settings)
{
  Json info = {{"type", m.type}, {"spec", m.text}};
  if(m.type == "isotropic") {
    info["tensor"] = "P + eps n n^T (surface geodesic distance; P the tangent projector, eps = 0.1)";
    info["normal_factor"] = 0.1;
    const Surface_isotropic_tensor<Oracle> f{&o, 0.1};
    return solve_with(o, band, AG::make_tensor_field<Traits, 3>(f), sources, targets, settings, info);
  }
  AG::Implicit_curvature_tensor_metric<Oracle> mv(o, m.delta, m.exponent);
  info["tensor"] = "MV = s(k1) e1 e1^T + s(k2) e2 e2^T + eps n n^T, s = 1/(delta + |k|)^p, eps = 0.1 min(s1, s2)";
  info["delta"] = m.delta;
  info["exponent"] = m.exponent;
  info["normal_factor"] = mv.normal_factor();
  return solve_with(o, band, mv, sources, targets, settings, info);
}

Json path_json(const Traced_path& tp, bool with_points)
{
  Json j = {{"at", vec3_json(tp.points.empty() ? tp.target : tp.points.front())}};
  j["reached"] = tp.result.reached;
  if(!tp.result.reached) j["reason"] = tp.result.reason;
  j["source"] = tp.result.source_index;
  j["g_target"] = tp.result.g_target;
  j["ag_length"] = tp.result.ag_length;
  j["length_3d"] = tp.result.coordinate_length;
  j["steps"] = tp.result.number_of_steps;
  if(with_points) {
    Json pts = Json::array();
    for(const P3& q : tp.points) pts.push_back(vec3_json(q));
    j["points"] = pts;
  }
  return j;
}

// The iso-surface as a triangle mesh, by CImg's marching cubes on the oracle sampled on a block
// of `cells` cells along the longest axis of the box (a library routine, as the issue asks).
template <class Oracle>
Surface_panel iso_surface_mesh(const Oracle& o, int cells)
{
  Surface_panel panel;
#ifdef AG_HAVE_CIMG
  const auto box = o.bounding_box();
  const P3 lo = box.first, hi = box.second;
  const double L = (hi - lo).maxCoeff();
  int n[3];
  for(int a = 0; a < 3; ++a) n[a] = std::max(2, int(std::lround(cells * (hi[a] - lo[a]) / L)));
  const double iso = o.iso_value();
  auto f = [&](float x, float y, float z) { return float(o.value(P3(x, y, z)) - iso); };
  cimg_library::CImgList<unsigned int> faces;
  const cimg_library::CImg<float> v = cimg_library::CImg<float>::isosurface3d(
      faces, f, 0.f, float(lo[0]), float(lo[1]), float(lo[2]), float(hi[0]), float(hi[1]), float(hi[2]), n[0], n[1],
      n[2]);
  panel.vertices.reserve(v.width());
  for(int i = 0; i < v.width(); ++i) panel.vertices.push_back(Vec3{v(i, 0), v(i, 1), v(i, 2)});
  panel.triangles.reserve(faces.size());
  for(const auto& t : faces)
    if(t.size() >= 3) panel.triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
#else
  (void)o;
  (void)cells;
#endif
  return panel;
}

Surface_panel coloured_panel(const Surface_panel& mesh, const Solved& s, const std::vector<P3>& marks)
{
  Surface_panel p = mesh;
  p.value.resize(p.vertices.size());
  for(std::size_t i = 0; i < p.vertices.size(); ++i)
    p.value[i] = s.field->value_at(P3(p.vertices[i][0], p.vertices[i][1], p.vertices[i][2]));
  for(const P3& q : marks) p.marks.push_back(Vec3{q[0], q[1], q[2]});
  for(const auto& tp : s.paths) {
    std::vector<Vec3> line;
    for(const P3& q : tp.points) line.push_back(Vec3{q[0], q[1], q[2]});
    p.paths.push_back(line);
  }
  return p;
}

std::vector<P3> project_points(const char* option, const std::vector<std::array<double, 3>>& pts,
                               const std::function<P3(const P3&)>& project)
{
  std::vector<P3> r;
  for(const auto& q : pts) {
    try {
      r.push_back(project(P3(q[0], q[1], q[2])));
    } catch(const AG::Invalid_input& e) {
      throw Usage_error(bad_argument(option, point_text(q), e.what()));
    }
  }
  return r;
}

template <class Oracle>
Json run_on(const Oracle& o, const Implicit_problem& p, const Output_target& out, const std::string& subcommand,
            Json domain, double reconstruction_seconds, bool cull = true)
{
  // Band.
  const auto tb = std::chrono::steady_clock::now();
  AG::Implicit_band_options<double> bo;
  bo.half_width = p.band;
  // Volume oracles bound f and |grad f| exactly over a brick (`bounds_on_box()`), so culling
  // keeps every band node; `cull = false` evaluates every node (for comparisons).
  if(!cull) bo.lipschitz = std::numeric_limits<double>::infinity();
  AG::Implicit_band_statistics bs;
  const Grid band = AG::make_implicit_band(o, p.grid, bo, &bs);
  const double band_seconds = seconds_since(tb);

  // Points, projected onto the surface (Newton); each must be near the surface.
  auto project = [&o](const P3& x) { return AG::project_onto_iso_surface(o, x); };
  const std::vector<P3> seeds = project_points("seed", p.seeds, project);
  const std::vector<P3> probes = project_points("probe", p.probes, project);
  const std::vector<P3> targets = project_points("target", p.targets, project);

  prepare_output_directory(out.directory);
  const Solved s = solve(o, band, p.metric, seeds, targets, p.solver);
  const Field& field = *s.field;

  const auto t1 = std::chrono::steady_clock::now();
  Json files = {"summary.json", "distance.vti"};
  AG::IO::write_vtk_image(join_path(out.directory, "distance.vti"), field);
  if(!s.paths.empty()) {
    std::vector<std::vector<Traits::Point_3>> lines;
    for(const auto& tp : s.paths) {
      std::vector<Traits::Point_3> line;
      for(const P3& q : tp.points) line.emplace_back(q[0], q[1], q[2]);
      lines.push_back(line);
    }
    AG::IO::write_vtk_polylines(join_path(out.directory, "path.vtp"), lines);
    files.push_back("path.vtp");
  }
  std::vector<P3> marks = seeds;
  marks.insert(marks.end(), targets.begin(), targets.end());
  View view;
  view.azimuth = p.azimuth;
  view.elevation = p.elevation;
  const int mesh_cells = p.mesh_resolution > 0 ? p.mesh_resolution : std::min(p.grid, 192);
  const Surface_panel mesh = iso_surface_mesh(o, mesh_cells);
  Json pictures = Json::object();
  Json comparison = Json::array();
  if(!mesh.vertices.empty()) {
    Surface_panel panel = coloured_panel(mesh, s, marks);
    std::vector<Traits::Point_3> pts;
    for(const Vec3& q : panel.vertices) pts.emplace_back(q[0], q[1], q[2]);
    AG::IO::Ply_distance_options po;
    for(const Rgb8& c : vertex_colours(panel.value)) po.colours.push_back(CGAL::IO::Color(c[0], c[1], c[2]));
    po.comments = "anisotropic_geodesic " + subcommand + " on " + domain["spec"].get<std::string>() + ", metric " +
                  p.metric.text;
    AG::IO::write_distance_PLY(join_path(out.directory, "surface.ply"), pts, panel.triangles, panel.value, po);
    files.push_back("surface.ply");
    if(pictures_available()) {
      panel.title = out.title.empty() ? domain["spec"].get<std::string>() + ", metric " + p.metric.text : out.title;
      const Picture_info info = write_surface_png({panel}, join_path(out.directory, "distance.png"), view);
      files.push_back("distance.png");
      pictures = {{"surface", "distance.png"}, {"isoline_step", info.isoline_step}, {"max_distance", info.max_value},
                  {"mesh", {{"method", "CImg isosurface3d (marching cubes) on the oracle"},
                            {"cells_longest_axis", mesh_cells},
                            {"vertices", mesh.vertices.size()},
                            {"triangles", mesh.triangles.size()}}}};
    }
  }
  if(!p.compare.empty()) {
    std::vector<Surface_panel> panels;
    for(const Implicit_metric_spec& m : p.compare) {
      const Solved c = m.text == p.metric.text ? Solved() : solve(o, band, m, seeds, targets, p.solver);
      const Solved& cs = m.text == p.metric.text ? s : c;
      Json paths_c = Json::array();
      for(const auto& tp : cs.paths) paths_c.push_back(path_json(tp, false));
      Json probes_c = Json::array();
      for(std::size_t i = 0; i < probes.size(); ++i)
        probes_c.push_back({{"point", vec3_json(probes[i])}, {"distance", null_if_not_finite(cs.field->value_at(probes[i]))}});
      comparison.push_back({{"metric", cs.metric},
                            {"solver", solver_json(cs.field->statistics(), cs.stencil, cs.options)},
                            {"probes", probes_c},
                            {"paths", paths_c}});
      if(!mesh.vertices.empty()) {
        Surface_panel q = coloured_panel(mesh, cs, marks);
        q.title = m.text;
        panels.push_back(std::move(q));
      }
    }
    if(!panels.empty() && pictures_available()) {
      write_surface_png(panels, join_path(out.directory, "compare.png"), view);
      files.push_back("compare.png");
      pictures["comparison"] = "compare.png";
    }
  }

  auto located = [](const std::array<double, 3>& at, const P3& x) {
    return Json{{"at", Json::array({at[0], at[1], at[2]})}, {"point", vec3_json(x)}};
  };
  Json seeds_j = Json::array();
  for(std::size_t i = 0; i < seeds.size(); ++i) {
    Json j = located(p.seeds[i], seeds[i]);
    j["label"] = int(i);
    j["distance"] = null_if_not_finite(field.value_at(seeds[i]));
    seeds_j.push_back(j);
  }
  Json probes_j = Json::array();
  for(std::size_t i = 0; i < probes.size(); ++i) {
    Json j = located(p.probes[i], probes[i]);
    double v;
    P3 g;
    j["distance"] = nullptr;
    if(field.interpolate(probes[i], v, g)) {
      j["distance"] = v;
      j["gradient"] = vec3_json(g);
    }
    probes_j.push_back(j);
  }
  Json targets_j = Json::array();
  for(std::size_t i = 0; i < targets.size(); ++i) {
    Json j = located(p.targets[i], targets[i]);
    j["distance"] = null_if_not_finite(field.value_at(targets[i]));
    targets_j.push_back(j);
  }
  Json paths = Json::array();
  for(const auto& tp : s.paths) paths.push_back(path_json(tp, true));

  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", subcommand}};
  j["command"] = out.command_line;
  j["domain"] = domain;
  const double dx = band.spacing()[0];
  j["band"] = {{"bounding_grid", {band.sizes()[0], band.sizes()[1], band.sizes()[2]}},
               {"bounding_nodes", bs.bounding_nodes},
               {"spacing", dx},
               {"origin", vec3_json(band.origin())},
               {"half_width_cells", p.band},
               {"half_width", p.band * dx},
               {"band_nodes", bs.band_nodes},
               {"band_fraction", double(bs.band_nodes) / double(bs.bounding_nodes)},
               {"bricks", bs.bricks},
               {"candidate_bricks", bs.candidate_bricks},
               {"stored_bricks", band.number_of_blocks()},
               {"oracle_evaluations", bs.evaluations},
               {"seconds", bs.seconds},
               {"peak_memory_mb", peak_memory_mb()}};
  j["grid"] = {{"nodes", band.number_of_nodes()}};
  j["metric"] = s.metric;
  j["solver"] = solver_json(field.statistics(), s.stencil, s.options);
  j["seeds"] = seeds_j;
  j["probes"] = probes_j;
  if(subcommand == "path" || !targets.empty()) {
    j["targets"] = targets_j;
    j["paths"] = paths;
    if(!paths.empty()) j["path"] = paths[0];
  }
  if(!comparison.empty()) j["comparison"] = comparison;
  j["pictures"] = pictures;
  if(pictures.contains("surface"))
    j["picture"] = {{"file", pictures.contains("comparison") ? "compare.png" : "distance.png"}};
  j["files"] = files;
  j["timings"] = {{"reconstruction_seconds", reconstruction_seconds},
                  {"band_seconds", band_seconds},
                  {"metric_and_solve_seconds", s.seconds},
                  {"path_seconds", s.path_seconds},
                  {"output_seconds", seconds_since(t1)}};
  j["peak_memory_mb"] = peak_memory_mb();
  write_json(join_path(out.directory, "summary.json"), j);
  return j;
}

Json box_json(const std::pair<P3, P3>& b)
{
  return {{"min", vec3_json(b.first)}, {"max", vec3_json(b.second)}};
}

} // namespace

Implicit_metric_spec parse_implicit_metric(const std::string& metric, const std::optional<std::string>& delta)
{
  Implicit_metric_spec m;
  m.text = metric;
  const std::size_t colon = metric.find(':');
  m.type = metric.substr(0, colon);
  if(m.type != "isotropic" && m.type != "curvature")
    throw Usage_error(bad_argument("metric", metric, "an implicit surface takes the metric isotropic or curvature[:p=..]"));
  if(colon != std::string::npos) {
    std::stringstream items(metric.substr(colon + 1));
    std::string item;
    while(std::getline(items, item, ',')) {
      const std::size_t eq = item.find('=');
      const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
      if(key == "p" && m.type == "curvature") m.exponent = parse_number("metric", value);
      else throw Usage_error(bad_argument("metric", metric, "unknown setting '" + key + "' (curvature: p)"));
    }
  }
  if(delta) m.delta = parse_number("delta", *delta);
  return m;
}

std::string implicit_help()
{
  return "  sphere[:R]             sphere of radius R (default 1) at the origin, f = R^2 - |x|^2\n"
         "  torus[:R,r]            ring torus about z, radii R > r (default 2,1), signed-distance form\n"
         "  ellipsoid[:a,b,c]      ellipsoid of semi-axes a, b, c (default 3,2,1)\n"
         "  --volume FILE --iso V  the iso-surface V of a volume image (.inr, .inr.gz, .nii, .nii.gz),\n"
         "                         cubic B-spline interpolation; --smoothing SIGMA pre-smooths it\n";
}

Json run_implicit_problem(const Implicit_problem& p, const Output_target& out, const std::string& subcommand)
{
  if(p.seeds.empty()) throw Usage_error("missing --seed: give at least one seed point x,y,z");
  if(p.grid < 3) throw Usage_error(bad_argument("grid", std::to_string(p.grid), "at least 3 nodes along the longest axis"));
  if(!(p.band > 0)) {
    std::ostringstream s;
    s << p.band;
    throw Usage_error(bad_argument("band", s.str(), "the band half-width in cells must be positive"));
  }
  const auto t0 = std::chrono::steady_clock::now();
  if(!p.volume_file.empty()) {
    if(!p.iso) throw Usage_error("missing --iso: give the iso-value of the surface in the volume image");
    const auto image = AG::IO::read_volume_image<double>(p.volume_file);
    AG::Bspline_volume_options bo;
    bo.smoothing_sigma = p.smoothing;
    const AG::Bspline_volume_oracle<Traits> o(image, *p.iso, bo);
    const double reconstruction = seconds_since(t0);
    const auto range = image.value_range();
    Json domain = {{"type", "volume"},
                   {"spec", p.volume_file + " iso " + format_number(*p.iso)},
                   {"file", p.volume_file},
                   {"iso", *p.iso},
                   {"dimensions", {image.dimensions()[0], image.dimensions()[1], image.dimensions()[2]}},
                   {"spacing", vec3_json(image.spacing())},
                   {"value_range", {double(range.first), double(range.second)}},
                   {"reconstruction", "cubic B-spline, interpolating prefilter"},
                   {"smoothing_sigma", p.smoothing},
                   {"bounding_box", box_json(o.bounding_box())}};
    return run_on(o, p, out, subcommand, domain, reconstruction);
  }
  const std::string& spec = p.implicit_spec;
  const std::string name = spec.substr(0, spec.find(':'));
  Json domain = {{"type", "implicit"}, {"surface", name}, {"spec", spec}};
  if(name == "sphere") {
    const std::vector<double> v = implicit_values(spec, {"R"}, {1});
    const AG::Implicit_sphere<Traits> o(P3(0, 0, 0), v[0]);
    domain["parameters"] = {{"R", v[0]}};
    domain["bounding_box"] = box_json(o.bounding_box());
    return run_on(o, p, out, subcommand, domain, seconds_since(t0));
  }
  if(name == "torus") {
    const std::vector<double> v = implicit_values(spec, {"R", "r"}, {2, 1});
    const AG::Implicit_torus<Traits> o(v[0], v[1], AG::Implicit_function_form::Signed_distance);
    domain["parameters"] = {{"R", v[0]}, {"r", v[1]}};
    domain["bounding_box"] = box_json(o.bounding_box());
    return run_on(o, p, out, subcommand, domain, seconds_since(t0));
  }
  if(name == "ellipsoid") {
    const std::vector<double> v = implicit_values(spec, {"a", "b", "c"}, {3, 2, 1});
    const AG::Implicit_ellipsoid<Traits> o(v[0], v[1], v[2]);
    domain["parameters"] = {{"a", v[0]}, {"b", v[1]}, {"c", v[2]}};
    domain["bounding_box"] = box_json(o.bounding_box());
    return run_on(o, p, out, subcommand, domain, seconds_since(t0));
  }
  throw Usage_error(bad_argument("implicit", spec, "unknown implicit surface (sphere, torus, ellipsoid)"));
}

} // namespace ag_cli
