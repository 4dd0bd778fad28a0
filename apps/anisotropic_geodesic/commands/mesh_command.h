// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The triangle-mesh side of `distance` and `path` (`--mesh FILE`), and the demo cases of issue 6
// (CGAL's cactus, paper Fig. 6c, and the bunny). Later subcommands (segment, match) read their
// mesh problem with read_mesh_problem() and run on Loaded_mesh (mesh_problem.h).

#ifndef AG_CLI_MESH_COMMAND_H
#define AG_CLI_MESH_COMMAND_H

#include "commands/commands.h"
#include "commands/demo_case.h"
#include "commands/common_options.h"
#include "domains/mesh_problem.h"
#include "output/output.h"

#include <functional>
#include <string>
#include <vector>

namespace ag_cli {

/// The mesh options of `distance` and `path`: --mesh, --subdivide, --view, --up.
po::options_description mesh_options();

/// Help text on mesh points and metrics, for --help.
std::string mesh_help();

/// Whether `vm` names a mesh domain (`--mesh`).
bool has_mesh_domain(const po::variables_map& vm);

/// The mesh problem of `vm` (domain, metric, seeds, probes, targets, solver, view).
Mesh_problem read_mesh_problem(const po::variables_map& vm);

/// Runs `distance` or `path` (`subcommand`) on `--mesh`, already parsed into `vm`.
int run_mesh_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand);


/*!
The demo cases of triangle meshes, isotropic vs MC side by side with a path: `cactus`
(data/cache/meshes/cactus.off, paper Fig. 6c) and `bunny` (data/cache/meshes/bunny00.off). A case
whose file is missing prints that `scripts/fetch_data.sh` must be run and is left out. `common`
carries the demo's --threads and --verbose.
*/
std::vector<Demo_case> mesh_demo_cases(const Solver_settings& common);

} // namespace ag_cli

#endif // AG_CLI_MESH_COMMAND_H
