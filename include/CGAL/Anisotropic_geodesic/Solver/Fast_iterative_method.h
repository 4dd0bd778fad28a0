// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SOLVER_FAST_ITERATIVE_METHOD_H
#define CGAL_ANISOTROPIC_GEODESIC_SOLVER_FAST_ITERATIVE_METHOD_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fim_options.h>
#include <CGAL/Anisotropic_geodesic/Solver/Hopf_lax_update.h>

#include <CGAL/assertions.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSolver

\brief The Fast Iterative Method (Jeong and Whitaker 2008) for the anisotropic eikonal
equation `sqrt(grad g^T M grad g) = 1`, block variant, on any `FimDiscretization`.

The nodes are grouped in the discretization's blocks. Each iteration processes every active
block: a few alternating Gauss-Seidel sweeps of the local update over the block's nodes,
reading the nodes of other blocks as they were at the start of the iteration; a block whose
last sweep changed nothing is converged, and the blocks that depend on a changed node near its
border become active. The iteration ends when no block is active.

Because a block reads only its own values and the state at the start of the iteration, the
result is the same, bit for bit, whatever the number of threads; and since the local update is
monotone and values only decrease, the solve converges to the scheme's unique fixed point,
whatever the order, up to the tolerance.

Labels: every source carries a label (default 0). Each node keeps the distances of up to
`Fim_options::label_slots` labels, each computed from the neighbours' distances of the same
label only, so the label of a node (the one with the smallest distance, ties to the smaller label)
is the nearest source's as in separate solves: a generalised Voronoi diagram in one solve.

\tparam Discretization a model of `FimDiscretization`
\tparam TensorField a model of `TensorField`
\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag` (parallel with TBB)
\tparam LocalUpdate a model of `FimLocalUpdate`; the default is `Hopf_lax_update<Discretization, TensorField>`
*/
template <class Discretization, class TensorField,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag,
          class LocalUpdate = Hopf_lax_update<Discretization, TensorField>>
class Fast_iterative_method
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag is enabled but TBB is unavailable.");
#endif
  static constexpr bool parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;

public:
  /// \name Types
  /// @{
  /// The number type.
  typedef typename Discretization::FT FT;
  /// The node index.
  typedef typename Discretization::Node_index Node_index;
  /// The coordinates.
  typedef typename Discretization::Coordinates Coordinates;
  /// The local update.
  typedef LocalUpdate Local_update;
  /// The stencil of the local update.
  typedef typename Local_update::Stencil Stencil;
  /// The result type.
  typedef Distance_field<Discretization> Field;
  /// @}

  /*!
  Prepares a solver on `d` for tensor field `m` with stencil `s`: the tensors are evaluated
  and checked here (see `Hopf_lax_update`).
  \throws Invalid_input for a tensor that is not finite or not SPD, naming the node.
  */
  Fast_iterative_method(const Discretization& d, const TensorField& m,
                        const Stencil& s = Local_update::default_stencil())
    : d_(&d), update_(d, m, s)
  {}

  /// The local update (tensors and stencil).
  const Local_update& local_update() const { return update_; }

  /*!
  Adds a source at node `n` with label `label`: the node gets the value 0.
  \throws Invalid_input if `n` is not a node or `label` is negative.
  */
  void add_source_node(Node_index n, int label = 0)
  {
    if(!d_->is_node(n)) {
      std::ostringstream s;
      s << "source node " << n << " is not a node of the discretization";
      throw Invalid_input(s.str());
    }
    check_label(label);
    sources_.push_back(Source{true, n, Coordinates::Zero(), label});
  }

  /*!
  Adds a point source at `p` with label `label`. A point that coincides with a node (to 1e-9
  of a cell) is that node's source; otherwise the corners of its cell and the nodes within
  `Fim_options::initialization_radius` get the exact distance of the metric frozen at the
  node nearest to `p`.
  \throws Invalid_input if a coordinate of `p` is not finite, `p` is outside the domain, no
  node lies near it, or `label` is negative.
  */
  void add_source(const Coordinates& p, int label = 0)
  {
    check_label(label);
    for(int a = 0; a < Coordinates::RowsAtCompileTime; ++a)
      if(!std::isfinite(CGAL::to_double(p[a])))
        throw Invalid_input("source " + point_to_string(p) + " has a non-finite coordinate");
    if(!d_->contains(p))
      throw Invalid_input("source " + point_to_string(p) + " is outside the domain");
    bool any = false;
    d_->for_each_node_near(p, FT(0), [&](Node_index, const Coordinates&) { any = true; });
    if(!any)
      throw Invalid_input("source " + point_to_string(p) + " has no node of the discretization near it");
    sources_.push_back(Source{false, 0, p, label});
  }

  /// Removes all sources.
  void clear_sources() { sources_.clear(); }
  /// The number of sources.
  std::size_t number_of_sources() const { return sources_.size(); }

  /*!
  Solves from the sources added so far.
  \throws Invalid_input if there is no source or an option is invalid (tolerance negative or
  NaN, stop distance NaN or negative, label slots outside 0..4, sweeps below 1).
  */
  Field solve(const Fim_options<FT>& options = Fim_options<FT>()) const
  {
    check_options(options);
    const auto t0 = std::chrono::steady_clock::now();
    Run run(*this, options);
    run.initialize();
    run.iterate();
    Fim_statistics st = run.stats;
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return run.result(st);
  }

private:
  struct Source
  {
    bool is_node;
    Node_index node;
    Coordinates point;
    int label;
  };

  static void check_label(int label)
  {
    if(label < 0)
      throw Invalid_input("source label " + std::to_string(label) + " is negative");
  }

  static std::string point_to_string(const Coordinates& p)
  {
    std::ostringstream s;
    s.precision(17);
    s << "(";
    for(int a = 0; a < Coordinates::RowsAtCompileTime; ++a) s << (a ? ", " : "") << CGAL::to_double(p[a]);
    s << ")";
    return s.str();
  }

  void check_options(const Fim_options<FT>& o) const
  {
    if(sources_.empty())
      throw Invalid_input("Fast_iterative_method::solve: no source was added");
    if(!(o.tolerance >= FT(0)))
      throw Invalid_input("tolerance " + std::to_string(CGAL::to_double(o.tolerance)) + " must be >= 0");
    if(!(o.stop_distance >= FT(0)))
      throw Invalid_input("stop distance " + std::to_string(CGAL::to_double(o.stop_distance)) + " must be >= 0");
    if(o.label_slots < 0 || o.label_slots > 4)
      throw Invalid_input("label slots " + std::to_string(o.label_slots) + " must be in 0..4");
    if(o.max_block_sweeps < 1)
      throw Invalid_input("max block sweeps " + std::to_string(o.max_block_sweeps) + " must be >= 1");
    if(!(o.initialization_radius >= FT(0)) || !std::isfinite(CGAL::to_double(o.initialization_radius)))
      throw Invalid_input("initialization radius " + std::to_string(CGAL::to_double(o.initialization_radius)) +
                          " must be finite and >= 0");
    if(o.number_of_threads < 0)
      throw Invalid_input("number of threads " + std::to_string(o.number_of_threads) + " must be >= 0");
  }

  // One solve: the state arrays and the iteration.
  struct Run
  {
    enum : std::uint8_t { ABSENT = 0, FREE = 1, FROZEN = 2 };
    static constexpr int max_slots = 4;

    const Fast_iterative_method& fim;
    const Fim_options<FT>& opt;
    const Discretization& d;
    const Local_update& up;
    int K = 1;
    std::size_t slots = 0, nblocks = 0;
    static constexpr std::size_t bs = Discretization::block_size;
    std::vector<FT> cur_v, next_v;
    std::vector<std::int32_t> cur_l, next_l;
    std::vector<std::uint8_t> state;
    // dirty[n]: n must be updated (a neighbour changed); written only by n's block.
    // incoming[n]: set by other blocks during an iteration, merged into dirty afterwards.
    std::vector<std::uint8_t> dirty;
    std::unique_ptr<std::atomic<std::uint8_t>[]> incoming;
    std::unique_ptr<std::atomic<std::uint8_t>[]> mark;
    std::vector<std::uint32_t> active;
    Fim_statistics stats;
    const FT inf = std::numeric_limits<FT>::infinity();

    Run(const Fast_iterative_method& f, const Fim_options<FT>& o)
      : fim(f), opt(o), d(*f.d_), up(f.update_)
    {}

    void initialize()
    {
      std::vector<int> labels;
      for(const Source& s : fim.sources_) labels.push_back(s.label);
      std::sort(labels.begin(), labels.end());
      labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
      K = opt.label_slots > 0 ? opt.label_slots : (labels.size() > 1 ? 2 : 1);
      slots = d.number_of_slots();
      nblocks = d.number_of_blocks();
      cur_v.assign(slots * K, inf);
      cur_l.assign(slots * K, -1);
      state.assign(slots, ABSENT);
      for(std::size_t n = 0; n < slots; ++n)
        if(d.is_node(Node_index(n))) state[n] = FREE;
      dirty.assign(slots, 0);
      incoming.reset(new std::atomic<std::uint8_t>[slots]);
      for(std::size_t n = 0; n < slots; ++n) incoming[n].store(0, std::memory_order_relaxed);
      mark.reset(new std::atomic<std::uint8_t>[nblocks]);
      for(std::size_t b = 0; b < nblocks; ++b) mark[b].store(0, std::memory_order_relaxed);

      std::vector<Node_index> frozen;
      auto set_source_value = [&](Node_index n, FT value, int label) {
        if(value > opt.stop_distance) return;
        if(state[n] != FROZEN) {
          state[n] = FROZEN;
          frozen.push_back(n);
        }
        merge_slot(&cur_v[std::size_t(n) * K], &cur_l[std::size_t(n) * K], label, value);
      };
      for(const Source& s : fim.sources_) {
        if(s.is_node) {
          set_source_value(s.node, FT(0), s.label);
          continue;
        }
        // A point on a node is that node's source (unless a ball is asked for).
        Node_index nearest = Discretization::null_node;
        FT nearest_d = inf;
        d.for_each_node_near(s.point, FT(0), [&](Node_index n, const Coordinates& disp) {
          FT e = disp.norm();
          if(e < nearest_d) { nearest_d = e; nearest = n; }
        });
        CGAL_assertion(nearest != Discretization::null_node);
        FT cell = cell_size(nearest, s.point);
        if(nearest_d <= FT(1e-9) * cell && !(opt.initialization_radius > FT(0))) {
          set_source_value(nearest, FT(0), s.label);
          continue;
        }
        d.for_each_node_near(s.point, opt.initialization_radius, [&](Node_index n, const Coordinates& disp) {
          set_source_value(n, up.distance(nearest, disp), s.label);
        });
      }
      stats.nodes = d.number_of_nodes();
      stats.label_slots = K;
      next_v = cur_v;
      next_l = cur_l;
      Node_index ids[Local_update::max_vertices];
      for(Node_index n : frozen) {
        activate(std::uint32_t(Discretization::block_of(n)));
        const int nv = up.gather(n, ids);
        for(int i = 0; i < nv; ++i)
          if(ids[i] != Discretization::null_node) {
            activate(std::uint32_t(Discretization::block_of(ids[i])));
            if(state[ids[i]] == FREE) dirty[ids[i]] = 1;
          }
      }
      std::sort(active.begin(), active.end());
      for(std::uint32_t b : active) mark[b].store(0, std::memory_order_relaxed);
    }

    // The smallest distance from `n` to another node near `p`: a length scale for "on a node".
    FT cell_size(Node_index n, const Coordinates& p) const
    {
      FT s = inf;
      d.for_each_node_near(p, FT(0), [&](Node_index m, const Coordinates&) {
        if(m != n) s = (std::min)(s, (d.coordinates(m) - d.coordinates(n)).norm());
      });
      return s < inf ? s : FT(1);
    }

    void activate(std::uint32_t b)
    {
      if(mark[b].load(std::memory_order_relaxed) == 0 && mark[b].exchange(1) == 0) active.push_back(b);
    }

    // Inserts (label, value) into the sorted slot list, keeping per label the smaller value.
    // Returns the decrease of that label's value (infinity if the label is new), or 0 if unchanged.
    FT merge_slot(FT* v, std::int32_t* l, int label, FT value) const
    {
      int pos = -1, used = 0;
      for(int k = 0; k < K; ++k) {
        if(l[k] < 0) break;
        ++used;
        if(l[k] == label) pos = k;
      }
      FT change;
      if(pos >= 0) {
        if(!(value < v[pos])) return FT(0);
        change = v[pos] - value;
        v[pos] = value;
      } else {
        if(used == K) {
          if(!(value < v[K - 1] || (value == v[K - 1] && label < l[K - 1]))) return FT(0);
          pos = K - 1;
        } else {
          pos = used;
        }
        v[pos] = value;
        l[pos] = label;
        change = inf;
      }
      // Restore the order (value, then label) by moving the entry towards the front.
      while(pos > 0 && (v[pos] < v[pos - 1] || (v[pos] == v[pos - 1] && l[pos] < l[pos - 1]))) {
        std::swap(v[pos], v[pos - 1]);
        std::swap(l[pos], l[pos - 1]);
        --pos;
      }
      return change;
    }

    // Updates node n of block b; returns true if it changed by more than the tolerance.
    template <class Marker>
    bool update_node(Node_index n, std::size_t b, Marker& marker, std::size_t& pending)
    {
      Node_index ids[Local_update::max_vertices];
      FT vals[Local_update::max_vertices * max_slots];
      std::int32_t labs[Local_update::max_vertices * max_slots];
      const int nv = up.gather(n, ids);
      for(int i = 0; i < nv; ++i) {
        const Node_index id = ids[i];
        if(id == Discretization::null_node) {
          for(int k = 0; k < K; ++k) { vals[i * K + k] = inf; labs[i * K + k] = -1; }
          continue;
        }
        const bool own = Discretization::block_of(id) == b;
        const FT* sv = own ? &next_v[std::size_t(id) * K] : &cur_v[std::size_t(id) * K];
        const std::int32_t* sl = own ? &next_l[std::size_t(id) * K] : &cur_l[std::size_t(id) * K];
        for(int k = 0; k < K; ++k) { vals[i * K + k] = sv[k]; labs[i * K + k] = sl[k]; }
      }
      FT* mv = &next_v[std::size_t(n) * K];
      std::int32_t* ml = &next_l[std::size_t(n) * K];
      FT change(0);
      if(K == 1) {
        // Fast path: one label everywhere around n.
        std::int32_t lab = -1;
        bool mixed = false;
        for(int i = 0; i < nv; ++i)
          if(labs[i] >= 0) {
            if(lab < 0) lab = labs[i];
            else if(labs[i] != lab) { mixed = true; break; }
          }
        if(lab < 0) return false;
        if(!mixed) {
          FT c = up.evaluate(n, vals, mv[0]);
          if(c < mv[0] && c <= opt.stop_distance) change = merge_slot(mv, ml, lab, c);
        } else {
          change = update_labels(n, nv, vals, labs, mv, ml);
        }
      } else {
        change = update_labels(n, nv, vals, labs, mv, ml);
      }
      if(!(change > opt.tolerance)) return false;
      // The stencil is symmetric: the nodes that read n are its stencil vertices.
      for(int i = 0; i < nv; ++i) {
        const Node_index id = ids[i];
        if(id == Discretization::null_node || state[id] != FREE) continue;
        const std::size_t nb = Discretization::block_of(id);
        if(nb == b) {
          if(!dirty[id]) { dirty[id] = 1; ++pending; }
        } else {
          if(incoming[id].load(std::memory_order_relaxed) == 0) incoming[id].store(1, std::memory_order_relaxed);
          marker(std::uint32_t(nb));
        }
      }
      return true;
    }

    // The general update: one evaluation per label present around n, each from that label's
    // values only.
    FT update_labels(Node_index n, int nv, const FT* vals, const std::int32_t* labs, FT* mv,
                     std::int32_t* ml) const
    {
      std::int32_t seen[Local_update::max_vertices * max_slots];
      int ns = 0;
      for(int i = 0; i < nv * K; ++i)
        if(labs[i] >= 0 && std::find(seen, seen + ns, labs[i]) == seen + ns) seen[ns++] = labs[i];
      std::sort(seen, seen + ns);
      FT change(0);
      FT vv[Local_update::max_vertices];
      for(int s = 0; s < ns; ++s) {
        const std::int32_t lab = seen[s];
        for(int i = 0; i < nv; ++i) {
          vv[i] = inf;
          for(int k = 0; k < K; ++k)
            if(labs[i * K + k] == lab) { vv[i] = vals[i * K + k]; break; }
        }
        FT bestl = inf;
        int used = 0;
        bool present = false;
        for(int k = 0; k < K; ++k) {
          if(ml[k] < 0) break;
          ++used;
          if(ml[k] == lab) { bestl = mv[k]; present = true; }
        }
        if(!present && used == K) bestl = mv[K - 1];
        FT c = up.evaluate(n, vv, bestl);
        if(c < bestl && c <= opt.stop_distance) change = (std::max)(change, merge_slot(mv, ml, lab, c));
      }
      return change;
    }

    template <class Marker>
    void process_block(std::uint32_t b, Marker& marker, std::size_t& updates, bool& converged)
    {
      const std::size_t first = std::size_t(b) * bs;
      std::size_t pending = 0;
      for(std::size_t i = 0; i < bs; ++i) pending += dirty[first + i];
      for(int sweep = 0; sweep < opt.max_block_sweeps && pending > 0; ++sweep) {
        const bool forward = (sweep % 2) == 0;
        for(std::size_t i = 0; i < bs; ++i) {
          const Node_index n = Node_index(first + (forward ? i : bs - 1 - i));
          if(!dirty[n]) continue;
          dirty[n] = 0;
          --pending;
          ++updates;
          update_node(n, b, marker, pending);
        }
      }
      converged = (pending == 0);
    }

    void commit(std::uint32_t b)
    {
      const std::size_t first = std::size_t(b) * bs * K, count = bs * K;
      std::copy(next_v.begin() + first, next_v.begin() + first + count, cur_v.begin() + first);
      std::copy(next_l.begin() + first, next_l.begin() + first + count, cur_l.begin() + first);
    }

    void iterate()
    {
#ifdef CGAL_LINKED_WITH_TBB
      if constexpr(parallel) {
        const int nt = opt.number_of_threads > 0 ? opt.number_of_threads : tbb::task_arena::automatic;
        tbb::task_arena arena(nt);
        stats.threads = arena.max_concurrency();
        arena.execute([&] { iterate_impl(); });
        return;
      }
#endif
      stats.threads = 1;
      iterate_impl();
    }

    void iterate_impl()
    {
      std::vector<std::uint8_t> converged;
      std::vector<std::size_t> updates;
      while(!active.empty()) {
        if(stats.iterations >= opt.max_iterations) return;
        const std::size_t na = active.size();
        converged.assign(na, 0);
        updates.assign(na, 0);
        std::vector<std::uint32_t> next_active;
        auto run_one = [&](std::size_t i, std::vector<std::uint32_t>& out) {
          auto marker = [&](std::uint32_t nb) {
            if(mark[nb].load(std::memory_order_relaxed) == 0 && mark[nb].exchange(1) == 0) out.push_back(nb);
          };
          bool conv = false;
          process_block(active[i], marker, updates[i], conv);
          converged[i] = conv;
          if(!conv) marker(active[i]);
        };
#ifdef CGAL_LINKED_WITH_TBB
        if constexpr(parallel) {
          tbb::enumerable_thread_specific<std::vector<std::uint32_t>> lists;
          tbb::parallel_for(tbb::blocked_range<std::size_t>(0, na, 1), [&](const tbb::blocked_range<std::size_t>& r) {
            auto& out = lists.local();
            for(std::size_t i = r.begin(); i != r.end(); ++i) run_one(i, out);
          });
          tbb::parallel_for(tbb::blocked_range<std::size_t>(0, na, 1), [&](const tbb::blocked_range<std::size_t>& r) {
            for(std::size_t i = r.begin(); i != r.end(); ++i) commit(active[i]);
          });
          for(auto& l : lists) next_active.insert(next_active.end(), l.begin(), l.end());
        } else
#endif
        {
          for(std::size_t i = 0; i < na; ++i) run_one(i, next_active);
          for(std::size_t i = 0; i < na; ++i) commit(active[i]);
        }
        // Hand the flags other blocks raised to the blocks of the next iteration.
        auto merge_incoming = [&](std::uint32_t b) {
          const std::size_t first = std::size_t(b) * bs;
          for(std::size_t i = first; i < first + bs; ++i)
            if(incoming[i].load(std::memory_order_relaxed)) {
              incoming[i].store(0, std::memory_order_relaxed);
              dirty[i] = 1;
            }
        };
#ifdef CGAL_LINKED_WITH_TBB
        if constexpr(parallel) {
          tbb::parallel_for(tbb::blocked_range<std::size_t>(0, next_active.size(), 1),
                            [&](const tbb::blocked_range<std::size_t>& r) {
                              for(std::size_t i = r.begin(); i != r.end(); ++i) merge_incoming(next_active[i]);
                            });
        } else
#endif
        {
          for(std::uint32_t b : next_active) merge_incoming(b);
        }
        for(std::size_t i = 0; i < na; ++i) stats.node_updates += updates[i];
        stats.block_visits += na;
        ++stats.iterations;
        std::sort(next_active.begin(), next_active.end());
        for(std::uint32_t b : next_active) mark[b].store(0, std::memory_order_relaxed);
        active.swap(next_active);
        if(opt.progress) {
          Fim_progress p;
          p.iterations = stats.iterations;
          p.active_blocks = active.size();
          p.node_updates = stats.node_updates;
          if(!opt.progress(p)) return;
        }
      }
      stats.converged = true;
    }

    Field result(Fim_statistics st)
    {
      std::vector<FT> values(slots, inf);
      std::vector<std::int32_t> labels(slots, -1);
      std::size_t reached = 0;
      for(std::size_t n = 0; n < slots; ++n) {
        values[n] = cur_v[n * K];
        labels[n] = cur_l[n * K];
        if(values[n] < inf) ++reached;
      }
      st.reached_nodes = reached;
      return Field(d, std::move(values), std::move(labels), st);
    }
  };

  const Discretization* d_;
  Local_update update_;
  std::vector<Source> sources_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SOLVER_FAST_ITERATIVE_METHOD_H
