// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The implicit-surface and volume side of `distance` and `path` (`--implicit`, `--volume`), and
// the demo cases of issue 4 (implicit torus, CGAL's skull, the MNI brain).

#ifndef AG_CLI_IMPLICIT_COMMAND_H
#define AG_CLI_IMPLICIT_COMMAND_H

#include "commands/commands.h"
#include "commands/demo_case.h"
#include "commands/common_options.h"
#include "output/output.h"

#include <functional>
#include <string>
#include <vector>

namespace ag_cli {

/// Whether `vm` names an implicit domain (`--implicit` or `--volume`).
bool has_implicit_domain(const po::variables_map& vm);

/// Runs `distance` or `path` (`subcommand`) on `--implicit` / `--volume`, already parsed into `vm`.
int run_implicit_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand);


/*!
The demo cases of implicit surfaces and volumes: `implicit_torus` (MV vs isotropic, paths),
`skull` (data/cache/images/skull_2.9.inr, iso 2.9) and `brain` (data/cache/templates/ch2bet.nii.gz).
A case whose data file is missing prints that `scripts/fetch_data.sh` must be run and is left out.
`common` carries the demo's --threads and --verbose.
*/
std::vector<Demo_case> implicit_demo_cases(const Solver_settings& common);

} // namespace ag_cli

#endif // AG_CLI_IMPLICIT_COMMAND_H
