// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `segment`: multi-level local shape clusters and their generalised Voronoi labels (paper
// section 5.1) on a parametric surface, with the signature of every cluster (section 5.2), which
// `match` compares between shapes.

#include "commands/segment_command.h"

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/common_options.h"
#include "commands/parse_arguments.h"
#include "domains/mesh_problem.h"
#include "domains/surface_model.h"
#include "domains/surface_problem.h"
#include "domains/surface_support.h"
#include "render/surface_picture.h"
#include "run/solver_output.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/parametric_grid_maps.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>
#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>

#include <CGAL/property_map.h>

#include <chrono>
#include <filesystem>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef AG::Curvature_tensor_metric<Any_surface> MC_metric;
typedef AG::Isotropic_surface_metric<Any_surface> Iso_metric;
typedef AG::Difference_curvature_tensor_metric<Any_surface, Surface_grid> MDC_metric;

po::options_description segment_options()
{
  po::options_description d("Segmentation");
  d.add_options()
    ("help,h", "print this help and exit")
    ("surface", po::value<std::string>(), "the parametric surface NAME[:values] (see below), or --mesh FILE")
    ("metric", po::value<std::string>(), "difference[:p=..,delta_dc=..,mode=..] (MDC, default; seeds by g1 g2), "
                                         "curvature[:p=..] (MC; seeds by |K|) or isotropic (geodesic distance; "
                                         "seeds by |K|, paper Fig. 6a)")
    ("delta", po::value<std::string>(), "delta of s = 1/(delta + |k|), absolute (default 0.1)")
    ("delta-relative", po::value<std::string>(), "delta relative to the bounding-box diagonal")
    ("grid", po::value<std::string>(), "--surface: nodes along u and v, NUxNV (default 200x200)")
    ("levels", po::value<std::string>(), "number of levels with the default radius (default 1)")
    ("epsilon", po::value<std::vector<std::string>>(), "the radius of a level, repeatable, decreasing "
                                                        "(overrides --levels)")
    ("radius", po::value<std::string>(), "the default radius: per-seed (default: a fraction of the largest "
                                         "distance from each seed) or global (one radius per region, from its "
                                         "first seed)")
    ("fraction", po::value<std::string>(), "the fraction of the largest distance in the default radius (default 0.5, "
                                           "the paper's half)")
    ("threads", po::value<std::string>(), "solver threads (0: every core, default); the result does not depend on it")
    ("tolerance", po::value<std::string>(), "the solver's convergence tolerance")
    ("verbose", po::bool_switch(), "progress on stderr")
    ("title", po::value<std::string>(), "caption of the pictures")
    ("out", po::value<std::string>(), "output directory");
  d.add(mesh_options());
  return d;
}

// --levels, --epsilon, --radius, --fraction, for every domain.
AG::Shape_cluster_options<double> read_cluster_options(const po::variables_map& vm)
{
  AG::Shape_cluster_options<double> o;
  if(vm.count("levels")) o.number_of_levels = parse_count("levels", vm["levels"].as<std::string>());
  for(const std::string& e : repeated_option(vm, "epsilon")) {
    const double v = parse_number("epsilon", e);
    if(!(v > 0)) throw Usage_error(bad_argument("epsilon", e, "a radius must be positive"));
    if(!o.epsilons.empty() && !(v < o.epsilons.back()))
      throw Usage_error(bad_argument("epsilon", e, "the radii of the levels must decrease"));
    o.epsilons.push_back(v);
  }
  if(vm.count("radius")) {
    const std::string r = vm["radius"].as<std::string>();
    if(r == "per-seed") o.radius = AG::Shape_cluster_radius::PER_SEED;
    else if(r == "global") o.radius = AG::Shape_cluster_radius::GLOBAL;
    else throw Usage_error(bad_argument("radius", r, "per-seed or global"));
  }
  if(vm.count("fraction")) {
    const std::string f = vm["fraction"].as<std::string>();
    o.fraction = parse_number("fraction", f);
    if(!(o.fraction > 0 && o.fraction <= 1))
      throw Usage_error(bad_argument("fraction", f, "the fraction must lie in (0, 1]"));
  }
  return o;
}

Solver_settings read_segment_solver(const po::variables_map& vm)
{
  Solver_settings s;
  if(vm.count("threads")) s.threads = parse_count("threads", vm["threads"].as<std::string>());
  if(vm.count("tolerance")) s.tolerance = parse_number("tolerance", vm["tolerance"].as<std::string>());
  s.verbose = vm["verbose"].as<bool>();
  return s;
}

Segment_problem read_segment_problem(const po::variables_map& vm)
{
  const std::string spec = required_option(
    vm, "surface", "segmentation runs on a parametric surface or a mesh, for instance --surface torus:2,1 or --mesh FILE");
  Segment_problem p(make_surface("surface", spec));
  p.surface_spec = spec;
  p.grid = read_surface_grid(vm);
  for(const char* o : {"mesh", "subdivide", "view", "up"})
    if(vm.count(o)) throw Usage_error(std::string("--") + o + " applies to --mesh only");
  p.metric = read_surface_metric(vm, "difference");
  p.options = read_cluster_options(vm);
  p.solver = read_segment_solver(vm);
  return p;
}

Mesh_segment_problem read_mesh_segment_problem(const po::variables_map& vm)
{
  if(vm.count("surface")) throw Usage_error("--surface and --mesh exclude each other: give one domain");
  Mesh_segment_problem p;
  p.mesh = read_mesh_problem(vm);
  // The default metric of a segmentation is MDC (read_mesh_problem's is MC).
  p.mesh.metric = read_mesh_metric(vm, "difference");
  p.options = read_cluster_options(vm);
  p.mesh.solver = read_segment_solver(vm);
  return p;
}

std::string radius_name(AG::Shape_cluster_radius r)
{
  return r == AG::Shape_cluster_radius::GLOBAL ? "global" : "per-seed";
}

Json statistics_json(const AG::Shape_cluster_statistics& s)
{
  return {{"solves", s.solves}, {"node_updates", s.node_updates}, {"node_visits", s.node_visits},
          {"seconds", s.seconds}};
}

} // namespace

Json segmentation_json(int levels, const AG::Shape_cluster_options<double>& options, const std::string& key_name,
                       const std::string& mode, const AG::Shape_cluster_statistics& statistics, Json per_level)
{
  Json eps = Json::array();
  for(double e : options.epsilons) eps.push_back(e);
  return {{"levels", levels},
          {"levels_requested", options.epsilons.empty() ? options.number_of_levels : int(options.epsilons.size())},
          {"saturated_levels", statistics.saturated_levels},
          {"epsilons", eps},
          {"radius", radius_name(options.radius)},
          {"fraction", options.fraction},
          {"seed_order", key_name},
          {"signature", "eigenvalues of the area-weighted centred covariance of (l1+, l1-, l2+, l2-), MDC " + mode},
          {"statistics", statistics_json(statistics)},
          {"per_level", std::move(per_level)}};
}

Json finish_segment_summary(Json j, const std::vector<Surface_panel>& panels, View view,
                            const AG::Shape_cluster_statistics& statistics, int threads, double segment_seconds,
                            Json segments, Json files, std::chrono::steady_clock::time_point output_start,
                            const Output_target& out)
{
  Json pictures = Json::object();
  if(pictures_available()) {
    view.panel_size = panels.size() > 2 ? 420 : 520;
    write_surface_png(panels, join_path(out.directory, "segments.png"), view);
    files.push_back("segments.png");
    pictures["segments"] = "segments.png";
    j["picture"] = {{"file", "segments.png"}};
  }
  j["solver"] = {{"solves", statistics.solves}, {"node_updates", statistics.node_updates}, {"threads", threads},
                 {"seconds", segment_seconds}};
  j["segments"] = std::move(segments);
  j["pictures"] = pictures;
  j["files"] = std::move(files);
  j["timings"] = {{"segment_seconds", segment_seconds}, {"output_seconds", seconds_since(output_start)}};
  write_json(join_path(out.directory, "summary.json"), j);
  return j;
}

std::string level_title(const std::string& title, int level, std::size_t clusters)
{
  std::ostringstream s;
  s << (title.empty() ? "" : title + ", ") << "level " << level << ": " << clusters << " clusters";
  return s.str();
}

namespace {

template <class Metric>
AG::Shape_clusters<Surface_grid> run_segmentation(const Segment_problem& p, const Surface_grid& grid,
                                                  const Metric& metric, std::string& key_name)
{
  AG::Shape_cluster_options<double> o = p.options;
  o.solver = make_options(p.solver);
  AG::Shape_cluster_segmentation<Surface_grid, Metric, CGAL::Parallel_if_available_tag> seg(grid, metric);
  if constexpr(std::is_same<Metric, MC_metric>::value || std::is_same<Metric, Iso_metric>::value) {
    // MC's default order is |K| too; the isotropic metric has no curvature, so the keys are given.
    key_name = "|K| (Gaussian curvature)";
    const std::vector<double> key = AG::parametric_gaussian_curvature_keys(p.surface, grid);
    return seg.segment(CGAL::make_property_map(key), o);
  } else {
    key_name = "g1 g2 (difference-curvature eigenvalues)";
    return seg.segment(o);
  }
}

} // namespace

Json segment_surface(const Segment_problem& p, const Output_target& out)
{
  const auto t0 = std::chrono::steady_clock::now();
  const Surface_grid grid = AG::make_parameter_grid(p.surface, p.grid[0], p.grid[1]);
  const double diagonal = bounding_box_diagonal(p.surface, grid);
  const double delta = effective_delta(p.metric, diagonal);
  prepare_output_directory(out.directory);
  const auto mode = p.metric.mode == "paper" ? AG::Difference_curvature_mode::PAPER_LITERAL
                                             : AG::Difference_curvature_mode::NORMALISED;
  // The signatures compare transported curvature differences (MDC, normalised by default) whatever
  // metric drives the waves.
  const MDC_metric mdc(p.surface, grid, delta, p.metric.delta_dc, mode, p.metric.exponent);
  std::string key_name;
  const AG::Shape_clusters<Surface_grid> clusters =
    p.metric.type == "curvature"   ? run_segmentation(p, grid, MC_metric(p.surface, delta, p.metric.exponent), key_name)
    : p.metric.type == "isotropic" ? run_segmentation(p, grid, Iso_metric(p.surface), key_name)
                                   : run_segmentation(p, grid, mdc, key_name);
  const double segment_seconds = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  const std::vector<double> areas = AG::parametric_node_areas(p.surface, grid);
  Json levels = Json::array(), segments = Json::array();
  std::vector<Surface_panel> panels;
  describe_levels(
      clusters, AG::make_difference_curvature_map(mdc), CGAL::make_property_map(areas), out.title,
      [&](int level) { return surface_label_panel(p.surface, grid, clusters.labels(level)); },
      [&](Surface_grid::Node_index n) {
        const auto x = grid.coordinates(n);
        const std::array<double, 2> uv{{x[0], x[1]}};
        const Eigen::Vector3d q = point_of(p.surface, uv[0], uv[1]);
        return std::make_pair(at_json(p.surface, uv), Vec3{q[0], q[1], q[2]});
      },
      levels, segments, panels);

  Json files = {"summary.json", "segments.ply"};
  {
    // The finest level's labels and colours on the sampled surface.
    const Surface_panel& finest = panels.back();
    std::vector<Surface_traits::Point_3> pts;
    for(const Vec3& q : finest.vertices) pts.emplace_back(q[0], q[1], q[2]);
    AG::IO::Ply_distance_options po;
    po.labels = finest.label;
    for(int l : finest.label) {
      const Rgb8 c = label_colour(l);
      po.colours.push_back(CGAL::IO::Color(c[0], c[1], c[2]));
    }
    po.comments = "anisotropic_geodesic segment on " + p.surface_spec + ", metric " + p.metric.text +
                  "; label: the finest level's cluster; distance: not computed (NaN)";
    const std::vector<double> none(pts.size(), std::numeric_limits<double>::quiet_NaN());
    AG::IO::write_distance_PLY(join_path(out.directory, "segments.ply"), pts, finest.triangles, none, po);
  }
  View view;

  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", "segment"}};
  j["command"] = out.command_line;
  const Surface_model& m = p.surface.model();
  j["domain"] = {{"type", "parametric"},
                 {"surface", m.name},
                 {"spec", p.surface_spec},
                 {"parameters", m.parameters},
                 {"description", m.description},
                 {"bounding_box_diagonal", diagonal}};
  j["grid"] = grid_json(grid);
  j["metric"] = metric_json(p.metric, delta, diagonal);
  j["segmentation"] = segmentation_json(clusters.number_of_levels(), p.options, key_name, p.metric.mode,
                                       clusters.statistics(), levels);
  return finish_segment_summary(std::move(j), panels, view, clusters.statistics(), p.solver.threads, segment_seconds,
                                std::move(segments), std::move(files), t1, out);
}

int run_segment(const Invocation& in)
{
  const po::variables_map vm = parse_options(in.args, segment_options());
  if(vm.count("help")) {
    std::cout << "usage: anisotropic_geodesic segment --surface NAME[:values] [--grid NUxNV]\n"
                 "                                    [--metric difference|curvature|isotropic]\n"
                 "                                    [--levels N | --epsilon E ...] --out DIR\n"
                 "       anisotropic_geodesic segment --mesh FILE [--subdivide N] [--metric difference|curvature|isotropic]\n"
                 "                                    [--levels N | --epsilon E ...] --out DIR\n\n"
                 "Segments the surface or the mesh into local shape clusters (paper section 5.1): seeds in\n"
                 "increasing order of the curvature key, each seed's wave stops at the radius epsilon and covers its nodes, then one\n"
                 "multi-source solve gives the generalised Voronoi labels; further levels refine every cluster.\n"
                 "Every cluster gets its signature (the sorted eigenvalues of the covariance of the transported\n"
                 "curvature differences, section 5.2). Writes DIR/summary.json (segments: label, seed, nodes,\n"
                 "area, signature), DIR/segments.png (one panel per level) and DIR/segments.ply (labels).\n\n"
              << segment_options() << "\nsurfaces:\n" << surface_help() << "\nmeshes:\n" << mesh_help()
              << "\nexamples:\n"
              << "  anisotropic_geodesic segment --surface compound-cylinder --metric difference --out out_seg\n"
              << "  anisotropic_geodesic segment --mesh data/cache/meshes/cactus.off --subdivide 2 --out out_seg_mesh\n";
    return 0;
  }
  Output_target out = read_output_target(vm, in);
  if(vm.count("title")) out.title = vm["title"].as<std::string>();
  Json s;
  std::string what, metric;
  if(has_mesh_domain(vm)) {
    const Mesh_segment_problem p = read_mesh_segment_problem(vm);
    s = segment_mesh(p, out);
    what = p.mesh.file;
    metric = p.mesh.metric.text;
  } else {
    const Segment_problem p = read_segment_problem(vm);
    s = segment_surface(p, out);
    what = p.surface_spec;
    metric = p.metric.text;
  }
  std::cout << "segment: " << what << ", metric " << metric << ", " << s["segmentation"]["levels"] << " level(s):";
  for(const auto& l : s["segmentation"]["per_level"]) std::cout << " " << l["clusters"];
  std::cout << " clusters, " << s["segmentation"]["statistics"]["solves"] << " solves, "
            << s["timings"]["segment_seconds"].get<double>() << " s\n";
  if(s["segmentation"]["saturated_levels"].get<int>() > 0)
    std::cout << "segment: the levels saturate: level " << s["segmentation"]["levels"]
              << " would split no cluster, so the last " << s["segmentation"]["saturated_levels"]
              << " requested level(s) were not computed\n";
  for(const auto& f : s["files"]) std::cout << "wrote " << join_path(out.directory, f.get<std::string>()) << "\n";
  return 0;
}

} // namespace ag_cli
