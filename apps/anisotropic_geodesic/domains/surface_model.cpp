// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "domains/surface_model.h"

#include "commands/cli_error.h"
#include "commands/parse_arguments.h"

#include <CGAL/Anisotropic_geodesic/Domain/Bspline_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Domain/Height_field_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Nurbs_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

namespace {

template <class S>
class Holder : public Surface_model
{
public:
  explicit Holder(S s) : s_(std::move(s))
  {
    for(int a = 0; a < 2; ++a) {
      lo[a] = s_.parameter_min(a);
      hi[a] = s_.parameter_max(a);
      periodic[a] = s_.is_periodic(a);
      poles[a] = s_.has_poles(a);
    }
  }
  Jet jet(double u, double v) const override { return s_.jet(u, v); }

private:
  S s_;
};

// A surface's parameters: names in order (for positional values) with their defaults.
struct Parameter
{
  const char* name;
  double value;
};

struct Entry
{
  const char* name;
  std::vector<Parameter> parameters;
  const char* description;
  std::function<std::shared_ptr<Surface_model>(const std::vector<double>&)> make;
};

template <class S>
std::shared_ptr<Surface_model> hold(S s)
{
  return std::make_shared<Holder<S>>(std::move(s));
}

typedef Surface_traits T;

const std::vector<Entry>& entries()
{
  static const std::vector<Entry> table = {
    {"plane", {{"u0", -1}, {"u1", 1}, {"v0", -1}, {"v1", 1}}, "S(u, v) = (u, v, 0)",
     [](const std::vector<double>& x) { return hold(AG::Plane_patch<T>(x[0], x[1], x[2], x[3])); }},
    {"sphere", {{"R", 1}}, "S(theta, phi) = R (sin theta cos phi, sin theta sin phi, cos theta); staggered grid with poles",
     [](const std::vector<double>& x) { return hold(AG::Sphere<T>(x[0])); }},
    {"torus", {{"R", 2}, {"r", 1}}, "S(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v)",
     [](const std::vector<double>& x) { return hold(AG::Torus<T>(x[0], x[1])); }},
    {"cylinder", {{"r", 1}, {"h", 2}}, "S(theta, z) = (r cos theta, r sin theta, z), z in [0, h]",
     [](const std::vector<double>& x) { return hold(AG::Cylinder<T>(x[0], x[1])); }},
    {"compound-cylinder", {{"r1", 1}, {"r2", 2}, {"h", 4}, {"w", 0}},
     "surface of revolution: radius r1 below z = h/2 - w/2, r2 above z = h/2 + w/2, quintic smooth junction of "
     "width w (0: h/4; paper Fig. 8)",
     [](const std::vector<double>& x) {
       return x[3] != 0 ? hold(AG::Compound_cylinder<T>(x[0], x[1], x[2], x[3]))
                       : hold(AG::Compound_cylinder<T>(x[0], x[1], x[2]));
     }},
    {"ellipsoid", {{"a", 2}, {"b", 1.5}, {"c", 1}}, "S(u, v) = (a cos v cos u, b cos v sin u, c sin v); staggered grid with poles at v = +-pi/2",
     [](const std::vector<double>& x) { return hold(AG::Ellipsoid<T>(x[0], x[1], x[2])); }},
    {"paraboloid", {{"u0", -1}, {"u1", 1}, {"v0", -1}, {"v1", 1}}, "hyperbolic paraboloid S(u, v) = (u, v, u v)",
     [](const std::vector<double>& x) { return hold(AG::Hyperbolic_paraboloid<T>(x[0], x[1], x[2], x[3])); }},
    {"monkey-saddle", {{"u0", -1}, {"u1", 1}, {"v0", -1}, {"v1", 1}}, "S(u, v) = (u, v, u^3 - 3 u v^2)",
     [](const std::vector<double>& x) { return hold(AG::Monkey_saddle<T>(x[0], x[1], x[2], x[3])); }},
    {"face", {{"scale", 1}}, "face-like height field of Gaussian bumps on [-1, 1]^2 (paper Fig. 1), heights times scale",
     [](const std::vector<double>& x) { return hold(AG::Face_like_surface<T>(x[0])); }},
  };
  return table;
}

std::vector<std::string> split(const std::string& s, char c)
{
  std::vector<std::string> out;
  std::string cur;
  for(char ch : s) {
    if(ch == c) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}

// The first word of the first line that is not blank or a comment ("bspline", "nurbs", ...), empty
// if the file cannot be read (the reader then names the file).
std::string header_word(const std::string& file)
{
  std::ifstream in(file);
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream s(line.substr(0, line.find('#')));
    std::string w;
    if(s >> w) return w;
  }
  return "";
}

std::string names()
{
  std::string s;
  for(const Entry& e : entries()) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return s + ", bspline:FILE";
}

} // namespace

Any_surface make_surface(const std::string& option, const std::string& spec)
{
  const std::size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if(name == "bspline") {
    if(rest.empty())
      throw Usage_error(bad_argument(option, spec, "give the control-net file: bspline:FILE"));
    // The header names the format: a rational NURBS with its knots, or a uniform cubic net.
    if(header_word(rest) == "nurbs") {
      auto m = hold(AG::Nurbs_surface<T>(AG::read_nurbs_control_net<T>(rest)));
      m->name = "bspline";
      m->parameters = {{"file", rest}, {"format", "nurbs"}};
      m->description = "tensor-product NURBS surface (rational, knots as in the file)";
      return Any_surface(m);
    }
    auto m = hold(AG::Bspline_surface<T>(AG::read_bspline_control_net<T>(rest)));
    m->name = "bspline";
    m->parameters = {{"file", rest}, {"format", "uniform cubic"}};
    m->description = "tensor-product cubic B-spline surface of the control net in the file";
    return Any_surface(m);
  }
  for(const Entry& e : entries()) {
    if(name != e.name) continue;
    std::vector<double> x;
    for(const Parameter& p : e.parameters) x.push_back(p.value);
    if(!rest.empty()) {
      std::size_t position = 0;
      for(const std::string& item : split(rest, ',')) {
        const std::size_t eq = item.find('=');
        std::size_t k = position;
        std::string value = item;
        if(eq != std::string::npos) {
          const std::string key = item.substr(0, eq);
          value = item.substr(eq + 1);
          k = e.parameters.size();
          for(std::size_t i = 0; i < e.parameters.size(); ++i)
            if(key == e.parameters[i].name) k = i;
          if(k == e.parameters.size()) {
            std::string known;
            for(const Parameter& p : e.parameters) known += (known.empty() ? "" : ", ") + std::string(p.name);
            throw Usage_error(bad_argument(option, spec, "unknown parameter '" + key + "' of " + name +
                                                           " (known: " + known + ")"));
          }
        } else if(position >= e.parameters.size()) {
          throw Usage_error(bad_argument(option, spec, name + " takes at most " +
                                                         std::to_string(e.parameters.size()) + " values"));
        }
        x[k] = parse_number(option, value);
        position = k + 1;
      }
    }
    auto m = e.make(x);
    m->name = e.name;
    m->parameters = Json::object();
    for(std::size_t i = 0; i < x.size(); ++i) m->parameters[e.parameters[i].name] = x[i];
    m->description = e.description;
    return Any_surface(m);
  }
  throw Usage_error(bad_argument(option, spec, "unknown surface '" + name + "' (known: " + names() + ")"));
}

std::string surface_help()
{
  std::ostringstream s;
  for(const Entry& e : entries()) {
    s << "  " << e.name;
    if(!e.parameters.empty()) {
      s << ":";
      for(std::size_t i = 0; i < e.parameters.size(); ++i)
        s << (i ? "," : "") << e.parameters[i].name << "=" << e.parameters[i].value;
    }
    s << "\n      " << e.description << "\n";
  }
  s << "  bspline:FILE\n      a uniform cubic B-spline control net ('bspline 3 ...') or a NURBS surface ('nurbs ...':\n"
       "      degrees, knots, weighted control points), format in the manual\n";
  return s.str();
}

} // namespace ag_cli
