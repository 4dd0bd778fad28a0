// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `distance`, `path` and `curvature` on a parametric surface (`--surface NAME[:k=v,...]`):
// the problem as read from the command line (surface_options.cpp), and its run through the
// pipeline with the surface's adapter (surface_problem.cpp).

#ifndef AG_CLI_SURFACE_PROBLEM_H
#define AG_CLI_SURFACE_PROBLEM_H

#include "commands/commands.h"
#include "commands/common_options.h"
#include "domains/surface_model.h"
#include "output/output.h"
#include "run/settings.h"

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ag_cli {

/// `--metric isotropic|curvature|difference[:k=v,...]`, `--delta`, `--delta-relative`.
struct Surface_metric_spec
{
  /// "isotropic", "curvature" (MC) or "difference" (MDC).
  std::string type = "curvature";
  /// The spec as written, for summary.json.
  std::string text = "curvature";
  /// delta of MC (and of the MC tensors MDC compares), absolute (1/length) ...
  double delta = 0.1;
  /// ... or relative to the bounding-box diagonal of the surface when set.
  std::optional<double> delta_relative;
  /// The exponent p of s = 1/(delta + |k|).
  double exponent = 1;
  /// MDC: delta_DC, and "normalised" or "paper" (paper-literal raw differences).
  double delta_dc = 0.1;
  std::string mode = "normalised";
};

struct Surface_problem
{
  explicit Surface_problem(Any_surface s) : surface(std::move(s)) {}
  Any_surface surface;
  /// The surface spec as written.
  std::string surface_spec;
  /// Nodes along u and v.
  std::array<int, 2> grid{{200, 200}};
  Surface_metric_spec metric;
  /// Seed i gets the label i; all points are (u, v).
  std::vector<std::array<double, 2>> seeds;
  std::vector<std::array<double, 2>> probes;
  /// Path targets (the `path` subcommand).
  std::vector<std::array<double, 2>> targets;
  Solver_settings solver;
  /// "characteristic" (default) or "steepest" (-grad g, for comparison).
  std::string path_direction = "characteristic";
  /// Metrics drawn side by side in compare.png (same seeds, targets, grid); the main metric is
  /// added first when it is not among them.
  std::vector<Surface_metric_spec> compare;
};

/// Reads `--metric`, `--delta`, `--delta-relative` (shared by distance, path and curvature).
Surface_metric_spec parse_surface_metric(const std::string& metric, const std::optional<std::string>& delta,
                                         const std::optional<std::string>& delta_relative);

/// Throws Usage_error naming the option if a seed, probe or target is outside the parameter domain.
void validate(const Surface_problem& p);

/*!
Solves `p` and writes into `out.directory`: summary.json, distance.vti (the field on the (u, v)
grid), distance_uv.png (the parameter domain), distance.png (the surface rendered in 3D with
isolines, seeds and paths), surface.ply (vertices with distance and colour), with targets
path.vtp (the 3D paths), and with `p.compare` compare.png (one panel per metric) and a
`comparison` entry in the summary. `subcommand` is "distance" or "path".
*/
Json run_surface_problem(const Surface_problem& p, const Output_target& out, const std::string& subcommand);

/// --grid NUxNV of a surface (default 200x200).
std::array<int, 2> read_surface_grid(const po::variables_map& vm);

/// --metric (default `default_type`), --delta and --delta-relative of a surface.
Surface_metric_spec read_surface_metric(const po::variables_map& vm, const std::string& default_type);

/// The problem of `distance` or `path` on `--surface`: the surface, grid, metric, points, path
/// direction, compared metrics and solver settings of `vm`.
Surface_problem read_surface_problem(const po::variables_map& vm);

/// `distance` or `path` (`subcommand`) on `--surface`, parsed into `vm`: the run into --out and a
/// few lines on stdout.
int run_surface_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand);

/// The `curvature` report at (u, v): point, normal, k1, k2, directions, K, H, MC and MDC tensors
/// (MDC on the grid `grid`, at the node nearest to (u, v)).
Json surface_curvature(const Any_surface& s, const std::array<double, 2>& uv, const Surface_metric_spec& m,
                       const std::array<int, 2>& grid);

} // namespace ag_cli

#endif // AG_CLI_SURFACE_PROBLEM_H
