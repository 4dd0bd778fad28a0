// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "commands/mesh_command.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"

#include <algorithm>
#include <iostream>
#include <sstream>

namespace ag_cli {

namespace {

std::optional<std::string> optional_text(const po::variables_map& vm, const std::string& name)
{
  if(!vm.count(name)) return std::nullopt;
  return vm[name].as<std::string>();
}

void print_result(const Json& s, const std::string& dir)
{
  const auto& st = s["solver"];
  const auto& d = s["domain"];
  std::cout << s["program"]["subcommand"].get<std::string>() << ": " << d["file"].get<std::string>() << ", metric "
            << s["metric"]["spec"].get<std::string>() << ", " << d["vertices"] << " vertices, " << st["iterations"]
            << " iterations, " << st["seconds"].get<double>() << " s"
            << (st["converged"].get<bool>() ? "" : " (NOT converged)");
  if(s["unreached_vertices"].get<std::size_t>() > 0) std::cout << ", " << s["unreached_vertices"] << " unreached";
  std::cout << "\n";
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

std::string format(double v)
{
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string mesh_caption(const Json& s)
{
  std::string c = format(s["domain"]["vertices"].get<double>()) + " vertices";
  const Json& list = s.contains("comparison") ? s["comparison"] : Json::array();
  for(const auto& m : list) {
    c += "; " + m["metric"]["type"].get<std::string>() + " " + format(m["seconds"].get<double>()) + " s";
    if(!m["paths"].empty())
      c += ", path AG length " + format(m["paths"][0]["ag_length"].get<double>()) + ", 3D length " +
           format(m["paths"][0]["length_3d"].get<double>());
  }
  if(list.empty()) c += ", solve " + format(s["solver"]["seconds"].get<double>()) + " s";
  return c;
}

} // namespace

po::options_description mesh_options()
{
  po::options_description d("Triangle meshes (--mesh FILE)");
  d.add_options()
    ("mesh", po::value<std::string>(), "a triangle mesh FILE (OFF, PLY, OBJ, STL, ...); points are vertices v:I or "
                                       "x,y,z located on the mesh")
    ("subdivide", po::value<std::string>(), "--mesh: Loop-subdivide the mesh N times first (default 0)")
    ("view", po::value<std::string>(), "--mesh pictures: camera azimuth,elevation in degrees (default 35,30)")
    ("up", po::value<std::string>(), "--mesh pictures: the axis drawn upwards, x, y or z (default z)");
  return d;
}

std::string mesh_help()
{
  return "  points   v:I (vertex I of the mesh, 0-based, in file order) or x,y,z (located on the mesh:\n"
         "           the nearest point of its nearest face; summary.json reports it as \"point\")\n"
         "  metrics  isotropic (geodesic distance), curvature[:p=1,rings=2,radius=0] (MC from Monge jet\n"
         "           fitting on the rings-ring, or on the vertices within radius when radius > 0) or\n"
         "           difference[:..,delta_dc=0.1,mode=normalised|paper] (MDC over the 1-ring);\n"
         "           delta: --delta D (absolute, 1/length) or --delta-relative R (delta = R / bounding-box\n"
         "           diagonal; the default is --delta-relative 1, so that the mesh's scale does not matter)\n";
}

bool has_mesh_domain(const po::variables_map& vm) { return vm.count("mesh") > 0; }

Mesh_problem read_mesh_problem(const po::variables_map& vm)
{
  Mesh_problem p;
  p.file = vm["mesh"].as<std::string>();
  for(const char* o : {"grid", "extent", "periodic", "iso", "band", "smoothing"})
    if(vm.count(o)) throw Usage_error(std::string("--") + o + " does not apply to --mesh (the mesh is the discretization)");
  if(vm.count("subdivide")) {
    p.subdivisions = parse_count("subdivide", vm["subdivide"].as<std::string>());
    if(p.subdivisions > 6)
      throw Usage_error(bad_argument("subdivide", vm["subdivide"].as<std::string>(),
                                     "at most 6 (each Loop subdivision multiplies the faces by 4)"));
  }
  if(vm.count("view")) {
    const std::vector<double> v = parse_numbers("view", vm["view"].as<std::string>());
    if(v.size() != 2) throw Usage_error(bad_argument("view", vm["view"].as<std::string>(), "give azimuth,elevation"));
    p.azimuth = v[0];
    p.elevation = v[1];
  }
  if(vm.count("up")) {
    const std::string u = vm["up"].as<std::string>();
    if(u != "x" && u != "y" && u != "z") throw Usage_error(bad_argument("up", u, "x, y or z"));
    p.up_axis = u[0] - 'x';
  }
  p.metric = parse_mesh_metric(vm.count("metric") ? vm["metric"].as<std::string>() : "curvature",
                               optional_text(vm, "delta"), optional_text(vm, "delta-relative"));
  for(const std::string& s : repeated_option(vm, "seed")) p.seeds.push_back(parse_mesh_point("seed", s));
  for(const std::string& s : repeated_option(vm, "probe")) p.probes.push_back(parse_mesh_point("probe", s));
  if(vm.count("target"))
    for(const std::string& s : repeated_option(vm, "target")) p.targets.push_back(parse_mesh_point("target", s));
  if(vm.count("direction")) {
    p.path_direction = vm["direction"].as<std::string>();
    if(p.path_direction != "characteristic" && p.path_direction != "steepest")
      throw Usage_error(bad_argument("direction", p.path_direction, "characteristic or steepest"));
  }
  if(vm.count("compare"))
    for(const std::string& m : repeated_option(vm, "compare"))
      p.compare.push_back(parse_mesh_metric(m, optional_text(vm, "delta"), optional_text(vm, "delta-relative")));
  if(!p.compare.empty() && std::none_of(p.compare.begin(), p.compare.end(),
                                        [&](const Mesh_metric_spec& m) { return m.text == p.metric.text; }))
    p.compare.insert(p.compare.begin(), p.metric);
  p.solver = read_solver_settings(vm, 3);
  return p;
}

int run_mesh_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand)
{
  const Mesh_problem p = read_mesh_problem(vm);
  if(subcommand == "path" && p.targets.empty())
    throw Usage_error("missing --target: give at least one path target, a vertex v:I or a point x,y,z");
  Output_target out;
  out.directory = required_option(vm, "out", "give the output directory, for instance --out result");
  out.command_line = in.command_line;
  const Json summary = run_mesh_problem(p, out, subcommand);
  print_result(summary, out.directory);
  return 0;
}

std::vector<Demo_case> mesh_demo_cases(const Solver_settings& common)
{
  std::vector<Demo_case> cases;
  const std::string group = "Triangle meshes (native mesh domain): isotropic vs curvature (MC) metrics, "
                            "paths (paper Fig. 6c)";
  auto add = [&](const std::string& name, Mesh_problem p) {
    p.solver.threads = common.threads;
    p.solver.verbose = common.verbose;
    p.compare = {parse_mesh_metric("isotropic", std::nullopt, std::nullopt), p.metric};
    p.probes = p.targets;
    p.single_picture = false;  // the demo shows compare.png
    cases.push_back({name, group, [p](const Output_target& out) { return run_mesh_problem(p, out, "path"); },
                     mesh_caption});
  };
  const std::string cactus = find_data("meshes/cactus.off");
  if(cactus.empty()) {
    std::cout << "demo: cactus skipped: data/cache/meshes/cactus.off is missing; run scripts/fetch_data.sh\n";
  } else {
    Mesh_problem p;
    p.file = cactus;
    // 620 vertices: two Loop subdivisions (9.9k vertices) smooth the facets, whose curvature
    // would otherwise be concentrated at the vertices.
    p.subdivisions = 2;
    p.metric = parse_mesh_metric("curvature", std::nullopt, std::nullopt);
    // Paper Fig. 6c: from the tip of the right arm to the foot of the trunk. MC makes moving along
    // the arms and the trunk (least curvature) cheap and around them dear.
    p.seeds = {parse_mesh_point("seed", "0.29,0.4,0.05")};
    p.targets = {parse_mesh_point("target", "-0.12,-0.6,0.1")};
    p.up_axis = 1;  // the trunk is along y
    p.azimuth = 0;  // the front, the cactus is flat in z
    p.elevation = 10;
    add("cactus", p);
  }
  const std::string bunny = find_data("meshes/bunny00.off");
  if(bunny.empty()) {
    std::cout << "demo: bunny skipped: data/cache/meshes/bunny00.off is missing; run scripts/fetch_data.sh\n";
  } else {
    Mesh_problem p;
    p.file = bunny;
    p.metric = parse_mesh_metric("curvature", std::nullopt, std::nullopt);
    // From the tip of an ear to the haunch, over the back.
    p.seeds = {parse_mesh_point("seed", "-0.04,0.47,-0.065")};
    p.targets = {parse_mesh_point("target", "0.3,-0.25,0.35")};
    p.up_axis = 1;  // the Stanford bunny stands along y
    p.azimuth = 20;
    p.elevation = 15;
    add("bunny", p);
  }
  return cases;
}

} // namespace ag_cli
