// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "commands/implicit_command.h"

#include "commands/cli_error.h"
#include "domains/implicit_problem.h"
#include "commands/parse_arguments.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace ag_cli {

namespace {

std::optional<std::string> optional_text(const po::variables_map& vm, const std::string& name)
{
  if(!vm.count(name)) return std::nullopt;
  return vm[name].as<std::string>();
}

std::array<double, 3> xyz_point(const std::string& option, const std::string& text)
{
  const std::vector<double> p = parse_point(option, text, 3);
  return {p[0], p[1], p[2]};
}

Implicit_problem read_implicit_problem(const po::variables_map& vm)
{
  Implicit_problem p;
  if(vm.count("implicit") && vm.count("volume"))
    throw Usage_error("--implicit and --volume exclude each other: give one domain");
  if(vm.count("implicit")) p.implicit_spec = vm["implicit"].as<std::string>();
  if(vm.count("volume")) {
    p.volume_file = vm["volume"].as<std::string>();
    if(!vm.count("iso")) throw Usage_error("missing --iso: give the iso-value of the surface, for instance --iso 2.9");
    p.iso = parse_number("iso", vm["iso"].as<std::string>());
  } else if(vm.count("iso")) {
    throw Usage_error("--iso goes with --volume FILE");
  }
  if(vm.count("smoothing")) {
    p.smoothing = parse_number("smoothing", vm["smoothing"].as<std::string>());
    if(p.smoothing < 0) throw Usage_error(bad_argument("smoothing", vm["smoothing"].as<std::string>(), "must be >= 0"));
  }
  if(vm.count("grid")) {
    const std::string g = vm["grid"].as<std::string>();
    p.grid = parse_count("grid", g);
    if(p.grid < 3) throw Usage_error(bad_argument("grid", g, "an implicit surface takes --grid N, N >= 3 nodes along "
                                                             "the longest axis of the bounding box"));
  }
  if(vm.count("band")) {
    const std::string b = vm["band"].as<std::string>();
    p.band = parse_number("band", b);
    if(!(p.band > 0)) throw Usage_error(bad_argument("band", b, "the band half-width in cells must be positive"));
  }
  if(vm.count("delta-relative")) throw Usage_error("--delta-relative is not available on implicit surfaces: give --delta");
  p.metric = parse_implicit_metric(vm.count("metric") ? vm["metric"].as<std::string>() : "curvature",
                                   optional_text(vm, "delta"));
  for(const std::string& s : repeated_option(vm, "seed")) p.seeds.push_back(xyz_point("seed", s));
  for(const std::string& s : repeated_option(vm, "probe")) p.probes.push_back(xyz_point("probe", s));
  if(vm.count("target"))
    for(const std::string& s : repeated_option(vm, "target")) p.targets.push_back(xyz_point("target", s));
  if(vm.count("direction") && vm["direction"].as<std::string>() != "characteristic")
    throw Usage_error(bad_argument("direction", vm["direction"].as<std::string>(),
                                   "implicit surfaces trace the characteristic only"));
  if(vm.count("compare"))
    for(const std::string& m : repeated_option(vm, "compare"))
      p.compare.push_back(parse_implicit_metric(m, optional_text(vm, "delta")));
  if(!p.compare.empty() && std::none_of(p.compare.begin(), p.compare.end(),
                                        [&](const Implicit_metric_spec& m) { return m.text == p.metric.text; }))
    p.compare.insert(p.compare.begin(), p.metric);
  p.solver = read_solver_settings(vm, 3);
  return p;
}

void print_result(const Json& s, const std::string& dir)
{
  const auto& st = s["solver"];
  const auto& b = s["band"];
  std::cout << s["program"]["subcommand"].get<std::string>() << ": " << s["domain"]["spec"].get<std::string>()
            << ", metric " << s["metric"]["spec"].get<std::string>() << ", band " << b["band_nodes"] << " of "
            << b["bounding_nodes"] << " nodes, " << st["iterations"] << " iterations, " << st["seconds"].get<double>()
            << " s" << (st["converged"].get<bool>() ? "" : " (NOT converged)") << "\n";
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

// ---------------------------------------------------------------- demo

std::string format(double v)
{
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string implicit_caption(const Json& s)
{
  std::string c = format(s["band"]["band_nodes"].get<double>()) + " band nodes";
  const Json& list = s.contains("comparison") ? s["comparison"] : Json::array();
  for(const auto& m : list) {
    c += "; " + m["metric"]["type"].get<std::string>() + " " + format(m["solver"]["seconds"].get<double>()) + " s";
    if(!m["paths"].empty())
      c += ", path AG length " + format(m["paths"][0]["ag_length"].get<double>()) + ", 3D length " +
           format(m["paths"][0]["length_3d"].get<double>());
  }
  if(list.empty()) c += ", solve " + format(s["solver"]["seconds"].get<double>()) + " s";
  return c;
}

Demo_case demo(const std::string& name, const std::string& group, Implicit_problem p,
                        const Solver_settings& common)
{
  p.solver.threads = common.threads;
  p.solver.verbose = common.verbose;
  return {name, group, [p](const Output_target& out) { return run_implicit_problem(p, out, "path"); },
          implicit_caption};
}

} // namespace

bool has_implicit_domain(const po::variables_map& vm) { return vm.count("implicit") || vm.count("volume"); }

int run_implicit_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand)
{
  const Implicit_problem p = read_implicit_problem(vm);
  if(subcommand == "path" && p.targets.empty())
    throw Usage_error("missing --target: give at least one path target x,y,z");
  Output_target out;
  out.directory = required_option(vm, "out", "give the output directory, for instance --out result");
  out.command_line = in.command_line;
  const Json summary = run_implicit_problem(p, out, subcommand);
  print_result(summary, out.directory);
  return 0;
}

std::vector<Demo_case> implicit_demo_cases(const Solver_settings& common)
{
  std::vector<Demo_case> cases;
  const std::string group = "Implicit surfaces and volume images on a narrow band: isotropic vs curvature (MV) "
                            "metrics, paths (paper Fig. 10, 11)";
  const Implicit_metric_spec iso = parse_implicit_metric("isotropic", std::string("0.1"));
  const Implicit_metric_spec mv = parse_implicit_metric("curvature", std::string("0.1"));

  Implicit_problem torus;
  torus.implicit_spec = "torus:2,1";
  torus.grid = 97;
  torus.metric = mv;
  torus.compare = {iso, mv};
  torus.seeds = {{3, 0, 0}};
  torus.targets = {{-1.2, 2.2, 0.6}};
  torus.probes = torus.targets;
  torus.elevation = 40;
  cases.push_back(demo("implicit_torus", group, torus, common));

  const std::string skull = find_data("images/skull_2.9.inr");
  if(skull.empty()) {
    std::cout << "demo: skull skipped: data/cache/images/skull_2.9.inr is missing; run scripts/fetch_data.sh\n";
  } else {
    Implicit_problem s;
    s.volume_file = skull;
    s.iso = 2.9;
    s.grid = 96;
    s.metric = mv;
    s.compare = {iso, mv};
    s.seeds = {{124.2, 124.2, 223.6}};  // the top of the skull (a ray from its centre)
    s.targets = {{51.4, 124.2, 115}};  // its side
    s.probes = s.targets;
    s.azimuth = 200;
    s.elevation = 20;
    cases.push_back(demo("skull", group, s, common));
  }
  const std::string brain = find_data("templates/ch2bet.nii.gz");
  if(brain.empty()) {
    std::cout << "demo: brain skipped: data/cache/templates/ch2bet.nii.gz is missing; run scripts/fetch_data.sh\n";
  } else {
    Implicit_problem b;
    b.volume_file = brain;
    // 50 on the 0..133 range of the skull-stripped T1 template: the outer (pial) surface. The image
    // is a sharp tissue step, not distance-like: without smoothing |F| / |grad F| is large on the
    // plateaus next to the edges, the band has holes there and the picture grey patches; a 2 mm
    // Gaussian (about one cell) makes the band whole and keeps the gyri.
    b.iso = 50;
    b.smoothing = 2;
    b.grid = 96;
    b.metric = mv;
    b.compare = {iso, mv};
    b.seeds = {{0, -17, 80.3}};  // the vertex of the brain (MNI coordinates, mm)
    b.targets = {{68.3, -17, 19}};  // the right temporal lobe
    b.probes = b.targets;
    b.azimuth = 35;
    b.elevation = 30;
    cases.push_back(demo("brain", group, b, common));
  }
  return cases;
}

} // namespace ag_cli
