// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `anisotropic_geodesic curvature`: the exact differential geometry of a parametric surface at a
// point, and its MC and MDC tensors, as JSON on stdout.

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/common_options.h"
#include "commands/parse_arguments.h"
#include "domains/surface_model.h"
#include "domains/surface_problem.h"

#include <iostream>

namespace ag_cli {

namespace {

po::options_description curvature_options()
{
  po::options_description d("Curvature");
  d.add_options()
    ("help,h", "print this help and exit")
    ("surface", po::value<std::string>(), "the parametric surface NAME[:values]")
    ("at", po::value<std::string>(), "the parameter point u,v")
    ("metric", po::value<std::string>(), "settings of the tensors: curvature[:p=..] or difference[:p=..,delta_dc=..,mode=..]")
    ("delta", po::value<std::string>(), "delta of s = 1/(delta + |k|), absolute (default 0.1)")
    ("delta-relative", po::value<std::string>(), "delta relative to the bounding-box diagonal")
    ("grid", po::value<std::string>(), "the grid on which MDC compares neighbours (default 200x200)")
    ("out", po::value<std::string>(), "also write DIR/summary.json");
  return d;
}

} // namespace

int run_curvature(const Invocation& in)
{
  const po::variables_map vm = parse_options(in.args, curvature_options());
  if(vm.count("help")) {
    std::cout << "usage: anisotropic_geodesic curvature --surface NAME[:values] --at u,v [--delta D] [--metric M]\n\n"
                 "Prints, as JSON, the exact differential geometry of the surface at (u, v): point, normal,\n"
                 "principal curvatures k1 >= k2 and directions, Gaussian and mean curvature, G, B, and the MC\n"
                 "and MDC tensors (tangent-plane 3x3 and parameter-domain 2x2).\n\n"
              << curvature_options() << "\nsurfaces:\n" << surface_help();
    return 0;
  }
  const std::string spec = required_option(vm, "surface", "give the surface, for instance --surface torus:2,1");
  const Any_surface s = make_surface("surface", spec);
  const std::array<double, 2> uv =
    parse_point_array<2>("at", required_option(vm, "at", "give the point, for instance --at 0.5,0.3"));
  Surface_problem check(s);
  check.seeds.push_back(uv);
  try {
    validate(check);
  } catch(const Usage_error& e) {
    std::string what = e.what();
    throw Usage_error("--at" + what.substr(what.find(' ')));
  }
  const Surface_metric_spec m = read_surface_metric(vm, "curvature");
  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", "curvature"}};
  j["surface"] = spec;
  j["curvature"] = surface_curvature(s, uv, m, read_surface_grid(vm));
  std::cout << j.dump(2) << "\n";
  if(vm.count("out")) {
    const std::string dir = vm["out"].as<std::string>();
    prepare_output_directory(dir);
    write_json(join_path(dir, "summary.json"), j);
  }
  return 0;
}

} // namespace ag_cli
