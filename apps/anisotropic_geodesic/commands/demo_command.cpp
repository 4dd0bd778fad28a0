// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `anisotropic_geodesic demo`: a gallery of built-in cases, each run into its own subfolder
// (summary.json, VTI, PNG), and an index.html that shows the pictures by group. A case is a
// name, a group, a function that runs it and a function that captions its summary: surfaces,
// volumes and meshes become more entries of demo_cases().

#include "commands/cli_error.h"
#include "commands/commands.h"
#include "commands/implicit_command.h"
#include "commands/mesh_command.h"
#include "commands/common_options.h"
#include "output/output.h"
#include "domains/plane_problem.h"
#include "commands/segment_command.h"
#include "domains/surface_problem.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>

namespace ag_cli {

namespace {


const double pi = 3.14159265358979323846;

// The 2D tensor whose unit-cost ellipse has axis ratio `ratio`, its long axis at `degrees`:
// eigenvalue ratio^2 along that axis and 1 across (the cost along an eigenvector of eigenvalue
// l is 1/sqrt(l)).
Matrix rotated_tensor_2(double ratio, double degrees)
{
  const double c = std::cos(degrees * pi / 180), s = std::sin(degrees * pi / 180), l1 = ratio * ratio, l2 = 1;
  return {{l1 * c * c + l2 * s * s, (l1 - l2) * c * s}, {(l1 - l2) * c * s, l1 * s * s + l2 * c * c}};
}

std::string spec_of(const Matrix& m)
{
  std::ostringstream s;
  s.precision(10);
  s << "constant:";
  const int d = int(m.size());
  for(int i = 0; i < d; ++i)
    for(int j = i; j < d; ++j) s << (i + j ? "," : "") << "m" << i + 1 << j + 1 << "=" << m[i][j];
  return s.str();
}

Plane_problem plane_2(int n, const Matrix& m, const std::string& stencil)
{
  Plane_problem p;
  p.dimension = 2;
  p.sizes = {n, n};
  p.extent = {{-1, 1}, {-1, 1}};
  p.periodic = {false, false};
  p.metric = m;
  p.metric_spec = spec_of(m);
  p.seeds = {{0, 0}};
  p.probes = {{0.5, 0.5}, {0.8, -0.3}};
  p.solver.stencil = stencil;
  return p;
}

std::string format(double v)
{
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// "stencil 16: max error 0.0123, rms 0.004 (129x129)": the accuracy is what the stencils change.
std::string accuracy_caption(const std::string& what, const Json& s)
{
  std::string c = what + ", stencil " + s["solver"]["stencil"].get<std::string>();
  if(!s["accuracy"].is_null())
    c += ": max error " + format(s["accuracy"]["max_abs_error"].get<double>()) + ", rms " +
         format(s["accuracy"]["rms_error"].get<double>());
  return c;
}

// `common` carries the demo's --threads and --verbose into every case.
Demo_case plane_case(const std::string& name, const std::string& group, const std::string& what, Plane_problem p,
                     const Solver_settings& common)
{
  p.solver.threads = common.threads;
  p.solver.verbose = common.verbose;
  return {name, group, [p](const Output_target& out) { return run_plane_problem(p, out); },
          [what](const Json& s) { return accuracy_caption(what, s); }};
}

Surface_metric_spec metric_spec(const std::string& text, double delta)
{
  return parse_surface_metric(text, std::to_string(delta), std::nullopt);
}

Surface_problem surface_case(const std::string& spec, std::array<int, 2> grid, double delta,
                             std::vector<std::array<double, 2>> seeds, std::vector<std::array<double, 2>> targets)
{
  Surface_problem p(make_surface("surface", spec));
  p.surface_spec = spec;
  p.grid = grid;
  p.metric = metric_spec("curvature", delta);
  p.seeds = std::move(seeds);
  p.targets = std::move(targets);
  p.probes = p.targets;
  for(const char* m : {"isotropic", "curvature", "difference"}) p.compare.push_back(metric_spec(m, delta));
  return p;
}

std::string path_caption(const Json& s)
{
  std::string c;
  const Json& list = s.contains("comparison") ? s["comparison"] : Json::array();
  for(const auto& m : list) {
    c += (c.empty() ? "" : "; ") + m["metric"]["type"].get<std::string>();
    if(!m["paths"].empty())
      c += ": path AG length " + format(m["paths"][0]["ag_length"].get<double>()) + ", 3D length " +
           format(m["paths"][0]["length_3d"].get<double>());
  }
  if(c.empty() && s.contains("paths") && !s["paths"].empty())
    c = "path AG length " + format(s["paths"][0]["ag_length"].get<double>()) + " (distance " +
        format(s["paths"][0]["g_target"].get<double>()) + "), 3D length " +
        format(s["paths"][0]["length_3d"].get<double>());
  return c;
}

Demo_case surface_demo(const std::string& name, const std::string& group, Surface_problem p, const Solver_settings& common)
{
  p.solver.threads = common.threads;
  p.solver.verbose = common.verbose;
  return {name, group, [p](const Output_target& out) { return run_surface_problem(p, out, "path"); }, path_caption};
}

std::vector<Demo_case> demo_cases(const Solver_settings& common)
{
  std::vector<Demo_case> cases;
  const int n = 129;
  const Matrix identity = {{1, 0}, {0, 1}};
  for(const char* st : {"4", "16"})
    cases.push_back(plane_case(std::string("isotropic_") + st, "Isotropic metric, one seed: circles", "isotropic",
                               plane_2(n, identity, st), common));
  for(const double ratio : {std::sqrt(10.0), 10.0}) {
    const std::string r = ratio < 5 ? "3.16" : "10";
    const std::string group = "Constant metric, ellipse axis ratio " + r +
                              " rotated by 30 degrees: the narrow stencil 4 against the wide stencil 16";
    for(const char* st : {"4", "16"})
      cases.push_back(plane_case("ratio_" + std::string(ratio < 5 ? "3" : "10") + "_stencil_" + st, group,
                                 "ratio " + r, plane_2(n, rotated_tensor_2(ratio, 30), st), common));
  }
  Plane_problem voronoi = plane_2(n, rotated_tensor_2(std::sqrt(10.0), -20), "16");
  voronoi.seeds = {{-0.5, -0.4}, {0.5, -0.3}, {0.1, 0.6}};
  cases.push_back(plane_case("voronoi_3_seeds", "Several seeds and periodic axes", "3 labelled seeds, ratio 3.16",
                             voronoi, common));
  Plane_problem torus = plane_2(n - 1, rotated_tensor_2(2.0, 45), "16");
  torus.periodic = {true, true};
  torus.seeds = {{0.7, 0.7}};
  torus.probes = {{-0.9, -0.9}};
  cases.push_back(
      plane_case("periodic_xy", "Several seeds and periodic axes", "periodic x and y, ratio 2", torus, common));
  Plane_problem box;
  box.dimension = 3;
  box.sizes = {49, 49, 49};
  box.extent = {{-1, 1}, {-1, 1}, {-1, 1}};
  box.periodic = {false, false, false};
  box.metric = {{4, 1, 0.5}, {1, 2, 0}, {0.5, 0, 1}};
  box.metric_spec = spec_of(box.metric);
  box.seeds = {{0, 0, 0}};
  box.probes = {{0.5, 0.5, 0.5}};
  box.solver.stencil = "26";
  cases.push_back(plane_case("box_3d", "3D: the z = 0 slice of a 49x49x49 box", "3D box, anisotropic", box, common));

  // The paper's parametric gallery: isotropic, curvature (MC) and difference-curvature (MDC)
  // metrics side by side, with the optimal paths from the targets back to the seed.
  const std::string gallery = "Parametric surfaces: isotropic vs curvature (MC) vs difference-curvature (MDC) "
                              "metrics, paths from the targets to the seed (paper Fig. 1, 2, 5, 8)";
  cases.push_back(surface_demo("face", gallery,
                               surface_case("face", {200, 200}, 0.1, {{0.0, 0.75}}, {{0.0, -0.75}, {-0.75, -0.2}}),
                               common));
  cases.push_back(surface_demo("torus", gallery,
                               surface_case("torus:2,1", {256, 128}, 0.1, {{0.0, 0.0}}, {{2.2, 1.2}, {3.8, 3.3}}),
                               common));
  cases.push_back(surface_demo("compound_cylinder", gallery,
                               surface_case("compound-cylinder:1,2,4", {160, 161}, 0.1, {{0.0, 0.6}},
                                            {{2.6, 3.4}, {0.0, 3.6}}),
                               common));
  Surface_problem sphere = surface_case("sphere:1", {128, 256}, 0.1, {{0.35, 0.0}}, {{0.35, 3.1416}, {2.0, 1.5}});
  sphere.compare.clear();
  cases.push_back(surface_demo("sphere_over_the_pole", "Paths: over the pole of the staggered sphere grid, helices on the cylinder", sphere, common));
  Surface_problem helix = surface_case("cylinder:1.5,4", {192, 161}, 0.1, {{0.0, 1.0}}, {{1.5708, 2.0}, {5.9832, 0.5}});
  helix.compare.clear();
  cases.push_back(surface_demo("cylinder_helix", "Paths: over the pole of the staggered sphere grid, helices on the cylinder", helix, common));
  // Implicit surfaces and volume images (issue 4); cases whose data is missing are skipped.
  for(Demo_case& c : implicit_demo_cases(common)) cases.push_back(std::move(c));
  // Triangle meshes (issue 6): CGAL's cactus and the bunny, skipped if the data is missing.
  for(Demo_case& c : mesh_demo_cases(common)) cases.push_back(std::move(c));
  // Shape clusters, signatures and matching (issue 5).
  for(Demo_case& c : segment_demo_cases(common)) cases.push_back(std::move(c));
  return cases;
}

std::string html_escape(const std::string& s)
{
  std::string r;
  for(char c : s) {
    switch(c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      default: r += c;
    }
  }
  return r;
}

struct Demo_result
{
  std::string name, group, caption, picture;
};

std::string index_html(const std::vector<Demo_result>& results)
{
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>anisotropic_geodesic demo</title>\n"
       "<style>body{font-family:sans-serif;margin:2em} .row{display:flex;flex-wrap:wrap;gap:1.5em}"
       " figure{margin:0;width:400px} img{width:400px;border:1px solid #ccc}"
       " figcaption{font-size:0.9em}</style></head><body>\n"
       "<h1>anisotropic_geodesic demo</h1>\n"
       "<p>Distance g with sqrt(grad g<sup>T</sup> M grad g) = 1 from the white seeds; dark lines are "
       "isolines, white lines separate the seeds' regions. Each picture links to its folder "
       "(summary.json, distance.vti for ParaView).</p>\n";
  std::string group;
  for(const Demo_result& r : results) {
    if(r.group != group) {
      h << (group.empty() ? "" : "</div>\n") << "<h2>" << html_escape(r.group) << "</h2>\n<div class=\"row\">\n";
      group = r.group;
    }
    h << "<figure><a href=\"" << r.name << "/summary.json\">";
    if(!r.picture.empty()) h << "<img src=\"" << r.name << "/" << r.picture << "\" alt=\"" << r.name << "\">";
    else h << r.name;
    h << "</a><figcaption><b>" << html_escape(r.name) << "</b>: " << html_escape(r.caption)
      << "</figcaption></figure>\n";
  }
  if(!group.empty()) h << "</div>\n";
  h << "</body></html>\n";
  return h.str();
}

po::options_description demo_options()
{
  po::options_description d("Options");
  d.add_options()
    ("help,h", "print this help and exit")
    ("out", po::value<std::string>()->default_value("demo_output"), "output directory")
    ("threads", po::value<std::string>(), "threads, 0 for every core (default 0)")
    ("verbose", po::bool_switch(), "progress of each solve on stderr");
  return d;
}

} // namespace

int run_demo(const Invocation& in)
{
  const po::variables_map vm = parse_options(in.args, demo_options());
  if(vm.count("help")) {
    std::cout << "usage: anisotropic_geodesic demo [--out DIR]\n\n"
                 "Runs the built-in cases, each into DIR/<case>/ (summary.json, distance.vti, PNG),\n"
                 "and writes DIR/index.html with the pictures.\n\n"
              << demo_options();
    return 0;
  }
  const std::string dir = vm["out"].as<std::string>();
  Solver_settings common;
  if(vm.count("threads")) common.threads = parse_count("threads", vm["threads"].as<std::string>());
  common.verbose = vm["verbose"].as<bool>();
  prepare_output_directory(dir);
  std::vector<Demo_result> results;
  const auto t0 = std::chrono::steady_clock::now();
  for(const Demo_case& c : demo_cases(common)) {
    Output_target out;
    out.directory = join_path(dir, c.name);
    out.command_line = in.command_line;
    out.title = c.name;
    const Json s = c.run(out);
    Demo_result r{c.name, c.group, c.caption(s), s["picture"].is_null() ? "" : s["picture"]["file"].get<std::string>()};
    const double seconds = s.contains("solver") ? s["solver"]["seconds"].get<double>() : 0.0;
    std::cout << "demo: " << c.name << " (" << seconds << " s): " << r.caption << "\n";
    results.push_back(r);
  }
  write_text(join_path(dir, "index.html"), index_html(results));
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "demo: " << results.size() << " cases in " << total << " s; results in " << dir
            << "/, pictures listed in " << join_path(dir, "index.html") << "\n";
  return 0;
}

} // namespace ag_cli
