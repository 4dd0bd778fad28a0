// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// Option groups shared by the subcommands (solver settings, output), the parsing of a
// subcommand's arguments with Boost.Program_options, its errors turned into Usage_error, and the
// readings every domain makes of them (optional values, points, compared metrics, --out).

#ifndef AG_CLI_COMMON_OPTIONS_H
#define AG_CLI_COMMON_OPTIONS_H

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "run/settings.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <initializer_list>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ag_cli {

namespace po = boost::program_options;

/// The options of `distance` (domains, metric, seeds, probes, solver, output); `path` adds its own.
po::options_description distance_options();

/// --stencil, --threads, --tolerance, --stop-distance, --init-radius, --verbose.
po::options_description solver_options();

/// Reads the options of solver_options(); `dimension` checks the stencil name early.
Solver_settings read_solver_settings(const po::variables_map& vm, int dimension);

/// --max-memory: the memory limit every subcommand takes (parse_options() adds it and applies it).
po::options_description limit_options();

/// Parses `args` against `desc` and limit_options(): unknown options, missing values, repeated
/// single options and stray positional words are Usage_errors. Sets the library's memory limit
/// from --max-memory (its default when not given).
po::variables_map parse_options(const std::vector<std::string>& args, const po::options_description& desc);

/// A Usage_error naming the first of `names` that was given: those options do not apply to
/// `domain` (for instance "--delta does not apply to --plane (...)"), where silently ignoring
/// them would report a result the user did not ask for.
void reject_inapplicable_options(const po::variables_map& vm, std::initializer_list<const char*> names,
                                 const std::string& domain, const std::string& why);

/// The value of a required option; "missing --name" otherwise.
std::string required_option(const po::variables_map& vm, const std::string& name, const std::string& what);

/// The values of a repeatable option (empty if not given).
std::vector<std::string> repeated_option(const po::variables_map& vm, const std::string& name);

/// The value of an option, if given.
std::optional<std::string> optional_option(const po::variables_map& vm, const std::string& name);

/// The value of an option, or `fallback` if not given.
std::string option_or(const po::variables_map& vm, const std::string& name, const std::string& fallback);

/// Where a subcommand writes: --out (required) and the command line of `in`.
Output_target read_output_target(const po::variables_map& vm, const Invocation& in);

/// --direction: "characteristic" (default) or "steepest".
std::string read_path_direction(const po::variables_map& vm);

/// The points of the repeatable option `name`, each read by `parse(name, text)`.
template <class Parse>
auto read_points(const po::variables_map& vm, const std::string& name, Parse parse)
{
  std::vector<decltype(parse(name, std::string()))> points;
  for(const std::string& s : repeated_option(vm, name)) points.push_back(parse(name, s));
  return points;
}

/// The metrics of --compare, each read by `parse(text)`, with `main` first when it is not among them.
template <class Metric_spec, class Parse>
std::vector<Metric_spec> read_compared_metrics(const po::variables_map& vm, const Metric_spec& main, Parse parse)
{
  std::vector<Metric_spec> compare;
  for(const std::string& m : repeated_option(vm, "compare")) compare.push_back(parse(m));
  if(!compare.empty() &&
     std::none_of(compare.begin(), compare.end(), [&](const Metric_spec& m) { return m.text == main.text; }))
    compare.insert(compare.begin(), main);
  return compare;
}

} // namespace ag_cli

#endif // AG_CLI_COMMON_OPTIONS_H
