// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// What every domain's run shares around the solver: the Fim_options of the command line's
// settings (with the --verbose progress lines), the solver's record in summary.json, timings,
// and the grid node nearest to a point.

#ifndef AG_CLI_SOLVER_OUTPUT_H
#define AG_CLI_SOLVER_OUTPUT_H

#include "output/output.h"
#include "run/settings.h"

#include <CGAL/Anisotropic_geodesic/Solver/Fim_options.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace ag_cli {

/// Wall-clock seconds since `t0`.
double seconds_since(std::chrono::steady_clock::time_point t0);

/// `v` as a JSON number, or null if it is not finite (JSON has no infinity).
Json null_if_not_finite(double v);

/// The solver options of `s`; with `s.verbose`, at most two progress lines a second on stderr.
CGAL::Anisotropic_geodesic::Fim_options<double> make_options(const Solver_settings& s);

/// The "solver" entry of summary.json: the statistics of the solve and the options it ran with.
Json solver_json(const CGAL::Anisotropic_geodesic::Fim_statistics& st, const std::string& stencil,
                 const CGAL::Anisotropic_geodesic::Fim_options<double>& o);

/// The node of the regular grid `g` nearest to `x` (wrapped on periodic axes, clamped on the
/// others); `Grid::null_node` if that slot is not a node (a band's hole).
template <class Grid>
typename Grid::Node_index nearest_node(const Grid& g, const typename Grid::Coordinates& x)
{
  typename Grid::Grid_index idx;
  for(int a = 0; a < Grid::dimension; ++a) {
    const int n = g.sizes()[a];
    const int i = int(std::lround((x[a] - g.origin()[a]) / g.spacing()[a]));
    idx[a] = g.is_periodic(a) ? ((i % n) + n) % n : std::clamp(i, 0, n - 1);
  }
  return g.node(idx);
}

} // namespace ag_cli

#endif // AG_CLI_SOLVER_OUTPUT_H
