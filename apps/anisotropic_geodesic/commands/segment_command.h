// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `segment` and `match` as functions, for their subcommands and for the demo's gallery.

#ifndef AG_CLI_SEGMENT_COMMAND_H
#define AG_CLI_SEGMENT_COMMAND_H

#include "domains/mesh_problem.h"
#include "domains/surface_model.h"
#include "domains/surface_problem.h"
#include "output/output.h"
#include "render/surface_picture.h"
#include "run/settings.h"

#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>
#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>

#include <array>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace ag_cli {

/// A segmentation of a parametric surface as read from the command line.
struct Segment_problem
{
  explicit Segment_problem(Any_surface s) : surface(std::move(s)) {}
  Any_surface surface;
  /// The surface spec as written.
  std::string surface_spec;
  /// Nodes along u and v.
  std::array<int, 2> grid{{200, 200}};
  /// "difference" (MDC, seeds by g1 g2) or "curvature" (MC, seeds by |K|).
  Surface_metric_spec metric;
  /// Levels, radii and their reading; the solver entry is filled from `solver`.
  CGAL::Anisotropic_geodesic::Shape_cluster_options<double> options;
  Solver_settings solver;
};

/// A segmentation of a triangle mesh (`segment --mesh FILE`): the mesh, metric (difference or
/// curvature) and view of `mesh`, and the levels.
struct Mesh_segment_problem
{
  Mesh_problem mesh;
  CGAL::Anisotropic_geodesic::Shape_cluster_options<double> options;
};

/*!
Segments `p.surface` and writes into `out.directory`: summary.json (`segmentation` with the
statistics and the clusters per level, `segments` [{level, label, parent, seed {at, point},
epsilon, nodes, area, signature {eigenvalues, mean}}]), segments.png (one panel per level,
clusters in distinct colours, seeds as dots) and segments.ply (the finest labels per vertex).
*/
Json segment_surface(const Segment_problem& p, const Output_target& out);

/*!
Segments the mesh of `p` and writes the same files as `segment_surface()` (summary.json with
`segmentation` and `segments`, the seeds as vertices; segments.png; segments.ply with the labels
on the mesh), so that `match` compares mesh and surface segmentations alike.
*/
Json segment_mesh(const Mesh_segment_problem& p, const Output_target& out);

/// The `segments` entry of cluster `c` of `level` with its seed (`seed`: at, point, ...) and
/// its signature, as `match` reads it.
template <class Cluster, class FT>
Json segment_json(int level, const Cluster& c, Json seed, const CGAL::Anisotropic_geodesic::Shape_cluster_signature<FT>& sg)
{
  return {{"level", level},
          {"label", c.label},
          {"parent", c.parent},
          {"seed", std::move(seed)},
          {"epsilon", c.epsilon},
          {"nodes", c.number_of_nodes},
          {"area", sg.area},
          {"signature",
           {{"eigenvalues", {sg.eigenvalues[0], sg.eigenvalues[1], sg.eigenvalues[2], sg.eigenvalues[3]}},
            {"mean", {sg.mean[0], sg.mean[1], sg.mean[2], sg.mean[3]}}}}};
}

/// The caption of a level's panel.
std::string level_title(const std::string& title, int level, std::size_t clusters);

/*!
The records and pictures of every level of `clusters`, for segment_surface() and segment_mesh():
`levels` gets each level's cluster count and adjacency, `segments` the segment_json() of each
cluster (its signature from the difference-curvature map `differences` and the node areas
`areas`), `panels` one panel per level, `level_panel(level)` (the surface with the level's
labels) with the seeds marked and a caption from `title`. `seed(node)` is the record of a seed
node and its point on the panel.
*/
template <class Clusters, class Differences, class Areas, class Level_panel, class Seed>
void describe_levels(const Clusters& clusters, const Differences& differences, const Areas& areas,
                     const std::string& title, Level_panel level_panel, Seed seed, Json& levels, Json& segments,
                     std::vector<Surface_panel>& panels)
{
  for(int level = 0; level < clusters.number_of_levels(); ++level) {
    const auto signatures = CGAL::Anisotropic_geodesic::shape_cluster_signatures(clusters, level, differences, areas);
    const auto& cs = clusters.clusters(level);
    Json adjacency = Json::array();
    for(const auto& ab : clusters.adjacency(level)) adjacency.push_back({ab.first, ab.second});
    levels.push_back({{"level", level}, {"clusters", cs.size()}, {"adjacency", adjacency}});
    Surface_panel panel = level_panel(level);
    for(std::size_t c = 0; c < cs.size(); ++c) {
      std::pair<Json, Vec3> s = seed(cs[c].seed);
      panel.marks.push_back(s.second);
      segments.push_back(segment_json(level, cs[c], std::move(s.first), signatures[c]));
    }
    panel.title = level_title(title, level, cs.size());
    panels.push_back(std::move(panel));
  }
}

/// The `segmentation` entry of summary.json (levels, radii, seed order, statistics, `per_level`).
Json segmentation_json(int levels, const CGAL::Anisotropic_geodesic::Shape_cluster_options<double>& options,
                       const std::string& key_name, const std::string& mode,
                       const CGAL::Anisotropic_geodesic::Shape_cluster_statistics& statistics, Json per_level);

/*!
Draws `panels` (one per level) to segments.png when pictures are available, completes `j` with
`solver`, `segments`, `pictures`, `files` (`files` plus the picture) and `timings` (the output
time since `output_start`), writes `out.directory`/summary.json and returns `j`: the end that
`segment_surface()` and `segment_mesh()` share.
*/
Json finish_segment_summary(Json j, const std::vector<Surface_panel>& panels, View view,
                            const CGAL::Anisotropic_geodesic::Shape_cluster_statistics& statistics, int threads,
                            double segment_seconds, Json segments, Json files,
                            std::chrono::steady_clock::time_point output_start, const Output_target& out);

/// The default `--max-distance` of `match`: pairs of clusters at a signature distance below it
/// are kept. Measured (manual, section "Shape Clusters, Signatures and Matching"): the clusters of
/// one shape segmented on two grids pair at 0.03 to 0.3 (median 0.11, 5 of 9 below 0.15);
/// clusters of different shapes at 0.14 to 0.95 (median 0.38, 1 of 21 below 0.15).
constexpr double default_match_max_distance = 0.15;

/*!
Matches the clusters (at `level`, -1: each shape's finest) of the segmented shape `a` with those
of every shape of `bs` (output folders of `segment`, or their summary.json), keeping the pairs
below `max_distance` (partial matching; 1: every pair the assignment can make), and writes
summary.json (`matches` with the pairs and the unmatched clusters of both shapes), matches.txt
and scatter.png into `out.directory`. Throws Usage_error naming the option and the folder for a
missing or malformed summary.
*/
Json match_shapes(const std::string& a, const std::vector<std::string>& bs, int level, const std::string& title,
                  const Output_target& out, double max_distance = default_match_max_distance);

} // namespace ag_cli

#endif // AG_CLI_SEGMENT_COMMAND_H
