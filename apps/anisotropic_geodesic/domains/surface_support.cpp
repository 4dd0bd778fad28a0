// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "domains/surface_support.h"

#include <cmath>
#include <limits>

namespace ag_cli {

Eigen::Vector3d point_of(const Any_surface& s, double u, double v) { return s.jet(u, v).S; }

Json at_json(const Any_surface& s, const std::array<double, 2>& uv)
{
  return {{"at", {uv[0], uv[1]}}, {"point", vec3_json(point_of(s, uv[0], uv[1]))}};
}

double bounding_box_diagonal(const Any_surface& s, const Surface_grid& g)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for(std::size_t n = 0; n < g.number_of_slots(); ++n) {
    const auto node = Surface_grid::Node_index(n);
    if(!g.is_node(node)) continue;
    const Surface_grid::Coordinates x = g.coordinates(node);
    const Eigen::Vector3d p = point_of(s, x[0], x[1]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

double effective_delta(const Surface_metric_spec& m, double diagonal)
{
  return m.delta_relative ? *m.delta_relative / diagonal : m.delta;
}

Json metric_json(const Surface_metric_spec& m, double delta, double diagonal)
{
  Json j = {{"type", m.type}, {"spec", m.text}};
  if(m.type == "isotropic") {
    j["tensor"] = "G^-1 (surface geodesic distance)";
    return j;
  }
  j["delta"] = delta;
  j["delta_given"] = m.delta_relative ? Json{{"relative", *m.delta_relative}, {"bounding_box_diagonal", diagonal}}
                                      : Json{{"absolute", m.delta}};
  j["exponent"] = m.exponent;
  if(m.type == "curvature") {
    j["tensor"] = "M_uv = alpha G^-1 + beta G^-1 B G^-1 (MC, s = 1/(delta + |k|)^p)";
  } else {
    j["tensor"] = "MDC3 = sum w_i w_i^T / (delta_DC + g_i) of C = T^T T, transported differences";
    j["delta_dc"] = m.delta_dc;
    j["mode"] = m.mode;
  }
  return j;
}

Json grid_json(const Surface_grid& g)
{
  return {{"sizes", {g.sizes()[0], g.sizes()[1]}},
          {"spacing", {g.spacing()[0], g.spacing()[1]}},
          {"origin", {g.origin()[0], g.origin()[1]}},
          {"periodic", {g.is_periodic(0), g.is_periodic(1)}},
          {"poles", g.has_poles() ? Json{{"polar_axis", g.pole_axis()}, {"staggered", true}} : Json()},
          {"nodes", g.number_of_nodes()}};
}

Surface_panel surface_panel(const Any_surface& s, const Surface_grid& g, const Surface_field* f)
{
  const int nu = g.sizes()[0], nv = g.sizes()[1];
  Surface_panel panel = grid_surface_mesh(nu, nv, g.is_periodic(0), g.is_periodic(1), [&](int i, int j) {
    const Surface_grid::Coordinates x = g.coordinates(Surface_grid::Grid_index{{i, j}});
    const Eigen::Vector3d p = point_of(s, x[0], x[1]);
    return Vec3{p[0], p[1], p[2]};
  });
  if(f) {
    panel.value.resize(panel.vertices.size());
    for(int j = 0; j < nv; ++j)
      for(int i = 0; i < nu; ++i) panel.value[std::size_t(i + nu * j)] = f->value(g.node(Surface_grid::Grid_index{{i, j}}));
  }
  if(g.has_poles()) {
    const int pa = g.pole_axis(), na = g.sizes()[pa], nb = g.sizes()[1 - pa];
    for(int end = 0; end < 2; ++end) {
      const int row = end == 0 ? 0 : na - 1;
      Surface_grid::Coordinates pole_uv;
      pole_uv[pa] = end == 0 ? s.parameter_min(pa) : s.parameter_max(pa);
      pole_uv[1 - pa] = s.parameter_min(1 - pa);
      const Eigen::Vector3d p = point_of(s, pole_uv[0], pole_uv[1]);
      const int c = int(panel.vertices.size());
      panel.vertices.push_back(Vec3{p[0], p[1], p[2]});
      double sum = 0;
      int count = 0;
      for(int k = 0; k < nb; ++k) {
        Surface_grid::Grid_index a{}, b{};
        a[pa] = row; a[1 - pa] = k;
        b[pa] = row; b[1 - pa] = (k + 1) % nb;
        const int ia = a[0] + nu * a[1], ib = b[0] + nu * b[1];
        // Oriented like the grid's triangles, so that the closed surface is a manifold.
        if((end == 1) != (pa == 1)) panel.triangles.push_back({c, ib, ia});
        else panel.triangles.push_back({c, ia, ib});
        if(f && std::isfinite(panel.value[std::size_t(ia)])) {
          sum += panel.value[std::size_t(ia)];
          ++count;
        }
      }
      if(f) panel.value.push_back(count ? sum / count : std::numeric_limits<double>::infinity());
    }
  }
  return panel;
}


Surface_panel surface_label_panel(const Any_surface& s, const Surface_grid& g, const std::vector<std::int32_t>& labels)
{
  Surface_panel panel = surface_panel(s, g, nullptr);
  const int nu = g.sizes()[0], nv = g.sizes()[1];
  panel.label.assign(panel.vertices.size(), -1);
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const auto n = g.node(Surface_grid::Grid_index{{i, j}});
      if(n != Surface_grid::null_node) panel.label[std::size_t(i + nu * j)] = labels[std::size_t(n)];
    }
  if(g.has_poles()) { // the two pole vertices follow the grid's, first row then last row
    const int pa = g.pole_axis();
    for(int end = 0; end < 2; ++end) {
      Surface_grid::Grid_index idx{};
      idx[pa] = end == 0 ? 0 : g.sizes()[pa] - 1;
      panel.label[std::size_t(nu) * nv + std::size_t(end)] = labels[std::size_t(g.node(idx))];
    }
  }
  return panel;
}

} // namespace ag_cli
