// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_TRACER_SKELETON_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_TRACER_SKELETON_H

#include <CGAL/Anisotropic_geodesic/Path/Path_result.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_point_to_string.h>

#include <CGAL/number_utils.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The anisotropic cost of a straight segment, the integral along it of sqrt(s^T M^-1 s) with M
// interpolated: a composite midpoint rule whose number of pieces is doubled until two levels
// agree to 1e-4 (at most 64 pieces). Across a barrier, where M drops by orders of magnitude within
// a cell, a single midpoint can be off by a factor of 2 or more. `piece(i, n)` is the cost of the
// i-th of n equal pieces; with `first_level_exact` (a constant M) the single midpoint is returned.
template <class FT, class Piece>
FT midpoint_segment_cost(const Piece& piece, bool first_level_exact = false)
{
  FT coarse = piece(0, 1);
  if(first_level_exact) return coarse;
  for(int n = 2; n <= 64; n *= 2) {
    FT fine(0);
    for(int i = 0; i < n; ++i) fine += piece(i, n);
    if(CGAL::abs(fine - coarse) <= FT(1e-4) * fine) return fine;
    coarse = fine;
  }
  return coarse;
}

// What the grid and the mesh tracers share: the result being built, the points written, the
// segments charged, and the rules that stop a path (the step cap, the cost cap: a path costs
// about g(target), and far more means it circles; steepest descent in a strongly anisotropic
// metric costs ~10% more, so a factor 4 plus 10 cells of slack is safe).
template <class FT, class Point, class OutputIterator>
class Path_tracer_skeleton
{
public:
  Path_tracer_skeleton(OutputIterator& out, std::size_t max_steps) : out_(out), max_steps_(max_steps) {}

  Path_result<FT>& result() { return res_; }

  // Starts at the target: its point written, g(target) and the cost cap set (`cell_cost`, the
  // cost of the longest cell or edge step at the target).
  void start(const Point& target, const FT& g_target, const FT& cell_cost)
  {
    res_.g_target = g_target;
    max_cost_ = FT(4) * res_.g_target + FT(10) * cell_cost;
    *out_++ = target;
    res_.number_of_points = 1;
  }

  // A segment of the path ending at `to`, of anisotropic cost `cost` and coordinate length `length`.
  void emit(const Point& to, const FT& cost, const FT& length)
  {
    res_.ag_length += cost;
    res_.coordinate_length += length;
    ++res_.number_of_steps;
    *out_++ = to;
    ++res_.number_of_points;
  }

  // Whether the step cap or the cost cap stops the path (then `fail()` was called, at `x`, with
  // the label `label_at()`).
  template <class Label_at>
  bool stopped(const Point& x, const Label_at& label_at)
  {
    if(res_.number_of_steps >= max_steps_) {
      fail(Path_status::MAX_STEPS, "the cap of " + std::to_string(max_steps_) + " steps was hit", x, label_at());
      return true;
    }
    if(res_.ag_length > max_cost_) {
      fail(Path_status::STALLED, "the path cost exceeds 4 g(target) without reaching a source", x, label_at());
      return true;
    }
    return false;
  }

  // The path stops at `x`, with the field's label `label` there.
  const Path_result<FT>& fail(Path_status st, const std::string& why, const Point& x, std::int32_t label)
  {
    res_.reached = false;
    res_.status = st;
    res_.reason = why + " at " + path_point_to_string(x);
    res_.label = label;
    return res_;
  }

  // The straight finish to source `s`: `emit_finish()` emits its segment.
  template <class Emit_finish>
  const Path_result<FT>& finish(int s, std::int32_t label, const FT& g_at_finish, const Emit_finish& emit_finish)
  {
    res_.label = label;
    res_.g_at_finish = g_at_finish;
    const FT before = res_.ag_length;
    emit_finish();
    res_.finish_length = res_.ag_length - before;
    res_.source_index = s;
    res_.reached = true;
    res_.status = Path_status::REACHED_SOURCE;
    return res_;
  }

private:
  OutputIterator& out_;
  std::size_t max_steps_;
  FT max_cost_ = FT(0);
  Path_result<FT> res_;
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_PATH_TRACER_SKELETON_H
