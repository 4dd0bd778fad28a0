// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `--implicit` and `--volume` on the command line: the options read into an Implicit_problem, its
// run, and the lines printed on stdout.

#include "domains/implicit_problem.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "run/pipeline.h"

#include <sstream>

namespace ag_cli {

Implicit_metric_spec parse_implicit_metric(const std::string& metric, const std::optional<std::string>& delta)
{
  Implicit_metric_spec m;
  m.text = metric;
  const Metric_text t = split_metric_text(metric);
  m.type = t.type;
  if(m.type != "isotropic" && m.type != "curvature")
    throw Usage_error(bad_argument("metric", metric, "an implicit surface takes the metric isotropic or curvature[:p=..]"));
  for(const auto& [key, value] : t.settings) {
    if(key == "p" && m.type == "curvature") m.exponent = parse_number("metric", value);
    else throw Usage_error(bad_argument("metric", metric, "unknown setting '" + key + "' (curvature: p)"));
  }
  if(delta) m.delta = parse_number("delta", *delta);
  return m;
}

std::string implicit_help()
{
  return "  sphere[:R]             sphere of radius R (default 1) at the origin, f = R^2 - |x|^2\n"
         "  torus[:R,r]            ring torus about z, radii R > r (default 2,1), signed-distance form\n"
         "  ellipsoid[:a,b,c]      ellipsoid of semi-axes a, b, c (default 3,2,1)\n"
         "  --volume FILE --iso V  the iso-surface V of a volume image (.inr, .inr.gz, .nii, .nii.gz),\n"
         "                         cubic B-spline interpolation; --smoothing SIGMA pre-smooths it\n";
}

bool has_implicit_domain(const po::variables_map& vm) { return vm.count("implicit") || vm.count("volume"); }

Implicit_problem read_implicit_problem(const po::variables_map& vm)
{
  Implicit_problem p;
  reject_inapplicable_options(vm, {"extent", "periodic", "subdivide", "view", "up"}, "--implicit / --volume",
                              "the band follows the surface's bounding box, not an extent");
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
  if(vm.count("smoothing") && !vm.count("volume")) throw Usage_error("--smoothing goes with --volume FILE");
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
  p.metric = parse_implicit_metric(option_or(vm, "metric", "curvature"), optional_option(vm, "delta"));
  p.seeds = read_points(vm, "seed", parse_point_array<3>);
  p.probes = read_points(vm, "probe", parse_point_array<3>);
  p.targets = read_points(vm, "target", parse_point_array<3>);
  if(vm.count("direction") && vm["direction"].as<std::string>() != "characteristic")
    throw Usage_error(bad_argument("direction", vm["direction"].as<std::string>(),
                                   "implicit surfaces trace the characteristic only"));
  p.compare = read_compared_metrics(vm, p.metric, [&vm](const std::string& m) {
    return parse_implicit_metric(m, optional_option(vm, "delta"));
  });
  p.solver = read_solver_settings(vm, 3);
  return p;
}

int run_implicit_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand)
{
  const Implicit_problem p = read_implicit_problem(vm);
  if(subcommand == "path" && p.targets.empty())
    throw Usage_error("missing --target: give at least one path target x,y,z");
  const Output_target out = read_output_target(vm, in);
  const Json s = run_implicit_problem(p, out, subcommand);
  const auto& st = s["solver"];
  const auto& b = s["band"];
  std::ostringstream headline;
  headline << s["program"]["subcommand"].get<std::string>() << ": " << s["domain"]["spec"].get<std::string>()
           << ", metric " << s["metric"]["spec"].get<std::string>() << ", band " << b["band_nodes"] << " of "
           << b["bounding_nodes"] << " nodes, " << st["iterations"] << " iterations, " << st["seconds"].get<double>()
           << " s" << (st["converged"].get<bool>() ? "" : " (NOT converged)");
  print_summary(s, out.directory, headline.str());
  return 0;
}

} // namespace ag_cli
