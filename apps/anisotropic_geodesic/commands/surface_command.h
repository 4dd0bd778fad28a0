// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The surface side of `distance` and `path`, and the `curvature` subcommand.

#ifndef AG_CLI_SURFACE_COMMAND_H
#define AG_CLI_SURFACE_COMMAND_H

#include "commands/commands.h"
#include "commands/common_options.h"

namespace ag_cli {

/// The options of `distance` (domain, metric, seeds, probes, solver, output).
po::options_description distance_options();

/// Runs `distance` or `path` (`subcommand`) on `--surface`, already parsed into `vm`.
int run_surface_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand);

} // namespace ag_cli

#endif // AG_CLI_SURFACE_COMMAND_H
