// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "commands/surface_command.h"

#include "commands/cli_error.h"
#include "commands/implicit_command.h"
#include "commands/mesh_command.h"
#include "commands/parse_arguments.h"
#include "domains/surface_model.h"
#include "domains/surface_problem.h"

#include <algorithm>
#include <iostream>

namespace ag_cli {

namespace {

std::optional<std::string> optional_text(const po::variables_map& vm, const std::string& name)
{
  if(!vm.count(name)) return std::nullopt;
  return vm[name].as<std::string>();
}

std::array<double, 2> uv_point(const std::string& option, const std::string& text)
{
  const std::vector<double> p = parse_point(option, text, 2);
  return {p[0], p[1]};
}

std::array<int, 2> surface_grid(const po::variables_map& vm)
{
  if(!vm.count("grid")) return {200, 200};
  const std::vector<int> n = parse_grid_sizes("grid", vm["grid"].as<std::string>());
  if(n.size() != 2)
    throw Usage_error(bad_argument("grid", vm["grid"].as<std::string>(), "a surface takes a 2D grid NUxNV"));
  return {n[0], n[1]};
}

Surface_metric_spec surface_metric(const po::variables_map& vm)
{
  return parse_surface_metric(vm.count("metric") ? vm["metric"].as<std::string>() : "curvature",
                              optional_text(vm, "delta"), optional_text(vm, "delta-relative"));
}

Surface_problem read_surface_problem(const po::variables_map& vm)
{
  const std::string spec = vm["surface"].as<std::string>();
  Surface_problem p(make_surface("surface", spec));
  p.surface_spec = spec;
  p.grid = surface_grid(vm);
  p.metric = surface_metric(vm);
  for(const std::string& s : repeated_option(vm, "seed")) p.seeds.push_back(uv_point("seed", s));
  for(const std::string& s : repeated_option(vm, "probe")) p.probes.push_back(uv_point("probe", s));
  if(vm.count("target"))
    for(const std::string& s : repeated_option(vm, "target")) p.targets.push_back(uv_point("target", s));
  if(vm.count("direction")) {
    p.path_direction = vm["direction"].as<std::string>();
    if(p.path_direction != "characteristic" && p.path_direction != "steepest")
      throw Usage_error(bad_argument("direction", p.path_direction, "characteristic or steepest"));
  }
  if(vm.count("compare"))
    for(const std::string& m : repeated_option(vm, "compare"))
      p.compare.push_back(parse_surface_metric(m, optional_text(vm, "delta"), optional_text(vm, "delta-relative")));
  if(!p.compare.empty() && std::none_of(p.compare.begin(), p.compare.end(),
                                        [&](const Surface_metric_spec& m) { return m.text == p.metric.text; }))
    p.compare.insert(p.compare.begin(), p.metric);
  p.solver = read_solver_settings(vm, 2);
  return p;
}

void print_result(const Json& s, const std::string& dir)
{
  const auto& st = s["solver"];
  std::cout << s["program"]["subcommand"].get<std::string>() << ": " << s["domain"]["spec"].get<std::string>()
            << ", metric " << s["metric"]["spec"].get<std::string>() << ", " << st["nodes"] << " nodes, "
            << st["iterations"] << " iterations, " << st["seconds"].get<double>() << " s"
            << (st["converged"].get<bool>() ? "" : " (NOT converged)") << "\n";
  for(const auto& q : s["probes"])
    std::cout << "probe " << q["at"].dump() << " at " << q["point"].dump() << ": distance " << q["distance"].dump()
              << "\n";
  if(s.contains("paths"))
    for(const auto& q : s["paths"])
      std::cout << "path from " << q["at"].dump() << ": " << (q["reached"].get<bool>() ? "reached seed " : "NOT reached ")
                << q["source"] << ", AG length " << q["ag_length"] << " (distance " << q["g_target"] << "), 3D length "
                << q["length_3d"] << ", " << q["points"].size() << " points\n";
  for(const auto& f : s["files"]) std::cout << "wrote " << join_path(dir, f.get<std::string>()) << "\n";
}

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

int run_surface_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand)
{
  const Surface_problem p = read_surface_problem(vm);
  if(subcommand == "path" && p.targets.empty())
    throw Usage_error("missing --target: give at least one path target u,v");
  Output_target out;
  out.directory = required_option(vm, "out", "give the output directory, for instance --out result");
  out.command_line = in.command_line;
  const Json summary = run_surface_problem(p, out, subcommand);
  print_result(summary, out.directory);
  return 0;
}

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
  const std::array<double, 2> uv = uv_point("at", required_option(vm, "at", "give the point, for instance --at 0.5,0.3"));
  Surface_problem check(s);
  check.seeds.push_back(uv);
  try {
    validate(check);
  } catch(const Usage_error& e) {
    std::string what = e.what();
    throw Usage_error("--at" + what.substr(what.find(' ')));
  }
  Surface_metric_spec m = parse_surface_metric(vm.count("metric") ? vm["metric"].as<std::string>() : "curvature",
                                               optional_text(vm, "delta"), optional_text(vm, "delta-relative"));
  Json j;
  j["program"] = {{"name", "anisotropic_geodesic"}, {"subcommand", "curvature"}};
  j["surface"] = spec;
  j["curvature"] = surface_curvature(s, uv, m, surface_grid(vm));
  std::cout << j.dump(2) << "\n";
  if(vm.count("out")) {
    const std::string dir = vm["out"].as<std::string>();
    prepare_output_directory(dir);
    write_json(join_path(dir, "summary.json"), j);
  }
  return 0;
}

} // namespace ag_cli
