// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `segment --mesh FILE`: the generic segmentation on the native mesh domain, with curvatures
// from jet fitting (computed once for the metric, the seed keys and the signatures).

#include "commands/cli_error.h"
#include "domains/mesh_domain.h"
#include "commands/segment_command.h"
#include "run/solver_output.h"
#include "render/surface_picture.h"

#include <CGAL/Anisotropic_geodesic/IO/write_ply.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/mesh_vertex_maps.h>

#include <CGAL/property_map.h>

#include <boost/property_map/function_property_map.hpp>

#include <chrono>
#include <filesystem>
#include <limits>

namespace ag_cli {

namespace {

typedef AG::Mesh_curvature_tensor_metric<Cli_mesh_domain> Mesh_MC;
typedef AG::Mesh_difference_curvature_tensor_metric<Cli_mesh_domain> Mesh_MDC;
typedef AG::Isotropic_mesh_metric<Cli_mesh_domain::Traits> Mesh_iso;

template <class Metric>
AG::Shape_clusters<Cli_mesh_domain> run(const Mesh_segment_problem& p, const Cli_mesh_domain& d, const Metric& metric,
                                        const std::vector<double>* key)
{
  AG::Shape_cluster_options<double> o = p.options;
  o.solver = make_options(p.mesh.solver);
  AG::Shape_cluster_segmentation<Cli_mesh_domain, Metric, CGAL::Parallel_if_available_tag> seg(d, metric);
  return key ? seg.segment(CGAL::make_property_map(*key), o) : seg.segment(o);
}

} // namespace

Json segment_mesh(const Mesh_segment_problem& p, const Output_target& out)
{
  const Mesh_metric_spec& m = p.mesh.metric;
  const auto t0 = std::chrono::steady_clock::now();
  const Loaded_mesh lm(p.mesh.file, p.mesh.subdivisions);
  const Cli_mesh_domain& d = lm.impl().domain;
  prepare_output_directory(out.directory);
  const double delta = effective_delta(m, lm.bounding_box_diagonal());
  std::vector<AG::Mesh_principal_curvatures<double>> curvatures;
  try {
    curvatures = AG::compute_mesh_principal_curvatures(d, m.rings, m.radius);
  } catch(const AG::Invalid_input& e) {
    throw Usage_error(std::string("--mesh: ") + e.what());
  }
  // The signatures compare transported curvature differences (MDC) whatever metric drives the waves.
  const Mesh_MDC mdc(d, curvatures, delta, m.delta_dc,
                     m.mode == "paper" ? AG::Difference_curvature_mode::PAPER_LITERAL
                                       : AG::Difference_curvature_mode::NORMALISED,
                     m.exponent);
  std::string key_name;
  AG::Shape_clusters<Cli_mesh_domain> clusters = [&] {
    if(m.type == "curvature" || m.type == "isotropic") {
      // Both in increasing |K| (paper Fig. 6 a, b: the same seed order, two metrics).
      key_name = "|K| (Gaussian curvature, jet fitting)";
      const std::vector<double> key = AG::mesh_gaussian_curvature_keys(curvatures);
      if(m.type == "isotropic") return run(p, d, Mesh_iso(), &key);
      return run(p, d, Mesh_MC(curvatures, delta, m.exponent), &key);
    }
    key_name = "g1 g2 (difference-curvature eigenvalues)";
    return run(p, d, mdc, static_cast<const std::vector<double>*>(nullptr));
  }();
  const double segment_seconds = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  const Cli_mesh& mesh = lm.mesh();
  const std::vector<double> areas = AG::mesh_vertex_areas(d);
  Json levels = Json::array(), segments = Json::array();
  std::vector<Surface_panel> panels;
  describe_levels(
      clusters, AG::make_difference_curvature_map(mdc), CGAL::make_property_map(areas), out.title,
      [&](int level) {
        // The labels are per node (the domain's order); the panel is per mesh vertex.
        Surface_panel panel = mesh_panel_geometry(mesh, p.mesh.up_axis);
        panel.label.reserve(mesh.number_of_vertices());
        for(auto v : mesh.vertices()) panel.label.push_back(clusters.label(level, d.node(v)));
        return panel;
      },
      [&](Cli_mesh_domain::Node_index n) {
        const auto x = d.coordinates(n);
        const std::size_t v = std::size_t(d.vertex(n));
        return std::make_pair(Json{{"at", "v:" + std::to_string(v)}, {"vertex", v}, {"point", {x[0], x[1], x[2]}}},
                              view_point(x, p.mesh.up_axis));
      },
      levels, segments, panels);

  Json files = {"summary.json", "segments.ply"};
  {
    const std::vector<int>& finest = panels.back().label;
    AG::IO::Ply_distance_options po;
    po.labels = finest;
    for(int l : finest) {
      const Rgb8 c = label_colour(l);
      po.colours.push_back(CGAL::IO::Color(c[0], c[1], c[2]));
    }
    po.comments = "anisotropic_geodesic segment on " + p.mesh.file + ", metric " + m.text +
                  "; label: the finest level's cluster; distance: not computed (NaN)";
    AG::IO::write_distance_PLY(join_path(out.directory, "segments.ply"), mesh,
                               boost::make_function_property_map<Cli_mesh::Vertex_index, double>(
                                 [](Cli_mesh::Vertex_index) { return std::numeric_limits<double>::quiet_NaN(); }),
                               po);
  }
  const View view = camera_view(p.mesh.azimuth, p.mesh.elevation);

  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", "segment"}};
  j["command"] = out.command_line;
  j["domain"] = lm.domain_json();
  // `match` names a shape by its domain's spec.
  j["domain"]["spec"] = std::filesystem::path(p.mesh.file).filename().string();
  j["metric"] = {{"type", m.type},
                 {"spec", m.text},
                 {"delta", delta},
                 {"exponent", m.exponent},
                 {"delta_dc", m.delta_dc},
                 {"mode", m.mode},
                 {"jet_fitting", m.radius > 0 ? Json{{"radius", m.radius}} : Json{{"rings", m.rings}}}};
  j["segmentation"] =
    segmentation_json(clusters.number_of_levels(), p.options, key_name, m.mode, clusters.statistics(), levels);
  return finish_segment_summary(std::move(j), panels, view, clusters.statistics(), p.mesh.solver.threads, segment_seconds,
                                std::move(segments), std::move(files), t1, out);
}

} // namespace ag_cli
