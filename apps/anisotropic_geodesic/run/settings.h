// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// What every run takes besides its domain: the solver's settings and where the files go.

#ifndef AG_CLI_RUN_SETTINGS_H
#define AG_CLI_RUN_SETTINGS_H

#include <optional>
#include <string>
#include <vector>

namespace ag_cli {

/// Settings of the Fast Iterative Method; unset ones keep the library's defaults.
struct Solver_settings
{
  /// Stencil name ("4", "8", "16", "6", "26", "selling"); empty: the library's default stencil.
  std::string stencil;
  /// Order of the scheme (`Fim_options::order`): 1 or 2 (2 with the Selling stencil).
  int order = 1;
  /// Source factoring of order 2 (`Fim_options::source_factoring`).
  bool factoring = true;
  /// Threads; 0 uses every core.
  int threads = 0;
  std::optional<double> tolerance;
  std::optional<double> stop_distance;
  std::optional<double> initialization_radius;
  /// Progress lines on stderr.
  bool verbose = false;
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

} // namespace ag_cli

#endif // AG_CLI_RUN_SETTINGS_H
