// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// Errors of the command line: a bad argument is a Usage_error (exit status 2), reported on one
// line that names the argument and its value.

#ifndef AG_CLI_CLI_ERROR_H
#define AG_CLI_CLI_ERROR_H

#include <stdexcept>
#include <string>

namespace ag_cli {

/// Exit status for bad arguments and invalid input, as the usual command-line convention.
constexpr int exit_usage = 2;
/// Exit status for a failure that is not the user's input (for instance a full disk).
constexpr int exit_failure = 1;
/// Exit status for a resource limit: an estimate above --max-memory or the work limit, or memory exhausted.
constexpr int exit_resource = 3;

/// A bad command-line argument; the message names the argument and the bad value.
class Usage_error : public std::runtime_error
{
public:
  explicit Usage_error(const std::string& what) : std::runtime_error(what) {}
};

/// Builds the message "--name 'value': problem".
inline std::string bad_argument(const std::string& name, const std::string& value, const std::string& problem)
{
  return "--" + name + " '" + value + "': " + problem;
}

} // namespace ag_cli

#endif // AG_CLI_CLI_ERROR_H
