// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `distance` and `path` on an implicit surface (`--implicit NAME[:k=v,...]`) or on the iso-surface
// of a volume image (`--volume FILE --iso VALUE`): the problem as read from the command line
// (implicit_options.cpp), and its run on the narrow band of a bounding grid (method notes,
// sections 3 and 6) through the pipeline with the band's adapter (band_adapter.h).

#ifndef AG_CLI_IMPLICIT_PROBLEM_H
#define AG_CLI_IMPLICIT_PROBLEM_H

#include "commands/commands.h"
#include "commands/common_options.h"
#include "output/output.h"
#include "run/settings.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ag_cli {

/// `--metric isotropic|curvature[:p=..]` and `--delta` on an implicit surface.
struct Implicit_metric_spec
{
  /// "isotropic" (the surface geodesic distance: identity on the tangent plane, the normal factor
  /// across it) or "curvature" (MV, method notes section 3).
  std::string type = "curvature";
  /// The spec as written, for summary.json and captions.
  std::string text = "curvature";
  /// delta of s = 1/(delta + |k|)^p, absolute (1/length).
  double delta = 0.1;
  double exponent = 1;
};

struct Implicit_problem
{
  /// `sphere[:R]`, `torus[:R,r]`, `ellipsoid[:a,b,c]` (empty for a volume).
  std::string implicit_spec;
  /// A volume image (.inr, .inr.gz, .nii, .nii.gz) and its iso-value.
  std::string volume_file;
  std::optional<double> iso;
  /// Gaussian pre-smoothing of the image, world units (0: none).
  double smoothing = 0;
  /// Bounding-grid nodes along the longest axis of the box.
  int grid = 128;
  /// Band half-width in cells.
  double band = 8;
  Implicit_metric_spec metric;
  /// Metrics drawn side by side in compare.png; the main one is added first when missing.
  std::vector<Implicit_metric_spec> compare;
  /// World 3D points, projected onto the iso-surface; seed i gets label i.
  std::vector<std::array<double, 3>> seeds;
  std::vector<std::array<double, 3>> probes;
  std::vector<std::array<double, 3>> targets;
  Solver_settings solver;
  /// Camera of the pictures (degrees, see View in surface_picture.h).
  double azimuth = 35;
  double elevation = 30;
  /// Marching-cubes cells along the longest axis for the pictures and surface.ply (0: the grid's).
  int mesh_resolution = 0;
};

/// Reads `--metric` and `--delta` for an implicit surface.
Implicit_metric_spec parse_implicit_metric(const std::string& metric, const std::optional<std::string>& delta);

/*!
Solves `p` and writes into `out.directory`: summary.json (domain, band statistics, metric, solver,
seeds / probes / targets with their projected 3D points, paths, timings), distance.vti (the band
field on its bounding grid), surface.ply (the iso-surface extracted by CImg's marching cubes,
coloured by distance), distance.png (that surface rendered with isolines, seeds and paths),
path.vtp with targets, compare.png with `p.compare`. `subcommand` is "distance" or "path".
Throws Usage_error for bad options and Invalid_input (from the library) for bad input.
*/
Json run_implicit_problem(const Implicit_problem& p, const Output_target& out, const std::string& subcommand);

/// The help text of `--implicit` and `--volume`.
std::string implicit_help();

/// run_implicit_problem() on `--volume` (volume_problem.cpp).
Json run_volume_problem(const Implicit_problem& p, const Output_target& out, const std::string& subcommand);

/// Whether `vm` names an implicit domain (`--implicit` or `--volume`).
bool has_implicit_domain(const po::variables_map& vm);

/// The problem of `distance` or `path` on `--implicit` or `--volume`.
Implicit_problem read_implicit_problem(const po::variables_map& vm);

/// `distance` or `path` (`subcommand`) on `--implicit` / `--volume`, parsed into `vm`: the run into
/// --out and a few lines on stdout.
int run_implicit_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand);

} // namespace ag_cli

#endif // AG_CLI_IMPLICIT_PROBLEM_H
