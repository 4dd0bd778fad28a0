// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SOLVER_FAST_ITERATIVE_METHOD_H
#define CGAL_ANISOTROPIC_GEODESIC_SOLVER_FAST_ITERATIVE_METHOD_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fim_options.h>
#include <CGAL/Anisotropic_geodesic/Solver/internal/second_order_passes.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/large_arrays.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>
#include <CGAL/Anisotropic_geodesic/internal/parallel_for.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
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

The nodes are grouped in the discretization's blocks and the active list is a list of blocks.
As in the original method, a node stays active while its value keeps changing; only when it
converges (its change is at most the tolerance) are its dependents checked: evaluated once, and
made active if they improve. Each iteration processes every active block with one pass over its
working nodes (two, forward then backward, on 2D grids with a front window:
`Fim_options::max_block_sweeps`), reading the nodes of other blocks as they were at the start of
the iteration; messages to other blocks are delivered after it. With a front width
(`Fim_options::front_width`) a node far above the smallest active value is still updated but
waits to converge until the front comes near. The iteration ends when no node is active.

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
  and checked here (see `Hopf_lax_update`), by several threads with a parallel `ConcurrencyTag`
  if the local update takes the tag as a fourth constructor argument.
  \throws Invalid_input for a tensor that is not finite or not SPD, naming the node.
  */
  Fast_iterative_method(const Discretization& d, const TensorField& m,
                        const Stencil& s = Local_update::default_stencil())
    : d_(&d), update_(make_local_update(d, m, s))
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
      throw Invalid_input(internal::error_message("source node ", n, " is not a node of the discretization"));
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
  NaN, stop distance NaN or negative, label slots outside 0..4, block sweeps 0).
  */
  Field solve(const Fim_options<FT>& options = Fim_options<FT>()) const
  {
    check_options(options);
    const auto t0 = std::chrono::steady_clock::now();
    Run run(*this, options);
    run.initialize();
    run.iterate();
    if(options.order == 2 && run.stats.converged) run.refine_second_order();
    Fim_statistics st = run.stats;
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return run.result(st);
  }

  /// \cond SKIP_IN_MANUAL
private:
  // A local update that accepts the concurrency tag prepares its tensors with it (the concept
  // requires only the three-argument constructor).
  static Local_update make_local_update(const Discretization& d, const TensorField& m, const Stencil& s)
  {
    if constexpr(std::is_constructible<Local_update, const Discretization&, const TensorField&, const Stencil&,
                                       ConcurrencyTag>::value)
      return Local_update(d, m, s, ConcurrencyTag());
    else
      return Local_update(d, m, s);
  }

  // The optional members of the concepts (see internal/optional_members.h): the tensor field's
  // default front width, the discretization's default passes per block visit, the update's lists
  // of dependents (adaptive stencils, which are not symmetric) and its second-order mode.
  static double default_front_width()
  {
    if constexpr(internal::has_member<internal::optional_member::default_front_width, TensorField>)
      return double(TensorField::default_front_width);
    else
      return std::numeric_limits<double>::infinity();
  }
  static int default_block_sweeps()
  {
    if constexpr(internal::has_member<internal::optional_member::default_block_sweeps, Discretization>)
      return int(Discretization::default_block_sweeps);
    else
      return 1;
  }
  static constexpr bool update_has_dependents =
      internal::has_member<internal::optional_member::lists_dependents, Local_update>;
  static constexpr bool update_has_second_order_mode =
      internal::has_member<internal::optional_member::second_order_update, Local_update>;

  bool update_lists_dependents() const
  {
    if constexpr(update_has_dependents) return update_.lists_dependents();
    else return false;
  }

  bool update_has_second_order() const
  {
    if constexpr(update_has_second_order_mode) return update_.second_order_update() != nullptr;
    else return false;
  }

  // The front window of `Fim_options::front_width`, in distance units.
  FT front_window(const Fim_options<FT>& o) const
  {
    const FT w = o.front_width < FT(0) ? FT(default_front_width()) : o.front_width;
    return w < std::numeric_limits<FT>::infinity() ? w * FT(update_.max_step_cost()) : w;
  }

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

  static std::string point_to_string(const Coordinates& p) { return internal::point_to_string(p); }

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
    if(o.max_block_sweeps == 0)
      throw Invalid_input("max block sweeps 0: give at least 1, or a negative value for the discretization's default");
    if(!(o.initialization_radius >= FT(0)) || !std::isfinite(CGAL::to_double(o.initialization_radius)))
      throw Invalid_input("initialization radius " + std::to_string(CGAL::to_double(o.initialization_radius)) +
                          " must be finite and >= 0");
    if(std::isnan(CGAL::to_double(o.front_width)))
      throw Invalid_input("front width is NaN");
    if(o.order != 1 && o.order != 2)
      throw Invalid_input("order " + std::to_string(o.order) + " must be 1 or 2");
    if(o.order == 2 && !update_has_second_order())
      throw Invalid_input("order 2 needs the Selling stencil (selling_stencil(), --stencil selling)");
    if(o.number_of_threads < 0)
      throw Invalid_input("number of threads " + std::to_string(o.number_of_threads) + " must be >= 0");
    if(o.region != nullptr && o.region->size() != d_->number_of_slots())
      throw Invalid_input("region of " + std::to_string(o.region->size()) + " entries; the discretization has " +
                          std::to_string(d_->number_of_slots()) + " slots");
  }

  // One solve: the state arrays and the iteration.
  //
  // Per node: the values and labels of up to K labels (sorted), a bit mask `dirty` of the stencil
  // vertices whose values changed since the node was last evaluated (the next evaluation only
  // looks at the simplices that contain them, which is exact because values only decrease), and
  // flags. As in the Fast Iterative Method, a node is ACTIVE while its value keeps changing; when
  // it converges (its change is at most the tolerance) and it changed since it last told its
  // dependents, those dependents are CHECKed: evaluated once, and activated if they improve.
  // Propagating only converged values keeps early, poor values from flooding the domain.
  //
  // Blocks: an iteration processes the active blocks in parallel. A block writes only its own
  // nodes (in next_*), reads other blocks from cur_* (their state at the start of the iteration),
  // and leaves messages for other blocks in atomic words that are merged after the iteration.
  // Each block's work thus depends only on the state at the start of the iteration: the result
  // is the same for any number of threads.
  struct Run
  {
    typedef typename Fast_iterative_method::FT FT_type;
    typedef typename Fast_iterative_method::Node_index Node_index_type;
    typedef typename Fast_iterative_method::Coordinates Coordinates_type;
    typedef Discretization Discretization_type;
    enum : std::uint8_t { ABSENT = 0, FREE = 1, FROZEN = 2 };
    enum : std::uint8_t { ACTIVE = 1, CHECK = 2, PENDING = 4 };
    static constexpr int max_slots = 4;
    static constexpr std::size_t bs = Discretization::block_size;

    const Fast_iterative_method& fim;
    const Fim_options<FT>& opt;
    const Discretization& d;
    const Local_update& up;
    int K = 1;
    bool single = false;  // one label and one slot: labels are not stored during the solve
    int single_label = 0;
    std::size_t slots = 0, nblocks = 0;
    std::vector<FT> cur_v, next_v;
    std::vector<std::int32_t> cur_l, next_l;
    static constexpr std::size_t words = (bs + 63) / 64;
    std::vector<std::uint8_t> state, flags;
    std::vector<std::uint32_t> dirty;
    std::vector<std::uint64_t> work;  // per block, one bit per node that is ACTIVE or CHECK
    std::unique_ptr<std::atomic<std::uint8_t>[]> mark;  // block listed for the next iteration

    // What one block visit leaves for the serial phase after the iteration: the nodes it
    // changed (to commit), its messages to nodes of other blocks, the blocks to list.
    struct Message
    {
      Node_index node;
      std::uint32_t dirty_bits;
      bool check;
    };
    // (Aligned: the visits of two threads share no cache line; `updates` is written at every node.)
    struct alignas(64) Visit
    {
      std::vector<Node_index> changed;
      std::vector<Message> messages;
      std::vector<std::uint32_t> blocks;
      std::size_t updates = 0;
      FT min_active = std::numeric_limits<FT>::infinity();  // over the block's waiting active nodes
    };
    std::vector<std::uint32_t> active;
    std::vector<std::pair<Node_index, int>> frozen_entries;  // (node, label) of source values, sorted
    Fim_statistics stats;
    const FT inf = std::numeric_limits<FT>::infinity();
    // Values are computed up to `cutoff`, a little beyond the stop distance: through non-causal
    // simplices a node below the stop distance can depend on neighbours above it. Nodes beyond
    // the stop distance are reported unreached at the end.
    FT cutoff;
    // The front window (`Fim_options::front_width` times the largest step cost) and the value
    // above which active nodes wait in this iteration: the smallest value of an active node at
    // the end of the previous one, plus the window. Both are infinite without a window.
    FT window, threshold = std::numeric_limits<FT>::infinity();
    // Passes per block visit: `Fim_options::max_block_sweeps`, or by default the discretization's
    // default with a front window and one pass without.
    int sweeps = 1;
    // Whether the dependents of a node come from the local update (adaptive stencils) rather than
    // from its own stencil vertices (symmetric stencils).
    bool reverse = false;

    Run(const Fast_iterative_method& f, const Fim_options<FT>& o)
      : fim(f), opt(o), d(*f.d_), up(f.update_),
        cutoff(o.stop_distance < std::numeric_limits<FT>::infinity()
                   ? o.stop_distance + FT(2 * f.update_.max_step_cost())
                   : o.stop_distance),
        window(f.front_window(o)), reverse(f.update_lists_dependents())
    {}

    template <class T>
    static void zero_atomics(std::unique_ptr<std::atomic<T>[]>& a, std::size_t n)
    {
      a.reset(new std::atomic<T>[n]);
      for(std::size_t i = 0; i < n; ++i) a[i].store(0, std::memory_order_relaxed);
    }

    void initialize()
    {
      std::vector<int> labels;
      for(const Source& s : fim.sources_) labels.push_back(s.label);
      std::sort(labels.begin(), labels.end());
      labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
      K = opt.label_slots > 0 ? opt.label_slots : (labels.size() > 1 ? 2 : 1);
      // With several slots a node's slots follow the fronts of different labels, and the window
      // (on its smallest value) would hold back the fronts of the others: it is not used then.
      // (Measured: the 4-slot Voronoi solve of a 200^2 torus segmentation took 456,504
      // iterations with it, against 264 without.)
      if(K > 1) window = inf;
      // Without a window further passes run ahead of the front (torus, curvature metric, 1000^2:
      // 3.8 updates per node with one pass, 18 with two).
      sweeps = opt.max_block_sweeps > 0 ? opt.max_block_sweeps
                                        : (window < inf ? default_block_sweeps() : 1);
      slots = d.number_of_slots();
      nblocks = d.number_of_blocks();
      single = (K == 1 && labels.size() == 1);
      single_label = labels.front();
      // (Large arrays, written at once: in huge pages where the system gives them, see large_arrays.h.)
      // (One slot more, at infinity: read for missing stencil vertices.)
      internal::assign_large(cur_v, slots * K + K, inf);
      if(!single) internal::assign_large(cur_l, slots * K, std::int32_t(-1));
      internal::assign_large(state, slots, std::uint8_t(ABSENT));
      const std::uint8_t* region = opt.region ? opt.region->data() : nullptr;
      for(std::size_t n = 0; n < slots; ++n)
        if(d.is_node(Node_index(n)) && (region == nullptr || region[n] != 0)) state[n] = FREE;
      internal::assign_large(flags, slots, std::uint8_t(0));
      internal::assign_large(dirty, slots, std::uint32_t(0));
      work.assign(nblocks * words, 0);
      zero_atomics(mark, nblocks);

      std::vector<Node_index> frozen;
      auto set_source_value = [&](Node_index n, FT value, int label) {
        if(value > cutoff || state[n] == ABSENT) return;  // (ABSENT: outside `Fim_options::region`)
        if(state[n] != FROZEN) {
          state[n] = FROZEN;
          frozen.push_back(n);
        }
        frozen_entries.push_back({n, label});
        if(single) cur_v[n] = (std::min)(cur_v[n], value);
        else merge_slot(&cur_v[std::size_t(n) * K], &cur_l[std::size_t(n) * K], label, value);
      };
      for(const Source& s : fim.sources_) {
        if(s.is_node) {
          set_source_value(s.node, FT(0), s.label);
          continue;
        }
        Node_index nearest = Discretization::null_node;
        FT nearest_d = inf;
        d.for_each_node_near(s.point, FT(0), [&](Node_index n, const Coordinates& disp) {
          FT e = disp.norm();
          if(e < nearest_d) { nearest_d = e; nearest = n; }
        });
        CGAL_assertion(nearest != Discretization::null_node);
        // A point on a node is that node's source (unless a ball is asked for).
        if(nearest_d <= FT(1e-9) * cell_size(nearest, s.point) && !(opt.initialization_radius > FT(0))) {
          set_source_value(nearest, FT(0), s.label);
          continue;
        }
        d.for_each_node_near(s.point, opt.initialization_radius, [&](Node_index n, const Coordinates& disp) {
          set_source_value(n, up.distance(nearest, disp), s.label);
        });
      }
      std::sort(frozen_entries.begin(), frozen_entries.end());
      stats.nodes = d.number_of_nodes();
      stats.label_slots = K;
      next_v = internal::copy_large(cur_v);
      next_l = internal::copy_large(cur_l);
      Node_index ids[Local_update::max_vertices];
      for(Node_index n : frozen) {
        if(reverse) {
          for_each_dependent(n, [&](Node_index m, int back) {
            if(!updatable(m)) return;
            dirty[m] |= std::uint32_t(1) << back;
            set_flags(m, flags[m] | CHECK);
            list_block(std::uint32_t(Discretization::block_of(m)), active);
          });
          continue;
        }
        const int nv = up.gather(n, ids);
        for(int i = 0; i < nv; ++i) {
          const Node_index m = ids[i];
          if(m == Discretization::null_node || !updatable(m)) continue;
          dirty[m] |= std::uint32_t(1) << up.reverse_index(n, i);
          set_flags(m, flags[m] | CHECK);
          list_block(std::uint32_t(Discretization::block_of(m)), active);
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

    // A source node keeps its source's value, but with several labels its other labels are
    // computed as at any node (it must not block the other sources' fronts).
    bool updatable(Node_index m) const { return state[m] == FREE || (!single && state[m] == FROZEN); }

    bool is_frozen(Node_index n, std::int32_t label) const
    {
      return state[n] == FROZEN &&
             std::binary_search(frozen_entries.begin(), frozen_entries.end(), std::make_pair(n, int(label)));
    }

    void set_flags(Node_index n, std::uint8_t f)
    {
      flags[n] = f;
      const std::size_t w = std::size_t(n) / 64;
      const std::uint64_t bit = std::uint64_t(1) << (n % 64);
      if(f & (ACTIVE | CHECK)) work[w] |= bit;
      else work[w] &= ~bit;
    }

    void list_block(std::uint32_t b, std::vector<std::uint32_t>& out)
    {
      if(mark[b].load(std::memory_order_relaxed) == 0 && mark[b].exchange(1) == 0) out.push_back(b);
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

    // The labels whose values decreased at a node in one update, with their new values.
    struct Label_changes
    {
      int size = 0;
      std::int32_t label[max_slots];
      FT value[max_slots];
      void add(std::int32_t l, FT v)
      {
        label[size] = l;
        value[size] = v;
        ++size;
      }
    };

    // Whether the stencil vertex i, whose K slots are vals[i K ..] and labs[i K ..], can take one of
    // the changed labels through a causal simplex: where it has the label, only below its value
    // there; where it has not, only below its last slot (infinity if it has a free slot).
    bool may_take(int i, const Label_changes& ch, const FT* vals, const std::int32_t* labs) const
    {
      return may_take_at(vals + i * K, labs + i * K, ch);
    }

    // The same for a node whose K slots are vals[0 ..] and labs[0 ..].
    bool may_take_at(const FT* vals, const std::int32_t* labs, const Label_changes& ch) const
    {
      for(int c = 0; c < ch.size; ++c) {
        FT here = vals[K - 1];
        bool has = false;
        for(int k = 0; k < K && !has; ++k)
          if(labs[k] == ch.label[c]) {
            here = vals[k];
            has = true;
          }
        // (Not above, when new: merge_slot() breaks ties by label.)
        if(has ? ch.value[c] < here : !(ch.value[c] > here)) return true;
      }
      return false;
    }

    // Evaluates node n of block b from the simplices touching the vertices in `changed`. On a
    // decrease, records the changed vertex in the dirty masks of the dependents that may
    // improve. Returns the decrease (0 if none; infinity if a label is new at n).
    FT update_node(Node_index n, std::size_t b, std::uint32_t changed, const Node_index* ids, int nv, Visit& visit)
    {
      FT vals[Local_update::max_vertices * max_slots];
      std::int32_t labs[Local_update::max_vertices * max_slots];
      FT* mv = &next_v[std::size_t(n) * K];
      FT change(0);
      Label_changes ch;
      if(single) {
        // One source label, one slot: no labels to read or compare.
        // Without a branch: a missing vertex reads the slot past the last (infinity in both
        // arrays), a vertex of another block reads cur_v.
        const FT* const own = next_v.data();
        const FT* const other = cur_v.data();
        const Node_index past = Node_index(slots);
        for(int i = 0; i < nv; ++i) {
          const Node_index id = ids[i] == Discretization::null_node ? past : ids[i];
          const FT* src = Discretization::block_of(id) == b ? own : other;
          vals[i] = src[id];
        }
        const FT c = up.evaluate(n, vals, mv[0], changed);
        if(!(c < mv[0] && c <= cutoff)) return FT(0);
        change = mv[0] - c;
        mv[0] = c;
      } else {
        change = update_general(n, b, nv, ids, vals, labs, changed, ch);
      }
      if(!(change > FT(0))) return FT(0);
      visit.changed.push_back(n);
      if(reverse) {
        mark_dependents(n, b, mv[0], ch, visit);
        return change;
      }
      // The stencil is symmetric: the nodes that read n are its stencil vertices. Those whose
      // value is already below n's can only improve through a non-causal simplex. (Their values
      // are still those read into `vals`: only n changed since.) With labels the same holds per
      // changed label (`may_take()`); the unchanged labels of n are no reason to revisit them.
      const FT vn = mv[0];
      for(int i = 0; i < nv; ++i) {
        const Node_index m = ids[i];
        if(m == Discretization::null_node || !updatable(m)) continue;
        const std::size_t nb = Discretization::block_of(m);
        const int back = up.reverse_index(n, i);
        const bool causal_gain = single ? vn < vals[i] : may_take(i, ch, vals, labs);
        if(!causal_gain && !up.may_depend_downwind(m, back)) continue;
        const std::uint32_t bit = std::uint32_t(1) << back;
        if(nb == b)
          dirty[m] |= bit;
        else
          visit.messages.push_back(Message{m, bit, false});
      }
      return change;
    }

    // update_node() for a local update that lists the dependents: the same rule, with the values
    // of each dependent read where its block reads them.
    void mark_dependents(Node_index n, std::size_t b, FT vn, const Label_changes& ch, Visit& visit)
    {
      for_each_dependent(n, [&](Node_index m, int back) {
        if(!updatable(m)) return;
        const std::size_t nb = Discretization::block_of(m);
        const bool own = nb == b;
        const std::size_t first = std::size_t(m) * K;
        const bool causal_gain = single ? vn < (own ? next_v : cur_v)[first]
                                        : may_take_at(&(own ? next_v : cur_v)[first], &(own ? next_l : cur_l)[first], ch);
        if(!causal_gain && !up.may_depend_downwind(m, back)) return;
        const std::uint32_t bit = std::uint32_t(1) << back;
        if(own)
          dirty[m] |= bit;
        else
          visit.messages.push_back(Message{m, bit, false});
      });
    }

    template <class F>
    void for_each_dependent(Node_index n, const F& f) const
    {
      if constexpr(update_has_dependents) up.for_each_dependent(n, f);
      else { (void)n; (void)f; }
    }

    // Order 2: passes of the second-order update after the first-order solve.
    void refine_second_order()
    {
      if constexpr(update_has_second_order_mode) {
        std::vector<internal::Factoring_source<FT, Coordinates>> sources;
        std::vector<std::pair<Node_index, FT>> reinit;
        if(opt.source_factoring)
          for(const Source& s : fim.sources_) {
            internal::Factoring_source<FT, Coordinates> f;
            f.label = s.label;
            if(s.is_node) {
              f.point = d.coordinates(s.node);
              f.node = s.node;
              f.dual = up.second_order_update()->dual_tensor(f.node);
            } else {
              // The metric at the source point, interpolated from the corners of its cell: frozen
              // at the nearest node instead, its O(h) error leaves a cone of slope O(h) in u - T0
              // (measured: the error of order 2 stalls at 1e-5 on the linear-speed metric).
              f.point = s.point;
              constexpr int corners = 1 << Coordinates::RowsAtCompileTime;
              Node_index nodes[corners];
              FT w[corners];
              Coordinates gw[corners];
              const int nc = d.interpolation_stencil(s.point, nodes, w, gw);
              FT sum(0), best(-1);
              f.dual.setZero();
              for(int c = 0; c < nc; ++c) {
                if(nodes[c] == Discretization::null_node || !(w[c] > FT(0))) continue;
                f.dual += w[c] * up.second_order_update()->dual_tensor(nodes[c]);
                sum += w[c];
                if(w[c] > best) { best = w[c]; f.node = nodes[c]; }
              }
              if(!(sum > FT(0))) continue;
              f.dual /= sum;
              // The nodes it initialised get the distance of that metric too (O(h^3) instead of
              // O(h^2) next to the source: the error of order 2 stalled there, 9e-6 at h = 0.0025
              // on the linear-speed metric of the tests). One label in one slot only.
              if(single)
                d.for_each_node_near(s.point, opt.initialization_radius, [&](Node_index n, const Coordinates& disp) {
                  if(state[n] == FROZEN) reinit.push_back({n, FT(CGAL::sqrt(FT(disp.dot(f.dual * disp))))});
                });
            }
            sources.push_back(f);
          }
        // (Node sources keep their 0; the others take the smallest distance of their sources.)
        for(const auto& r : reinit) if(cur_v[r.first] > FT(0)) cur_v[r.first] = inf;
        for(const auto& r : reinit) if(cur_v[r.first] > FT(0) || cur_v[r.first] == inf) cur_v[r.first] = (std::min)(cur_v[r.first], r.second);
        internal::second_order_passes(*this, *up.second_order_update(), sources);
      }
    }

    // The update with labels: read every slot of the stencil vertices.
    FT update_general(Node_index n, std::size_t b, int nv, const Node_index* ids, FT* vals,
                      std::int32_t* labs, std::uint32_t changed, Label_changes& ch)
    {
      for(int i = 0; i < nv; ++i) {
        const Node_index id = ids[i];
        if(id == Discretization::null_node) {
          for(int k = 0; k < K; ++k) { vals[i * K + k] = inf; labs[i * K + k] = -1; }
          continue;
        }
        const bool own = Discretization::block_of(id) == b;
        const FT* sv = own ? &next_v[std::size_t(id) * K] : &cur_v[std::size_t(id) * K];
        const std::int32_t* sl = own ? &next_l[std::size_t(id) * K] : &cur_l[std::size_t(id) * K];
        if(K == 1) {  // (a runtime-length copy would become a memmove call)
          vals[i] = sv[0];
          labs[i] = sl[0];
        } else {
          for(int k = 0; k < K; ++k) { vals[i * K + k] = sv[k]; labs[i * K + k] = sl[k]; }
        }
      }
      FT* mv = &next_v[std::size_t(n) * K];
      std::int32_t* ml = &next_l[std::size_t(n) * K];
      FT change(0);
      std::int32_t lab = -1;
      bool mixed = K > 1;
      for(int i = 0; i < nv && !mixed; ++i)
        if(labs[i] >= 0) {
          if(lab < 0) lab = labs[i];
          else if(labs[i] != lab) mixed = true;
        }
      if(!mixed) {
        // Fast path: one label around n and one slot.
        if(lab < 0 || is_frozen(n, lab)) return FT(0);
        FT c = up.evaluate(n, vals, mv[0], changed);
        if(c < mv[0] && c <= cutoff) {
          change = merge_slot(mv, ml, lab, c);
          if(change > FT(0)) ch.add(lab, c);
        }
      } else {
        change = update_labels(n, nv, vals, labs, mv, ml, changed, ch);
      }
      return change;
    }

    // n converged after changing: its dependents are evaluated once (CHECK), in this block now,
    // in other blocks at the next iteration.
    void notify(Node_index n, std::size_t b, const Node_index* ids, int nv, Visit& visit)
    {
      if(reverse) {
        for_each_dependent(n, [&](Node_index m, int) {
          if(!updatable(m)) return;
          if(Discretization::block_of(m) == b) {
            if(dirty[m] && !(flags[m] & ACTIVE)) set_flags(m, flags[m] | CHECK);
          } else {
            visit.messages.push_back(Message{m, 0, true});
          }
        });
        return;
      }
      for(int i = 0; i < nv; ++i) {
        const Node_index m = ids[i];
        if(m == Discretization::null_node || !updatable(m)) continue;
        const std::size_t nb = Discretization::block_of(m);
        if(nb == b) {
          if(dirty[m] && !(flags[m] & ACTIVE)) set_flags(m, flags[m] | CHECK);
        } else {
          visit.messages.push_back(Message{m, 0, true});
        }
      }
    }

    // The general update: one evaluation per label present around n, each from that label's
    // values only.
    FT update_labels(Node_index n, int nv, const FT* vals, const std::int32_t* labs, FT* mv,
                     std::int32_t* ml, std::uint32_t changed, Label_changes& ch) const
    {
      std::int32_t seen[Local_update::max_vertices * max_slots];
      int ns = 0;
      for(int i = 0; i < nv * K; ++i)
        if(labs[i] >= 0 && std::find(seen, seen + ns, labs[i]) == seen + ns) seen[ns++] = labs[i];
      std::sort(seen, seen + ns);
      FT change(0);
      FT vv[Local_update::max_vertices];
      FT old_v[max_slots];
      std::int32_t old_l[max_slots];
      std::copy(mv, mv + K, old_v);
      std::copy(ml, ml + K, old_l);
      for(int s = 0; s < ns; ++s) {
        const std::int32_t lab = seen[s];
        if(is_frozen(n, lab)) continue;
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
        // A label new at n has never been evaluated here: look at all its simplices.
        FT c = up.evaluate(n, vv, bestl, present ? changed : ~std::uint32_t(0));
        if(c < bestl && c <= cutoff) change = (std::max)(change, merge_slot(mv, ml, lab, c));
      }
      // The changes: the labels now in the slots that are new or lower (a label that came in and
      // was pushed out again by a nearer one is not at n any more).
      for(int k = 0; k < K && ml[k] >= 0; ++k) {
        const std::int32_t* o = std::find(old_l, old_l + K, ml[k]);
        if(o == old_l + K || mv[k] < old_v[o - old_l]) ch.add(ml[k], mv[k]);
      }
      return change;
    }

    // One node of a pass: evaluate if its inputs changed, then apply the FIM rules.
    void visit_node(Node_index n, std::size_t b, Visit& visit)
    {
      std::uint8_t f = flags[n];
      // Ahead of the front (above `threshold`) a node is evaluated when its inputs change, but
      // it does not converge, and tell its dependents, until the front is near.
      if((f & ACTIVE) && !dirty[n] && next_v[std::size_t(n) * K] > threshold) return;
      Node_index ids[Local_update::max_vertices];
      int nv = 0;
      if(dirty[n] || (f & (ACTIVE | PENDING)) == (ACTIVE | PENDING)) nv = up.gather(n, ids);
      FT dec(0);
      if(dirty[n]) {
        const std::uint32_t changed = dirty[n];
        dirty[n] = 0;
        ++visit.updates;
        dec = update_node(n, b, changed, ids, nv, visit);
        if(dec > FT(0)) f |= PENDING;
      }
      if(f & ACTIVE) {
        if(!(dec > opt.tolerance)) {  // converged
          if(next_v[std::size_t(n) * K] > threshold) {  // but ahead of the front: wait
            set_flags(n, f);
            return;
          }
          f &= std::uint8_t(~ACTIVE);
          if(f & PENDING) {
            f &= std::uint8_t(~PENDING);
            set_flags(n, f);
            notify(n, b, ids, nv, visit);
            return;
          }
        }
      } else {  // a check: activate if it improved
        f &= std::uint8_t(~CHECK);
        if(dec > FT(0)) f |= ACTIVE;
      }
      set_flags(n, f);
    }

    void process_block(std::uint32_t b, Visit& visit)
    {
      std::uint64_t* wb = &work[std::size_t(b) * words];
      const std::size_t first = std::size_t(b) * bs;
      auto busy = [&] {
        for(std::size_t w = 0; w < words; ++w)
          if(wb[w]) return true;
        return false;
      };
      for(int pass = 0; pass < sweeps && busy(); ++pass) {
        // Alternate directions; visit the nodes with work in index order (bits set during the
        // pass ahead of the current node are taken in the same pass).
        if(pass % 2 == 0) {
          for(std::size_t w = 0; w < words; ++w)
            for(std::uint64_t done = 0;;) {
              const std::uint64_t bits = wb[w] & ~done;
              if(!bits) break;
              const int k = __builtin_ctzll(bits);
              done |= (std::uint64_t(2) << k) - 1;
              visit_node(Node_index(first + 64 * w + k), b, visit);
            }
        } else {
          for(std::size_t w = words; w-- > 0;)
            for(std::uint64_t done = 0;;) {
              const std::uint64_t bits = wb[w] & ~done;
              if(!bits) break;
              const int k = 63 - __builtin_clzll(bits);
              done |= ~std::uint64_t(0) << k;
              visit_node(Node_index(first + 64 * w + k), b, visit);
            }
        }
      }
      if(busy()) {
        list_block(b, visit.blocks);
        if(window < inf)
          for(std::size_t w = 0; w < words; ++w)
            for(std::uint64_t bits = wb[w]; bits; bits &= bits - 1) {
              const std::size_t n = first + 64 * w + std::size_t(__builtin_ctzll(bits));
              if(flags[n] & ACTIVE) visit.min_active = (std::min)(visit.min_active, next_v[n * K]);
            }
      }
    }

    void commit(const Visit& visit)
    {
      for(Node_index n : visit.changed) {
        const std::size_t first = std::size_t(n) * K;
        if(single) {
          cur_v[first] = next_v[first];
        } else if(K == 1) {
          cur_v[first] = next_v[first];
          cur_l[first] = next_l[first];
        } else {
          for(int k = 0; k < K; ++k) {
            cur_v[first + k] = next_v[first + k];
            cur_l[first + k] = next_l[first + k];
          }
        }
      }
    }

    // Delivers a visit's messages (serial phase: no block is running).
    void deliver(Visit& visit)
    {
      for(const Message& m : visit.messages) {
        dirty[m.node] |= m.dirty_bits;
        if(m.check && dirty[m.node] && !(flags[m.node] & ACTIVE)) {
          set_flags(m.node, flags[m.node] | CHECK);
          list_block(std::uint32_t(Discretization::block_of(m.node)), visit.blocks);
        }
      }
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

    template <class F>
    void for_each_index(std::size_t n, const F& f)
    {
      internal::parallel_for<ConcurrencyTag>(n, f);
    }

    void iterate_impl()
    {
      std::vector<Visit> visits;
      std::vector<std::uint32_t> next_active;
      while(!active.empty()) {
        if(stats.iterations >= opt.max_iterations) return;
        const std::size_t na = active.size();
        if(visits.size() < na) visits.resize(na);
        for_each_index(na, [&](std::size_t i) {
          Visit& v = visits[i];
          v.changed.clear();
          v.messages.clear();
          v.blocks.clear();
          v.updates = 0;
          v.min_active = inf;
          process_block(active[i], v);
        });
        // Serial phase: a parallel loop per phase costs more than these copies.
        next_active.clear();
        FT front = inf;
        for(std::size_t i = 0; i < na; ++i) {
          commit(visits[i]);
          deliver(visits[i]);
          next_active.insert(next_active.end(), visits[i].blocks.begin(), visits[i].blocks.end());
          stats.node_updates += visits[i].updates;
          front = (std::min)(front, visits[i].min_active);
        }
        // Every block with an active node is listed, so `front` is the smallest active value:
        // the node that has it is processed next time, and the solve always advances.
        threshold = front + window;
        std::sort(next_active.begin(), next_active.end());
        for(std::uint32_t b : next_active) mark[b].store(0, std::memory_order_relaxed);
        stats.block_visits += na;
        ++stats.iterations;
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
      // One slot: hand the value array over instead of copying it.
      std::vector<FT> values;
      if(K == 1) {
        values = std::move(cur_v);
        values.resize(slots);
      }
      else internal::assign_large(values, slots, inf);
      std::vector<std::int32_t> labels;
      internal::assign_large(labels, slots, std::int32_t(-1));
      std::size_t reached = 0;
      for(std::size_t n = 0; n < slots; ++n) {
        if(K > 1) values[n] = cur_v[n * K];
        if(values[n] > opt.stop_distance) values[n] = inf;
        if(values[n] < inf) {
          labels[n] = single ? single_label : cur_l[n * K];
          ++reached;
        }
      }
      st.reached_nodes = reached;
      return Field(d, std::move(values), std::move(labels), st);
    }
  };

  const Discretization* d_;
  Local_update update_;
  std::vector<Source> sources_;
  /// \endcond
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SOLVER_FAST_ITERATIVE_METHOD_H
