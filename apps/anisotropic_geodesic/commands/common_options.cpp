// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "commands/common_options.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"

#include <CGAL/Anisotropic_geodesic/Resource_limits.h>


namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

po::options_description solver_options()
{
  po::options_description d("Solver");
  d.add_options()
    ("stencil", po::value<std::string>(), "local-update stencil: 4, 8 or 16 in 2D; 6 or 26 in 3D; selling "
                                          "(adaptive, both) (default: the library's, 16 in 2D and 26 in 3D; "
                                          "selling with --order 2)")
    ("order", po::value<std::string>(), "order of the scheme, 1 or 2 (default 1); 2 needs --stencil selling "
                                        "(chosen when --stencil is not given)")
    ("factoring", po::value<std::string>(), "source factoring of order 2, on or off (default on)")
    ("threads", po::value<std::string>(), "threads, 0 for every core (default 0); the result does not depend on it")
    ("tolerance", po::value<std::string>(), "convergence tolerance of the FIM, in distance units (default 1e-12)")
    ("stop-distance", po::value<std::string>(), "leave nodes farther than this unreached (default: no limit)")
    ("init-radius", po::value<std::string>(), "nodes within this radius of a seed get the exact "
                                              "distance of the metric frozen at the seed (default 0: the seed's cell)")
    ("verbose", po::bool_switch(), "progress of the solve on stderr");
  return d;
}

namespace {

std::optional<double> optional_number(const po::variables_map& vm, const std::string& name, bool positive)
{
  if(!vm.count(name)) return std::nullopt;
  const std::string text = vm[name].as<std::string>();
  const double v = parse_number(name, text);
  if(positive ? !(v > 0) : !(v >= 0))
    throw Usage_error(bad_argument(name, text, positive ? "must be positive" : "must be non-negative"));
  return v;
}

} // namespace

Solver_settings read_solver_settings(const po::variables_map& vm, int dimension)
{
  Solver_settings s;
  if(vm.count("stencil")) {
    s.stencil = vm["stencil"].as<std::string>();
    const bool known = s.stencil == "selling" || (dimension == 2 ? (s.stencil == "4" || s.stencil == "8" || s.stencil == "16")
                                                                 : (s.stencil == "6" || s.stencil == "26"));
    if(!known)
      throw Usage_error(bad_argument("stencil", s.stencil, dimension == 2 ? "a 2D grid takes the stencil 4, 8, 16 or selling"
                                                                          : "a 3D grid takes the stencil 6, 26 or selling"));
  }
  if(vm.count("order")) {
    const std::string text = vm["order"].as<std::string>();
    if(text != "1" && text != "2") throw Usage_error(bad_argument("order", text, "must be 1 or 2"));
    s.order = text == "2" ? 2 : 1;
    if(s.order == 2 && s.stencil.empty()) s.stencil = "selling";
    if(s.order == 2 && s.stencil != "selling")
      throw Usage_error(bad_argument("order", text, "order 2 needs --stencil selling, not " + s.stencil));
  }
  if(vm.count("factoring")) {
    const std::string text = vm["factoring"].as<std::string>();
    if(text != "on" && text != "off") throw Usage_error(bad_argument("factoring", text, "must be on or off"));
    s.factoring = text == "on";
  }
  if(vm.count("threads")) s.threads = parse_count("threads", vm["threads"].as<std::string>());
  s.tolerance = optional_number(vm, "tolerance", false);
  s.stop_distance = optional_number(vm, "stop-distance", true);
  s.initialization_radius = optional_number(vm, "init-radius", false);
  s.verbose = vm["verbose"].as<bool>();
  return s;
}

po::options_description limit_options()
{
  po::options_description d("Limits");
  d.add_options()
    ("max-memory", po::value<std::string>(), "refuse inputs whose memory estimate exceeds SIZE: bytes, or with "
                                             "K, M, G, T, or a percentage of the physical memory (default 50%)");
  return d;
}

po::variables_map parse_options(const std::vector<std::string>& args, const po::options_description& subcommand)
{
  po::options_description desc;
  desc.add(subcommand);
  if(!subcommand.find_nothrow("max-memory", false)) desc.add(limit_options());
  po::variables_map vm;
  try {
    // No guessing: an abbreviated option would silently change meaning when options are added.
    const auto style = po::command_line_style::unix_style ^ po::command_line_style::allow_guessing;
    const po::parsed_options parsed = po::command_line_parser(args).options(desc).style(style).run();
    const std::vector<std::string> stray = po::collect_unrecognized(parsed.options, po::include_positional);
    if(!stray.empty())
      throw Usage_error("unexpected argument '" + stray.front() + "' (options start with --)");
    po::store(parsed, vm);
    po::notify(vm);
  } catch(const po::error& e) {
    throw Usage_error(e.what());
  }
  // The limit holds for the whole run (every allocation the library estimates).
  AG::set_memory_limit(vm.count("max-memory") ? parse_memory_size("max-memory", vm["max-memory"].as<std::string>()) : 0);
  return vm;
}

void reject_inapplicable_options(const po::variables_map& vm, std::initializer_list<const char*> names,
                                 const std::string& domain, const std::string& why)
{
  for(const char* name : names) {
    const auto it = vm.find(name);
    if(it != vm.end() && !it->second.defaulted())
      throw Usage_error(std::string("--") + name + " does not apply to " + domain + " (" + why + ")");
  }
}

std::string required_option(const po::variables_map& vm, const std::string& name, const std::string& what)
{
  if(!vm.count(name)) throw Usage_error("missing --" + name + ": " + what);
  return vm[name].as<std::string>();
}

std::vector<std::string> repeated_option(const po::variables_map& vm, const std::string& name)
{
  if(!vm.count(name)) return {};
  return vm[name].as<std::vector<std::string>>();
}

std::optional<std::string> optional_option(const po::variables_map& vm, const std::string& name)
{
  if(!vm.count(name)) return std::nullopt;
  return vm[name].as<std::string>();
}

std::string option_or(const po::variables_map& vm, const std::string& name, const std::string& fallback)
{
  return vm.count(name) ? vm[name].as<std::string>() : fallback;
}

Output_target read_output_target(const po::variables_map& vm, const Invocation& in)
{
  Output_target out;
  out.directory = required_option(vm, "out", "give the output directory, for instance --out result");
  out.command_line = in.command_line;
  return out;
}

std::string read_path_direction(const po::variables_map& vm)
{
  const std::string d = option_or(vm, "direction", "characteristic");
  if(d != "characteristic" && d != "steepest")
    throw Usage_error(bad_argument("direction", d, "characteristic or steepest"));
  return d;
}

} // namespace ag_cli
