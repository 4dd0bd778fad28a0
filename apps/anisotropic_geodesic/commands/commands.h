// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The subcommands of `anisotropic_geodesic`. Each takes the arguments after its name and the
// whole command line (recorded in summary.json), and returns the exit status. A new subcommand
// is one function declared here and one line in the table of main.cpp.

#ifndef AG_CLI_COMMANDS_H
#define AG_CLI_COMMANDS_H

#include <string>
#include <vector>

namespace ag_cli {

/// The arguments of one run: those after the subcommand, and the full argv for the record.
struct Invocation
{
  std::vector<std::string> args;
  std::vector<std::string> command_line;
};

/// `distance`: the distance field from seeds on a domain (for now the plane, 2D or 3D).
int run_distance(const Invocation& in);
int run_path(const Invocation& in);
int run_curvature(const Invocation& in);
/// `segment`: multi-level local shape clusters with their signatures on a parametric surface or a mesh.
int run_segment(const Invocation& in);
/// `match`: the clusters of one segmented shape against those of others, by signature.
int run_match(const Invocation& in);
/// `demo`: a gallery of built-in cases, with an index.html.
int run_demo(const Invocation& in);

} // namespace ag_cli

#endif // AG_CLI_COMMANDS_H
