// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// anisotropic_geodesic: the command line of the Anisotropic_geodesic package.
// main() only dispatches to a subcommand and turns errors into one line on stderr:
// bad arguments and input the library rejects exit with status 2, other failures with 1.

#include "commands/cli_error.h"
#include "commands/commands.h"

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Command
{
  const char* name;
  const char* summary;
  int (*run)(const ag_cli::Invocation&);
};

const Command commands[] = {
  {"distance", "distance field from seeds on a plane, a box or a parametric surface", ag_cli::run_distance},
  {"path", "optimal anisotropic paths from targets back to the seeds on a parametric surface", ag_cli::run_path},
  {"curvature", "exact curvature, MC and MDC tensors of a parametric surface at a point (JSON)", ag_cli::run_curvature},
  {"segment", "local shape clusters, Voronoi labels and cluster signatures on a parametric surface or a mesh", ag_cli::run_segment},
  {"match", "match the clusters of segmented shapes by their signatures (optimal assignment)", ag_cli::run_match},
  {"demo", "run the built-in gallery of cases into a folder with an index.html", ag_cli::run_demo},
};

std::string command_names()
{
  std::string s;
  for(const Command& c : commands) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

void print_usage(std::ostream& os)
{
  os << "usage: anisotropic_geodesic <subcommand> [options]\n\n"
        "Anisotropic geodesic distances: solves sqrt(grad g^T M grad g) = 1 with the Fast Iterative Method.\n\n"
        "subcommands:\n";
  for(const Command& c : commands) {
    const std::string name = c.name;
    os << "  " << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') << c.summary << "\n";
  }
  os << "\n'anisotropic_geodesic <subcommand> --help' lists the options of a subcommand.\n"
        "Errors are one line on stderr; bad arguments exit with status 2.\n";
}

// One line whatever the message holds, so that scripts can rely on it.
void report_error(const std::string& what)
{
  std::string line = what;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::cerr << "anisotropic_geodesic: error: " << line << std::endl;
}

int dispatch(const std::vector<std::string>& argv)
{
  if(argv.size() < 2)
    throw ag_cli::Usage_error("missing subcommand (expected one of: " + command_names() + "); see --help");
  std::string name = argv[1];
  std::vector<std::string> args(argv.begin() + 2, argv.end());
  if(name == "--help" || name == "-h" || (name == "help" && args.empty())) {
    print_usage(std::cout);
    return 0;
  }
  if(name == "help") { // "help distance" is "distance --help"
    name = args.front();
    args = {"--help"};
  }
  for(const Command& c : commands)
    if(name == c.name) return c.run(ag_cli::Invocation{args, argv});
  throw ag_cli::Usage_error("unknown subcommand '" + name + "' (expected one of: " + command_names() + ")");
}

} // namespace

int main(int argc, char** argv)
{
  try {
    return dispatch(std::vector<std::string>(argv, argv + argc));
  } catch(const ag_cli::Usage_error& e) {
    report_error(e.what());
    return ag_cli::exit_usage;
  } catch(const CGAL::Anisotropic_geodesic::Invalid_input& e) {
    report_error(e.what());
    return ag_cli::exit_usage;
  } catch(const std::exception& e) {
    report_error(e.what());
    return ag_cli::exit_failure;
  }
}
