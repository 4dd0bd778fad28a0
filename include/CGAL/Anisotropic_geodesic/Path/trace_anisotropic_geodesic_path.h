// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Named_parameters.h>
#include <CGAL/Anisotropic_geodesic/Path/Path_result.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/grid_path_tracer.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_point_to_string.h>
#include <CGAL/Anisotropic_geodesic/Path/parametric_path_to_3d.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicPath

\brief Traces the anisotropic geodesic path from `target` back to the nearest of `sources`
through the distance field `field` of the metric `metric`, and writes its points to `out`.

The path follows the characteristic of `sqrt(grad g^T M grad g) = 1`,
`dx/dtau = -M(x) grad g(x)` (method notes, section 6), not the gradient: when `M` is anisotropic
the optimal path is not orthogonal to the level sets. The velocity is normalised to unit
anisotropic speed (`sqrt(v^T M^-1 v) = 1`), so `tau` is the path's own cost and `g` decreases by
about one per unit of `tau` on the exact solution. The integration uses the classical
fourth-order Runge-Kutta method with `g` and `grad g` from `Distance_field::interpolate()`
(multilinear) and `M` at any point from the nodal tensors of `metric` (their inverses `M^-1`
combined with the same interpolation weights, then inverted: a convex combination of SPD
tensors, hence SPD, so any `TensorField` model works). A step moves at most `path_step` cells
along every axis, each of its Runge-Kutta stages at most four times that, and never more, in `tau`,
than the distance left; a step that leaves the field, or does not decrease `g`, is halved.
Non-periodic axes clamp the path to the domain box (a path that meets the border slides along
it). Within `finish_radius` cells of a source the path ends with a straight segment to it;
the source chosen is the nearest one, in the metric at the current point, among those within
that radius.

<b>Discrete steps across barriers.</b> Where the metric drops by orders of magnitude within a
cell or two (the difference-curvature metric across a change of curvature), the solver's wide
stencil can reach a node from beyond a barrier row, with the node's own fast tensor: that row is
then a ridge of `g` and the interpolated field has a local minimum (a valley) on its far side
that no continuous flow leaves. Where no halved step decreases `g`, or where 5 steps in a row
decrease it by less than a tenth of the step first tried (on the exact solution `g` decreases by
one per unit of `tau`), the path takes one discrete step: a straight segment to the reached node
within 2.5 cells with a lower `g` that minimises `g(node) + |node - x|` (the cost with `M` frozen
at the current point `x`, as in the solver's update: the stencil neighbour through which the
solver most likely reached `x`). `Path_result::number_of_discrete_steps` counts them; if there
is no such node the tracer stops (`Path_status::STALLED`). Every segment is charged its cost
in the interpolated metric (see `Path_result::ag_length`), so a path across a barrier costs what
crossing it costs, which can exceed `g(target)`: the solver's jump over the last slow row saves
about one slow cell.

<b>Periodic axes.</b> The points are written as *unwrapped*, continuous coordinates: the first is
`target` as given, the next ones follow the integration, and a path that crosses the seam leaves
the interval `[origin, origin + period)` (for example `theta` goes below 0). The last point is the
image of the source nearest to the path's end. Reduce the coordinates modulo the period if
needed (`parametric_path_to_3d()` does so before evaluating the surface).

The points are written from the target to the source: the target first, the source last.

\tparam Discretization a `Regular_grid` (a model of `FimDiscretization` that also offers
`spacing()`, `sizes()`, `origin()`, `is_periodic()` and `period()`)
\tparam TensorField a model of `TensorField`, the metric the field was solved with
\tparam PointRange a range of `Discretization::Coordinates`: the solve's sources, in the order of
their labels if `source_index` should match the labels
\tparam OutputIterator an output iterator accepting `Discretization::Coordinates`
\tparam NamedParameters a sequence of named parameters

\param field the solved distance field
\param metric the tensor field the distance was computed with
\param sources the sources of the solve
\param target the start of the path
\param out receives the path's points
\param np an optional sequence of named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{algorithm}
    \cgalParamDescription{the direction field: `Path_direction::CHARACTERISTIC` or
    `Path_direction::STEEPEST_DESCENT`}
    \cgalParamType{`Path_direction`}
    \cgalParamDefault{`Path_direction::CHARACTERISTIC`}
  \cgalParamNEnd
  \cgalParamNBegin{projection_functor}
    \cgalParamDescription{applied to the point after each step (after the clamp to the domain box):
    `Coordinates operator()(const Coordinates&)`. On a 3D band around an implicit surface `f = c`,
    the Newton projection `x - (f - c) grad f / |grad f|^2` keeps the path on the surface.}
    \cgalParamType{a functor}
    \cgalParamDefault{the identity}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{the cap on the number of steps}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{`1000 + 10 * (sum of the grid sizes)`}
  \cgalParamNEnd
  \cgalParamNBegin{path_step}
    \cgalParamDescription{the largest step, in cells along any axis}
    \cgalParamType{`FT`}
    \cgalParamDefault{0.5}
  \cgalParamNEnd
  \cgalParamNBegin{finish_radius}
    \cgalParamDescription{the radius, in cells along every axis, within which the path finishes with a
    straight segment to a source}
    \cgalParamType{`FT`}
    \cgalParamDefault{2}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns what the tracer found. When `reached` is `false` the points up to where it stopped are
written and `status` and `reason` say why.
\throws Invalid_input if `sources` is empty, a source or the target is not finite or outside the
domain, the field is not reached at the target, or an option is not finite and positive; the
message names the point or the value.

Complexity: linear in the number of steps, about `2 * (path length in cells) / path_step`.
*/
template <class Discretization, class TensorField, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Path_result<typename Discretization::FT>
trace_anisotropic_geodesic_path(const Distance_field<Discretization>& field, const TensorField& metric,
                                const PointRange& sources,
                                const typename Discretization::Coordinates& target, OutputIterator out,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename Discretization::FT FT;
  typedef typename Discretization::Coordinates Coordinates;
  constexpr int D = Coordinates::RowsAtCompileTime;
  const Discretization& d = field.discretization();

  // The named parameters onto the tracer's options (the defaults are those of the struct).
  internal::reject_renamed_parameters<NamedParameters>();
  internal::Grid_path_options<FT> o;
  o.direction = choose_parameter(get_parameter(np, CGAL::internal_np::algorithm), o.direction);
  const auto projection =
    choose_parameter(get_parameter(np, CGAL::internal_np::projection_functor), internal::Identity_path_projection());
  std::size_t default_steps = 1000;
  for(int a = 0; a < D; ++a) default_steps += 10 * std::size_t(d.sizes()[a]);
  o.max_steps = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), default_steps);
  o.step_cells = choose_parameter(get_parameter(np, internal::np_tags::path_step), o.step_cells);
  o.finish_cells = choose_parameter(get_parameter(np, internal::np_tags::finish_radius), o.finish_cells);
  auto check_option = [](const char* name, const FT& v) {
    if(!(std::isfinite(CGAL::to_double(v)) && v > FT(0))) {
      throw Invalid_input(internal::error_message("trace_anisotropic_geodesic_path: ", name, " is ",
                              CGAL::to_double(v), "; it must be finite and positive"));
    }
  };
  check_option("path_step (the step, in cells)", o.step_cells);
  check_option("finish_radius (in cells)", o.finish_cells);

  auto check_point = [&](const Coordinates& p, const std::string& what) {
    for(int a = 0; a < D; ++a)
      if(!std::isfinite(CGAL::to_double(p[a])))
        throw Invalid_input("trace_anisotropic_geodesic_path: " + what + " " +
                            internal::path_point_to_string(p) + " has a non-finite coordinate");
    if(!d.contains(p))
      throw Invalid_input("trace_anisotropic_geodesic_path: " + what + " " +
                          internal::path_point_to_string(p) + " is outside the domain");
  };
  typedef internal::Grid_path_tracer<Discretization, TensorField, std::decay_t<decltype(projection)>> Tracer;
  typename Tracer::Points src;
  for(const auto& p : sources) {
    src.push_back(p);
    check_point(src.back(), "source " + std::to_string(src.size() - 1));
  }
  if(src.empty())
    throw Invalid_input("trace_anisotropic_geodesic_path: no source was given");
  check_point(target, "target");
  FT g;
  Coordinates grad;
  if(!field.interpolate(target, g, grad))
    throw Invalid_input("trace_anisotropic_geodesic_path: the field is not reached at the target " +
                        internal::path_point_to_string(target));
  Tracer tracer(field, metric, src, o, projection);
  return tracer.trace(target, g, out);
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_H
