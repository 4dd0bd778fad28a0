// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// An implicit surface or a volume image's iso-surface in the run pipeline (run/pipeline.h): the
// narrow band of a bounding grid around the surface of an oracle, the surface-isotropic and MV
// metrics, paths kept on the surface by a Newton step (method notes, sections 3 and 6). Included
// by implicit_problem.cpp (analytic oracles) and volume_problem.cpp (the B-spline volume oracle).

#ifndef AG_CLI_BAND_ADAPTER_H
#define AG_CLI_BAND_ADAPTER_H

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "domains/implicit_problem.h"
#include "domains/surface_model.h"
#include "render/iso_surface.h"
#include "render/surface_picture.h"
#include "run/pipeline.h"
#include "run/solve.h"
#include "run/solver_output.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Implicit_band.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Implicit_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Tensor_field_from_functor.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace ag_cli {

namespace band {

namespace AG = CGAL::Anisotropic_geodesic;

typedef Surface_traits Traits;
typedef AG::Regular_grid_3<Traits> Grid;
typedef Grid::Coordinates P3;

// Peak resident memory of the process (Linux VmHWM), in MB; 0 if unknown.
inline double peak_memory_mb()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

inline Json box_json(const std::pair<P3, P3>& b) { return {{"min", vec3_json(b.first)}, {"max", vec3_json(b.second)}}; }

inline Vec3 vec3_of(const P3& x) { return Vec3{x[0], x[1], x[2]}; }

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

// The points of `option`, projected onto the surface (Newton); each must be near it.
template <class Oracle>
std::vector<P3> project_points(const Oracle& o, const char* option, const std::vector<std::array<double, 3>>& pts)
{
  std::vector<P3> r;
  for(const auto& q : pts) {
    try {
      r.push_back(AG::project_onto_iso_surface(o, P3(q[0], q[1], q[2])));
    } catch(const AG::Invalid_input& e) {
      throw Usage_error(bad_argument(option, point_text(q), e.what()));
    }
  }
  return r;
}

template <class Oracle>
class Band_adapter
{
public:
  typedef AG::Distance_field<Grid> Field;
  typedef Implicit_metric_spec Metric_spec;
  static constexpr bool traces_paths = true;

  // `domain` is the summary's record of the oracle, built in `reconstruction_seconds`.
  Band_adapter(const Oracle& o, const Implicit_problem& p, Json domain, double reconstruction_seconds)
    : o_(o), p_(p), domain_(std::move(domain)), reconstruction_seconds_(reconstruction_seconds),
      band_start_(std::chrono::steady_clock::now()), band_(make_band(o, p, statistics_)),
      band_seconds_(seconds_since(band_start_)), seeds_(project_points(o, "seed", p.seeds)),
      probes_(project_points(o, "probe", p.probes)), targets_(project_points(o, "target", p.targets))
  {
  }

  const Metric_spec& metric() const { return p_.metric; }
  const std::vector<Metric_spec>& compare() const { return p_.compare; }

  Solution<Field> solve(const Metric_spec& m) const
  {
    Json info = {{"type", m.type}, {"spec", m.text}};
    if(m.type == "isotropic") {
      info["tensor"] = "P + eps n n^T (surface geodesic distance; P the tangent projector, eps = 0.1)";
      info["normal_factor"] = 0.1;
      const Surface_isotropic_tensor<Oracle> f{&o_, 0.1};
      return solve_with(AG::make_tensor_field<Traits, 3>(f), info);
    }
    AG::Implicit_curvature_tensor_metric<Oracle> mv(o_, m.delta, m.exponent);
    info["tensor"] = "MV = s(k1) e1 e1^T + s(k2) e2 e2^T + eps n n^T, s = 1/(delta + |k|)^p, eps = 0.1 min(s1, s2)";
    info["delta"] = m.delta;
    info["exponent"] = m.exponent;
    info["normal_factor"] = mv.normal_factor();
    return solve_with(mv, info);
  }

  // The band field on its bounding grid.
  void write_field(const Solution<Field>& s, const Output_target& out, const std::string&, Json& files) const
  {
    AG::IO::write_vtk_image(join_path(out.directory, "distance.vti"), *s.field);
    files.push_back("distance.vti");
  }

  // The iso-surface (marching cubes on the oracle) coloured by distance: surface.ply and distance.png.
  Json write_pictures(const Solution<Field>& s, const Output_target& out, const std::string& subcommand, Json& files)
  {
    const auto box = o_.bounding_box();
    const P3 lo = box.first, hi = box.second;
    const double L = (hi - lo).maxCoeff();
    std::array<int, 3> n;
    for(int a = 0; a < 3; ++a) n[a] = std::max(2, int(std::lround(mesh_cells() * (hi[a] - lo[a]) / L)));
    const double iso = o_.iso_value();
    mesh_ = iso_surface_panel([&](float x, float y, float z) { return float(o_.value(P3(x, y, z)) - iso); },
                              vec3_of(lo), vec3_of(hi), n);
    if(mesh_.vertices.empty()) return Json::object();
    Surface_panel q = panel(s);
    const std::string spec = domain_["spec"].get<std::string>();
    write_panel_ply(join_path(out.directory, "surface.ply"), q,
                    "anisotropic_geodesic " + subcommand + " on " + spec + ", metric " + p_.metric.text);
    files.push_back("surface.ply");
    if(!pictures_available()) return Json::object();
    q.title = out.title.empty() ? spec + ", metric " + p_.metric.text : out.title;
    const Picture_info info = write_surface_png({q}, join_path(out.directory, "distance.png"), view());
    files.push_back("distance.png");
    return {{"surface", "distance.png"}, {"isoline_step", info.isoline_step}, {"max_distance", info.max_value},
            {"mesh", {{"method", "CImg isosurface3d (marching cubes) on the oracle"},
                      {"cells_longest_axis", mesh_cells()},
                      {"vertices", mesh_.vertices.size()},
                      {"triangles", mesh_.triangles.size()}}}};
  }

  // The iso-surface of write_pictures() coloured by `s`, with the seeds, the targets and the paths.
  Surface_panel panel(const Solution<Field>& s) const
  {
    Surface_panel q = mesh_;
    q.value.resize(q.vertices.size());
    for(std::size_t i = 0; i < q.vertices.size(); ++i)
      q.value[i] = s.field->value_at(P3(q.vertices[i][0], q.vertices[i][1], q.vertices[i][2]));
    for(const P3& x : seeds_) q.marks.push_back(vec3_of(x));
    for(const P3& x : targets_) q.marks.push_back(vec3_of(x));
    for(const Traced_path& tp : s.paths) q.paths.push_back(tp.points);
    return q;
  }

  View view() const { return camera_view(p_.azimuth, p_.elevation); }

  void describe(Json& j, const Solution<Field>& s) const
  {
    j["domain"] = domain_;
    const double dx = band_.spacing()[0];
    j["band"] = {{"bounding_grid", {band_.sizes()[0], band_.sizes()[1], band_.sizes()[2]}},
                 {"bounding_nodes", statistics_.bounding_nodes},
                 {"spacing", dx},
                 {"origin", vec3_json(band_.origin())},
                 {"half_width_cells", p_.band},
                 {"half_width", p_.band * dx},
                 {"band_nodes", statistics_.band_nodes},
                 {"band_fraction", double(statistics_.band_nodes) / double(statistics_.bounding_nodes)},
                 {"bricks", statistics_.bricks},
                 {"candidate_bricks", statistics_.candidate_bricks},
                 {"stored_bricks", band_.number_of_blocks()},
                 {"oracle_evaluations", statistics_.evaluations},
                 {"seconds", statistics_.seconds},
                 {"peak_memory_mb", peak_memory_mb()}};
    j["grid"] = {{"nodes", band_.number_of_nodes()}};
    j["metric"] = s.metric;
    j["solver"] = s.solver;
  }

  void add_points(Json& j, const Solution<Field>& s) const
  {
    Json seeds = Json::array();
    for(std::size_t i = 0; i < seeds_.size(); ++i) {
      Json q = located(p_.seeds[i], seeds_[i]);
      q["label"] = int(i);
      q["distance"] = null_if_not_finite(s.field->value_at(seeds_[i]));
      seeds.push_back(q);
    }
    Json probes = Json::array();
    for(std::size_t i = 0; i < probes_.size(); ++i) {
      Json q = located(p_.probes[i], probes_[i]);
      double v;
      P3 g;
      q["distance"] = nullptr;
      if(s.field->interpolate(probes_[i], v, g)) {
        q["distance"] = v;
        q["gradient"] = vec3_json(g);
      }
      probes.push_back(q);
    }
    j["seeds"] = seeds;
    j["probes"] = probes;
  }

  Json targets_json(const Solution<Field>& s) const
  {
    Json targets = Json::array();
    for(std::size_t i = 0; i < targets_.size(); ++i) {
      Json q = located(p_.targets[i], targets_[i]);
      q["distance"] = null_if_not_finite(s.field->value_at(targets_[i]));
      targets.push_back(q);
    }
    return targets;
  }

  // A path's entry starts at its first point (the projected target).
  Json path_start(const Json& target, const Traced_path& tp) const
  {
    return {{"at", tp.points.empty() ? target["point"] : vec3_json(tp.points.front())}};
  }

  // Paths follow the characteristic only.
  std::optional<std::string> path_direction() const { return std::nullopt; }

  Json comparison_entry(const Solution<Field>& c) const
  {
    Json probes = Json::array();
    for(const P3& q : probes_)
      probes.push_back({{"point", vec3_json(q)}, {"distance", null_if_not_finite(c.field->value_at(q))}});
    return {{"metric", c.metric}, {"solver", c.solver}, {"probes", probes}};
  }

  void add_pictures(Json& j, const Json& pictures) const { add_surface_pictures(j, pictures); }

  void add_timings(Json& j, const Solution<Field>& s, double output_seconds) const
  {
    j["timings"] = {{"reconstruction_seconds", reconstruction_seconds_},
                    {"band_seconds", band_seconds_},
                    {"metric_and_solve_seconds", s.seconds},
                    {"path_seconds", s.path_seconds},
                    {"output_seconds", output_seconds}};
    j["peak_memory_mb"] = peak_memory_mb();
  }

private:
  static Grid make_band(const Oracle& o, const Implicit_problem& p, AG::Implicit_band_statistics& statistics)
  {
    AG::Implicit_band_options<double> bo;
    bo.half_width = p.band;
    return AG::make_implicit_band(o, p.grid, bo, &statistics);
  }

  static Json located(const std::array<double, 3>& at, const P3& x)
  {
    return Json{{"at", Json::array({at[0], at[1], at[2]})}, {"point", vec3_json(x)}};
  }

  // Marching-cubes cells along the longest axis of the box.
  int mesh_cells() const { return p_.mesh_resolution > 0 ? p_.mesh_resolution : std::min(p_.grid, 192); }

  template <class Metric>
  Solution<Field> solve_with(const Metric& metric, Json info) const
  {
    typedef AG::Fast_iterative_method<Grid, Metric, CGAL::Parallel_if_available_tag> Solver;
    const typename Solver::Stencil stencil = stencil_by_name<3, Solver>(p_.solver.stencil);
    const auto t0 = std::chrono::steady_clock::now();
    Solver solver(band_, metric, stencil);
    add_sources(solver, seeds_);
    Solution<Field> s = solve_with_settings(solver, p_.solver, std::move(info), stencil.name, t0);
    const auto t1 = std::chrono::steady_clock::now();
    // One Newton step per integration step keeps the path on the surface (method notes, section 6).
    auto projection = [this](const P3& x) { return newton_projection(o_, x); };
    for(const P3& t : targets_) {
      std::vector<P3> points;
      const AG::Path_result<double> r =
          AG::trace_anisotropic_geodesic_path(*s.field, metric, seeds_, t, std::back_inserter(points),
                                              CGAL::parameters::projection_functor(projection));
      std::vector<Vec3> xyz;
      for(const P3& q : points) xyz.push_back(vec3_of(q));
      s.paths.push_back(traced_path(r, std::move(xyz), r.coordinate_length));
    }
    s.path_seconds = seconds_since(t1);
    return s;
  }

  const Oracle& o_;
  const Implicit_problem& p_;
  const Json domain_;
  const double reconstruction_seconds_;
  const std::chrono::steady_clock::time_point band_start_;
  AG::Implicit_band_statistics statistics_;
  const Grid band_;
  const double band_seconds_;
  const std::vector<P3> seeds_, probes_, targets_;
  Surface_panel mesh_;
};

} // namespace band

/// Runs `subcommand` on the iso-surface of the oracle `o` (recorded in the summary as `domain`,
/// built in `reconstruction_seconds`) through the pipeline.
template <class Oracle>
Json run_band_problem(const Oracle& o, const Implicit_problem& p, const Output_target& out,
                      const std::string& subcommand, Json domain, double reconstruction_seconds)
{
  band::Band_adapter<Oracle> a(o, p, std::move(domain), reconstruction_seconds);
  return run_pipeline(a, out, subcommand);
}

} // namespace ag_cli

#endif // AG_CLI_BAND_ADAPTER_H
