// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The cases of `anisotropic_geodesic demo`, by domain: the plane (stencils, anisotropy, seeds,
// periodic axes, 3D), the parametric surfaces of the paper, implicit surfaces and volume images,
// triangle meshes, and the shape clusters with their matching. A case is a problem of its domain
// with a caption drawn from its summary; cases whose data is missing are left out.

#include "commands/demo_case.h"

#include "domains/implicit_problem.h"
#include "domains/mesh_problem.h"
#include "domains/plane_problem.h"
#include "domains/surface_model.h"
#include "domains/surface_problem.h"
#include "commands/segment_command.h"
#include "output/output.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace ag_cli {

namespace {

// ---------------------------------------------------------------- the plane and parametric surfaces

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

// ---------------------------------------------------------------- implicit surfaces and volumes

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
  if(s.contains("path_differences"))
    for(const auto& d : s["path_differences"])
      c += "; " + d["metrics"][0].get<std::string>() + " and " + d["metrics"][1].get<std::string>() +
           " paths: Hausdorff distance " + format(d["hausdorff_3d"].get<double>());
  return c;
}

Demo_case implicit_demo(const std::string& name, const std::string& group, Implicit_problem p,
                        const Solver_settings& common)
{
  p.solver.threads = common.threads;
  p.solver.verbose = common.verbose;
  return {name, group, [p](const Output_target& out) { return run_implicit_problem(p, out, "path"); },
          implicit_caption};
}

std::vector<Demo_case> implicit_cases(const Solver_settings& common)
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
  cases.push_back(implicit_demo("implicit_torus", group, torus, common));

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
    cases.push_back(implicit_demo("skull", group, s, common));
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
    cases.push_back(implicit_demo("brain", group, b, common));
  }
  return cases;
}

// ---------------------------------------------------------------- triangle meshes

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

std::vector<Demo_case> mesh_cases(const Solver_settings& common)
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

// ---------------------------------------------------------------- shape clusters

Demo_case segment_case(const std::string& name, const std::string& group, const std::string& spec,
                       std::array<int, 2> grid, int levels, const Solver_settings& common,
                       const std::string& metric = "difference")
{
  Segment_problem p(make_surface("surface", spec));
  p.surface_spec = spec;
  p.grid = grid;
  // delta relative to the size, so that the scaled copy gets the same normalised differences.
  p.metric = parse_surface_metric(metric, std::nullopt, std::string("0.5"));
  p.options.number_of_levels = levels;
  p.solver.threads = common.threads;
  p.solver.verbose = common.verbose;
  auto caption = [](const Json& s) {
    std::string c;
    for(const auto& l : s["segmentation"]["per_level"])
      c += (c.empty() ? "" : ", ") + std::to_string(l["clusters"].get<int>()) + " clusters at level " +
           std::to_string(l["level"].get<int>());
    return c + " (" + std::to_string(s["segmentation"]["statistics"]["solves"].get<int>()) + " solves, " +
           format(s["timings"]["segment_seconds"].get<double>()) + " s)";
  };
  return {name, group, [p](const Output_target& out) { return segment_surface(p, out); }, caption};
}

std::vector<Demo_case> segment_cases(const Solver_settings& common)
{
  const std::string seg = "Shape clusters (MDC): seeds in increasing g1 g2, waves to epsilon, generalised Voronoi "
                          "labels (paper Fig. 3, 6, 8)";
  const std::string sig = "Signatures and matching: the torus, its copy scaled by two, the face (paper Fig. 7)";
  std::vector<Demo_case> cases;
  cases.push_back(segment_case("segment_compound_cylinder", seg, "compound-cylinder:1,2,4", {80, 121}, 2, common));
  cases.push_back(segment_case("segment_face", seg, "face", {100, 100}, 2, common));
  // The same surfaces with the isotropic metric and MC (seeds by |K|): paper Fig. 3, 6 (a, b) and
  // 8 (a), where MC's clusters ignore the junction of the compound cylinder that MDC finds.
  const std::string metrics = "Shape clusters with the isotropic metric and MC (seeds in increasing |K|) beside "
                              "MDC above: paper Fig. 3, 6 (a, b), 8 (a, b)";
  for(const char* m : {"isotropic", "curvature"}) {
    cases.push_back(segment_case(std::string("segment_face_") + m, metrics, "face", {100, 100}, 1, common, m));
    cases.push_back(segment_case(std::string("segment_compound_cylinder_") + m, metrics, "compound-cylinder:1,2,4",
                                 {80, 121}, 1, common, m));
  }
  // Partial matching (paper Fig. 9): two compound cylinders sharing the cylinder of radius 1, the
  // other part of radius 2 or 3.
  const std::string partial = "Partial matching: compound cylinders of radii (1, 2) and (1, 3) share the cylinder "
                              "of radius 1; pairs below the maximum distance 0.15 (paper Fig. 9)";
  cases.push_back(segment_case("segment_compound_cylinder_1_3", partial, "compound-cylinder:1,3,4", {80, 121}, 2, common));
  cases.push_back(segment_case("segment_torus", sig, "torus:2,1", {128, 64}, 1, common));
  cases.push_back(segment_case("segment_torus_scaled", sig, "torus:4,2", {128, 64}, 1, common));
  // The native mesh domain (paper Fig. 6 segments the cactus through a geometry image): CGAL's
  // cactus, Loop-subdivided once (2.5k vertices), MDC over the 1-ring, one level.
  const std::string cactus = find_data("meshes/cactus.off");
  if(cactus.empty()) {
    std::cout << "demo: segment_cactus skipped: data/cache/meshes/cactus.off is missing; run scripts/fetch_data.sh\n";
  } else {
    Mesh_segment_problem p;
    p.mesh.file = cactus;
    p.mesh.subdivisions = 1;
    p.mesh.metric = parse_mesh_metric("difference", std::nullopt, std::nullopt);
    p.mesh.up_axis = 1;
    p.mesh.azimuth = 0;
    p.mesh.elevation = 10;
    p.mesh.solver.threads = common.threads;
    p.mesh.solver.verbose = common.verbose;
    auto caption = [](const Json& s) {
      return std::to_string(s["segmentation"]["per_level"][0]["clusters"].get<int>()) + " clusters on " +
             std::to_string(s["domain"]["vertices"].get<int>()) + " vertices (" +
             std::to_string(s["segmentation"]["statistics"]["solves"].get<int>()) + " solves, " +
             format(s["timings"]["segment_seconds"].get<double>()) + " s)";
    };
    cases.push_back({"segment_cactus", seg, [p](const Output_target& out) { return segment_mesh(p, out); }, caption});
    // Paper Fig. 6 (c) segments the cactus with MC: the same mesh, seeds by |K|.
    Mesh_segment_problem q = p;
    q.mesh.metric = parse_mesh_metric("curvature", std::nullopt, std::nullopt);
    cases.push_back({"segment_cactus_curvature", metrics, [q](const Output_target& out) { return segment_mesh(q, out); },
                     caption});
  }
  Demo_case m;
  m.name = "match";
  m.group = sig;
  m.run = [](const Output_target& out) {
    // The segment cases ran into folders beside this one.
    const std::string parent = std::filesystem::path(out.directory).parent_path().string();
    return match_shapes(parent + "/segment_torus", {parent + "/segment_torus_scaled", parent + "/segment_face"}, 0,
                        "cluster signatures (level 0)", out);
  };
  m.caption = [](const Json& s) {
    std::string c;
    for(const auto& x : s["matches"])
      c += (c.empty() ? "torus:2,1 vs " : "; vs ") + x["b_name"].get<std::string>() + ": similarity " +
           format(x["similarity"].get<double>());
    return c;
  };
  cases.push_back(m);
  Demo_case pm;
  pm.name = "match_partial";
  pm.group = partial;
  pm.run = [](const Output_target& out) {
    const std::string parent = std::filesystem::path(out.directory).parent_path().string();
    return match_shapes(parent + "/segment_compound_cylinder", {parent + "/segment_compound_cylinder_1_3"}, -1,
                        "compound cylinders (1, 2) and (1, 3)", out);
  };
  pm.caption = [](const Json& s) {
    const Json& x = s["matches"][0];
    return std::to_string(x["pairs"].size()) + " pairs below " + format(s["max_distance"].get<double>()) + "; unmatched: " +
           std::to_string(x["unmatched_a"].size()) + " of A, " + std::to_string(x["unmatched_b"].size()) + " of B";
  };
  cases.push_back(pm);
  return cases;
}

} // namespace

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
  for(Demo_case& c : implicit_cases(common)) cases.push_back(std::move(c));
  // Triangle meshes (issue 6): CGAL's cactus and the bunny, skipped if the data is missing.
  for(Demo_case& c : mesh_cases(common)) cases.push_back(std::move(c));
  // Shape clusters, signatures and matching (issue 5).
  for(Demo_case& c : segment_cases(common)) cases.push_back(std::move(c));
  return cases;
}

} // namespace ag_cli
