// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The one run of `distance` and `path` on every domain: solve the main metric, trace the paths,
// write the field, the paths and the pictures, solve and draw the compared metrics, then
// summary.json. What differs between domains (their discretization, metrics, files and the
// entries of the summary) is the domain's adapter (domains/*_problem.cpp); a new domain is one
// adapter.

#ifndef AG_CLI_RUN_PIPELINE_H
#define AG_CLI_RUN_PIPELINE_H

#include "output/output.h"
#include "render/surface_picture.h"
#include "run/settings.h"
#include "run/solver_output.h"

#include <array>
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ag_cli {

/// A path traced from a target back to the seeds, as summary.json and path.vtp report it.
struct Traced_path
{
  bool reached = false;
  /// Why the path did not reach a seed (empty when it did).
  std::string reason;
  /// The index of the seed reached (-1: none).
  int source = -1;
  double g_target = 0;
  double ag_length = 0;
  double length_3d = 0;
  std::size_t steps = 0;
  /// Meshes: how many of the steps were discrete (reported only when set).
  std::optional<std::size_t> discrete_steps;
  /// The 3D points, from the target to the seed.
  std::vector<Vec3> points;
  /// Parametric surfaces: the same points in (u, v) (reported only when not empty).
  std::vector<std::array<double, 2>> points_uv;
};

/// The solve of one metric on a domain: the field, the paths from the targets, and the records of
/// the metric and of the solver for summary.json.
template <class Field>
struct Solution
{
  std::unique_ptr<Field> field;
  std::vector<Traced_path> paths;
  Json metric;
  Json solver;
  /// Wall-clock seconds of the metric's preparation and the solve, and of the paths.
  double seconds = 0;
  double path_seconds = 0;
};

/// The entry of `p` in summary.json: `start` (the target as the domain reports it), the path's
/// record and, `with_points`, its points.
Json path_json(Json start, const Traced_path& p, bool with_points);

/// The symmetric Hausdorff distance between two 3D polylines: the largest distance from a vertex
/// of one to the other polyline (its segments), both ways; infinity if one is empty.
double polyline_hausdorff_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

/// Writes `paths` (if any) to `directory`/path.vtp as VTK polylines and adds it to `files`.
void write_paths(const std::vector<Traced_path>& paths, const std::string& directory, Json& files);

/// Writes the surface of `panel` with its values (distance and colour per vertex) to the PLY file `path`.
void write_panel_ply(const std::string& path, const Surface_panel& panel, const std::string& comments);

/// The summary's `pictures` and, when something was drawn, `picture`: the one to show first
/// (compare.png if drawn, else distance.png).
void add_surface_pictures(Json& summary, const Json& pictures);

/// Prints `headline`, then the probes, the paths and the files of the summary `s` of a run into
/// `directory`, one line each.
void print_summary(const Json& s, const std::string& directory, const std::string& headline);

/*!
Runs `subcommand` ("distance" or "path") on the domain of the adapter `a` into `out.directory`
and returns the summary it writes there (summary.json). `a` was built from the problem before:
it has validated it and located its points, so that bad input is reported before the output
folder is made.

The adapter `A` provides:
- `Field`, the distance field type, and `Metric_spec`, a metric as read (its member `text` names it);
- `traces_paths`: `false` for a domain without targets and compared metrics (the plane);
- `const Metric_spec& metric() const`, the main metric;
- `Solution<Field> solve(const Metric_spec&)`: the field and a path from every target;
- `void write_field(const Solution<Field>&, const Output_target&, const std::string& subcommand, Json& files)`;
- `Json write_pictures(const Solution<Field>&, const Output_target&, const std::string& subcommand,
  Json& files)`: the pictures of the main metric, returned as the summary's record of them;
- `void describe(Json& summary, const Solution<Field>&) const`: the entries before the seeds
  (domain, discretization, metric, solver);
- `void add_points(Json& summary, const Solution<Field>&) const`: seeds, probes and what follows them;
- `void add_pictures(Json& summary, const Json& pictures) const`;
- `void add_timings(Json& summary, const Solution<Field>&, double output_seconds) const`;

and, with `traces_paths`:
- `const std::vector<Metric_spec>& compare() const`: the metrics drawn side by side in compare.png
  (one equal to the main metric reuses its solve);
- `Json targets_json(const Solution<Field>&) const`: the summary's targets, in the main field;
- `Json path_start(const Json& target, const Traced_path&) const`: the head of a path's entry;
- `std::optional<std::string> path_direction() const`: recorded beside the paths when set;
- `Json comparison_entry(const Solution<Field>&) const`: metric, solver and probes of a compared metric;
- `Surface_panel panel(const Solution<Field>&)`: its panel of compare.png (no vertices: none);
- `View view() const`: the camera of compare.png.
*/
template <class A>
Json run_pipeline(A& a, const Output_target& out, const std::string& subcommand)
{
  prepare_output_directory(out.directory);
  const Solution<typename A::Field> solved = a.solve(a.metric());

  const auto output_start = std::chrono::steady_clock::now();
  Json files = {"summary.json"};
  a.write_field(solved, out, subcommand, files);
  Json targets = Json::array(), paths = Json::array(), comparison = Json::array();
  if constexpr(A::traces_paths) {
    targets = a.targets_json(solved);
    for(std::size_t i = 0; i < solved.paths.size(); ++i)
      paths.push_back(path_json(a.path_start(targets[i], solved.paths[i]), solved.paths[i], true));
    write_paths(solved.paths, out.directory, files);
  }
  Json pictures = a.write_pictures(solved, out, subcommand, files);
  Json path_differences = Json::array();
  if constexpr(A::traces_paths) {
    std::vector<Surface_panel> panels;
    // The paths of the first compared metric, against which the others are measured (Hausdorff).
    std::string first_metric;
    std::vector<Traced_path> first_paths;
    for(const typename A::Metric_spec& m : a.compare()) {
      const bool is_main = m.text == a.metric().text;
      Solution<typename A::Field> other;
      if(!is_main) other = a.solve(m);
      const Solution<typename A::Field>& c = is_main ? solved : other;
      Json entry = a.comparison_entry(c);
      Json compared_paths = Json::array();
      for(std::size_t i = 0; i < c.paths.size(); ++i)
        compared_paths.push_back(path_json(a.path_start(targets[i], c.paths[i]), c.paths[i], false));
      entry["paths"] = compared_paths;
      comparison.push_back(std::move(entry));
      if(first_metric.empty()) {
        first_metric = m.text;
        first_paths = c.paths;
      } else {
        for(std::size_t i = 0; i < c.paths.size() && i < first_paths.size(); ++i)
          path_differences.push_back({{"target", i},
                                      {"metrics", {first_metric, m.text}},
                                      {"hausdorff_3d", polyline_hausdorff_distance(first_paths[i].points, c.paths[i].points)},
                                      {"ag_lengths", {first_paths[i].ag_length, c.paths[i].ag_length}},
                                      {"lengths_3d", {first_paths[i].length_3d, c.paths[i].length_3d}}});
      }
      if(pictures_available()) {
        Surface_panel q = a.panel(c);
        if(!q.vertices.empty()) {
          q.title = m.text;
          panels.push_back(std::move(q));
        }
      }
    }
    if(!panels.empty()) {
      write_surface_png(panels, join_path(out.directory, "compare.png"), a.view());
      files.push_back("compare.png");
      pictures["comparison"] = "compare.png";
    }
  }

  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", subcommand}};
  j["command"] = out.command_line;
  a.describe(j, solved);
  a.add_points(j, solved);
  if constexpr(A::traces_paths) {
    if(subcommand == "path") {
      j["targets"] = targets;
      if(const std::optional<std::string> direction = a.path_direction()) j["path_direction"] = *direction;
      j["paths"] = paths;
      if(!paths.empty()) j["path"] = paths[0];
    }
    if(!comparison.empty()) j["comparison"] = comparison;
    if(!path_differences.empty()) j["path_differences"] = path_differences;
  }
  a.add_pictures(j, pictures);
  j["files"] = files;
  a.add_timings(j, solved, seconds_since(output_start));
  write_json(join_path(out.directory, "summary.json"), j);
  return j;
}

} // namespace ag_cli

#endif // AG_CLI_RUN_PIPELINE_H
