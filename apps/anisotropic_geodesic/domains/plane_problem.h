// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// A distance problem on a plane (2D) or a box (3D) with a constant metric, as plain data, so
// that the `distance` subcommand and the demo describe cases the same way, whatever the
// dimension; run_plane_problem() runs it through the pipeline (run/pipeline.h) with the plane's
// adapter: a grid, a solve against the closed form, and the output files.

#ifndef AG_CLI_PLANE_PROBLEM_H
#define AG_CLI_PLANE_PROBLEM_H

#include "commands/commands.h"
#include "commands/common_options.h"
#include "commands/parse_arguments.h"
#include "output/output.h"
#include "run/settings.h"

#include <array>
#include <string>
#include <vector>

namespace ag_cli {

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

/// The problem of `distance --plane`: --grid, --extent, --periodic, --metric, --seed, --probe and
/// the solver options of `vm`.
Plane_problem read_plane_problem(const po::variables_map& vm);

/// `distance --plane`, parsed into `vm`: the run into --out and a few lines on stdout.
int run_plane_subcommand(const po::variables_map& vm, const Invocation& in);

} // namespace ag_cli

#endif // AG_CLI_PLANE_PROBLEM_H
