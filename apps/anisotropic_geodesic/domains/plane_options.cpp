// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `distance --plane` on the command line: the options read into a Plane_problem, its run, and
// the lines printed on stdout.

#include "domains/plane_problem.h"

#include "commands/parse_arguments.h"
#include "run/pipeline.h"

#include <sstream>

namespace ag_cli {

Plane_problem read_plane_problem(const po::variables_map& vm)
{
  Plane_problem p;
  reject_inapplicable_options(vm, {"delta", "delta-relative", "compare", "subdivide", "view", "up", "iso", "band",
                                   "smoothing", "target", "direction"},
                              "--plane", "the plane takes a constant metric, on a grid");
  p.sizes = parse_grid_sizes("grid", required_option(vm, "grid", "give the grid size, for instance --grid 101x101"));
  p.dimension = int(p.sizes.size());
  p.extent = parse_extent("extent", option_or(vm, "extent", "-1,1"), p.dimension);
  p.periodic = vm.count("periodic") ? parse_periodic_axes("periodic", vm["periodic"].as<std::string>(), p.dimension)
                                    : std::vector<bool>(p.dimension, false);
  p.metric_spec = option_or(vm, "metric", "isotropic");
  p.metric = parse_constant_metric("metric", p.metric_spec, p.dimension);
  const auto point = [&p](const std::string& option, const std::string& text) {
    return parse_point(option, text, p.dimension);
  };
  p.seeds = read_points(vm, "seed", point);
  p.probes = read_points(vm, "probe", point);
  p.solver = read_solver_settings(vm, p.dimension);
  return p;
}

int run_plane_subcommand(const po::variables_map& vm, const Invocation& in)
{
  const Plane_problem p = read_plane_problem(vm);
  const Output_target out = read_output_target(vm, in);
  const Json s = run_plane_problem(p, out);
  const auto& st = s["solver"];
  std::ostringstream headline;
  headline << "distance: " << s["grid"]["nodes"] << " nodes, stencil " << st["stencil"].get<std::string>() << ", "
           << st["iterations"] << " iterations, " << st["reached_nodes"] << " reached, " << st["seconds"].get<double>()
           << " s" << (st["converged"].get<bool>() ? "" : " (NOT converged)");
  print_summary(s, out.directory, headline.str());
  return 0;
}

} // namespace ag_cli
