// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// What the subcommands on a parametric surface share (distance, path, curvature, segment): the
// (u, v) grid type, the 3D points and JSON records of parameter points, the delta of the curvature
// metrics, and the sampled surface as a picture panel.

#ifndef AG_CLI_SURFACE_SUPPORT_H
#define AG_CLI_SURFACE_SUPPORT_H

#include "output/output.h"
#include "domains/surface_model.h"
#include "render/surface_picture.h"
#include "domains/surface_problem.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace ag_cli {

/// The (u, v) grid of the surface subcommands.
typedef CGAL::Anisotropic_geodesic::Regular_grid_2<Surface_traits> Surface_grid;
/// A distance field on it.
typedef CGAL::Anisotropic_geodesic::Distance_field<Surface_grid> Surface_field;

/// The 3D point S(u, v).
Eigen::Vector3d point_of(const Any_surface& s, double u, double v);

/// `{"at": [u, v], "point": [x, y, z]}`.
Json at_json(const Any_surface& s, const std::array<double, 2>& uv);

/// The diagonal of the bounding box of the grid's 3D points (the scale of `--delta-relative`).
double bounding_box_diagonal(const Any_surface& s, const Surface_grid& g);

/// delta of `m`: absolute, or relative to `diagonal`.
double effective_delta(const Surface_metric_spec& m, double diagonal);

/// The "metric" entry of summary.json.
Json metric_json(const Surface_metric_spec& m, double delta, double diagonal);

/// The "grid" entry of summary.json.
Json grid_json(const Surface_grid& g);

/// The sampled surface: one vertex per grid node (vertex i + nu j is node (i, j)), plus a vertex
/// at each pole of a staggered grid, so that the sphere is closed; coloured by `f` if given.
Surface_panel surface_panel(const Any_surface& s, const Surface_grid& g, const Surface_field* f);

/// The sampled surface of `surface_panel()` coloured by region: `labels` per slot of `g`
/// (a pole vertex takes the label of the first node of its row).
Surface_panel surface_label_panel(const Any_surface& s, const Surface_grid& g, const std::vector<std::int32_t>& labels);

} // namespace ag_cli

#endif // AG_CLI_SURFACE_SUPPORT_H
