// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_SECOND_ORDER_PASSES_H
#define CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_SECOND_ORDER_PASSES_H

#include <CGAL/Anisotropic_geodesic/internal/large_arrays.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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
  const FT tt = FT(d.dot(Nd));
  const FT t0 = CGAL::sqrt(tt);
  if(!(t0 > FT(0))) return false;
  for(int i = 0; i < nv; ++i) {
    const Coordinates y = so.vertex_displacement(n, i);
    // (d + k y)^T N (d + k y) = tt + 2 k y.Nd + k^2 y.Ny
    const FT yd = FT(y.dot(Nd)), yy = FT(y.dot(N * y));
    const FT t1 = CGAL::sqrt((std::max)(FT(0), tt + FT(2) * yd + yy));
    const FT t2 = CGAL::sqrt((std::max)(FT(0), tt + FT(4) * yd + FT(4) * yy));
    const FT exact = -yd / t0;  // -y . grad T0, grad T0 = N d / T0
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
// The vertices of a node taken by the second-order update: a pair with both sides present takes
// the smaller one, upwind or not (restricting it to the first-order upwind side costs accuracy near
// the source, where the first-order values are poor: 7% instead of 0.05% on the JSON's 3D tensor
// at 41^3); a pair with one side only (at the border) takes it only if it is upwind in the
// first-order solution (`first_upwind`): a downwind side would enter the sum through the
// corrections. (The passes converge linearly, measured a factor 3 per pass next to the border on
// that case.)
template <class Node_index>
std::uint32_t upwind_vertices(const Node_index* ids1, int nv, std::uint32_t first_upwind, Node_index null)
{
  std::uint32_t upwind = first_upwind;
  for(int i = 0; i < nv; ++i)
    if(ids1[i ^ 1] != null && ids1[i] != null) upwind |= std::uint32_t(1) << i;
  return upwind;
}

// The factoring shifts of node n for label `lab`: those of the source of that label nearest in its
// frozen metric. False if there is none (or n is on it).
template <class FT, class Run, class Update, class Source>
bool label_shifts(const Run& run, const Update& so, const std::vector<Source>& sources, typename Run::Node_index_type n,
                  int nv, std::int32_t lab, FT* s1, FT* s2)
{
  typedef typename Run::Coordinates_type Coordinates;
  const Source* best = nullptr;
  FT best_t = std::numeric_limits<FT>::infinity();
  Coordinates best_d;
  for(const Source& s : sources) {
    if(s.label != lab) continue;
    const Coordinates dd = run.d.displacement(s.point, n);
    const FT t = FT(dd.dot(s.dual * dd));
    if(t < best_t) {
      best_t = t;
      best = &s;
      best_d = dd;
    }
  }
  return best != nullptr && factoring_shifts<FT>(so, n, nv, best_d, best->dual, s1, s2);
}

// second_order_passes() with one label in one slot.
template <class Run, class Update, class Source, class Order>
void single_label_passes(Run& run, const Update& so, const std::vector<Source>& sources, const Order& order)
{
  typedef typename Run::FT_type FT;
  typedef typename Run::Node_index_type Node_index;
  constexpr int mv = Update::max_vertices;
  const Node_index null = Run::Discretization_type::null_node;
  const FT tol = run.opt.second_order_tolerance;
  std::vector<FT>& val = run.cur_v;  // (one slot more at infinity: read for missing vertices)
  const Node_index past = Node_index(run.slots);
  // Per entry: the node, its vertices (first and second neighbours), the mask of upwind
  // vertices, the factoring shifts (in single precision: they are corrections of about h^2 / r).
  struct Entry
  {
    Node_index node;
    std::uint32_t upwind;
    int nv;
  };
  std::vector<Entry> entries;
  std::vector<Node_index> ids;
  std::vector<float> shifts;
  const bool factoring = !sources.empty();
  entries.reserve(order.size());
  internal::resize_large(ids, order.size() * 2 * mv);
  if(factoring) internal::resize_large(shifts, order.size() * 2 * mv);
  {
    Node_index ids1[mv], ids2[mv];
    FT s1[mv], s2[mv];
    for(const auto& o : order) {
      const Node_index n = o.second;
      if(run.state[n] == Run::FROZEN) continue;  // a source keeps its value
      const int nv = so.gather(n, ids1);
      so.gather_second(n, ids2);
      std::uint32_t first_upwind = 0;
      for(int i = 0; i < nv; ++i)
        if(ids1[i] != null && val[ids1[i]] < o.first) first_upwind |= std::uint32_t(1) << i;
      const std::size_t e = entries.size();
      entries.push_back(Entry{n, upwind_vertices(ids1, nv, first_upwind, null), nv});
      for(int i = 0; i < nv; ++i) {
        ids[e * 2 * mv + i] = ids1[i] == null ? past : ids1[i];
        ids[e * 2 * mv + mv + i] = ids2[i] == null ? past : ids2[i];
      }
      if(factoring) {
        float* sh = &shifts[e * 2 * mv];
        if(label_shifts<FT>(run, so, sources, n, nv, std::int32_t(run.single_label), s1, s2)) {
          for(int i = 0; i < nv; ++i) {
            sh[i] = float(s1[i]);
            sh[mv + i] = float(s2[i]);
          }
        } else {
          std::fill(sh, sh + 2 * mv, 0.0f);
        }
      }
    }
  }
  // changed_at[m]: the time (pass * entries + position + 1) of the last change of m above the
  // tolerance; an entry is evaluated again only if an input changed after its last evaluation.
  const std::uint64_t ne = entries.size();
  std::vector<std::uint64_t> changed_at;
  internal::assign_large(changed_at, run.slots + 1, std::uint64_t(0));
  FT v1[mv], v2[mv], s1[mv], s2[mv];
  int pass = 0;
  FT change(0);
  std::size_t evaluations = 0;
  for(; pass < run.opt.max_second_order_passes; ++pass) {
    change = FT(0);
    for(std::uint64_t e = 0; e < ne; ++e) {
      const Entry& en = entries[e];
      const Node_index* id = &ids[e * 2 * mv];
      if(pass > 0) {
        const std::uint64_t last = std::uint64_t(pass - 1) * ne + e + 1;
        bool stale = false;
        for(int i = 0; i < en.nv && !stale; ++i) stale = changed_at[id[i]] > last || changed_at[id[mv + i]] > last;
        if(!stale) continue;
      }
      ++evaluations;
      for(int i = 0; i < en.nv; ++i) {
        v1[i] = val[id[i]];
        v2[i] = val[id[mv + i]];
      }
      FT u;
      if(factoring) {
        const float* sh = &shifts[e * 2 * mv];
        for(int i = 0; i < en.nv; ++i) {
          s1[i] = FT(sh[i]);
          s2[i] = FT(sh[mv + i]);
        }
        u = so.evaluate_second_order(en.node, v1, v2, s1, s2, en.upwind);
      } else {
        u = so.evaluate_second_order(en.node, v1, v2, nullptr, nullptr, en.upwind);
      }
      if(!(u < std::numeric_limits<FT>::infinity())) continue;
      const FT d = CGAL::abs(u - val[en.node]);
      val[en.node] = u;
      if(d > tol) changed_at[en.node] = std::uint64_t(pass) * ne + e + 1;
      change = (std::max)(change, d);
    }
    if(!(change > tol)) {
      ++pass;
      break;
    }
  }
  run.stats.second_order_passes = pass;
  run.stats.second_order_change = CGAL::to_double(change);
  run.stats.node_updates += evaluations;
}

template <class Run, class Update, class Source>
void second_order_passes(Run& run, const Update& so, const std::vector<Source>& sources)
{
  typedef typename Run::FT_type FT;
  typedef typename Run::Node_index_type Node_index;
  const FT inf = std::numeric_limits<FT>::infinity();
  const int K = run.K;
  constexpr int mv = Update::max_vertices;
  // The nodes in the order of their first-order values (sorted as 64-bit keys: the value rounded
  // to single precision, whose bits order like the values since they are >= 0, then the node; a
  // third of the time of sorting pairs).
  std::vector<std::uint64_t> keys;
  keys.reserve(run.d.number_of_nodes());
  for(std::size_t n = 0; n < run.slots; ++n)
    if(run.state[n] != Run::ABSENT && run.cur_v[n * K] < inf) {
      const float f = float(CGAL::to_double(run.cur_v[n * K]));
      std::uint32_t bits;
      std::memcpy(&bits, &f, sizeof bits);
      keys.push_back((std::uint64_t(bits) << 32) | std::uint64_t(n));
    }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<FT, Node_index>> order(keys.size());
  for(std::size_t i = 0; i < keys.size(); ++i) {
    const Node_index n = Node_index(keys[i] & 0xffffffffu);
    order[i] = {run.cur_v[std::size_t(n) * K], n};
  }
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
  // One label in one slot (the common case): the stencils, upwind masks and factoring shifts do
  // not change from pass to pass, so they are computed once (measured on 1001^2 nodes, 2D: a pass
  // 0.4 s without, ...), and a node is evaluated again only if one of its inputs changed by more
  // than the tolerance since its last evaluation.
  if(run.single) {
    single_label_passes(run, so, sources, order);
    return;
  }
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
        std::uint32_t first_upwind = 0;
        for(int i = 0; i < nv; ++i) {
          v1[i] = value(ids1[i], lab);
          v2[i] = value(ids2[i], lab);
          if(value_in(first_v, first_l, ids1[i], lab) < here) first_upwind |= std::uint32_t(1) << i;
        }
        const std::uint32_t upwind = upwind_vertices(ids1, nv, first_upwind, Run::Discretization_type::null_node);
        const bool factored = !sources.empty() && label_shifts<FT>(run, so, sources, n, nv, lab, s1, s2);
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
