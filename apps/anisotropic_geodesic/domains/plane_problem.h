// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// A distance problem on a plane (2D) or a box (3D) with a constant metric, as plain data, so
// that the `distance` subcommand and the demo describe cases the same way, whatever the
// dimension; run_plane_problem() turns it into a grid, a solve and the output files.

#ifndef AG_CLI_PLANE_PROBLEM_H
#define AG_CLI_PLANE_PROBLEM_H

#include "output/output.h"
#include "commands/parse_arguments.h"

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ag_cli {

/// Settings of the Fast Iterative Method; unset ones keep the library's defaults.
struct Solver_settings
{
  /// Stencil name ("4", "8", "16", "6", "26"); empty: the library's default stencil.
  std::string stencil;
  /// Threads; 0 uses every core.
  int threads = 0;
  std::optional<double> tolerance;
  std::optional<double> stop_distance;
  std::optional<double> initialization_radius;
  /// Progress lines on stderr.
  bool verbose = false;
};

/// A plane (or box) problem; coordinates are in the plane's units.
struct Plane_problem
{
  int dimension = 2;
  std::vector<int> sizes;
  /// [min, max] per axis. On a periodic axis max is the image of min (the period is max - min).
  std::vector<std::array<double, 2>> extent;
  std::vector<bool> periodic;
  Matrix metric;
  /// How the metric was written (recorded in summary.json).
  std::string metric_spec;
  /// Seed i gets the label i.
  std::vector<std::vector<double>> seeds;
  std::vector<std::vector<double>> probes;
  Solver_settings solver;
};

/// Where and under what name a run writes its files.
struct Output_target
{
  std::string directory;
  /// The command line, recorded in summary.json.
  std::vector<std::string> command_line;
  /// A line of text written on the pictures (empty: none).
  std::string title;
};

/// Checks what the parsers cannot see alone (seeds and probes inside the extent, at least one
/// seed); throws Usage_error naming the option.
void validate(const Plane_problem& p);

/*!
Solves `p`, then writes summary.json, distance.vti and a PNG picture (2D: the field; 3D: the
slice through the first seed) into `out.directory`, creating it. Returns the summary.
Throws Usage_error for an unusable output directory and the library's Invalid_input for input
it rejects (for instance a metric that is not positive definite), before writing anything.
*/
Json run_plane_problem(const Plane_problem& p, const Output_target& out);

} // namespace ag_cli

#endif // AG_CLI_PLANE_PROBLEM_H
