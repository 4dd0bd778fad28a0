// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "run/solver_output.h"

#include "commands/diagnostics.h"

#include <iostream>
#include <memory>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Json null_if_not_finite(double v) { return std::isfinite(v) ? Json(v) : Json(); }

AG::Fim_options<double> make_options(const Solver_settings& s)
{
  AG::Fim_options<double> o;
  if(s.tolerance) o.tolerance = *s.tolerance;
  if(s.stop_distance) o.stop_distance = *s.stop_distance;
  if(s.initialization_radius) o.initialization_radius = *s.initialization_radius;
  o.number_of_threads = s.threads;
  o.order = s.order;
  o.source_factoring = s.factoring;
  if(s.verbose) {
    // At most a few lines a second: long runs show they progress without flooding stderr.
    auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    o.progress = [last](const AG::Fim_progress& pr) {
      if(seconds_since(*last) >= 0.5) {
        *last = std::chrono::steady_clock::now();
        diagnostics() << "anisotropic_geodesic: iteration " << pr.iterations << ", " << pr.active_blocks
                  << " active blocks, " << pr.node_updates << " node updates\n";
      }
      return true;
    };
  }
  return o;
}

Json solver_json(const AG::Fim_statistics& st, const std::string& stencil, const AG::Fim_options<double>& o)
{
  return {{"method", "fast_iterative_method"},
          {"stencil", stencil},
          {"threads", st.threads},
          {"iterations", st.iterations},
          {"node_updates", st.node_updates},
          {"block_visits", st.block_visits},
          {"seconds", st.seconds},
          {"converged", st.converged},
          {"reached_nodes", st.reached_nodes},
          {"nodes", st.nodes},
          {"label_slots", st.label_slots},
          {"tolerance", o.tolerance},
          {"stop_distance", null_if_not_finite(o.stop_distance)},
          {"initialization_radius", o.initialization_radius},
          {"order", o.order},
          {"source_factoring", o.source_factoring},
          {"second_order_passes", st.second_order_passes}};
}

} // namespace ag_cli
