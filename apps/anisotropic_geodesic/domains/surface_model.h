// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The parametric surfaces of the command line, chosen at run time by name
// (`--surface NAME[:k=v,...]`): one type-erased model of ParametricSurface_3 over every surface
// model of the library, so that the solver, the metrics and the path tracer are instantiated once.

#ifndef AG_CLI_SURFACE_MODEL_H
#define AG_CLI_SURFACE_MODEL_H

#include "output/output.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>

#include <memory>
#include <string>

namespace ag_cli {

typedef CGAL::Anisotropic_geodesic::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Surface_traits;

/// What every surface of the command line provides; `Any_surface` forwards to it.
class Surface_model
{
public:
  typedef CGAL::Anisotropic_geodesic::Parametric_surface_jet<Surface_traits> Jet;
  virtual ~Surface_model() = default;
  virtual Jet jet(double u, double v) const = 0;
  double lo[2] = {0, 0}, hi[2] = {1, 1};
  bool periodic[2] = {false, false};
  bool poles[2] = {false, false};
  /// The name and the parameters as used (defaults filled in), for summary.json.
  std::string name;
  Json parameters = Json::object();
  /// The formula or a short description, for summary.json.
  std::string description;
};

/// A model of `ParametricSurface_3` holding any surface of the command line.
class Any_surface
{
public:
  typedef Surface_traits Traits;
  typedef double FT;
  typedef Traits::Point_3 Point_3;
  typedef Surface_model::Jet Jet;

  explicit Any_surface(std::shared_ptr<const Surface_model> m) : m_(std::move(m)) {}
  double u_min() const { return m_->lo[0]; }
  double u_max() const { return m_->hi[0]; }
  double v_min() const { return m_->lo[1]; }
  double v_max() const { return m_->hi[1]; }
  double parameter_min(int a) const { return m_->lo[a == 0 ? 0 : 1]; }
  double parameter_max(int a) const { return m_->hi[a == 0 ? 0 : 1]; }
  double period(int a) const { return parameter_max(a) - parameter_min(a); }
  bool is_periodic(int a) const { return m_->periodic[a == 0 ? 0 : 1]; }
  bool has_poles(int a) const { return m_->poles[a == 0 ? 0 : 1]; }
  Jet jet(double u, double v) const { return m_->jet(u, v); }
  Point_3 point(double u, double v) const
  {
    const auto s = m_->jet(u, v).S;
    return Point_3(s[0], s[1], s[2]);
  }
  const Surface_model& model() const { return *m_; }

private:
  std::shared_ptr<const Surface_model> m_;
};

/*!
The surface named by `spec`, `NAME[:values]`: values are positional (in the documented order)
or `key=value`, comma-separated; `bspline:FILE` takes a file. Throws Usage_error naming `option`
and the bad part; the library's Invalid_input (bad radius, unreadable control net) passes through.
*/
Any_surface make_surface(const std::string& option, const std::string& spec);

/// The list of surface names with their parameters and defaults, for --help.
std::string surface_help();

} // namespace ag_cli

#endif // AG_CLI_SURFACE_MODEL_H
