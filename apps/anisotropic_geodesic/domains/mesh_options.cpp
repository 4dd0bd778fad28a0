// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `--mesh FILE` on the command line: the mesh options, read into a Mesh_problem, its run, and the
// lines printed on stdout.

#include "domains/mesh_problem.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "run/pipeline.h"

#include <sstream>

namespace ag_cli {

// ---------------------------------------------------------------- parsing

Mesh_point_spec parse_mesh_point(const std::string& option, const std::string& text)
{
  Mesh_point_spec p;
  p.text = text;
  if(text.rfind("v:", 0) == 0) {
    const std::string index = text.substr(2);
    if(index.empty() || index.size() > 12 || index.find_first_not_of("0123456789") != std::string::npos)
      throw Usage_error(bad_argument(option, text, "a vertex is v:I, I a vertex index (0, 1, 2, ...)"));
    p.vertex = std::size_t(std::stoull(index));
    return p;
  }
  const std::vector<double> x = parse_point(option, text, 3);
  p.point = {x[0], x[1], x[2]};
  return p;
}

Mesh_metric_spec parse_mesh_metric(const std::string& metric, const std::optional<std::string>& delta,
                                   const std::optional<std::string>& delta_relative)
{
  Mesh_metric_spec m;
  m.text = metric;
  const Metric_text t = split_metric_text(metric);
  m.type = t.type;
  if(m.type != "isotropic" && m.type != "curvature" && m.type != "difference")
    throw Usage_error(bad_argument("metric", metric, "a mesh takes the metric isotropic, curvature[:p=..,rings=..,radius=..] "
                                                     "or difference[:p=..,rings=..,radius=..,delta_dc=..,mode=..]"));
  const bool curved = m.type != "isotropic";
  for(const auto& [key, value] : t.settings) {
    if(key == "p" && curved) {
      m.exponent = parse_number("metric", value);
    } else if(key == "rings" && curved) {
      m.rings = parse_count("metric", value);
      if(m.rings < 1) throw Usage_error(bad_argument("metric", metric, "rings must be at least 1"));
    } else if(key == "radius" && curved) {
      m.radius = parse_number("metric", value);
      if(!(m.radius >= 0)) throw Usage_error(bad_argument("metric", metric, "radius must be >= 0"));
    } else if(key == "delta_dc" && m.type == "difference") {
      m.delta_dc = parse_number("metric", value);
      if(!(m.delta_dc > 0)) throw Usage_error(bad_argument("metric", metric, "delta_dc must be positive"));
    } else if(key == "mode" && m.type == "difference") {
      if(value != "normalised" && value != "paper")
        throw Usage_error(bad_argument("metric", metric, "mode is normalised or paper"));
      m.mode = value;
    } else {
      throw Usage_error(bad_argument("metric", metric, "unknown setting '" + key + "' (curvature: p, rings, radius; "
                                                       "difference: also delta_dc, mode)"));
    }
  }
  if(delta && delta_relative) throw Usage_error("--delta and --delta-relative exclude each other: give one");
  if(delta) m.delta = parse_number("delta", *delta);
  if(delta_relative) m.delta_relative = parse_number("delta-relative", *delta_relative);
  if(m.delta && !(*m.delta > 0)) throw Usage_error(bad_argument("delta", *delta, "must be positive"));
  if(!(m.delta_relative > 0)) throw Usage_error(bad_argument("delta-relative", *delta_relative, "must be positive"));
  if(!(m.exponent > 0)) throw Usage_error(bad_argument("metric", metric, "p must be positive"));
  return m;
}

Mesh_metric_spec read_mesh_metric(const po::variables_map& vm, const std::string& default_type)
{
  return parse_mesh_metric(option_or(vm, "metric", default_type), optional_option(vm, "delta"),
                           optional_option(vm, "delta-relative"));
}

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
  p.metric = read_mesh_metric(vm, "curvature");
  p.seeds = read_points(vm, "seed", parse_mesh_point);
  p.probes = read_points(vm, "probe", parse_mesh_point);
  p.targets = read_points(vm, "target", parse_mesh_point);
  p.path_direction = read_path_direction(vm);
  p.compare = read_compared_metrics(vm, p.metric, [&vm](const std::string& m) {
    return parse_mesh_metric(m, optional_option(vm, "delta"), optional_option(vm, "delta-relative"));
  });
  p.solver = read_solver_settings(vm, 3);
  return p;
}

int run_mesh_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand)
{
  const Mesh_problem p = read_mesh_problem(vm);
  if(subcommand == "path" && p.targets.empty())
    throw Usage_error("missing --target: give at least one path target, a vertex v:I or a point x,y,z");
  const Output_target out = read_output_target(vm, in);
  const Json s = run_mesh_problem(p, out, subcommand);
  const auto& st = s["solver"];
  const auto& d = s["domain"];
  std::ostringstream headline;
  headline << s["program"]["subcommand"].get<std::string>() << ": " << d["file"].get<std::string>() << ", metric "
           << s["metric"]["spec"].get<std::string>() << ", " << d["vertices"] << " vertices, " << st["iterations"]
           << " iterations, " << st["seconds"].get<double>() << " s"
           << (st["converged"].get<bool>() ? "" : " (NOT converged)");
  if(s["unreached_vertices"].get<std::size_t>() > 0) headline << ", " << s["unreached_vertices"] << " unreached";
  print_summary(s, out.directory, headline.str());
  return 0;
}

} // namespace ag_cli
