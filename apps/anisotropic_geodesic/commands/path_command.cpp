// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `anisotropic_geodesic path`: the options of `distance` and the targets; the run of the domain
// named (--surface, --implicit, --volume, --mesh).

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/common_options.h"
#include "domains/implicit_problem.h"
#include "domains/mesh_problem.h"
#include "domains/surface_model.h"
#include "domains/surface_problem.h"

#include <iostream>

namespace ag_cli {

namespace {

po::options_description path_options()
{
  po::options_description d("Path");
  d.add_options()
    ("target", po::value<std::vector<std::string>>(), "a path target u,v (implicit: x,y,z; mesh: v:I or x,y,z); "
                                                      "repeatable (one path each)")
    ("direction", po::value<std::string>(), "characteristic (-M grad g, default) or steepest (-grad g, for comparison)");
  po::options_description all;
  all.add(distance_options()).add(d);
  return all;
}

} // namespace

int run_path(const Invocation& in)
{
  const po::variables_map vm = parse_options(in.args, path_options());
  if(vm.count("help")) {
    std::cout << "usage: anisotropic_geodesic path --surface NAME[:values] --seed u,v --target u,v [--target ...]\n"
                 "                                 [--metric M] [--delta D] [--grid NUxNV] --out DIR [options]\n\n"
                 "Solves the distance from the seeds, then traces the optimal path from every target back to\n"
                 "the nearest seed along the characteristic du/dtau = -M grad g. Writes what `distance` writes,\n"
                 "plus DIR/path.vtp and the paths in summary.json (points, ag_length, length_3d).\n\n"
              << path_options() << "\nsurfaces:\n" << surface_help() << "\ntriangle meshes:\n" << mesh_help()
              << "\nexample:\n"
              << "  anisotropic_geodesic path --surface cylinder:1.5,2 --metric curvature --seed 0,0.5 \\\n"
                 "      --target 1.5708,1.5 --out out_helix\n"
                 "  anisotropic_geodesic path --mesh data/cache/meshes/cactus.off --subdivide 2 --seed v:0 \\\n"
                 "      --target -0.2,-0.6,0 --compare isotropic --up y --out out_cactus\n";
    return 0;
  }
  if(has_mesh_domain(vm)) {
    if(vm.count("surface") || has_implicit_domain(vm))
      throw Usage_error("--mesh excludes --surface, --implicit and --volume: give one domain");
    return run_mesh_subcommand(vm, in, "path");
  }
  if(has_implicit_domain(vm)) {
    if(vm.count("surface")) throw Usage_error("--implicit / --volume exclude --surface: give one domain");
    return run_implicit_subcommand(vm, in, "path");
  }
  if(!vm.count("surface"))
    throw Usage_error("missing domain: paths are traced on a surface (--surface NAME, --implicit NAME, "
                      "--volume FILE or --mesh FILE)");
  return run_surface_subcommand(vm, in, "path");
}

} // namespace ag_cli
