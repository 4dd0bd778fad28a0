// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `anisotropic_geodesic distance`: the options of every domain, and the run of the domain named
// (--plane, --surface, --implicit, --volume, --mesh).

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/common_options.h"
#include "domains/implicit_problem.h"
#include "domains/mesh_problem.h"
#include "domains/plane_problem.h"
#include "domains/surface_model.h"
#include "domains/surface_problem.h"

#include <iostream>

namespace ag_cli {

po::options_description distance_options()
{
  po::options_description domain("Domain and metric");
  domain.add_options()
    ("help,h", "print this help and exit")
    ("plane", po::bool_switch(), "the plane (2D) or box (3D) domain, [-1,1]^d unless --extent")
    ("surface", po::value<std::string>(), "a parametric surface NAME[:values] (see below); points are (u, v)")
    ("implicit", po::value<std::string>(), "an implicit surface sphere[:R] | torus[:R,r] | ellipsoid[:a,b,c]; "
                                           "points are x,y,z, projected onto the surface")
    ("volume", po::value<std::string>(), "the iso-surface of a volume image FILE (.inr, .inr.gz, .nii, .nii.gz)")
    ("iso", po::value<std::string>(), "--volume: the iso-value")
    ("band", po::value<std::string>(), "implicit/volume: band half-width in cells (default 8)")
    ("smoothing", po::value<std::string>(), "--volume: Gaussian pre-smoothing sigma, world units (default 0)")
    ("grid", po::value<std::string>(), "grid nodes per axis: NxN or NUxNV (2D), NxNxN (3D); N >= 2 "
                                       "(surfaces: default 200x200; implicit/volume: N, nodes along the "
                                       "longest axis of the bounding box, default 128)")
    ("extent", po::value<std::string>(), "a,b for every axis, or x0,x1,y0,y1[,z0,z1] (default -1,1)")
    ("periodic", po::value<std::string>(), "periodic axes: x, y, xy, ... or none (default none); "
                                           "a periodic axis of extent [a,b] has period b - a")
    ("metric", po::value<std::string>(), "plane: isotropic (default), or constant:m11=..,m12=..,m22=.. "
                                         "(3D: m11,m12,m13,m22,m23,m33); unnamed entries are the identity's. "
                                         "surface: isotropic, curvature[:p=1] (MC, default) or "
                                         "difference[:p=1,delta_dc=0.1,mode=normalised|paper] (MDC)")
    ("delta", po::value<std::string>(), "surface metrics: delta of s = 1/(delta + |k|), absolute, 1/length (default 0.1)")
    ("delta-relative", po::value<std::string>(), "surface metrics: delta relative to the bounding-box diagonal "
                                                 "(delta = value / diagonal)")
    ("compare", po::value<std::vector<std::string>>(), "surface: also solve with this metric and draw all of them "
                                                       "side by side in compare.png; repeatable")
    ("seed", po::value<std::vector<std::string>>(), "a seed x,y (3D: x,y,z; mesh: v:I or x,y,z); repeatable, "
                                                    "seed i gets label i")
    ("probe", po::value<std::vector<std::string>>(), "report the distance at x,y (3D: x,y,z; mesh: v:I or x,y,z); "
                                                     "repeatable");
  po::options_description output("Output");
  output.add_options()("out", po::value<std::string>(), "output directory (created if needed)");
  po::options_description all;
  all.add(domain).add(mesh_options()).add(solver_options()).add(output);
  return all;
}

namespace {

void print_help(std::ostream& os)
{
  os << "usage: anisotropic_geodesic distance --plane --grid NxN [--metric M] --seed x,y [--seed ...]\n"
        "                                     [--probe x,y ...] --out DIR [options]\n\n"
        "Computes the anisotropic geodesic distance sqrt(grad g^T M grad g) = 1 from the seeds and writes\n"
        "DIR/summary.json, DIR/distance.vti (ParaView) and a PNG picture (distance.png; in 3D\n"
        "distance_slice.png, the z slice through the first seed).\n\n"
     << distance_options() << "\nsurfaces (--surface NAME[:values], values positional or key=value):\n"
     << surface_help() << "\nimplicit surfaces and volumes (--implicit NAME[:values] or --volume FILE --iso V):\n"
     << implicit_help() << "\ntriangle meshes (--mesh FILE):\n" << mesh_help() << "\n"
     << "example:\n"
        "  anisotropic_geodesic distance --plane --metric constant:m11=1,m12=0.5,m22=2 --grid 101x101 \\\n"
        "      --seed 0,0 --probe 0.5,0.25 --out out_plane\n"
        "  anisotropic_geodesic distance --surface torus:2,1 --metric curvature --delta 0.1 --grid 256x128 \\\n"
        "      --seed 0,0 --probe 1.0,0 --out out_torus\n"
        "  anisotropic_geodesic distance --mesh data/cache/meshes/cactus.off --metric curvature --seed v:0 \\\n"
        "      --probe 0.1,0.2,0 --out out_cactus\n";
}

} // namespace

int run_distance(const Invocation& in)
{
  const po::variables_map vm = parse_options(in.args, distance_options());
  if(vm.count("help")) {
    print_help(std::cout);
    return 0;
  }
  if(has_mesh_domain(vm)) {
    if(vm["plane"].as<bool>() || vm.count("surface") || has_implicit_domain(vm))
      throw Usage_error("--mesh excludes --plane, --surface, --implicit and --volume: give one domain");
    return run_mesh_subcommand(vm, in, "distance");
  }
  if(has_implicit_domain(vm)) {
    if(vm["plane"].as<bool>() || vm.count("surface"))
      throw Usage_error("--implicit / --volume exclude --plane and --surface: give one domain");
    return run_implicit_subcommand(vm, in, "distance");
  }
  if(vm.count("surface")) {
    if(vm["plane"].as<bool>()) throw Usage_error("--plane and --surface exclude each other: give one domain");
    return run_surface_subcommand(vm, in, "distance");
  }
  if(!vm["plane"].as<bool>())
    throw Usage_error("missing domain: give --plane, --surface NAME, --implicit NAME, --volume FILE or --mesh FILE");
  return run_plane_subcommand(vm, in);
}

} // namespace ag_cli
