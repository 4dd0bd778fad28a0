// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// anisotropic_geodesic: the command line of the Anisotropic_geodesic package.
// main() only dispatches to a subcommand and turns errors into one line on stderr:
// bad arguments and input the library rejects exit with status 2, a resource limit (the
// estimate above --max-memory, or memory exhausted) with 3, other failures with 1. Library chatter
// on descriptor 2 is silenced (commands/diagnostics.h), so that the error line is the only one.

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/diagnostics.h"

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <algorithm>
#include <new>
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
        "Every subcommand also takes --max-memory SIZE (bytes, or with K, M, G, T, or a percentage of the\n"
        "physical memory; default 50%): inputs whose memory estimate exceeds it are refused.\n"
        "Errors are one line on stderr. Exit status: 0 success, 2 bad arguments or input, 3 a resource\n"
        "limit (--max-memory, the work limit, memory exhausted), 1 any other failure.\n";
}

// One line whatever the message holds, so that scripts can rely on it.
void report_error(const std::string& what)
{
  std::string line = what;
  std::replace(line.begin(), line.end(), '\n', ' ');
  ag_cli::diagnostics() << "anisotropic_geodesic: error: " << line << std::endl;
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
  ag_cli::silence_library_stderr();
  try {
    return dispatch(std::vector<std::string>(argv, argv + argc));
  } catch(const ag_cli::Usage_error& e) {
    report_error(e.what());
    return ag_cli::exit_usage;
  } catch(const CGAL::Anisotropic_geodesic::Invalid_input& e) {
    report_error(e.what());
    return ag_cli::exit_usage;
  } catch(const CGAL::Anisotropic_geodesic::Resource_limit& e) {
    const std::string what = e.what();
    report_error(what + (what.find("memory limit") != std::string::npos ? "; raise --max-memory or reduce the input"
                                                                          : "; reduce the input"));
    return ag_cli::exit_resource;
  } catch(const std::bad_alloc&) {
    report_error("out of memory: the input needs more memory than the system gives; reduce it or lower --max-memory "
                 "so that it is refused before it runs");
    return ag_cli::exit_resource;
  } catch(const std::exception& e) {
    report_error(e.what());
    return ag_cli::exit_failure;
  }
}
