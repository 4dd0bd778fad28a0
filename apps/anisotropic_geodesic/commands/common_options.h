// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// Option groups shared by the subcommands (solver settings, output) and the parsing of a
// subcommand's arguments with Boost.Program_options, its errors turned into Usage_error.

#ifndef AG_CLI_COMMON_OPTIONS_H
#define AG_CLI_COMMON_OPTIONS_H

#include "domains/plane_problem.h"

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace ag_cli {

namespace po = boost::program_options;

/// --stencil, --threads, --tolerance, --stop-distance, --init-radius, --verbose.
po::options_description solver_options();

/// Reads the options of solver_options(); `dimension` checks the stencil name early.
Solver_settings read_solver_settings(const po::variables_map& vm, int dimension);

/// Parses `args` against `desc`: unknown options, missing values, repeated single options and
/// stray positional words are Usage_errors.
po::variables_map parse_options(const std::vector<std::string>& args, const po::options_description& desc);

/// The value of a required option; "missing --name" otherwise.
std::string required_option(const po::variables_map& vm, const std::string& name, const std::string& what);

/// The values of a repeatable option (empty if not given).
std::vector<std::string> repeated_option(const po::variables_map& vm, const std::string& name);

} // namespace ag_cli

#endif // AG_CLI_COMMON_OPTIONS_H
