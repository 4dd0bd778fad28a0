// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_SELLING_UPDATE_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_SELLING_UPDATE_H

#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/eulerian_quadratic.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/selling_decomposition.h>
#include <CGAL/Anisotropic_geodesic/internal/large_arrays.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>
#include <CGAL/Anisotropic_geodesic/internal/parallel_for.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSolver

\brief The adaptive-stencil (Selling) local update of a discretization: the primary template
is only declared; `Regular_grid` has the specialization.
*/
template <class Discretization, class TensorField>
class Selling_update;

/*!
\ingroup PkgAnisotropicGeodesicSolver

\brief The Eulerian update with Selling's adaptive stencils on a `Regular_grid` (Mirebeau,
"Anisotropic fast-marching on cartesian grids using lattice basis reduction", SINUM 2014).

In grid units (the index space, where the grid steps are 1) the equation
`sqrt(grad g^T M grad g) = 1` reads `sqrt(grad_k g^T A grad_k g) = 1` with
`A = H^-1 M H^-1`, `H = diag(spacing)`. At each node `x` the tensor `A(x)` is decomposed by
Selling's algorithm as `A = sum_k rho_k e_k e_k^T`, with `rho_k >= 0` and integer offsets `e_k`
from an obtuse superbase (3 offsets in 2D, 6 in 3D; offsets of weight zero are dropped, so an
isotropic metric gives the 4 or 6 axis neighbours). The update solves
\code
sum_k rho_k max(0, u - u(x - e_k), u - u(x + e_k))^2 = 1
\endcode
for `u`, by sorting the values `w_k = min(u(x - e_k), u(x + e_k))` and solving one quadratic
per active set. The scheme is monotone (a lower neighbour value never raises `u`) and causal
(`u` exceeds every value it uses), so a node never depends on a neighbour whose value is not
below its own (`may_depend_downwind()` is `false`), and it converges to first order (consistent
because the decomposition is exact: `sum rho_k e_k e_k^T = A` to a few ulps).

The offsets grow with the anisotropy (about its square root), and they differ from node to node:
the stencil is not symmetric, so the solver finds the nodes that read a node through the
reversed stencils (`for_each_dependent()`): for a constant field on a grid without poles the
opposite offsets (`x` reads `x + e` if and only if `x + e` reads `x`), otherwise lists built at
construction (5 bytes per stencil entry).

Boundary: an offset that leaves the grid, or the node subset of a band, reads no value, so of
its pair only the other side is used, and a pair with no side present is dropped from the sum
(a one-sided boundary scheme: the derivative along that offset is left free). Periodic axes wrap
and poles reflect through the grid's `neighbor()`.

Second order: `evaluate_second_order()` uses the one-sided difference `(3u - 4u_1 + u_2) / 2`
along an offset where the second neighbour `u_2 = u(x +- 2 e_k)` exists and is upwind
(`u_2 <= u_1`), and the first-order difference elsewhere; the solver applies it in passes after
the first-order solve (see `Fim_options::order`).

Storage: for a constant field on a grid without poles, one decomposition; otherwise per node the
weights and offsets (`(D (D + 1) / 2) (sizeof(FT) + 2 D)` bytes), the node indices of the
stencil (4 bytes per entry) and the reversed lists.

\cgalModels `FimLocalUpdate`
*/
template <class Traits, int D, class TensorField>
class Selling_update<Regular_grid<Traits, D>, TensorField>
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
  /// The stencil type (only `selling_stencil()` is accepted).
  typedef Grid_stencil<D> Stencil;
  /// The offsets of one decomposition: 3 in 2D, 6 in 3D.
  static constexpr int offsets_per_node = D * (D + 1) / 2;
  /// The largest number of stencil vertices of a node (each offset with both signs).
  static constexpr int max_vertices = 2 * offsets_per_node;

  /// The stencil: `selling_stencil<D>()`.
  static Stencil default_stencil() { return selling_stencil<D>(); }

  /*!
  Prepares the update of grid `g` for tensor field `m`: evaluates and checks the tensor at every
  node and decomposes it, in parallel with `CGAL::Parallel_tag` (then `m` is called from several
  threads at once).
  \throws Invalid_input if a tensor is not finite or not symmetric positive definite (naming the
  node of smallest index where it is not), if an offset exceeds 32767 grid steps (anisotropy far
  beyond 1e8), or if `s` is not the Selling stencil.
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Selling_update(const Discretization& g, const TensorField& m, const Stencil& s = default_stencil(),
                 ConcurrencyTag = ConcurrencyTag())
    : grid_(&g)
  {
    if(!s.adaptive)
      throw Invalid_input("Selling_update: the stencil '" + s.name + "' is not the Selling stencil (selling_stencil())");
    uniform_ = internal::is_constant_tensor_field<TensorField> && !g.has_poles();
    if(internal::is_constant_tensor_field<TensorField>) {
      Node_data nd;
      prepare(nd, m(Node_index(0), g.origin()), [] { return std::string("every node (constant field)"); });
      if(uniform_) {
        const_ = nd;
        for(int i = 0; i < 2 * nd.count; ++i) delta_[i] = Discretization::in_block_delta(vertex_offset(nd, i));
        radius_ = 0;
        for(int k = 0; k < nd.count; ++k)
          for(int a = 0; a < D; ++a) radius_ = (std::max)(radius_, std::abs(int(nd.offset[k][a])));
        max_step_ = nd.step;
        return;
      }
      build<ConcurrencyTag>([&](Node_index, Node_data& out, std::array<std::array<int, D>, D + 1>*) { out = nd; });
    } else {
      build<ConcurrencyTag>([&](Node_index n, Node_data& out, std::array<std::array<int, D>, D + 1>* warm) {
        prepare(out, m(n, g.coordinates(n)), [&] { return g.describe(n); }, warm);
      });
    }
  }

  /// The grid.
  const Discretization& discretization() const { return *grid_; }
  /// The stencil (`selling_stencil<D>()`: the offsets are per node).
  Stencil stencil() const { return selling_stencil<D>(); }

  /*!
  Writes to `out` the nodes at the stencil vertices of `n`, `x + e_k` at position `2k` and
  `x - e_k` at `2k + 1` for the offsets `e_k` of positive weight (`null_node` where there is
  none), and returns their number.
  */
  int gather(Node_index n, Node_index* out) const
  {
    if(!uniform_) {
      const std::size_t r = record(n);
      const int nv = 2 * data_[r].count;
      const Node_index* ids = &ids_[r * max_vertices];
      for(int i = 0; i < nv; ++i) out[i] = ids[i];
      return nv;
    }
    const int nv = 2 * const_.count;
    const std::size_t b = Discretization::block_of(n);
    if(!grid_->needs_wrapping(b) && interior(n)) {
      const bool full = grid_->is_full_block(b);
      for(int i = 0; i < nv; ++i) {
        const Node_index id = Node_index(std::ptrdiff_t(n) + delta_[i]);
        out[i] = full || grid_->is_node(id) ? id : Discretization::null_node;
      }
    } else {
      for(int i = 0; i < nv; ++i) out[i] = grid_->neighbor(n, vertex_offset(const_, i));
    }
    return nv;
  }

  /*!
  The updated value of `n` from the values `v` at its stencil vertices (in the order of
  `gather()`, `+infinity` where there is none): the minimum of `best` and of the solution of
  the Eulerian equation. (`changed` is not used: the update is cheap and always complete.)
  */
  FT evaluate(Node_index n, const FT* v, FT best, std::uint32_t changed = ~std::uint32_t(0)) const
  {
    CGAL_USE(changed);
    const Node_data& nd = data(n);
    FT w[offsets_per_node], c[offsets_per_node];
    int m = 0;
    for(int k = 0; k < nd.count; ++k) {
      const FT wk = (std::min)(v[2 * k], v[2 * k + 1]);
      // A value not below `best` is inactive at any solution below `best` (causality).
      if(wk < best) {
        w[m] = wk;
        c[m] = nd.weight[k];
        ++m;
      }
    }
    const FT u = internal::eulerian_update<FT>(w, c, m);
    return u < best ? u : best;
  }

  /*!
  The second-order update of `n` (see the class description): `v1` at the stencil vertices
  (`gather()`), `v2` at the vertices twice as far (`gather_second()`). If `shift1` and `shift2` are
  not null they are added to the first- and second-order one-sided differences of each vertex
  (source factoring: `Fim_options::source_factoring`). Only the vertices whose bit is set in
  `upwind` take part (the solver clears the single sides, at the border, that are downwind in the
  first-order solution: with the corrections they could otherwise enter the sum). Returns the new value, which may be above or below the current one (the scheme is not
  monotone).
  */
  FT evaluate_second_order(Node_index n, const FT* v1, const FT* v2, const FT* shift1 = nullptr,
                           const FT* shift2 = nullptr, std::uint32_t upwind = ~std::uint32_t(0)) const
  {
    const Node_data& nd = data(n);
    FT w[offsets_per_node], c[offsets_per_node];
    const FT inf = std::numeric_limits<FT>::infinity();
    int m = 0;
    for(int k = 0; k < nd.count; ++k) {
      // The upwind side: the smaller first neighbour among those allowed.
      const bool p = (upwind >> (2 * k)) & 1u, q = (upwind >> (2 * k + 1)) & 1u;
      if(!p && !q) continue;
      const int i = !p || (q && v1[2 * k + 1] < v1[2 * k]) ? 2 * k + 1 : 2 * k;
      const FT a = v1[i];
      if(!(a < inf)) continue;
      const FT b = v2[i];
      if(b <= a) {
        // (3u - 4a + b) / 2 + s = 3/2 (u - ((4a - b) / 3 - 2 s / 3))
        w[m] = (FT(4) * a - b) / FT(3) - (shift2 ? FT(2) * shift2[i] / FT(3) : FT(0));
        c[m] = FT(2.25) * nd.weight[k];
      } else {
        w[m] = a - (shift1 ? shift1[i] : FT(0));
        c[m] = nd.weight[k];
      }
      ++m;
    }
    return internal::eulerian_update<FT>(w, c, m);
  }

  /// Writes the nodes `x +- 2 e_k`, in the order of `gather()`, and returns their number.
  int gather_second(Node_index n, Node_index* out) const
  {
    const Node_data& nd = data(n);
    if(uniform_ && 2 * radius_ < Discretization::block_side / 2 && !grid_->needs_wrapping(Discretization::block_of(n)) &&
       interior(n, 2 * radius_)) {
      const bool full = grid_->is_full_block(Discretization::block_of(n));
      for(int i = 0; i < 2 * nd.count; ++i) {
        const Node_index id = Node_index(std::ptrdiff_t(n) + 2 * delta_[i]);
        out[i] = full || grid_->is_node(id) ? id : Discretization::null_node;
      }
      return 2 * nd.count;
    }
    for(int i = 0; i < 2 * nd.count; ++i) {
      std::array<int, D> o = vertex_offset(nd, i);
      for(int a = 0; a < D; ++a) o[a] *= 2;
      out[i] = grid_->neighbor(n, o);
    }
    return 2 * nd.count;
  }

  /// The displacement, in the grid's coordinates, of stencil vertex `i` of `n` (`+- e_k` times the
  /// spacing).
  Coordinates vertex_displacement(Node_index n, int i) const
  {
    const std::array<int, D> o = vertex_offset(data(n), i);
    Coordinates y;
    for(int a = 0; a < D; ++a) y[a] = FT(o[a]) * grid_->spacing()[a];
    return y;
  }

  /// The offset (grid steps) and the weight of stencil vertex `i` of `n` (the weight of `e_k` for
  /// both `2k` and `2k + 1`).
  std::pair<std::array<int, D>, FT> vertex(Node_index n, int i) const
  {
    const Node_data& nd = data(n);
    return {vertex_offset(nd, i), nd.weight[i / 2]};
  }

  /// Whether the solver must ask `for_each_dependent()` for the nodes that read a node (always:
  /// the stencils are not symmetric in general).
  bool lists_dependents() const { return true; }

  /*!
  Calls `f(m, j)` for every node `m` whose stencil vertex `j` (position in `gather(m)`) is `n`.
  */
  template <class F>
  void for_each_dependent(Node_index n, const F& f) const
  {
    if(uniform_) {
      Node_index ids[max_vertices];
      const int nv = gather(n, ids);
      for(int i = 0; i < nv; ++i)
        if(ids[i] != Discretization::null_node) f(ids[i], i ^ 1);
      return;
    }
    const std::size_t r = record(n);
    for(std::uint32_t k = rev_first_[r]; k != rev_first_[r + 1]; ++k) f(rev_[k].node, int(rev_[k].vertex));
  }

  /// Meaningless for this update (the solver uses `for_each_dependent()`): the opposite position.
  int reverse_index(Node_index, int i) const { return i ^ 1; }

  /// `false`: the update is causal (its value exceeds every value it uses).
  bool may_depend_downwind(Node_index, int) const { return false; }

  /// The cost `sqrt(d^T M(n)^-1 d)` of the straight displacement `d` in the metric frozen at `n`.
  FT distance(Node_index n, const Coordinates& d) const
  {
    const Eigen::Matrix<FT, D, D> N = dual_tensor(n);
    return CGAL::sqrt(FT(d.dot(N * d)));
  }

  /// The dual tensor `N = M^-1` at `n`, rebuilt from the decomposition (`M = H A H`).
  Eigen::Matrix<FT, D, D> dual_tensor(Node_index n) const
  {
    const Node_data& nd = data(n);
    Eigen::Matrix<FT, D, D> M = Eigen::Matrix<FT, D, D>::Zero();
    for(int k = 0; k < nd.count; ++k) {
      Coordinates y;
      for(int a = 0; a < D; ++a) y[a] = FT(nd.offset[k][a]) * grid_->spacing()[a];
      M += nd.weight[k] * y * y.transpose();
    }
    Eigen::Matrix<FT, D, D> N = M.inverse();
    return FT(0.5) * (N + N.transpose());
  }

  /// An upper bound of the cost of one stencil step over all nodes, `max sqrt(y^T M^-1 y)` over
  /// the offsets `y` (in coordinates) of positive weight.
  double max_step_cost() const { return max_step_; }

  /// The number of stencil entries of `n` (`gather()`'s count).
  int number_of_vertices(Node_index n) const { return 2 * data(n).count; }

  /// \cond SKIP_IN_MANUAL
  // The solver's hook for order 2 (`Fim_options::order`).
  const Selling_update* second_order_update() const { return this; }
  /// \endcond

private:
  typedef std::array<std::array<int, D>, D + 1> Superbase;

  struct Node_data
  {
    FT weight[offsets_per_node];
    std::array<std::int16_t, D> offset[offsets_per_node];
    std::int32_t count = 0;  // offsets of positive weight (first)
    double step = 0;         // the largest cost of an offset
  };

  struct Reverse_entry
  {
    Node_index node;
    std::uint8_t vertex;
  };

  static std::array<int, D> vertex_offset(const Node_data& nd, int i)
  {
    std::array<int, D> o;
    const int sign = (i & 1) ? -1 : 1;
    for(int a = 0; a < D; ++a) o[a] = sign * int(nd.offset[i / 2][a]);
    return o;
  }

  // Checks M, decomposes A = H^-1 M H^-1, keeps the offsets of positive weight.
  template <class Where>
  void prepare(Node_data& nd, const Eigen::Matrix<FT, D, D>& M, const Where& where, Superbase* warm = nullptr) const
  {
    double lmax = 0, lmin = 0;
    const Eigen::Matrix<FT, D, D> N = internal::checked_spd_inverse<FT, D>(M, where, &lmax, &lmin);
    Eigen::Matrix<double, D, D> A;
    for(int a = 0; a < D; ++a)
      for(int b = 0; b < D; ++b)
        A(a, b) = CGAL::to_double(M(a, b)) / (CGAL::to_double(grid_->spacing()[a]) * CGAL::to_double(grid_->spacing()[b]));
    const internal::Selling_decomposition<D> r = internal::selling_decomposition<D>(A, warm);
    if(warm) *warm = r.superbase;
    nd.count = 0;
    nd.step = 0;
    for(int s = 0; s < offsets_per_node; ++s) {
      if(!(r.weights[s] > 0)) continue;
      Coordinates y;
      for(int a = 0; a < D; ++a) {
        if(std::abs(r.offsets[s][a]) > 32767)
          throw Invalid_input("Selling_update: the tensor at " + where() +
                              " needs an offset of more than 32767 grid steps (anisotropy too large)");
        nd.offset[nd.count][a] = std::int16_t(r.offsets[s][a]);
        y[a] = FT(r.offsets[s][a]) * grid_->spacing()[a];
      }
      nd.weight[nd.count] = FT(r.weights[s]);
      nd.step = (std::max)(nd.step, std::sqrt(CGAL::to_double(y.dot(N * y))));
      ++nd.count;
    }
    for(int k = nd.count; k < offsets_per_node; ++k) {
      nd.weight[k] = FT(0);
      nd.offset[k].fill(0);
    }
  }

  // Per node: the decomposition (`prepare(n, record, warm superbase)`), the stencil's node
  // indices, then the reversed lists.
  template <class ConcurrencyTag, class Prepare>
  void build(const Prepare& prepare_node)
  {
    const Discretization& g = *grid_;
    const std::size_t nblocks = g.number_of_blocks();
    std::vector<std::uint32_t> first_record;
    first_record.assign(nblocks + 1, 0);
    for(std::size_t b = 0; b < nblocks; ++b) {
      std::uint32_t count = 0;
      for(std::size_t l = 0; l < Discretization::block_size; ++l)
        count += g.is_node(Node_index(b * Discretization::block_size + l)) ? 1 : 0;
      first_record[b + 1] = first_record[b] + count;
    }
    const std::size_t nrec = first_record[nblocks];
    internal::resize_large(record_of_, g.number_of_slots());
    internal::resize_large(data_, nrec);
    internal::resize_large(ids_, nrec * max_vertices);
    // (Filled with assign(): the sized constructor here draws a false -Wfree-nonheap-object from GCC 12.)
    std::vector<double> block_step;
    block_step.assign(nblocks, 0.0);
    // The exception of the smallest block that throws, whatever the threads.
    internal::parallel_for<ConcurrencyTag>(nblocks, [&](std::size_t b) {
      std::uint32_t r = first_record[b];
      Superbase warm = internal::canonical_superbase<D>();
      double step = 0;
      for(std::size_t l = 0; l < Discretization::block_size; ++l) {
        const Node_index n = Node_index(b * Discretization::block_size + l);
        if(!g.is_node(n)) {
          record_of_[n] = std::uint32_t(-1);
          continue;
        }
        record_of_[n] = r;
        Node_data& nd = data_[r];
        prepare_node(n, nd, &warm);
        step = (std::max)(step, nd.step);
        Node_index* ids = &ids_[std::size_t(r) * max_vertices];
        for(int i = 0; i < max_vertices; ++i)
          ids[i] = i < 2 * nd.count ? g.neighbor(n, vertex_offset(nd, i)) : Discretization::null_node;
        ++r;
      }
      block_step[b] = step;
    });
    for(double s : block_step) max_step_ = (std::max)(max_step_, s);
    // The reversed stencils: entry (x, i) in the list of y when vertex i of x is y.
    internal::assign_large(rev_first_, nrec + 1, std::uint32_t(0));
    for(std::size_t r = 0; r < nrec; ++r)
      for(int i = 0; i < 2 * data_[r].count; ++i) {
        const Node_index y = ids_[r * max_vertices + i];
        if(y != Discretization::null_node) ++rev_first_[record_of_[y] + 1];
      }
    for(std::size_t r = 0; r < nrec; ++r) rev_first_[r + 1] += rev_first_[r];
    internal::resize_large(rev_, std::size_t(rev_first_[nrec]));
    std::vector<std::uint32_t> fill(rev_first_.begin(), rev_first_.end() - 1);
    for(std::size_t b = 0; b < nblocks; ++b)
      for(std::size_t l = 0; l < Discretization::block_size; ++l) {
        const Node_index x = Node_index(b * Discretization::block_size + l);
        if(!g.is_node(x)) continue;
        const std::size_t r = record_of_[x];
        for(int i = 0; i < 2 * data_[r].count; ++i) {
          const Node_index y = ids_[r * max_vertices + i];
          if(y != Discretization::null_node) rev_[fill[record_of_[y]]++] = Reverse_entry{x, std::uint8_t(i)};
        }
      }
  }

  // Whether every vertex of n stays in n's block (the slot arithmetic of `delta_` holds).
  bool interior(Node_index n) const { return interior(n, radius_); }
  bool interior(Node_index n, int radius) const
  {
    const auto li = Discretization::local_index(n);
    for(int a = 0; a < D; ++a)
      if(li[a] < radius || li[a] >= Discretization::block_side - radius) return false;
    return true;
  }

  std::size_t record(Node_index n) const { return std::size_t(record_of_[n]); }
  const Node_data& data(Node_index n) const { return uniform_ ? const_ : data_[record(n)]; }

  const Discretization* grid_;
  bool uniform_ = false;  // one decomposition for every node, symmetric stencil
  Node_data const_;
  std::ptrdiff_t delta_[max_vertices] = {};
  int radius_ = 0;
  double max_step_ = 0;
  std::vector<std::uint32_t> record_of_;  // slot -> record
  std::vector<Node_data> data_;
  std::vector<Node_index> ids_;  // per record, max_vertices entries
  std::vector<std::uint32_t> rev_first_;
  std::vector<Reverse_entry> rev_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_SELLING_UPDATE_H
