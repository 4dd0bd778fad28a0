// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_GRID_PATH_TRACER_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_GRID_PATH_TRACER_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Path/Path_result.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_point_to_string.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_tensor_interpolation.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_tracer_skeleton.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/StdVector>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

struct Identity_path_projection
{
  template <class Coordinates>
  const Coordinates& operator()(const Coordinates& x) const { return x; }
};

// The options of `trace_anisotropic_geodesic_path()` (see its documentation).
template <class FT>
struct Grid_path_options
{
  Path_direction direction = Path_direction::CHARACTERISTIC;
  std::size_t max_steps = 0;
  FT step_cells = FT(0.5);    // the largest step, in cells along any axis
  FT finish_cells = FT(2);    // the radius of the straight finish, in cells
};

// The path tracer of `trace_anisotropic_geodesic_path()` on a `Regular_grid`: the characteristic
// (or steepest descent) integrated with RK4 from the target back to a source, discrete steps where
// the flow is stuck, and the straight finish (see the function's documentation). The geometry
// helpers are members; `trace()` is the loop.
template <class Discretization, class TensorField, class Projection>
class Grid_path_tracer
{
public:
  typedef typename Discretization::FT FT;
  typedef typename Discretization::Coordinates Coordinates;
  typedef typename Discretization::Node_index Node_index;
  static constexpr int D = Coordinates::RowsAtCompileTime;
  typedef Eigen::Matrix<FT, D, D> Matrix;
  typedef std::vector<Coordinates, Eigen::aligned_allocator<Coordinates>> Points;

  Grid_path_tracer(const Distance_field<Discretization>& field, const TensorField& metric, const Points& sources,
                   const Grid_path_options<FT>& options, const Projection& projection)
    : field_(field), d_(field.discretization()), tensor_at_(d_, metric), src_(sources), o_(options),
      projection_(projection), pole_axis_(d_.has_poles() ? d_.pole_axis() : -1)
  {
    for(int a = 0; a < D; ++a) max_spacing_ = (std::max)(max_spacing_, d_.spacing()[a]);
  }

  // Traces the path from `target` (checked by the caller; `g_target` is the field there).
  template <class OutputIterator>
  Path_result<FT> trace(const Coordinates& target, const FT& g_target, OutputIterator& out)
  {
    Path_tracer_skeleton<FT, Coordinates, OutputIterator> path(out, o_.max_steps);
    Coordinates x = target;
    FT g = g_target;
    path.start(target, g_target, cell_cost(target));
    auto emit = [&](const Coordinates& from, const Coordinates& to) {
      const Coordinates s = to - from;
      path.emit(to, segment_cost(from, s), CGAL::sqrt(FT(s.squaredNorm())));
    };
    auto label = [&] { return label_at(x); };
    int poor_steps = 0;
    for(;;) {
      const int s = source_in_reach(x);
      if(s >= 0)
        return path.finish(s, label_at(x), g, [&] { emit(x, x + d_.nearest_image(src_[std::size_t(s)] - x)); });
      if(path.stopped(x, label))
        return path.result();
      Coordinates xn;
      FT gn(0);
      const Step step = continuous_step(x, g, xn, gn, poor_steps);
      if(step != Step::accepted) {
        // The continuous flow is stuck (or crawls): one discrete step to a lower node.
        poor_steps = 0;
        if(!discrete_step(x, g, xn, gn)) {
          if(step == Step::no_velocity)
            return path.fail(Path_status::LEFT_FIELD, "the field or its gradient is not defined", x, label_at(x));
          if(step == Step::left_field)
            return path.fail(Path_status::LEFT_FIELD, "the path leaves the domain or the reached region of the field", x,
                             label_at(x));
          return path.fail(Path_status::STALLED, "the distance stopped decreasing far from every source", x, label_at(x));
        }
        ++path.result().number_of_discrete_steps;
      }
      emit(x, xn);
      x = xn;
      d_.reflect_across_pole(x);
      g = gn;
    }
  }

private:
  // The outcome of a continuous step: accepted; no velocity at x; every attempt left the domain
  // or the reached field; g did not decrease (or decreased too slowly for too long).
  enum class Step { accepted, no_velocity, left_field, not_decreasing };

  // The largest displacement along an axis, in cells.
  FT cells(const Coordinates& v) const
  {
    FT c(0);
    for(int a = 0; a < D; ++a) c = (std::max)(c, CGAL::abs(v[a]) / d_.spacing()[a]);
    return c;
  }

  // Clamps to the domain box on non-periodic axes (steps go across the poles: see
  // `Regular_grid::reflect_across_pole()`).
  void clamp_to_box(Coordinates& x) const
  {
    for(int a = 0; a < D; ++a)
      if(!d_.is_periodic(a)) {
        if(a == pole_axis_) continue;
        const FT lo = d_.origin()[a], hi = d_.origin()[a] + FT(d_.sizes()[a] - 1) * d_.spacing()[a];
        x[a] = (std::min)(hi, (std::max)(lo, x[a]));
      }
  }

  // M at y in the chart of y: on a grid with poles a step may cross a pole, and a point beyond
  // it is read at its reflection, whose polar components change sign (the Jacobian of the
  // reflection).
  bool tensor_in_chart(const Coordinates& y, Matrix& m) const
  {
    Coordinates x = y;
    const bool reflected = d_.reflect_across_pole(x);
    if(!tensor_at_(x, m))
      return false;
    if(reflected)
      for(int a = 0; a < D; ++a)
        if(a != pole_axis_) {
          m(a, pole_axis_) = -m(a, pole_axis_);
          m(pole_axis_, a) = -m(pole_axis_, a);
        }
    return true;
  }

  // The anisotropic cost of the straight segment from p to p + s (see `midpoint_segment_cost`;
  // for a constant M the first level is exact).
  FT segment_cost(const Coordinates& p, const Coordinates& s) const
  {
    auto piece = [&](const Coordinates& a, const Coordinates& ds) {
      Matrix m;
      if(!tensor_in_chart(a + ds / FT(2), m) && !tensor_in_chart(p, m))
        return FT(0);  // unreachable in practice: p itself was a valid point of the path
      return CGAL::sqrt((std::max)(FT(0), FT(ds.dot(m.inverse() * ds))));
    };
    return midpoint_segment_cost<FT>([&](int i, int n) {
      if(n == 1) return piece(p, s);
      const Coordinates ds = s / FT(n);
      return piece(p + FT(i) * ds, ds);
    });
  }

  // The unit-speed velocity at y, and g there; false where the field or the gradient fails.
  bool velocity(const Coordinates& y, Coordinates& v, FT& g) const
  {
    Coordinates x = y, grad;
    const bool reflected = d_.reflect_across_pole(x);
    Matrix m;
    if(!field_.interpolate(x, g, grad) || !tensor_in_chart(y, m))
      return false;
    if(reflected)
      grad[pole_axis_] = -grad[pole_axis_];  // back to the chart of y
    FT speed2;
    if(o_.direction == Path_direction::CHARACTERISTIC) {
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
  }

  // The field's label at x: that of the reached interpolation node with the largest weight.
  std::int32_t label_at(const Coordinates& x) const
  {
    Node_index nodes[16];
    FT w[16];
    Coordinates gw[16];
    const int k = d_.interpolation_stencil(x, nodes, w, gw);
    std::int32_t best = -1;
    FT bw(-1);
    for(int i = 0; i < k; ++i)
      if(nodes[i] != Discretization::null_node && field_.is_reached(nodes[i]) && w[i] > bw) {
        bw = w[i];
        best = field_.label(nodes[i]);
      }
    return best;
  }

  // The nearest source (metric at x) within the finish radius, or -1.
  int source_in_reach(const Coordinates& x) const
  {
    Matrix m;
    const bool have_m = tensor_at_(x, m);
    Matrix mi = have_m ? Matrix(m.inverse()) : Matrix(Matrix::Identity());
    int best = -1;
    FT best_cost(0);
    for(std::size_t i = 0; i < src_.size(); ++i) {
      const Coordinates s = d_.nearest_image(src_[i] - x);
      if(cells(s) > o_.finish_cells) continue;
      const FT c = s.dot(mi * s);
      if(best < 0 || c < best_cost) {
        best = int(i);
        best_cost = c;
      }
    }
    return best;
  }

  // The cost of the longest cell side at the target, in the metric there (0 where it is unknown).
  FT cell_cost(const Coordinates& target) const
  {
    FT c(0);
    Matrix m;
    if(tensor_at_(target, m)) {
      const Matrix mi = m.inverse();
      for(int a = 0; a < D; ++a) c = (std::max)(c, d_.spacing()[a] * CGAL::sqrt(mi(a, a)));
    }
    return c;
  }

  // One RK4 step from x (value g) to xn (value gn), at most `step_cells` cells and not past the
  // source (g decreases by ~1 per unit tau), halved while it fails. Progress control: on the
  // exact solution g decreases by one per unit of tau; where the interpolated field is
  // inconsistent with the metric (a local minimum of g behind a barrier that the solver's wide
  // stencil jumped over) the flow crawls or stops: after `max_poor_steps` steps in a row with a
  // decrease below `poor_rate` times the step first tried, the step is refused.
  Step continuous_step(const Coordinates& x, const FT& g, Coordinates& xn, FT& gn, int& poor_steps) const
  {
    const FT poor_rate(0.1);
    const int max_poor_steps = 5;
    Coordinates k1, k2, k3, k4;
    FT gs;
    bool ok = false, valid = false;
    FT dt(0), dt0(0);
    if(!velocity(x, k1, gs)) return Step::no_velocity;
    dt = o_.step_cells / (std::max)(cells(k1), FT(1e-300));
    if(g > FT(0)) dt = (std::min)(dt, g);
    dt0 = dt;
    // Every stage must stay within four times the step: at a barrier the speed changes by
    // orders of magnitude within a cell, and a stage evaluated on the fast side would throw the
    // step hundreds of cells away. (Unit-cost velocities differ in cells by the square root of
    // the tensor's condition number: 4 leaves smooth fields of anisotropy up to 16 untouched.)
    // A step must decrease g; otherwise it is halved.
    const FT stage_cells = FT(4) * o_.step_cells;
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
      xn = projection_(xn);
      Coordinates grad, xr = xn;
      d_.reflect_across_pole(xr);
      if(!d_.contains(xr) || !field_.interpolate(xr, gn, grad)) continue;
      valid = true;
      ok = gn < g;
      if(ok) break;
    }
    // Measured against the step first tried: on a kink of the field that the flow cannot leave
    // (the edge of a local minimum) the accepted steps are halved many times and crawl along it.
    if(ok && g - gn < poor_rate * dt0) {
      if(++poor_steps > max_poor_steps) ok = false;
    } else if(ok) {
      poor_steps = 0;
    }
    if(ok) return Step::accepted;
    return valid ? Step::not_decreasing : Step::left_field;
  }

  // The discrete fallback (see the documentation): the node within `discrete_cells` cells of x
  // with g(n) < g that minimises g(n) + |n - x|, the cost taken with M frozen at x (the solver's
  // update of a node freezes M there: this is the stencil neighbour through which the solver
  // most likely reached x). False if there is none: x is then a true minimum of the field.
  bool discrete_step(const Coordinates& x, const FT& g, Coordinates& to, FT& g_to) const
  {
    const FT discrete_cells(2.5);
    Matrix m;
    if(!tensor_at_(x, m))
      return false;
    const Matrix mi = m.inverse();
    bool found = false;
    FT best(0);
    d_.for_each_node_near(x, discrete_cells * max_spacing_, [&](Node_index n, const Coordinates& dn) {
      if(!field_.is_reached(n) || cells(dn) > discrete_cells || !(field_.value(n) < g)) return;
      const FT c = field_.value(n) + CGAL::sqrt((std::max)(FT(0), FT(dn.dot(mi * dn))));
      if(found && !(c < best)) return;
      Coordinates y = projection_(Coordinates(x + dn)), yr = y, grad;
      FT gy;
      d_.reflect_across_pole(yr);
      if(!d_.contains(yr) || !field_.interpolate(yr, gy, grad) || !(gy < g)) return;
      found = true;
      best = c;
      to = y;
      g_to = gy;
    });
    return found;
  }

  const Distance_field<Discretization>& field_;
  const Discretization& d_;
  const Path_tensor_interpolation<Discretization, TensorField> tensor_at_;
  const Points& src_;
  const Grid_path_options<FT> o_;
  const Projection& projection_;
  const int pole_axis_;
  FT max_spacing_ = FT(0);
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_GRID_PATH_TRACER_H
