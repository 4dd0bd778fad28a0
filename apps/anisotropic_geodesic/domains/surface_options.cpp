// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `--surface` on the command line: the options read into a Surface_problem, its run, and the
// lines printed on stdout.

#include "domains/surface_problem.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "run/pipeline.h"

#include <cmath>
#include <sstream>

namespace ag_cli {

std::array<int, 2> read_surface_grid(const po::variables_map& vm)
{
  if(!vm.count("grid")) return {200, 200};
  const std::vector<int> n = parse_grid_sizes("grid", vm["grid"].as<std::string>());
  if(n.size() != 2)
    throw Usage_error(bad_argument("grid", vm["grid"].as<std::string>(), "a surface takes a 2D grid NUxNV"));
  return {n[0], n[1]};
}

Surface_metric_spec parse_surface_metric(const std::string& metric, const std::optional<std::string>& delta,
                                         const std::optional<std::string>& delta_relative)
{
  Surface_metric_spec m;
  m.text = metric;
  const Metric_text t = split_metric_text(metric);
  m.type = t.type;
  if(m.type != "isotropic" && m.type != "curvature" && m.type != "difference")
    throw Usage_error(bad_argument("metric", metric, "a surface takes the metric isotropic, curvature or difference"));
  for(const auto& [key, value] : t.settings) {
    if(key == "p" && m.type != "isotropic") {
      m.exponent = parse_number("metric", value);
    } else if(key == "delta_dc" && m.type == "difference") {
      m.delta_dc = parse_number("metric", value);
    } else if(key == "mode" && m.type == "difference") {
      if(value != "normalised" && value != "paper")
        throw Usage_error(bad_argument("metric", metric, "mode is normalised or paper"));
      m.mode = value;
    } else {
      throw Usage_error(bad_argument("metric", metric, "unknown setting '" + key + "' (curvature: p; difference: p, "
                                                       "delta_dc, mode=normalised|paper)"));
    }
  }
  if(delta && delta_relative)
    throw Usage_error("--delta and --delta-relative exclude each other: give one");
  if(delta) m.delta = parse_number("delta", *delta);
  if(delta_relative) m.delta_relative = parse_number("delta-relative", *delta_relative);
  return m;
}

void validate(const Surface_problem& p)
{
  if(p.seeds.empty()) throw Usage_error("missing --seed: give at least one seed point u,v");
  auto check = [&](const char* option, const std::array<double, 2>& x) {
    for(int a = 0; a < 2; ++a) {
      if(!std::isfinite(x[a])) throw Usage_error(bad_argument(option, point_text(x), "not a finite point"));
      if(p.surface.is_periodic(a)) continue;
      const double lo = p.surface.parameter_min(a), hi = p.surface.parameter_max(a);
      if(x[a] < lo || x[a] > hi) {
        std::ostringstream s;
        s << "outside the parameter domain: " << (a == 0 ? "u" : "v") << " must lie in [" << lo << ", " << hi << "]";
        throw Usage_error(bad_argument(option, point_text(x), s.str()));
      }
    }
  };
  for(const auto& s : p.seeds) check("seed", s);
  for(const auto& s : p.probes) check("probe", s);
  for(const auto& s : p.targets) check("target", s);
}

Surface_metric_spec read_surface_metric(const po::variables_map& vm, const std::string& default_type)
{
  return parse_surface_metric(option_or(vm, "metric", default_type), optional_option(vm, "delta"),
                              optional_option(vm, "delta-relative"));
}

Surface_problem read_surface_problem(const po::variables_map& vm)
{
  const std::string spec = vm["surface"].as<std::string>();
  reject_inapplicable_options(vm, {"extent", "periodic", "subdivide", "view", "up", "iso", "band", "smoothing"},
                              "--surface", "the parameter domain and periodicity are the surface's own");
  Surface_problem p(make_surface("surface", spec));
  p.surface_spec = spec;
  p.grid = read_surface_grid(vm);
  p.metric = read_surface_metric(vm, "curvature");
  p.seeds = read_points(vm, "seed", parse_point_array<2>);
  p.probes = read_points(vm, "probe", parse_point_array<2>);
  p.targets = read_points(vm, "target", parse_point_array<2>);
  p.path_direction = read_path_direction(vm);
  p.compare = read_compared_metrics(vm, p.metric, [&vm](const std::string& m) {
    return parse_surface_metric(m, optional_option(vm, "delta"), optional_option(vm, "delta-relative"));
  });
  p.solver = read_solver_settings(vm, 2);
  return p;
}

int run_surface_subcommand(const po::variables_map& vm, const Invocation& in, const std::string& subcommand)
{
  const Surface_problem p = read_surface_problem(vm);
  if(subcommand == "path" && p.targets.empty())
    throw Usage_error("missing --target: give at least one path target u,v");
  const Output_target out = read_output_target(vm, in);
  const Json s = run_surface_problem(p, out, subcommand);
  const auto& st = s["solver"];
  std::ostringstream headline;
  headline << s["program"]["subcommand"].get<std::string>() << ": " << s["domain"]["spec"].get<std::string>()
           << ", metric " << s["metric"]["spec"].get<std::string>() << ", " << st["nodes"] << " nodes, "
           << st["iterations"] << " iterations, " << st["seconds"].get<double>() << " s"
           << (st["converged"].get<bool>() ? "" : " (NOT converged)");
  print_summary(s, out.directory, headline.str());
  return 0;
}

} // namespace ag_cli
