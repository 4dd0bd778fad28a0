// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_REGULAR_GRID_HOPF_LAX_UPDATE_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_REGULAR_GRID_HOPF_LAX_UPDATE_H

#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/hopf_lax_simplex.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Selling_update.h>
#include <CGAL/Anisotropic_geodesic/internal/large_arrays.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

namespace internal {
template <class F, class = void>
struct Is_constant_tensor_field : std::false_type {};
template <class F>
struct Is_constant_tensor_field<F, std::enable_if_t<F::is_constant>> : std::true_type {};
} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicLocalUpdate

\brief The Hopf-Lax update on a `Regular_grid` with a `Grid_stencil`.

At construction the tensor field is evaluated at every node, checked (finite, symmetric
positive definite; `Invalid_input` names the node and the tensor otherwise) and inverted; the
dual tensor `N = M^-1` is stored packed per node (once for a constant field, for which the
inverse Gram matrices of all simplices are also precomputed), in one record with the factors of
the lower bounds of its costs (in single precision, rounded down: they only decide what is
skipped); the stencil vertices of its non-causal simplices are kept beside it, in 4 bytes (in a
block where a run of nodes has every vertex non-causal, as with the implicit metric, the others
are given every vertex without the test: it costs 40% of the preparation in 3D, and more vertices
only mean more revisits, never another value). On a
grid whose blocks are at most three quarters full (a narrow band) the records are stored per node
and found through a table of 4 bytes per slot: 68 bytes per band node in 3D instead of 68 per
slot. With `CGAL::Parallel_tag` the
nodes are prepared by TBB threads, block by block; the result, and the node named by an error,
are the same as with `CGAL::Sequential_tag`.

The update of node `x` is the minimum, over the stencil's vertices, pairs and (3D) triples
whose nodes exist and are reached, of the simplex solve of `internal::hopf_lax_simplex`,
with the tensor frozen at `x`.

Given `selling_stencil()`, every operation is delegated to `Selling_update` (adaptive stencils,
Eulerian scheme), so that the stencil can be chosen at run time.

\cgalModels `FimLocalUpdate`
*/
template <class Traits, int D, class TensorField>
class Hopf_lax_update<Regular_grid<Traits, D>, TensorField>
{
public:
  /// The discretization.
  typedef Regular_grid<Traits, D> Discretization;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The node index.
  typedef typename Discretization::Node_index Node_index;
  /// The coordinates.
  typedef typename Discretization::Coordinates Coordinates;
  /// The stencil type.
  typedef Grid_stencil<D> Stencil;
  /// The largest number of stencil vertices this class accepts.
  static constexpr int max_vertices = 32;

  /*!
  The default stencil: `wide_stencil_2()` (16 neighbours) in 2D, `box_stencil<3>()` (26
  neighbours) in 3D. Measured on a constant tensor of speed ratio 10 rotated by 30 degrees
  (`benchmark/Anisotropic_geodesic/bench_fim.cpp`, 1001 x 1001 nodes), the 16-neighbour fan is
  about four times more accurate than the 8-neighbour one (max error 0.014 against 0.058) for 1.4
  to 1.6 times its time, and the paper's 4-neighbour stencil is eleven times less accurate. In 3D
  the 26-neighbour box is three times more accurate than the 6-neighbour axis stencil (mean error
  0.017 against 0.056 on 201^3 nodes) for 1.4 times its time. The user manual has the table.
  */
  static Stencil default_stencil()
  {
    if constexpr(D == 2) return wide_stencil_2();
    else return box_stencil<3>();
  }

  /*!
  Prepares the update of grid `g` for tensor field `m` with stencil `s`: evaluates, checks and
  inverts the tensor at every node, in parallel with `CGAL::Parallel_tag` (then `m` is called
  from several threads at once). Linear in the number of nodes.
  \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`
  \throws Invalid_input if a tensor is not finite or not symmetric positive definite (naming the
  node of smallest index where it is not, whatever the tag), or if the stencil is empty, too
  large or not symmetric.
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Hopf_lax_update(const Discretization& g, const TensorField& m, const Stencil& s = default_stencil(),
                  ConcurrencyTag = ConcurrencyTag())
    : grid_(&g), stencil_(s)
  {
    if(s.adaptive) {
      selling_ = std::make_shared<const Selling>(g, m, s, ConcurrencyTag());
      return;
    }
    const int nv = int(stencil_.vertices.size());
    if(nv == 0 || nv > max_vertices)
      throw Invalid_input("Hopf_lax_update: the stencil must have between 1 and 32 vertices");
    for(const auto& o : stencil_.vertices) {
      std::array<int, D> neg;
      for(int a = 0; a < D; ++a) neg[a] = -o[a];
      bool found = false;
      for(const auto& p : stencil_.vertices) found = found || p == neg;
      if(!found)
        throw Invalid_input("Hopf_lax_update: the stencil is not symmetric");
    }
    if(stencil_.pairs.size() > 128 || stencil_.triples.size() > 128)
      throw Invalid_input("Hopf_lax_update: the stencil has more than 128 pairs or 128 triples");
    if(stencil_.radius >= Discretization::block_side / 2)
      throw Invalid_input("Hopf_lax_update: the stencil is too wide for the grid's blocks");
    for(const auto& o : stencil_.vertices) {
      Coordinates y;
      for(int a = 0; a < D; ++a) y[a] = FT(o[a]) * g.spacing()[a];
      y_.push_back(y);
      delta_.push_back(Discretization::in_block_delta(o));
    }
    for(const auto& o : stencil_.vertices) {
      std::array<int, D> neg;
      for(int a = 0; a < D; ++a) neg[a] = -o[a];
      opposite_.push_back(int(std::find(stencil_.vertices.begin(), stencil_.vertices.end(), neg) -
                              stencil_.vertices.begin()));
      if(g.has_poles()) {
        // Across a pole the chart is reflected: the way back keeps the polar step and negates
        // the azimuthal one.
        std::array<int, D> mirror = o;
        mirror[g.azimuth_axis()] = -o[g.azimuth_axis()];
        const auto it = std::find(stencil_.vertices.begin(), stencil_.vertices.end(), mirror);
        if(it == stencil_.vertices.end())
          throw Invalid_input("Hopf_lax_update: the stencil is not symmetric under the reflection of a pole");
        mirrored_.push_back(int(it - stencil_.vertices.begin()));
      }
    }
    all_vertices_ = nv == 32 ? ~std::uint32_t(0) : (std::uint32_t(1) << nv) - 1;
    vertex_pairs_.assign(nv, Bits{0, 0});
    vertex_triples_.assign(nv, Bits{0, 0});
    for(std::size_t k = 0; k < stencil_.pairs.size(); ++k)
      for(int i : stencil_.pairs[k]) set_bit(vertex_pairs_[i], k);
    for(std::size_t k = 0; k < stencil_.triples.size(); ++k)
      for(int i : stencil_.triples[k]) set_bit(vertex_triples_[i], k);
    for(const auto& t : stencil_.triples) {
      std::array<int, 3> tp{-1, -1, -1};
      for(int e = 0; e < 3; ++e) {
        const int u = (std::min)(t[e], t[(e + 1) % 3]), w = (std::max)(t[e], t[(e + 1) % 3]);
        for(std::size_t k = 0; k < stencil_.pairs.size(); ++k)
          if((std::min)(stencil_.pairs[k][0], stencil_.pairs[k][1]) == u &&
             (std::max)(stencil_.pairs[k][0], stencil_.pairs[k][1]) == w)
            tp[e] = int(k);
      }
      if(tp[0] < 0 || tp[1] < 0 || tp[2] < 0)
        throw Invalid_input("Hopf_lax_update: an edge of a stencil triple is not among the stencil pairs");
      triple_pairs_.push_back(tp);
    }
    for(const auto& p : stencil_.pairs)
      pair_mask_.push_back((std::uint32_t(1) << p[0]) | (std::uint32_t(1) << p[1]));
    for(const auto& t : stencil_.triples)
      triple_mask_.push_back((std::uint32_t(1) << t[0]) | (std::uint32_t(1) << t[1]) | (std::uint32_t(1) << t[2]));
    // The simplex of the opposite vertices has the same Gram matrix, hence the same causality.
    auto mirror_mask = [&](std::uint32_t mask) {
      std::uint32_t r = 0;
      for(int i = 0; i < nv; ++i)
        if((mask >> i) & 1u) r |= std::uint32_t(1) << opposite_[i];
      return r;
    };
    auto opposites = [&](const std::vector<std::uint32_t>& masks) {
      std::vector<int> r(masks.size());
      for(std::size_t k = 0; k < masks.size(); ++k) {
        const auto it = std::find(masks.begin(), masks.end(), mirror_mask(masks[k]));
        r[k] = it == masks.end() ? int(k) : int(it - masks.begin());
      }
      return r;
    };
    opposite_pair_ = opposites(pair_mask_);
    for(std::size_t k = 0; k < stencil_.pairs.size(); ++k)
      if(std::size_t(opposite_pair_[k]) >= k) {
        half_pairs_.push_back(int(k));
        half_pair_mask_.push_back(pair_mask_[k] | pair_mask_[std::size_t(opposite_pair_[k])]);
        set_bit(half_pairs_valid_, k);
      }
    opposite_triple_ = opposites(triple_mask_);
    for(const auto& p : stencil_.pairs)
      pair_euclid_.push_back(FT(1 - 1e-9) * segment_distance(y_[p[0]], y_[p[1]]));
    for(const auto& t : stencil_.triples)
      triple_euclid_.push_back(FT(1 - 1e-9) * plane_distance(t));
    min_pair_euclid_ = smallest(pair_euclid_);
    min_triple_euclid_ = smallest(triple_euclid_);
    for(const auto& p : stencil_.pairs) pair_axis_.push_back(axis_offsets(p));
    for(const auto& t : stencil_.triples) triple_axis_.push_back(axis_offsets(t));
    min_pair_axis_ = smallest_separation(pair_axis_);
    min_triple_axis_ = smallest_separation(triple_axis_);
    border_code_.assign(Discretization::block_size * std::size_t(nv), 0);
    border_local_.assign(Discretization::block_size * std::size_t(nv), 0);
    for(std::size_t l = 0; l < Discretization::block_size; ++l) {
      auto li = Discretization::local_index(typename Discretization::Node_index(l));
      for(int i = 0; i < nv; ++i) {
        int code = 0, pow3 = 1;
        std::size_t target = 0;
        for(int a = 0; a < D; ++a, pow3 *= 3) {
          int t = li[a] + stencil_.vertices[i][a];
          int d = t < 0 ? -1 : (t >= Discretization::block_side ? 1 : 0);
          code += (d + 1) * pow3;
          target |= std::size_t(t - d * Discretization::block_side) << (a * Discretization::block_bits);
        }
        border_code_[l * std::size_t(nv) + i] = std::uint8_t(code);
        border_local_[l * std::size_t(nv) + i] = std::uint16_t(target);
      }
    }
    interior_.assign(Discretization::block_size, 0);
    for(std::size_t l = 0; l < Discretization::block_size; ++l) {
      auto li = Discretization::local_index(typename Discretization::Node_index(l));
      bool in = true;
      for(int a = 0; a < D; ++a)
        in = in && li[a] >= stencil_.radius && li[a] < Discretization::block_side - stencil_.radius;
      interior_[l] = in;
    }

    // Gram entries y_i^T N y_j as dot products with the packed N (a few multiplications instead of
    // a D x D bilinear form); a lower bound of each vertex's cost for skipping.
    for(const auto& y : y_) {
      dcoef_.push_back(gram_coefficients(y, y));
      ynorm_.push_back(FT(1 - 1e-9) * y.norm());
    }
    for(const auto& p : stencil_.pairs) pcoef_.push_back(gram_coefficients(y_[p[0]], y_[p[1]]));

    double longest = 0;
    for(const auto& y : y_) longest = (std::max)(longest, CGAL::to_double(y.norm()));
    constant_ = internal::Is_constant_tensor_field<TensorField>::value;
    if(constant_) {
      Eigen::Matrix<FT, D, D> M = m(Node_index(0), g.origin());
      double lmax = 0, lmin = 0;
      const_data_.n = internal::pack<FT, D>(internal::checked_spd_inverse<FT, D>(
          M, [] { return std::string("every node (constant field)"); }, &lmax, &lmin));
      set_bounds(const_data_, lmax);
      max_step_ = longest / std::sqrt(lmin);
      build_constant_tables();
      min_pair_lb_ = smallest(pair_lb_);
      min_triple_lb_ = smallest(triple_lb_);
      const_mask_ = noncausal_vertices(const_data_.n);
    } else {
      const std::size_t nblocks = g.number_of_blocks();
      // A narrow band fills its bricks to about a half: when at most 3/4 of the slots are nodes the
      // records are stored per node, found through a table of slots (4 bytes per slot).
      std::vector<std::uint32_t> first_record(nblocks + 1, 0);
      const bool compact = 4 * g.number_of_nodes() < 3 * g.number_of_slots() &&
                           g.number_of_nodes() < std::size_t(std::numeric_limits<std::uint32_t>::max());
      if(compact) {
        for(std::size_t b = 0; b < nblocks; ++b) {
          std::uint32_t count = 0;
          for(std::size_t l = 0; l < Discretization::block_size; ++l)
            count += g.is_node(Node_index(b * Discretization::block_size + l)) ? 1 : 0;
          first_record[b + 1] = first_record[b] + count;
        }
        internal::resize_large(record_of_, g.number_of_slots());
      }
      // (Node_data's constructor leaves it uninitialised: the threads below write each record
      // first, so its pages are also mapped by them, not by this thread.)
      internal::resize_large(data_, compact ? g.number_of_nodes() : g.number_of_slots());
      internal::resize_large(mask_, data_.size());
      // (Filled with assign(): the sized constructor here draws a false -Wfree-nonheap-object from GCC 12.)
      std::vector<double> block_step;
      block_step.assign(nblocks, 0.0);
      for_each_block<ConcurrencyTag>(nblocks, [&](std::size_t b) {
        const Node_index first = Node_index(b * Discretization::block_size);
        const Node_index last = Node_index(first + Discretization::block_size);
        std::uint32_t record = first_record[b];
        double step = 0;
        int full_run = 0;  // consecutive nodes of this block with every vertex non-causal
        for(Node_index n = first; n != last; ++n) {
          const bool node = g.is_node(n);
          if(compact) record_of_[n] = node ? record : std::uint32_t(-1);
          if(!node) {
            if(!compact) {  // never read; defined all the same
              data_[n] = Node_data(Packed{});
              mask_[n] = 0;
            }
            continue;
          }
          const std::size_t r = compact ? std::size_t(record++) : std::size_t(n);
          Node_data& nd = data_[r];
          Eigen::Matrix<FT, D, D> M = m(n, g.coordinates(n));
          double lmax = 0, lmin = 0;
          nd.n = internal::pack<FT, D>(
              internal::checked_spd_inverse<FT, D>(M, [&] { return g.describe(n); }, &lmax, &lmin));
          set_bounds(nd, lmax);
          step = (std::max)(step, longest / std::sqrt(lmin));
          // After `assumed_full_run` such nodes the rest of the block is taken to be alike without
          // the test (a superset of the non-causal vertices only adds revisits: see `mask_`).
          if(full_run >= assumed_full_run) {
            mask_[r] = all_vertices_;
          } else {
            mask_[r] = noncausal_vertices(nd.n);
            full_run = mask_[r] == all_vertices_ ? full_run + 1 : 0;
          }
        }
        block_step[b] = step;
      });
      for(double st : block_step) max_step_ = (std::max)(max_step_, st);
      // With the implicit metric every vertex of every node is in a non-causal simplex (its
      // normal direction is slow): then `may_depend_downwind()` need not read the masks.
      std::uint32_t all = all_vertices_;
      for(std::size_t r = 0; r < data_.size(); ++r)
        if(compact || g.is_node(Node_index(r))) all &= mask_[r];
      all_noncausal_ = all == all_vertices_;
    }
  }

  /// The grid.
  const Discretization& discretization() const { return *grid_; }
  /// The stencil.
  const Stencil& stencil() const { return stencil_; }
  /// The number of stencil vertices (an upper bound of what `gather()` writes).
  int number_of_vertices() const { return selling_ ? Selling::max_vertices : int(y_.size()); }

  /*!
  Writes the nodes at the stencil's vertices of `n` to `out` (`null_node` where there is none:
  outside the grid or outside the node subset) and returns their number. Because the stencil
  is symmetric these are also the nodes whose update reads `n`.
  */
  int gather(Node_index n, Node_index* out) const
  {
    if(selling_) return selling_->gather(n, out);
    const int nv = int(y_.size());
    const std::size_t b = Discretization::block_of(n);
    const std::size_t local = std::size_t(n) & (Discretization::block_size - 1);
    if(grid_->needs_wrapping(b) && near_wrap(n)) {
      for(int i = 0; i < nv; ++i) out[i] = grid_->neighbor(n, stencil_.vertices[i]);
    } else if(interior_[local]) {
      if(grid_->is_full_block(b)) {
        for(int i = 0; i < nv; ++i) out[i] = Node_index(std::ptrdiff_t(n) + delta_[i]);
      } else {
        for(int i = 0; i < nv; ++i) {
          const Node_index id = Node_index(std::ptrdiff_t(n) + delta_[i]);
          out[i] = grid_->is_node(id) ? id : Discretization::null_node;
        }
      }
    } else {
      // Near the block border: the target block from the grid's table of adjacent blocks.
      const std::uint8_t* code = &border_code_[local * std::size_t(nv)];
      const std::uint16_t* target = &border_local_[local * std::size_t(nv)];
      for(int i = 0; i < nv; ++i) {
        const std::int32_t nb = grid_->neighbor_block(b, code[i]);
        if(nb == -2) {
          out[i] = grid_->neighbor(n, stencil_.vertices[i]);
        } else if(nb < 0) {
          out[i] = Discretization::null_node;
        } else {
          const Node_index id = Node_index(std::size_t(nb) * Discretization::block_size + target[i]);
          out[i] = grid_->is_node(id) ? id : Discretization::null_node;
        }
      }
    }
    return nv;
  }

  /*!
  The updated value of `n` from the values `v` at its stencil vertices (in the order of
  `gather()`, `+infinity` where there is no value): the minimum of `best` and of every
  accepted simplex candidate. Only the simplices with a vertex in `changed` (bit `i` for vertex
  `i`) are evaluated: the others' inputs did not change since `best` took them into account.
  Simplices that cannot go below `best` (smallest value plus a lower bound of their distance) are
  skipped. The bound is `sqrt(lambda_min(N))` times the Euclidean distance, and in 3D also the
  distance in the metric to a face plane of the stencil cube that separates the simplex from the
  node, `c / sqrt(M_aa)` for the plane `x_a = c`: much sharper when motion along axis `a` is slow,
  as across the level sets with the implicit metric. Skipping changes no result.
  */
  FT evaluate(Node_index n, const FT* v, FT best, std::uint32_t changed = ~std::uint32_t(0)) const
  {
    if(selling_) return selling_->evaluate(n, v, best, changed);
    changed &= all_vertices_;
    const Node_data& nd = data(n);
    const FT scale = FT(nd.scale);
    Gram gram(nd.n);  // the Gram entries of this node, computed when first needed
    for(std::uint32_t bits = changed; bits; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      if(constant_) {
        if(v[i] + vcost_[i] < best) best = v[i] + vcost_[i];
      } else {
        // The cost sqrt(y_i^T N y_i) must be below `room`: compared squared, so that the square
        // root is taken only for a vertex that improves.
        const FT room = best - v[i];
        if(room > scale * ynorm_[i]) {
          const FT d = diagonal(gram, i);
          if(d < room * room) best = (std::min)(best, FT(v[i] + CGAL::sqrt(d)));
        }
      }
    }
    // The simplices that contain a changed vertex, as bit sets: each is visited once, in index
    // order, without a test per simplex (the branches of a scan were a fifth of the time).
    Bits pairs{0, 0}, triples{0, 0};
    for(std::uint32_t bits = changed; bits; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      for(int w = 0; w < 2; ++w) {
        pairs[w] |= vertex_pairs_[i][w];
        if constexpr(D == 3) triples[w] |= vertex_triples_[i][w];
      }
    }
    Bound bound{scale, {}};
    if constexpr(D == 3) {
      // In 3D a simplex is visited only if one of its values is below `best` minus the smallest
      // distance bound of all simplices: 40% of those with a changed vertex, found without a
      // branch for each of the others, and the planes of the faces give sharper bounds. (In 2D,
      // with few simplices per node, both cost more than they save.)
      if(!constant_)
        for(int a = 0; a < D; ++a) bound.r[a] = FT(nd.r[a]);
      const int nv = int(y_.size());
      auto keep_reaching = [&](Bits& set, const std::vector<Bits>& of_vertex, FT lowest_bound) {
        const std::uint32_t low = internal::below_mask(v, nv, FT(best - lowest_bound));
        Bits reach{0, 0};
        for(std::uint32_t bits = low; bits; bits &= bits - 1) {
          const int i = __builtin_ctz(bits);
          reach[0] |= of_vertex[i][0];
          reach[1] |= of_vertex[i][1];
        }
        set[0] &= reach[0];
        set[1] &= reach[1];
      };
      // Triples first: an accepted triple is the minimum over its closed triangle, so its edges
      // need no evaluation.
      keep_reaching(triples, vertex_triples_, constant_ ? min_triple_lb_ : lowest(bound, min_triple_euclid_, min_triple_axis_));
      for(int w = 0; w < 2; ++w)
        for(std::uint64_t b = triples[w]; b; b &= b - 1) {
          const std::size_t t = std::size_t(64 * w + __builtin_ctzll(b));
          const int clear = evaluate_triple(t, gram, bound, v, best);
          const auto& tp = triple_pairs_[t];
          for(int e = 0; e < 3; ++e)
            if((clear >> e) & 1) pairs[tp[e] >> 6] &= ~(std::uint64_t(1) << (tp[e] & 63));
        }
      keep_reaching(pairs, vertex_pairs_, constant_ ? min_pair_lb_ : lowest(bound, min_pair_euclid_, min_pair_axis_));
    }
    for(int w = 0; w < 2; ++w)
      for(std::uint64_t b = pairs[w]; b; b &= b - 1)
        evaluate_pair(std::size_t(64 * w + __builtin_ctzll(b)), gram, bound, v, best);
    return best;
  }

  /// An upper bound of the cost of one stencil step, over all nodes: how far above a node's
  /// value the values it depends on through non-causal simplices can lie.
  double max_step_cost() const { return selling_ ? selling_->max_step_cost() : max_step_; }

  /// The position of `n` among the stencil vertices of `ids[i]`, for `ids` written by
  /// `gather(n, ids)`: the opposite offset, or on a grid with poles, for a move across a pole,
  /// the offset mirrored along the pole axis.
  int reverse_index(Node_index n, int i) const
  {
    if(selling_) return selling_->reverse_index(n, i);
    if(grid_->has_poles() && grid_->crosses_pole(n, stencil_.vertices[i]))
      return mirrored_[i];
    return opposite_[i];
  }

  /*!
  Whether the update of `m` can be lowered by a new value of its stencil vertex `j` (written
  `n` below) that is not below the value of `m`. That happens only through a simplex of
  `m`'s stencil that contains `n` and is not causal: its inverse Gram matrix has a positive
  off-diagonal entry (an obtuse simplex in the metric `N(m)`), so that its accepted solutions
  may lie below some of its vertex values. For causal simplices an accepted value is at least
  every vertex value, so the solver need not revisit `m`.
  */
  bool may_depend_downwind(Node_index m, int j) const
  {
    if(selling_) return false;
    if(all_noncausal_) return true;
    const std::uint32_t mask = constant_ ? const_mask_ : mask_[record(m)];
    return (mask >> j) & 1u;
  }

  /// The cost `sqrt(d^T N(n) d)` of the straight displacement `d` in the dual metric frozen at `n`:
  /// the exact distance for a tensor that is constant near `n`.
  FT distance(Node_index n, const Coordinates& d) const
  {
    if(selling_) return selling_->distance(n, d);
    return CGAL::sqrt(internal::bilinear<FT, D>(data(n).n, d, d));
  }

  /// The dual tensor `N = M^-1` at node `n`.
  Eigen::Matrix<FT, D, D> dual_tensor(Node_index n) const
  {
    if(selling_) return selling_->dual_tensor(n);
    return internal::unpack<FT, D>(data(n).n);
  }

  /// Whether the solver must find the nodes that read a node with `for_each_dependent()`: with
  /// `selling_stencil()`, whose stencils differ from node to node.
  bool lists_dependents() const { return selling_ != nullptr; }

  /// With `selling_stencil()`: calls `f(m, j)` for every node `m` whose stencil vertex `j` is `n`
  /// (`Selling_update::for_each_dependent()`).
  template <class F>
  void for_each_dependent(Node_index n, const F& f) const
  {
    CGAL_precondition(selling_ != nullptr);
    selling_->for_each_dependent(n, f);
  }

  /// \cond SKIP_IN_MANUAL
  typedef Selling_update<Discretization, TensorField> Selling;
  // The solver's hook for order 2 (`Fim_options::order`): the Selling update, or null.
  const Selling* second_order_update() const { return selling_.get(); }
  /// \endcond

private:
  typedef internal::Packed_symmetric<FT, D> Packed;

  // Lower bounds of the N-distance from x to a simplex of a node: `scale` = sqrt(lambda_min(N))
  // times the Euclidean distance, and the distance to a plane x_a = c that separates the simplex
  // from x: c / sqrt(M_aa) with M = N^-1 (the smallest N-norm on that plane), r[a] = 1 / sqrt(M_aa).
  // The second is much sharper where M is small along axis a (where motion along a is slow, as
  // across the level sets with the implicit metric).
  struct Bound
  {
    FT scale;
    FT r[D];
  };

  typedef std::array<FT, D> Axis_offsets;  // per axis: c with every vertex at x_a >= c > 0 (or <= -c); 0 if none

  // What the update reads of a node, in one record: the dual tensor N = M^-1 and the factors of
  // its distance bounds (`Bound`): sqrt(lambda_min(N)) and, in 3D, 1 / sqrt(M_aa). The bounds only
  // decide which simplices are skipped, so they are stored in single precision, rounded down:
  // in 3D the record keeps 64 bytes, and the square roots and divisions are not paid at every
  // evaluation. (The non-causal vertices are in a separate array, `mask_`: they are read for the
  // neighbours of a changed node, where a dense array of 4 bytes per node is more cache-friendly.)
  struct Node_data
  {
    Node_data() {}  // uninitialised (see the constructor)
    explicit Node_data(const Packed& p) : n(p), scale(0), r{} {}
    Packed n;
    float scale;
    float r[D == 3 ? 3 : 1];  // (unused in 2D)
  };

  // x rounded down to single precision (x >= 0): a lower bound stays one.
  static float lower_float(double x)
  {
    float f = float(x);
    if(double(f) > x) f = std::nextafter(f, 0.0f);
    return f;
  }

  // The bound factors of a record whose tensor M has largest eigenvalue lmax.
  static void set_bounds(Node_data& nd, double lmax)
  {
    nd.scale = lower_float(1.0 / std::sqrt(lmax));
    if constexpr(D == 3) {
      FT r[3];
      axis_factors(nd.n, r);
      for(int a = 0; a < 3; ++a) nd.r[a] = lower_float(CGAL::to_double(r[a]));
    } else {
      nd.r[0] = 0;
    }
  }

  // The index of n's entries in data_ and mask_ (not for a constant field).
  std::size_t record(Node_index n) const { return record_of_.empty() ? std::size_t(n) : std::size_t(record_of_[n]); }

  const Node_data& data(Node_index n) const { return constant_ ? const_data_ : data_[record(n)]; }

  // The Gram entries y_i^T N y_j of one node, each computed on first use.
  struct Gram
  {
    explicit Gram(const Packed& n) : N(n) {}
    const Packed& N;
    FT d[max_vertices];
    FT o[128];
    std::uint32_t d_valid = 0;
    std::uint64_t o_valid[2] = {0, 0};
  };

  // Whether a stencil vertex of n may leave the grid on some axis (where a periodic axis or a
  // pole wraps it): only those nodes of a wrapping block need `neighbor()`; the others take the
  // block tables like any node (moves out of the grid are `null_node` there, as without wrapping).
  bool near_wrap(Node_index n) const
  {
    const auto gi = grid_->grid_index(n);
    for(int a = 0; a < D; ++a)
      if(gi[a] < stencil_.radius || gi[a] + stencil_.radius >= grid_->sizes()[a]) return true;
    return false;
  }

  static FT dot(const Packed& c, const Packed& n)
  {
    FT r = c[0] * n[0];
    for(std::size_t k = 1; k < c.size(); ++k) r += c[k] * n[k];
    return r;
  }

  // The coefficients c with y^T N z = dot(c, N) for packed N.
  static Packed gram_coefficients(const Coordinates& y, const Coordinates& z)
  {
    Packed c;
    for(int a = 0; a < D; ++a)
      for(int b = a; b < D; ++b)
        c[internal::packed_index<D>(a, b)] = a == b ? y[a] * z[a] : y[a] * z[b] + y[b] * z[a];
    return c;
  }

  FT diagonal(Gram& g, int i) const
  {
    if(!((g.d_valid >> i) & 1u)) {
      g.d[i] = dot(dcoef_[i], g.N);
      g.d_valid |= std::uint32_t(1) << i;
    }
    return g.d[i];
  }

  FT off_diagonal(Gram& g, int k) const
  {
    const std::uint64_t bit = std::uint64_t(1) << (k & 63);
    if(!(g.o_valid[k >> 6] & bit)) {
      g.o[k] = dot(pcoef_[std::size_t(k)], g.N);
      g.o_valid[k >> 6] |= bit;
    }
    return g.o[k];
  }

  // Calls f(b) for every block b < nb, on TBB threads with Parallel_tag. An exception is that of
  // the smallest block that throws, as in the sequential loop: blocks are independent and each
  // stops at its first failure, so the message names the same node whatever the threads.
  template <class ConcurrencyTag, class F>
  static void for_each_block(std::size_t nb, const F& f)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if constexpr(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
      std::mutex mutex;
      std::exception_ptr error;
      std::atomic<std::size_t> failed(nb);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nb), [&](const tbb::blocked_range<std::size_t>& r) {
        for(std::size_t b = r.begin(); b != r.end(); ++b) {
          if(b > failed.load(std::memory_order_relaxed)) return;
          try {
            f(b);
          } catch(...) {
            std::lock_guard<std::mutex> lock(mutex);
            if(b < failed.load()) {
              failed.store(b);
              error = std::current_exception();
            }
            return;
          }
        }
      });
      if(error) std::rethrow_exception(error);
      return;
    }
#endif
    for(std::size_t b = 0; b < nb; ++b) f(b);
  }

  void build_constant_tables()
  {
    const auto& N = const_data_.n;
    for(const auto& y : y_)
      vcost_.push_back(CGAL::sqrt(internal::bilinear<FT, D>(N, y, y)));
    for(const auto& p : stencil_.pairs) {
      // Exact N-distance from x to the segment: a sharp bound for skipping.
      const Coordinates& a = y_[p[0]];
      const Coordinates& b = y_[p[1]];
      Coordinates e = a - b;
      FT ee = internal::bilinear<FT, D>(N, e, e);
      FT lam = -internal::bilinear<FT, D>(N, b, e) / ee;
      lam = (std::max)(FT(0), (std::min)(FT(1), lam));
      Coordinates c = b + lam * e;
      pair_lb_.push_back(FT(1 - 1e-9) * CGAL::sqrt(internal::bilinear<FT, D>(N, c, c)));
      FT q[4];
      bool ok = internal::invert_gram_2(internal::bilinear<FT, D>(N, y_[p[0]], y_[p[0]]),
                                        internal::bilinear<FT, D>(N, y_[p[0]], y_[p[1]]),
                                        internal::bilinear<FT, D>(N, y_[p[1]], y_[p[1]]), q);
      CGAL_assertion(ok);
      CGAL_USE(ok);
      pair_q_.insert(pair_q_.end(), q, q + 4);
      pair_q_.push_back(q[0] + q[1]);
      pair_q_.push_back(q[2] + q[3]);
      pair_q_.push_back(q[0] + q[1] + q[2] + q[3]);
    }
    for(std::size_t k = 0; k < stencil_.triples.size(); ++k) {
      const auto& t = stencil_.triples[k];
      FT gm[9], q[9];
      for(int i = 0; i < 3; ++i)
        for(int j = 0; j < 3; ++j)
          gm[3 * i + j] = internal::bilinear<FT, D>(N, y_[t[i]], y_[t[j]]);
      bool ok = internal::invert_gram_3(gm, q);
      CGAL_assertion(ok);
      CGAL_USE(ok);
      triple_q_.insert(triple_q_.end(), q, q + 9);
      FT rows[3], all(0);
      for(int i = 0; i < 3; ++i) {
        rows[i] = q[3 * i] + q[3 * i + 1] + q[3 * i + 2];
        all += rows[i];
      }
      triple_q_.insert(triple_q_.end(), rows, rows + 3);
      triple_q_.push_back(all);
      // Exact N-distance from x to the triangle: the minimiser of lambda^T G lambda on the
      // simplex is Q 1 / (1^T Q 1) when that is non-negative, else it lies on an edge.
      FT q1[3], a(0);
      for(int i = 0; i < 3; ++i) {
        q1[i] = q[3 * i] + q[3 * i + 1] + q[3 * i + 2];
        a += q1[i];
      }
      FT lb;
      if(q1[0] >= FT(0) && q1[1] >= FT(0) && q1[2] >= FT(0)) {
        lb = FT(1) / CGAL::sqrt(a);
      } else {
        lb = std::numeric_limits<FT>::infinity();
        for(int e = 0; e < 3; ++e) {
          const int pe = triple_pairs_[k][e];
          lb = (std::min)(lb, pair_lb_[pe] / FT(1 - 1e-9));
        }
      }
      triple_lb_.push_back(FT(1 - 1e-9) * lb);
    }
  }

  // A simplex cannot give less than its smallest value plus its distance from x, which is at
  // least `distance_bound()` (see `Bound`): those that cannot improve are skipped.
  void evaluate_pair(std::size_t s, Gram& gram, const Bound& bound, const FT* v, FT& best) const
  {
    const FT inf = std::numeric_limits<FT>::infinity();
    const auto& p = stencil_.pairs[s];
    FT vv[2] = {v[p[0]], v[p[1]]};
    if(!(vv[0] < inf && vv[1] < inf)) return;
    if((std::min)(vv[0], vv[1]) + (constant_ ? pair_lb_[s] : distance_bound(bound, pair_euclid_[s], pair_axis_[s])) >= best) return;
    if(constant_) {
      const FT* q = &pair_q_[7 * s];
      internal::hopf_lax_simplex<FT, 2>(q, q + 4, q[6], vv, FT(1), best, best);
      return;
    }
    FT adj[4];
    const FT det = internal::adjugate_gram_2(diagonal(gram, p[0]), off_diagonal(gram, int(s)), diagonal(gram, p[1]), adj);
    if(!(det > FT(0))) return;
    internal::hopf_lax_simplex<FT, 2>(adj, vv, det, best, best);
  }

  // Returns the edges of the triple (bit e for triple_pairs_[s][e], the edge (t_e, t_e+1)) that
  // need no evaluation: all three if the interior solution was accepted (it is the minimum over
  // the closed triangle); the two edges at vertex t_j if the minimiser over the triangle's plane
  // has only its coordinate j negative (the minimum over the triangle is on the opposite edge,
  // see `internal::hopf_lax_simplex`). On the brain band of the demo: 1.6 edge solves per
  // evaluation instead of 4.2, for 4.7 triangle solves (of which 0.4 are accepted).
  int evaluate_triple(std::size_t s, Gram& gram, const Bound& bound, const FT* v, FT& best) const
  {
    const FT inf = std::numeric_limits<FT>::infinity();
    const auto& t = stencil_.triples[s];
    FT vv[3] = {v[t[0]], v[t[1]], v[t[2]]};
    if(!(vv[0] < inf && vv[1] < inf && vv[2] < inf) ||
       (std::min)({vv[0], vv[1], vv[2]}) + (constant_ ? triple_lb_[s] : distance_bound(bound, triple_euclid_[s], triple_axis_[s])) >= best)
      return 0;
    std::uint32_t outside = 0;
    internal::Simplex_solve r;
    if(constant_) {
      const FT* q = &triple_q_[13 * s];
      r = internal::hopf_lax_simplex<FT, 3>(q, q + 9, q[12], vv, FT(1), best, best, &outside);
    } else {
      FT gm[9], adj[9];
      triple_gram(s, gram, gm);
      const FT det = internal::adjugate_gram_3(gm, adj);
      if(!(det > FT(0))) return 0;
      r = internal::hopf_lax_simplex<FT, 3>(adj, vv, det, best, best, &outside);
    }
    if(r != internal::Simplex_solve::rejected) return 7;
    // One vertex j outside: the edges at t_j (bits j and j + 2 mod 3).
    static constexpr int edges_at[8] = {0, 5, 3, 0, 6, 0, 0, 0};
    return edges_at[outside & 7];
  }

  // The full 3 x 3 Gram matrix of triple s (row-major).
  void triple_gram(std::size_t s, Gram& gram, FT* gm) const
  {
    const auto& t = stencil_.triples[s];
    const auto& tp = triple_pairs_[s];  // edges (t0, t1), (t1, t2), (t2, t0)
    const FT o01 = off_diagonal(gram, tp[0]), o12 = off_diagonal(gram, tp[1]), o20 = off_diagonal(gram, tp[2]);
    gm[0] = diagonal(gram, t[0]);
    gm[1] = gm[3] = o01;
    gm[2] = gm[6] = o20;
    gm[4] = diagonal(gram, t[1]);
    gm[5] = gm[7] = o12;
    gm[8] = diagonal(gram, t[2]);
  }

  // Bit i set if vertex i lies in a non-causal simplex for the dual tensor N: a pair with
  // G_01 < 0 (Q_01 > 0), a triple whose inverse Gram matrix has a positive off-diagonal entry,
  // read from the sign of its cofactor (det > 0), without the inverse.
  std::uint32_t noncausal_vertices(const Packed& N) const
  {
    std::uint32_t mask = 0;
    Gram gram(N);
    // One pair of each opposite couple, without a branch on the sign (unpredictable; this loop is
    // a large part of the preparation).
    for(std::size_t h = 0; h < half_pairs_.size(); ++h) {
      const int k = half_pairs_[h];
      const FT o = dot(pcoef_[std::size_t(k)], N);
      gram.o[k] = o;
      mask |= half_pair_mask_[h] & (std::uint32_t(0) - std::uint32_t(o < FT(0)));
    }
    gram.o_valid[0] = half_pairs_valid_[0];
    gram.o_valid[1] = half_pairs_valid_[1];
    if constexpr(D == 3) {
      for(std::size_t s = 0; s < stencil_.triples.size(); ++s) {
        if(std::size_t(opposite_triple_[s]) < s) continue;
        const std::uint32_t both = triple_mask_[s] | triple_mask_[opposite_triple_[s]];
        if((mask & both) == both) continue;
        FT g[9];
        triple_gram(s, gram, g);
        const FT c00 = g[4] * g[8] - g[5] * g[7];
        const FT c01 = g[5] * g[6] - g[3] * g[8];
        const FT c02 = g[3] * g[7] - g[4] * g[6];
        const FT det = g[0] * c00 + g[1] * c01 + g[2] * c02;
        if(!(det > FT(0)) || g[2] * g[7] - g[1] * g[8] > FT(0) || g[1] * g[5] - g[2] * g[4] > FT(0) ||
           g[2] * g[3] - g[0] * g[5] > FT(0))
          mask |= both;
      }
    }
    return mask;
  }

  // r[a] = 1 / sqrt(M_aa) = sqrt(det N / cofactor_aa(N)), 3D only (the 2D update does not use it).
  static void axis_factors(const Packed& n, FT* r)
  {
    static_assert(D == 3, "axis_factors: 3D only");
    const FT c0 = n[3] * n[5] - n[4] * n[4], c1 = n[0] * n[5] - n[2] * n[2], c2 = n[0] * n[3] - n[1] * n[1];
    const FT det = n[0] * c0 + n[1] * (n[4] * n[2] - n[1] * n[5]) + n[2] * (n[1] * n[4] - n[3] * n[2]);
    r[0] = CGAL::sqrt(det / c0);
    r[1] = CGAL::sqrt(det / c1);
    r[2] = CGAL::sqrt(det / c2);
  }

  static FT distance_bound(const Bound& b, FT euclid, const Axis_offsets& c)
  {
    FT d = b.scale * euclid;
    if constexpr(D == 3)
      for(int a = 0; a < D; ++a) d = (std::max)(d, c[a] * b.r[a]);
    return d;
  }

  // A lower bound of distance_bound over a set of simplices, from the smallest Euclidean distance
  // and the smallest separating offset (0 if some simplex has none).
  static FT lowest(const Bound& b, FT euclid, FT axis)
  {
    FT r = b.r[0];
    for(int a = 1; a < D; ++a) r = (std::min)(r, b.r[a]);
    return (std::max)(b.scale * euclid, axis * r);
  }

  template <std::size_t m>
  Axis_offsets axis_offsets(const std::array<int, m>& simplex) const
  {
    Axis_offsets c;
    for(int a = 0; a < D; ++a) {
      int lo = 1 << 20, hi = -(1 << 20);
      for(int i : simplex) {
        lo = (std::min)(lo, stencil_.vertices[i][a]);
        hi = (std::max)(hi, stencil_.vertices[i][a]);
      }
      const int k = lo > 0 ? lo : (hi < 0 ? -hi : 0);
      c[a] = FT(1 - 1e-9) * FT(k) * grid_->spacing()[a];
    }
    return c;
  }

  static FT smallest_separation(const std::vector<Axis_offsets>& cs)
  {
    FT r = cs.empty() ? FT(0) : std::numeric_limits<FT>::infinity();
    for(const auto& c : cs) r = (std::min)(r, *std::max_element(c.begin(), c.end()));
    return r;
  }

  // The smallest entry (0 for none: no simplex, nothing is filtered).
  static FT smallest(const std::vector<FT>& x)
  {
    return x.empty() ? FT(0) : *std::min_element(x.begin(), x.end());
  }

  static FT segment_distance(const Coordinates& a, const Coordinates& b)
  {
    Coordinates e = a - b;
    FT lam = -b.dot(e) / e.dot(e);
    lam = (std::max)(FT(0), (std::min)(FT(1), lam));
    return (b + lam * e).norm();
  }

  // Distance from x to the plane of a triple: a lower bound of its distance to the triangle.
  FT plane_distance(const std::array<int, 3>& t) const
  {
    if constexpr(D == 3) {
      Eigen::Matrix<FT, 3, 1> a = y_[t[0]], b = y_[t[1]], c = y_[t[2]];
      Eigen::Matrix<FT, 3, 1> nrm = (b - a).cross(c - a);
      return CGAL::abs(nrm.dot(a)) / nrm.norm();
    } else {
      CGAL_USE(t);
      return FT(0);
    }
  }

  const Discretization* grid_;
  Stencil stencil_;
  std::shared_ptr<const Selling> selling_;  // with selling_stencil(): every operation goes there
  std::vector<Coordinates> y_;
  std::vector<std::ptrdiff_t> delta_;
  std::vector<std::uint8_t> interior_;
  std::vector<std::uint8_t> border_code_;    // per (local slot, vertex): direction of the target block
  std::vector<std::uint16_t> border_local_;  // per (local slot, vertex): slot in the target block
  std::vector<int> opposite_, mirrored_;
  std::vector<std::uint32_t> pair_mask_, triple_mask_;
  std::vector<int> opposite_pair_, opposite_triple_;  // the simplex of the opposite vertices
  std::vector<std::array<int, 3>> triple_pairs_;
  std::vector<FT> triple_lb_;
  std::uint32_t all_vertices_ = 0;
  typedef std::array<std::uint64_t, 2> Bits;
  static void set_bit(Bits& b, std::size_t k) { b[k >> 6] |= std::uint64_t(1) << (k & 63); }
  std::vector<Bits> vertex_pairs_, vertex_triples_;  // per vertex: the simplices that contain it
  // The pairs k with opposite_pair_[k] >= k (one of each opposite couple: the same Gram entry),
  // the vertices of both, and the set of the first ones.
  std::vector<int> half_pairs_;
  std::vector<std::uint32_t> half_pair_mask_;
  Bits half_pairs_valid_{0, 0};
  bool constant_ = false;
  Node_data const_data_{Packed{}};
  std::uint32_t const_mask_ = 0;
  bool all_noncausal_ = false;  // every vertex of every node non-causal (the masks are not read)
  std::vector<Node_data> data_;          // per slot, or per node with record_of_
  // Per node, a superset of the stencil vertices that lie in a non-causal simplex, indexed as
  // data_: `may_depend_downwind()` is a necessary condition, so extra bits only add revisits, never
  // change a value. The exact set costs about 40% of the preparation in 3D (24 cofactor tests),
  // and with the implicit metric it is every vertex at every node (its normal direction is slow):
  // once `assumed_full_run` consecutive nodes of a block have all their vertices non-causal, the
  // block's other nodes are given all of them without the test.
  std::vector<std::uint32_t> mask_;
  static constexpr int assumed_full_run = 16;
  std::vector<std::uint32_t> record_of_;  // slot -> record of a sparse grid (empty if dense)
  double max_step_ = 0;
  std::vector<FT> pair_euclid_, triple_euclid_, pair_lb_;
  // The smallest distance bounds of the pairs and of the triples (per unit scale, and for a constant field)
  FT min_pair_euclid_ = 0, min_triple_euclid_ = 0, min_pair_lb_ = 0, min_triple_lb_ = 0;
  std::vector<Axis_offsets> pair_axis_, triple_axis_;
  FT min_pair_axis_ = 0, min_triple_axis_ = 0;
  std::vector<FT> vcost_, pair_q_, triple_q_;
  std::vector<Packed> dcoef_, pcoef_;  // Gram coefficients of the vertices and of the pairs
  std::vector<FT> ynorm_;              // |y_i| (1 - 1e-9): cost_i >= scale * ynorm_[i]
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_REGULAR_GRID_HOPF_LAX_UPDATE_H
