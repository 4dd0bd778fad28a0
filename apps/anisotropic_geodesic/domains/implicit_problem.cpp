// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `--implicit NAME[:values]`: the analytic implicit surfaces of the library (sphere, torus,
// ellipsoid) run through the band's adapter; `--volume` is in volume_problem.cpp.

#include "domains/implicit_problem.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"
#include "domains/band_adapter.h"

#include <CGAL/Anisotropic_geodesic/Domain/Implicit_surfaces.h>

#include <algorithm>
#include <chrono>
#include <sstream>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

typedef Surface_traits Traits;
typedef band::P3 P3;

// "sphere:2", "torus:R=2,r=1", "ellipsoid:3,2,1": values positional or key=value.
std::vector<double> implicit_values(const std::string& spec, const std::vector<std::string>& keys,
                                    const std::vector<double>& defaults)
{
  std::vector<double> v = defaults;
  const std::size_t colon = spec.find(':');
  if(colon == std::string::npos) return v;
  std::stringstream items(spec.substr(colon + 1));
  std::string item;
  std::size_t position = 0;
  while(std::getline(items, item, ',')) {
    const std::size_t eq = item.find('=');
    std::size_t k = position++;
    std::string value = item;
    if(eq != std::string::npos) {
      const std::string key = item.substr(0, eq);
      value = item.substr(eq + 1);
      k = std::size_t(std::find(keys.begin(), keys.end(), key) - keys.begin());
      if(k == keys.size())
        throw Usage_error(bad_argument("implicit", spec, "unknown value '" + key + "'"));
    }
    if(k >= keys.size()) throw Usage_error(bad_argument("implicit", spec, "too many values"));
    v[k] = parse_number("implicit", value);
  }
  return v;
}

} // namespace

Json run_implicit_problem(const Implicit_problem& p, const Output_target& out, const std::string& subcommand)
{
  if(p.seeds.empty()) throw Usage_error("missing --seed: give at least one seed point x,y,z");
  if(p.grid < 3) throw Usage_error(bad_argument("grid", std::to_string(p.grid), "at least 3 nodes along the longest axis"));
  if(!(p.band > 0)) {
    std::ostringstream s;
    s << p.band;
    throw Usage_error(bad_argument("band", s.str(), "the band half-width in cells must be positive"));
  }
  if(!p.volume_file.empty()) return run_volume_problem(p, out, subcommand);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string& spec = p.implicit_spec;
  const std::string name = spec.substr(0, spec.find(':'));
  Json domain = {{"type", "implicit"}, {"surface", name}, {"spec", spec}};
  if(name == "sphere") {
    const std::vector<double> v = implicit_values(spec, {"R"}, {1});
    const AG::Implicit_sphere<Traits> o(P3(0, 0, 0), v[0]);
    domain["parameters"] = {{"R", v[0]}};
    domain["bounding_box"] = band::box_json(o.bounding_box());
    return run_band_problem(o, p, out, subcommand, domain, seconds_since(t0));
  }
  if(name == "torus") {
    const std::vector<double> v = implicit_values(spec, {"R", "r"}, {2, 1});
    const AG::Implicit_torus<Traits> o(v[0], v[1], AG::Implicit_function_form::SIGNED_DISTANCE);
    domain["parameters"] = {{"R", v[0]}, {"r", v[1]}};
    domain["bounding_box"] = band::box_json(o.bounding_box());
    return run_band_problem(o, p, out, subcommand, domain, seconds_since(t0));
  }
  if(name == "ellipsoid") {
    const std::vector<double> v = implicit_values(spec, {"a", "b", "c"}, {3, 2, 1});
    const AG::Implicit_ellipsoid<Traits> o(v[0], v[1], v[2]);
    domain["parameters"] = {{"a", v[0]}, {"b", v[1]}, {"c", v[2]}};
    domain["bounding_box"] = band::box_json(o.bounding_box());
    return run_band_problem(o, p, out, subcommand, domain, seconds_since(t0));
  }
  throw Usage_error(bad_argument("implicit", spec, "unknown implicit surface (sphere, torus, ellipsoid)"));
}

} // namespace ag_cli
