// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SOLVER_FIM_OPTIONS_H
#define CGAL_ANISOTROPIC_GEODESIC_SOLVER_FIM_OPTIONS_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSolver
\brief What the progress callback of the solver receives after each iteration.
*/
struct Fim_progress
{
  /// Iterations done so far.
  std::size_t iterations = 0;
  /// Blocks active for the next iteration.
  std::size_t active_blocks = 0;
  /// Node updates done so far.
  std::size_t node_updates = 0;
};

/*!
\ingroup PkgAnisotropicGeodesicSolver
\brief What a solve did: returned with the `Distance_field`.
*/
struct Fim_statistics
{
  /// Outer iterations (rounds over the active blocks).
  std::size_t iterations = 0;
  /// Local updates evaluated, all nodes and sweeps counted.
  std::size_t node_updates = 0;
  /// Block visits (one block processed in one iteration).
  std::size_t block_visits = 0;
  /// Nodes that received a finite value.
  std::size_t reached_nodes = 0;
  /// Nodes of the discretization.
  std::size_t nodes = 0;
  /// Label slots kept per node.
  int label_slots = 1;
  /// Threads the solver could use.
  int threads = 1;
  /// Wall-clock seconds of the solve (sources and iterations; not the tensor preparation).
  double seconds = 0;
  /// `true` if the active list emptied; `false` if the iteration cap or the callback stopped it.
  bool converged = false;
  /// With `Fim_options::order` 2: the second-order passes made after the first-order solve.
  int second_order_passes = 0;
  /// With `Fim_options::order` 2: the largest change of a value in the last second-order pass.
  double second_order_change = 0;
};

/*!
\ingroup PkgAnisotropicGeodesicSolver

\brief The settings of a `Fast_iterative_method` solve. Each has a default; set only those you need:
\code
Fim_options<double> o;
o.stop_distance = 2.0;
o.number_of_threads = 1;
\endcode
*/
template <class FT>
struct Fim_options
{
  /// A node counts as changed, and its dependents are revisited, when its value drops by more
  /// than this (absolute, in distance units). The solve ends when no node changes. The default
  /// is tight enough for the result to be the scheme's fixed point to about 1e-12.
  FT tolerance = FT(1e-12);
  /// Nodes whose value would exceed this stay unreached (value `+infinity`, label -1), and the
  /// front stops there (values are computed two stencil steps beyond it, then cut). Reached
  /// values equal those of the unrestricted solve when the stencil's simplices are causal for
  /// the metric (acute in `M^-1`; measured exact for the default stencils up to speed ratio 10).
  /// With non-causal ones (the axis stencil, or the 8-neighbour one, under strong anisotropy)
  /// a node can depend on larger values cut off beyond the stop: its value is then an upper
  /// bound of the unrestricted one (measured within a quarter of one cell's cost). Default: no limit.
  FT stop_distance = std::numeric_limits<FT>::infinity();
  /// Cap on the outer iterations; when reached the solve stops with `converged == false`.
  std::size_t max_iterations = (std::numeric_limits<std::size_t>::max)();
  /// Threads for a parallel solve; 0 uses every core TBB sees. Ignored by `Sequential_tag`.
  /// The result does not depend on it.
  int number_of_threads = 0;
  /// Distances of how many distinct labels each node keeps (1 to 4); 0 picks 1 for a single label and
  /// 2 for several. Two slots make the nearest-source labels agree with the argmin over separate
  /// solves also next to Voronoi boundaries (away from points where three regions meet).
  int label_slots = 0;
  /// A point source initialises the corners of its cell and the nodes within this Euclidean
  /// radius (in the discretization's coordinates) with the exact distance of the metric frozen
  /// at the source. Zero (the default) initialises the cell's corners only; a fixed radius removes
  /// the `log(1/h)` error of point sources.
  FT initialization_radius = FT(0);
  /// Passes over the working nodes of a block per iteration, at most (alternating directions).
  /// More passes need fewer iterations but may update nodes ahead of the front more often. A
  /// negative value (the default) takes, when the solve has a front window (`front_width` finite,
  /// one label slot), the discretization's `default_block_sweeps` if it has one, and otherwise 1;
  /// zero is an error. `Regular_grid` has 2 in 2D and 1 in 3D: on 2D grids the second, backward
  /// pass halves the iterations; without a window, in 3D and on meshes it runs ahead of the front
  /// (the manual's section Performance has the measurements).
  int max_block_sweeps = -1;
  /// How far ahead of the front nodes may converge, in units of the local update's
  /// `max_step_cost()`: an active node whose value exceeds the smallest value of an active node by
  /// more than `front_width * max_step_cost()` is still updated when its inputs change, but it
  /// waits to converge, and to pass its value on, until the front comes within that range.
  /// Values far ahead of the front are provisional; where a pass over a block runs far ahead (the
  /// 32 x 32 blocks of 2D grids) they are recomputed several times, and waiting saves those
  /// updates. The result does not depend on it beyond the tolerance: the order of the updates
  /// changes, not their fixed point.
  ///
  /// On the parametric surfaces' metrics a width of 1 halves the updates per node; it does not pay
  /// for a constant tensor, for a tensor that turns fast, nor on 3D bands, where the plain
  /// method's front is already tight (the manual's section Performance has the measurements).
  /// Infinity is the plain Fast Iterative Method. A
  /// negative value (the default) takes the tensor field's `default_front_width` if it has one
  /// (1 for the parametric surfaces' metrics `Curvature_tensor_metric`,
  /// `Difference_curvature_tensor_metric` and `Isotropic_surface_metric`), else infinity. NaN is
  /// an error. With more than one label slot (`label_slots`) the width is not used: a node's slots
  /// follow the fronts of different labels, and a window on its smallest value would hold back
  /// the others (the solve would take far more iterations).
  FT front_width = FT(-1);
  /*!
  The order of the scheme, 1 (the default) or 2. Order 2 needs the Selling stencil
  (`selling_stencil()`): after the first-order solve has converged, passes of the second-order
  update (`Selling_update::evaluate_second_order()`: one-sided differences `(3u - 4u_1 + u_2)/2`
  where the second neighbour is upwind, first order elsewhere) visit the nodes in the order of
  their first-order values, Gauss-Seidel, until no value changes by more than
  `second_order_tolerance` (at most `max_second_order_passes`). The passes are sequential, so the
  result does not depend on the number of threads. The second-order scheme is not monotone; it
  is not a fixed point of the first-order iteration, hence the separate passes.
  */
  int order = 1;
  /// Order 2: the passes stop when no value changes by more than this (distance units). The
  /// passes converge linearly, by a factor of about 4 each, so the remaining iteration error is
  /// about a third of the last change: the default keeps it below the discretization error of
  /// grids up to about 1000 cells across (measured on the linear-speed metric of `test_selling`,
  /// speed ratio 10, h = 0.0025: max error 4.2e-6 after 12 passes; capped at 3 passes it stalls at
  /// 2.9e-5, the error of the unconverged iteration).
  FT second_order_tolerance = FT(1e-7);
  /// Order 2: the most passes made (the statistics say how many were and the last change).
  int max_second_order_passes = 30;
  /*!
  Order 2: source factoring. Near a point source the distance is not smooth (a cone), and
  one-sided differences of it are only first-order accurate, which caps the order of the whole
  solution. With factoring, the differences are corrected by the exact ones of
  `T0(x) = sqrt((x - s)^T M(s)^-1 (x - s))`, the distance of the metric frozen at the source `s`
  (additive factoring: the scheme differentiates `u - T0`, which is smooth): at each node the
  correction of the nearest source of its label (in `T0`) is applied. Ignored with order 1.
  */
  bool source_factoring = true;
  /// Called after each iteration; return `false` to stop the solve.
  std::function<bool(const Fim_progress&)> progress;
  /// If not null, restricts the solve to the slots `n` with `(*region)[n] != 0` (one entry per
  /// slot of the discretization): the other nodes are treated as absent, so no front enters or
  /// crosses them and they stay unreached; sources on them are ignored. The vector must outlive
  /// the solve. Used by `segment_into_shape_clusters()` to solve inside one cluster.
  const std::vector<std::uint8_t>* region = nullptr;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SOLVER_FIM_OPTIONS_H
