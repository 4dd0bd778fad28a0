// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The solver calls the domain adapters share: the stencil named on the command line, the solve
// with the command line's settings and its record, and the record of a traced path.

#ifndef AG_CLI_RUN_SOLVE_H
#define AG_CLI_RUN_SOLVE_H

#include "commands/cli_error.h"
#include "run/pipeline.h"
#include "run/settings.h"
#include "run/solver_output.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Path/trace_anisotropic_geodesic_path.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ag_cli {

/// The stencil `name` of the `D`-dimensional grid solver `Solver` (empty: its default stencil);
/// Usage_error naming `--stencil` for a name the library does not know.
template <int D, class Solver>
typename Solver::Stencil stencil_by_name(const std::string& name)
{
  if(name.empty()) return Solver::Local_update::default_stencil();
  try {
    return CGAL::Anisotropic_geodesic::grid_stencil_by_name<D>(name);
  } catch(const CGAL::Anisotropic_geodesic::Invalid_input& e) {
    throw Usage_error(bad_argument("stencil", name, e.what()));
  }
}

/// Adds `sources[i]` to `solver` with the label i.
template <class Solver, class Point>
void add_sources(Solver& solver, const std::vector<Point>& sources)
{
  for(std::size_t i = 0; i < sources.size(); ++i) solver.add_source(sources[i], int(i));
}

/*!
Solves `solver` (its sources added) with the settings `s` and returns the solution with the
records `metric` and of the solver, whose stencil is called `stencil`; its `seconds` count from
`start`.
*/
template <class Solver>
Solution<typename Solver::Field> solve_with_settings(Solver& solver, const Solver_settings& s, Json metric,
                                                     const std::string& stencil,
                                                     std::chrono::steady_clock::time_point start)
{
  const CGAL::Anisotropic_geodesic::Fim_options<double> options = make_options(s);
  Solution<typename Solver::Field> r;
  r.field = std::make_unique<typename Solver::Field>(solver.solve(options));
  r.seconds = seconds_since(start);
  r.metric = std::move(metric);
  r.solver = solver_json(r.field->statistics(), stencil, options);
  return r;
}

/// The record of the path the library traced (`r`), through the 3D `points` of length `length_3d`.
template <class FT>
Traced_path traced_path(const CGAL::Anisotropic_geodesic::Path_result<FT>& r, std::vector<Vec3> points,
                        double length_3d)
{
  Traced_path p;
  p.reached = r.reached;
  p.reason = r.reason;
  p.source = r.source_index;
  p.g_target = r.g_target;
  p.ag_length = r.ag_length;
  p.length_3d = length_3d;
  p.steps = r.number_of_steps;
  p.points = std::move(points);
  return p;
}

} // namespace ag_cli

#endif // AG_CLI_RUN_SOLVE_H
