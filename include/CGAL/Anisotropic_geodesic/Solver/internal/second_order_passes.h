// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_SECOND_ORDER_PASSES_H
#define CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_SECOND_ORDER_PASSES_H

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// A point source for factoring: its position, label, the node nearest to it and the dual
// tensor N = M^-1 frozen there.
template <class FT, class Coordinates>
struct Factoring_source
{
  Coordinates point;
  int label = 0;
  std::uint32_t node = 0;
  Eigen::Matrix<FT, Coordinates::RowsAtCompileTime, Coordinates::RowsAtCompileTime> dual;
};

// The corrections of additive factoring at node n for the source s: with T0 the distance of
// the frozen metric from s and y_i the displacement of stencil vertex i,
//   shift1_i = -y_i . grad T0(x) - (T0(x) - T0(x + y_i))
//   shift2_i = -y_i . grad T0(x) - (3 T0(x) - 4 T0(x + y_i) + T0(x + 2 y_i)) / 2,
// the errors of the one-sided differences on T0 itself: adding them makes the scheme exact for
// T0 and leaves it to differentiate u - T0. False if x is the source (T0 has no gradient there).
template <class FT, class Coordinates, class Update>
bool factoring_shifts(const Update& so, std::uint32_t n, int nv, const Coordinates& d,
                      const Eigen::Matrix<FT, Coordinates::RowsAtCompileTime, Coordinates::RowsAtCompileTime>& N,
                      FT* shift1, FT* shift2)
{
  const Coordinates Nd = N * d;
  const FT t0 = CGAL::sqrt(FT(d.dot(Nd)));
  if(!(t0 > FT(0))) return false;
  const Coordinates grad = Nd / t0;
  for(int i = 0; i < nv; ++i) {
    const Coordinates y = so.vertex_displacement(n, i);
    const Coordinates d1 = d + y, d2 = d1 + y;
    const FT t1 = CGAL::sqrt(FT(d1.dot(N * d1))), t2 = CGAL::sqrt(FT(d2.dot(N * d2)));
    const FT exact = -FT(y.dot(grad));
    shift1[i] = exact - (t0 - t1);
    shift2[i] = exact - (FT(3) * t0 - FT(4) * t1 + t2) / FT(2);
  }
  return true;
}

// The second-order passes of `Fim_options::order` 2 over the solver's state `run` (the nested
// `Fast_iterative_method::Run`) after its first-order solve, with the second-order update `so`
// (`Selling_update`): Gauss-Seidel in the order of the first-order values, each slot of each node
// recomputed from its neighbours' values of the same label, until the largest change is at most
// the tolerance. Sources keep their values. Sequential: the result does not depend on threads.
template <class Run, class Update, class Source>
void second_order_passes(Run& run, const Update& so, const std::vector<Source>& sources)
{
  typedef typename Run::FT_type FT;
  typedef typename Run::Node_index_type Node_index;
  typedef typename Run::Coordinates_type Coordinates;
  const FT inf = std::numeric_limits<FT>::infinity();
  const int K = run.K;
  constexpr int mv = Update::max_vertices;
  std::vector<std::pair<FT, Node_index>> order;
  for(std::size_t n = 0; n < run.slots; ++n)
    if(run.state[n] != Run::ABSENT && run.cur_v[n * K] < inf) order.push_back({run.cur_v[n * K], Node_index(n)});
  std::sort(order.begin(), order.end());
  // The value of label `lab` at node m (+infinity if m is missing or has no slot for it).
  // (in the current values, or in the first-order ones).
  auto value_in = [&](const std::vector<FT>& vals, const std::vector<std::int32_t>& labs, Node_index m,
                      std::int32_t lab) -> FT {
    if(m == Run::Discretization_type::null_node) return inf;
    const std::size_t first = std::size_t(m) * K;
    if(run.single) return vals[first];
    for(int k = 0; k < K; ++k)
      if(labs[first + k] == lab) return vals[first + k];
    return inf;
  };
  auto value = [&](Node_index m, std::int32_t lab) { return value_in(run.cur_v, run.cur_l, m, lab); };
  // The first-order solution fixes which neighbours are upwind (see evaluate_second_order()).
  const std::vector<FT> first_v = run.cur_v;
  const std::vector<std::int32_t> first_l = run.cur_l;
  Node_index ids1[mv], ids2[mv];
  FT v1[mv], v2[mv], s1[mv], s2[mv];
  int pass = 0;
  FT change(0);
  for(; pass < run.opt.max_second_order_passes; ++pass) {
    change = FT(0);

    for(const auto& entry : order) {
      const Node_index n = entry.second;
      const int nv = so.gather(n, ids1);
      so.gather_second(n, ids2);
      const std::size_t first = std::size_t(n) * K;
      bool moved = false;
      for(int k = 0; k < K; ++k) {
        const std::int32_t lab = run.single ? std::int32_t(run.single_label) : run.cur_l[first + k];
        if(lab < 0 || !(run.cur_v[first + k] < inf)) break;
        if(run.state[n] == Run::FROZEN && run.is_frozen(n, lab)) continue;
        const FT here = value_in(first_v, first_l, n, lab);
        std::uint32_t upwind = 0;
        for(int i = 0; i < nv; ++i) {
          v1[i] = value(ids1[i], lab);
          v2[i] = value(ids2[i], lab);
          if(value_in(first_v, first_l, ids1[i], lab) < here) upwind |= std::uint32_t(1) << i;
        }
        // A pair with both sides present takes the smaller one, upwind or not (restricting it to
        // the first-order upwind side costs accuracy near the source, where the first-order
        // values are poor: 7% instead of 0.05% on the JSON's 3D tensor at 41^3); a pair with one
        // side only (at the border) takes it only if it is upwind in the first-order solution:
        // a downwind side would enter the sum through the corrections. (The passes converge
        // linearly, measured a factor 3 per pass next to the border on that case.)
        for(int i = 0; i < nv; ++i)
          if(ids1[i ^ 1] != Run::Discretization_type::null_node && ids1[i] != Run::Discretization_type::null_node)
            upwind |= std::uint32_t(1) << i;
        // Factoring by the source of this label nearest in its frozen metric.
        bool factored = false;
        if(!sources.empty()) {
          const Source* best = nullptr;
          FT best_t = inf;
          Coordinates best_d;
          for(const Source& s : sources) {
            if(s.label != lab) continue;
            const Coordinates dd = run.d.displacement(s.point, n);
            const FT t = FT(dd.dot(s.dual * dd));
            if(t < best_t) { best_t = t; best = &s; best_d = dd; }
          }
          if(best) factored = factoring_shifts<FT>(so, n, nv, best_d, best->dual, s1, s2);
        }
        const FT old = run.cur_v[first + k];
        const FT u = so.evaluate_second_order(n, v1, v2, factored ? s1 : nullptr, factored ? s2 : nullptr, upwind);
        if(!(u < inf)) continue;
        change = (std::max)(change, FT(CGAL::abs(u - old)));
        run.cur_v[first + k] = u;
        moved = true;
      }
      // Keep the slots sorted by value (then label).
      if(moved && K > 1)
        for(int k = 1; k < K && run.cur_l[first + k] >= 0; ++k)
          for(int j = k; j > 0; --j) {
            FT& a = run.cur_v[first + j - 1];
            FT& b = run.cur_v[first + j];
            std::int32_t& la = run.cur_l[first + j - 1];
            std::int32_t& lb = run.cur_l[first + j];
            if(b < a || (b == a && lb < la)) {
              std::swap(a, b);
              std::swap(la, lb);
            } else {
              break;
            }
          }
    }
    if(!(change > run.opt.second_order_tolerance)) {
      ++pass;
      break;
    }
  }
  run.stats.second_order_passes = pass;
  run.stats.second_order_change = CGAL::to_double(change);
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_SECOND_ORDER_PASSES_H
