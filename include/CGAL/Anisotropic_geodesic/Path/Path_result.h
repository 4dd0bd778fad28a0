// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_PATH_RESULT_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_PATH_RESULT_H

#include <cstddef>
#include <cstdint>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicPath

\brief The direction field that `trace_anisotropic_geodesic_path()` integrates.
*/
enum class Path_direction
{
  /// The characteristic `dx/dtau = -M grad g`: the optimal path of the metric (the default).
  CHARACTERISTIC,
  /// Steepest descent `dx/dtau = -grad g`: not optimal when `M` is anisotropic (for comparison).
  STEEPEST_DESCENT
};

/*!
\ingroup PkgAnisotropicGeodesicPath

\brief Why `trace_anisotropic_geodesic_path()` stopped.
*/
enum class Path_status
{
  /// The path reached a source (`Path_result::reached` is `true`).
  REACHED_SOURCE,
  /// The cap on the number of steps was hit.
  MAX_STEPS,
  /// The distance stopped decreasing, or the path cost far exceeded `g(target)`.
  STALLED,
  /// The path left the domain or the reached region of the field, or ran into a zero gradient.
  LEFT_FIELD
};

/*!
\ingroup PkgAnisotropicGeodesicPath

\brief What `trace_anisotropic_geodesic_path()` found.

\tparam FT the number type
*/
template <class FT>
struct Path_result
{
  /// Whether the path reached a source.
  bool reached = false;
  /// Why the tracer stopped.
  Path_status status = Path_status::STALLED;
  /// A human-readable reason when `reached` is `false` (empty otherwise).
  std::string reason;
  /// The index, in the range of sources, of the source reached (-1 if none).
  int source_index = -1;
  /// The field's label at the end of the traced part (before the straight finish), -1 if unknown.
  std::int32_t label = -1;
  /// The number of integration steps, the straight finish included.
  std::size_t number_of_steps = 0;
  /// How many of these steps were discrete steps to a grid node (where the characteristic flow
  /// through the interpolated field stalls, see `trace_anisotropic_geodesic_path()`).
  std::size_t number_of_discrete_steps = 0;
  /// The number of points written to the output iterator.
  std::size_t number_of_points = 0;
  /// The path's own anisotropic cost: the sum over its segments `d` of the integral along the
  /// segment of `sqrt(d^T M^-1 d)`, `M` interpolated (a composite midpoint rule refined until it
  /// agrees to 1e-4). Equals `g_target` up to the discretization error; across a barrier of the
  /// metric only a few nodes thick it can exceed it by about one slow cell per barrier.
  FT ag_length = FT(0);
  /// The interpolated distance at the target.
  FT g_target = FT(0);
  /// The Euclidean length of the path in the discretization's coordinates (the 3D length on a
  /// 3D band; the parameter-space length on a parametric grid).
  FT coordinate_length = FT(0);
  /// The interpolated distance where the straight finish starts (0 if there was none).
  FT g_at_finish = FT(0);
  /// The anisotropic cost of the straight finish.
  FT finish_length = FT(0);
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_PATH_RESULT_H
