// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Path/Path_result.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_point_to_string.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_tensor_interpolation.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/squared_distance_3.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/StdVector>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
namespace internal {

struct Identity_path_projection
{
  template <class Coordinates>
  const Coordinates& operator()(const Coordinates& x) const { return x; }
};

} // namespace internal
/// \endcond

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
tensors, hence SPD, so any `TensorField` model works). A step moves at most `accuracy` cells
along every axis, each of its Runge-Kutta stages at most four times that, and never more, in `tau`,
than the distance left; a step that leaves the field, or does not decrease `g`, is halved.
Non-periodic axes clamp the path to the domain box (a path that meets the border slides along
it). Within `threshold_distance` cells of a source the path ends with a straight segment to it;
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
  \cgalParamNBegin{accuracy}
    \cgalParamDescription{the largest step, in cells along any axis}
    \cgalParamType{`FT`}
    \cgalParamDefault{0.5}
  \cgalParamNEnd
  \cgalParamNBegin{threshold_distance}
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

Complexity: linear in the number of steps, about `2 * (path length in cells) / accuracy`.
*/
template <class Discretization, class TensorField, class PointRange, class OutputIterator,
          class NamedParameters = parameters::Default_named_parameters>
Path_result<typename Discretization::FT>
trace_anisotropic_geodesic_path(const Distance_field<Discretization>& field, const TensorField& metric,
                                const PointRange& sources,
                                const typename Discretization::Coordinates& target, OutputIterator out,
                                const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename Discretization::FT FT;
  typedef typename Discretization::Coordinates Coordinates;
  typedef typename Discretization::Node_index Node_index;
  constexpr int D = Coordinates::RowsAtCompileTime;
  typedef Eigen::Matrix<FT, D, D> Matrix;

  const Discretization& d = field.discretization();

  // ---------------------------------------------------------------- options
  const Path_direction direction =
    choose_parameter(get_parameter(np, internal_np::algorithm), Path_direction::CHARACTERISTIC);
  const auto projection =
    choose_parameter(get_parameter(np, internal_np::projection_functor), internal::Identity_path_projection());
  std::size_t default_steps = 1000;
  for(int a = 0; a < D; ++a) default_steps += 10 * std::size_t(d.sizes()[a]);
  const std::size_t max_steps =
    choose_parameter(get_parameter(np, internal_np::number_of_iterations), default_steps);
  const FT step_cells = choose_parameter(get_parameter(np, internal_np::accuracy), FT(0.5));
  const FT finish_cells = choose_parameter(get_parameter(np, internal_np::threshold_distance), FT(2));
  auto check_option = [](const char* name, const FT& v) {
    if(!(std::isfinite(CGAL::to_double(v)) && v > FT(0))) {
      std::ostringstream s;
      s << "trace_anisotropic_geodesic_path: " << name << " is " << CGAL::to_double(v)
        << "; it must be finite and positive";
      throw Invalid_input(s.str());
    }
  };
  check_option("accuracy (the step, in cells)", step_cells);
  check_option("threshold_distance (the finish radius, in cells)", finish_cells);

  // ---------------------------------------------------------------- input checks
  auto check_point = [&](const Coordinates& p, const std::string& what) {
    for(int a = 0; a < D; ++a)
      if(!std::isfinite(CGAL::to_double(p[a])))
        throw Invalid_input("trace_anisotropic_geodesic_path: " + what + " " +
                            internal::path_point_to_string(p) + " has a non-finite coordinate");
    if(!d.contains(p))
      throw Invalid_input("trace_anisotropic_geodesic_path: " + what + " " +
                          internal::path_point_to_string(p) + " is outside the domain");
  };
  std::vector<Coordinates, Eigen::aligned_allocator<Coordinates>> src;
  for(const auto& p : sources) {
    src.push_back(p);
    check_point(src.back(), "source " + std::to_string(src.size() - 1));
  }
  if(src.empty())
    throw Invalid_input("trace_anisotropic_geodesic_path: no source was given");
  check_point(target, "target");

  Path_result<FT> res;
  {
    FT g;
    Coordinates grad;
    if(!field.interpolate(target, g, grad))
      throw Invalid_input("trace_anisotropic_geodesic_path: the field is not reached at the target " +
                          internal::path_point_to_string(target));
    res.g_target = g;
  }

  // ---------------------------------------------------------------- geometry helpers
  const internal::Path_tensor_interpolation<Discretization, TensorField> tensor_at(d, metric);
  // The shortest difference q - p (nearest image on periodic axes).
  auto difference = [&](const Coordinates& p, const Coordinates& q) {
    Coordinates r = q - p;
    for(int a = 0; a < D; ++a)
      if(d.is_periodic(a)) {
        const FT per = d.period(a);
        r[a] -= per * FT(std::floor(CGAL::to_double(r[a] / per) + 0.5));
      }
    return r;
  };
  // The largest displacement along an axis, in cells.
  auto cells = [&](const Coordinates& v) {
    FT c(0);
    for(int a = 0; a < D; ++a) c = (std::max)(c, CGAL::abs(v[a]) / d.spacing()[a]);
    return c;
  };
  // On a grid with poles (a sphere's polar angle) a step may cross a pole: its points are then in
  // the chart reflected across the pole, where the velocity is that of the reflected point with
  // its polar component negated (the Jacobian of the reflection).
  const int pole_axis = d.has_poles() ? d.pole_axis() : -1;
  auto clamp_to_box = [&](Coordinates& x) {
    for(int a = 0; a < D; ++a)
      if(!d.is_periodic(a)) {
        if(a == pole_axis) continue;  // steps go across the poles (see `across_pole`)
        const FT lo = d.origin()[a], hi = d.origin()[a] + FT(d.sizes()[a] - 1) * d.spacing()[a];
        x[a] = (std::min)(hi, (std::max)(lo, x[a]));
      }
  };
  // Back into the grid's own chart after a step across a pole: the polar angle is reflected and
  // the azimuth turns by half a period (the point on the surface is the same).
  auto across_pole = [&](Coordinates& x) {
    if(pole_axis < 0) return false;
    const FT h = d.spacing()[pole_axis];
    const FT lo = d.origin()[pole_axis] - h / FT(2), hi = lo + FT(d.sizes()[pole_axis]) * h;
    const int az = d.azimuth_axis();
    if(x[pole_axis] < lo || x[pole_axis] > hi) {
      x[pole_axis] = FT(2) * (x[pole_axis] < lo ? lo : hi) - x[pole_axis];
      x[az] += d.period(az) / FT(2);
      return true;
    }
    return false;
  };
  // M at y in the chart of y (a point beyond a pole is read at its reflection, whose polar
  // components change sign: the Jacobian of the reflection).
  auto tensor_in_chart = [&](const Coordinates& y, Matrix& m) {
    Coordinates x = y;
    const bool reflected = across_pole(x);
    if(!tensor_at(x, m))
      return false;
    if(reflected)
      for(int a = 0; a < D; ++a)
        if(a != pole_axis) {
          m(a, pole_axis) = -m(a, pole_axis);
          m(pole_axis, a) = -m(pole_axis, a);
        }
    return true;
  };
  // Anisotropic cost of the straight segment from p to p + s: the integral along it of
  // sqrt(s^T M^-1 s), M interpolated. Composite midpoint rule, the number of pieces doubled until
  // two levels agree to 1e-4 (at most 64 pieces): across a barrier, where M drops by orders of
  // magnitude within a cell, a single midpoint can be off by a factor of 2 or more; for a
  // constant M the first level is exact.
  auto segment_cost = [&](const Coordinates& p, const Coordinates& s) {
    auto piece = [&](const Coordinates& a, const Coordinates& ds) {
      Matrix m;
      if(!tensor_in_chart(a + ds / FT(2), m) && !tensor_in_chart(p, m))
        return FT(0);  // unreachable in practice: p itself was a valid point of the path
      return CGAL::sqrt((std::max)(FT(0), FT(ds.dot(m.inverse() * ds))));
    };
    FT coarse = piece(p, s);
    for(int n = 2; n <= 64; n *= 2) {
      const Coordinates ds = s / FT(n);
      FT fine(0);
      for(int i = 0; i < n; ++i) fine += piece(p + FT(i) * ds, ds);
      if(CGAL::abs(fine - coarse) <= FT(1e-4) * fine)
        return fine;
      coarse = fine;
    }
    return coarse;
  };
  // The unit-speed velocity at x, and g there; false where the field or the gradient fails.
  auto velocity = [&](const Coordinates& y, Coordinates& v, FT& g) {
    Coordinates x = y, grad;
    const bool reflected = across_pole(x);
    Matrix m;
    if(!field.interpolate(x, g, grad) || !tensor_in_chart(y, m))
      return false;
    if(reflected)
      grad[pole_axis] = -grad[pole_axis];  // back to the chart of y
    FT speed2;
    if(direction == Path_direction::CHARACTERISTIC) {
      v = -(m * grad);
      speed2 = -grad.dot(v);  // |v|^2 in the M^-1 norm: grad^T M grad
    } else {
      v = -grad;
      speed2 = grad.dot(m.inverse() * grad);
    }
    if(!(speed2 > FT(0)) || !std::isfinite(CGAL::to_double(speed2)))
      return false;
    v /= CGAL::sqrt(speed2);
    return true;
  };
  // The field's label at x: that of the reached stencil node with the largest weight.
  auto label_at = [&](const Coordinates& x) {
    Node_index nodes[16];
    FT w[16];
    Coordinates gw[16];
    const int k = d.interpolation_stencil(x, nodes, w, gw);
    std::int32_t best = -1;
    FT bw(-1);
    for(int i = 0; i < k; ++i)
      if(nodes[i] != Discretization::null_node && field.is_reached(nodes[i]) && w[i] > bw) {
        bw = w[i];
        best = field.label(nodes[i]);
      }
    return best;
  };
  // The nearest source (metric at x) within the finish radius, or -1.
  auto source_in_reach = [&](const Coordinates& x) {
    Matrix m;
    const bool have_m = tensor_at(x, m);
    Matrix mi = have_m ? Matrix(m.inverse()) : Matrix(Matrix::Identity());
    int best = -1;
    FT best_cost(0);
    for(std::size_t i = 0; i < src.size(); ++i) {
      const Coordinates s = difference(x, src[i]);
      if(cells(s) > finish_cells) continue;
      const FT c = s.dot(mi * s);
      if(best < 0 || c < best_cost) {
        best = int(i);
        best_cost = c;
      }
    }
    return best;
  };

  // ---------------------------------------------------------------- integration
  Coordinates x = target;
  FT g = res.g_target;
  *out++ = x;
  res.number_of_points = 1;
  auto emit = [&](const Coordinates& from, const Coordinates& to) {
    const Coordinates s = to - from;
    res.ag_length += segment_cost(from, s);
    res.coordinate_length += CGAL::sqrt(FT(s.squaredNorm()));
    ++res.number_of_steps;
    *out++ = to;
    ++res.number_of_points;
  };
  auto fail = [&](Path_status st, const std::string& why) {
    res.reached = false;
    res.status = st;
    res.reason = why + " at " + internal::path_point_to_string(x);
    res.label = label_at(x);
    return res;
  };

  // A path costs about g(target); far more means it circles (steepest descent in a strongly
  // anisotropic metric costs ~10% more, so a factor 4 plus a few cells of slack is safe).
  FT cell_cost(0);
  {
    Matrix m;
    if(tensor_at(target, m)) {
      const Matrix mi = m.inverse();
      for(int a = 0; a < D; ++a)
        cell_cost = (std::max)(cell_cost, d.spacing()[a] * CGAL::sqrt(mi(a, a)));
    }
  }
  const FT max_cost = FT(4) * res.g_target + FT(10) * cell_cost;
  // The discrete fallback (see the documentation): the node within `discrete_cells` cells of x
  // with g(n) < g that minimises g(n) + |n - x|, the cost taken with M frozen at x (the solver's
  // update of a node freezes M there: this is the stencil neighbour through which the solver
  // most likely reached x). False if there is none: x is then a true minimum of the field.
  const FT discrete_cells(2.5);
  FT max_spacing(0);
  for(int a = 0; a < D; ++a) max_spacing = (std::max)(max_spacing, d.spacing()[a]);
  auto discrete_step = [&](Coordinates& to, FT& g_to) {
    Matrix m;
    if(!tensor_at(x, m))
      return false;
    const Matrix mi = m.inverse();
    bool found = false;
    FT best(0);
    d.for_each_node_near(x, discrete_cells * max_spacing, [&](Node_index n, const Coordinates& dn) {
      if(!field.is_reached(n) || cells(dn) > discrete_cells || !(field.value(n) < g)) return;
      const FT c = field.value(n) + CGAL::sqrt((std::max)(FT(0), FT(dn.dot(mi * dn))));
      if(found && !(c < best)) return;
      Coordinates y = projection(Coordinates(x + dn)), yr = y, grad;
      FT gy;
      across_pole(yr);
      if(!d.contains(yr) || !field.interpolate(yr, gy, grad) || !(gy < g)) return;
      found = true;
      best = c;
      to = y;
      g_to = gy;
    });
    return found;
  };

  // Progress control: on the exact solution g decreases by one per unit of tau. Where the
  // interpolated field is inconsistent with the metric (a local minimum of g behind a barrier
  // that the solver's wide stencil jumped over) the flow crawls or stops: after
  // `max_poor_steps` steps in a row with a decrease below `poor_rate` times the step first
  // tried, or when no step decreases g at all, the path takes a discrete step.
  const FT poor_rate(0.1);
  const int max_poor_steps = 5;
  int poor_steps = 0;

  for(;;) {
    const int s = source_in_reach(x);
    if(s >= 0) {
      res.label = label_at(x);
      res.g_at_finish = g;
      const FT before = res.ag_length;
      emit(x, x + difference(x, src[std::size_t(s)]));
      res.finish_length = res.ag_length - before;
      res.source_index = s;
      res.reached = true;
      res.status = Path_status::REACHED_SOURCE;
      return res;
    }
    if(res.number_of_steps >= max_steps)
      return fail(Path_status::MAX_STEPS, "the cap of " + std::to_string(max_steps) + " steps was hit");
    if(res.ag_length > max_cost)
      return fail(Path_status::STALLED, "the path cost exceeds 4 g(target) without reaching a source");

    Coordinates k1, k2, k3, k4;
    FT gs;
    bool ok = false, valid = false;
    Coordinates xn;
    FT gn(0), dt(0), dt0(0);
    const bool have_velocity = velocity(x, k1, gs);
    if(have_velocity) {
      // At most `step_cells` cells, and not past the source (g decreases by ~1 per unit tau).
      dt = step_cells / (std::max)(cells(k1), FT(1e-300));
      if(g > FT(0)) dt = (std::min)(dt, g);
      dt0 = dt;
      // Every stage must stay within four times the step: at a barrier the speed changes by
      // orders of magnitude within a cell, and a stage evaluated on the fast side would throw the
      // step hundreds of cells away. (Unit-cost velocities differ in cells by the square root of
      // the tensor's condition number: 4 leaves smooth fields of anisotropy up to 16 untouched.)
      // A step must decrease g; otherwise it is halved.
      const FT stage_cells = FT(4) * step_cells;
      for(int attempt = 0; attempt < 12 && !ok; ++attempt, dt /= FT(2)) {
        Coordinates y = x + (dt / FT(2)) * k1;
        clamp_to_box(y);
        if(!velocity(y, k2, gs) || cells(dt * k2) > stage_cells) continue;
        y = x + (dt / FT(2)) * k2;
        clamp_to_box(y);
        if(!velocity(y, k3, gs) || cells(dt * k3) > stage_cells) continue;
        y = x + dt * k3;
        clamp_to_box(y);
        if(!velocity(y, k4, gs) || cells(dt * k4) > stage_cells) continue;
        xn = x + (dt / FT(6)) * (k1 + FT(2) * (k2 + k3) + k4);
        clamp_to_box(xn);
        xn = projection(xn);
        Coordinates grad, xr = xn;
        across_pole(xr);
        if(!d.contains(xr) || !field.interpolate(xr, gn, grad)) continue;
        valid = true;
        ok = gn < g;
        if(ok) break;
      }
    }
    // Measured against the step first tried: on a kink of the field that the flow cannot leave
    // (the edge of a local minimum) the accepted steps are halved many times and crawl along it.
    if(ok && g - gn < poor_rate * dt0) {
      if(++poor_steps > max_poor_steps) ok = false;
    } else if(ok) {
      poor_steps = 0;
    }
    if(!ok) {
      // The continuous flow is stuck (or crawls): one discrete step to a lower node.
      poor_steps = 0;
      if(!discrete_step(xn, gn)) {
        if(!have_velocity)
          return fail(Path_status::LEFT_FIELD, "the field or its gradient is not defined");
        if(!valid)
          return fail(Path_status::LEFT_FIELD, "the path leaves the domain or the reached region of the field");
        return fail(Path_status::STALLED, "the distance stopped decreasing far from every source");
      }
      ++res.number_of_discrete_steps;
    }
    emit(x, xn);
    x = xn;
    across_pole(x);
    g = gn;
  }
}

/*!
\ingroup PkgAnisotropicGeodesicPath

\brief Maps a path in the parameter domain of `surface` (as written by
`trace_anisotropic_geodesic_path()`) to 3D points `surface.point(u, v)`, written to `out`, and
returns the length of the 3D polyline.

Coordinates on periodic axes are first reduced into `[parameter_min, parameter_min + period)`,
so unwrapped paths are accepted. The 3D length is the sum of the chord lengths between
consecutive points: with steps of half a cell it is within `O(h^2)` of the curve's length.

\tparam Surface a model of `ParametricSurface_3`
\tparam InputIterator an input iterator over 2D coordinates `c` with `c[0] = u`, `c[1] = v`
\tparam OutputIterator an output iterator accepting `Surface::Point_3`
*/
template <class Surface, class InputIterator, class OutputIterator>
typename Surface::FT parametric_path_to_3d(const Surface& surface, InputIterator begin, InputIterator end,
                                           OutputIterator out)
{
  typedef typename Surface::FT FT;
  typedef typename Surface::Point_3 Point_3;
  FT length(0);
  bool first = true;
  Point_3 previous;
  for(; begin != end; ++begin) {
    FT uv[2] = {FT((*begin)[0]), FT((*begin)[1])};
    for(int a = 0; a < 2; ++a)
      if(surface.is_periodic(a)) {
        const FT per = surface.period(a), lo = surface.parameter_min(a);
        uv[a] -= per * FT(std::floor(CGAL::to_double((uv[a] - lo) / per)));
      }
    const Point_3 p = surface.point(uv[0], uv[1]);
    if(!first)
      length += CGAL::sqrt(CGAL::squared_distance(previous, p));
    previous = p;
    first = false;
    *out++ = p;
  }
  return length;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_TRACE_ANISOTROPIC_GEODESIC_PATH_H
