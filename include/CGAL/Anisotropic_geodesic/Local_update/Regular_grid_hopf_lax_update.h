// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_REGULAR_GRID_HOPF_LAX_UPDATE_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_REGULAR_GRID_HOPF_LAX_UPDATE_H

#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Discretization/internal/grid_block_addressing.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Selling_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/grid_hopf_lax_kernel.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/grid_node_records.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/grid_stencil_tables.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Anisotropic_geodesic {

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
  neighbours) in 3D, more accurate than the paper's axis stencils when a fast direction of the
  metric is not aligned with a grid axis (the user manual's section Stencils compares their
  accuracy and time).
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
    : grid_(&g),
      kernel_(Tables(s, g.spacing(), g.has_poles() ? g.azimuth_axis() : -1, Discretization::block_side / 2)),
      addressing_(s.vertices, s.radius)
  {
    if(s.adaptive) {
      selling_ = std::make_shared<const Selling>(g, m, s, ConcurrencyTag());
      return;
    }
    const Tables& t = kernel_.tables();
    if(internal::is_constant_tensor_field<TensorField>) {
      double lmax = 0, lmin = 0;
      const Packed n = internal::pack<FT, D>(internal::checked_spd_inverse<FT, D>(
          m(Node_index(0), g.origin()), [] { return std::string("every node (constant field)"); }, &lmax, &lmin));
      kernel_.set_constant(n);
      records_.set_constant(n, lmax, kernel_.noncausal_vertices(n));
      records_.set_max_step(t.longest / std::sqrt(lmin));
    } else {
      auto dual_tensor = [&](Node_index n, double& lmax, double& lmin) {
        return internal::pack<FT, D>(internal::checked_spd_inverse<FT, D>(
            m(n, g.coordinates(n)), [&] { return g.describe(n); }, &lmax, &lmin));
      };
      auto noncausal = [this](const Packed& n) { return kernel_.noncausal_vertices(n); };
      records_.template build<ConcurrencyTag>(g, dual_tensor, noncausal, t.all_vertices, t.longest);
    }
  }

  /// The grid.
  const Discretization& discretization() const { return *grid_; }
  /// The stencil.
  const Stencil& stencil() const { return kernel_.tables().stencil; }
  /// The number of stencil vertices (an upper bound of what `gather()` writes).
  int number_of_vertices() const { return selling_ ? Selling::max_vertices : kernel_.tables().number_of_vertices(); }

  /*!
  Writes the nodes at the stencil's vertices of `n` to `out` (`null_node` where there is none:
  outside the grid or outside the node subset) and returns their number. Because the stencil
  is symmetric these are also the nodes whose update reads `n`.
  */
  int gather(Node_index n, Node_index* out) const
  {
    if(selling_) return selling_->gather(n, out);
    return addressing_.gather(*grid_, n, out);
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
    return kernel_.evaluate(records_[n], v, best, changed);
  }

  /// An upper bound of the cost of one stencil step, over all nodes: how far above a node's
  /// value the values it depends on through non-causal simplices can lie.
  double max_step_cost() const { return selling_ ? selling_->max_step_cost() : records_.max_step(); }

  /// The position of `n` among the stencil vertices of `ids[i]`, for `ids` written by
  /// `gather(n, ids)`: the opposite offset, or on a grid with poles, for a move across a pole,
  /// the offset mirrored along the pole axis.
  int reverse_index(Node_index n, int i) const
  {
    if(selling_) return selling_->reverse_index(n, i);
    const Tables& t = kernel_.tables();
    if(grid_->has_poles() && grid_->crosses_pole(n, t.stencil.vertices[i]))
      return t.mirrored[i];
    return t.opposite[i];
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
    if(records_.all_noncausal()) return true;
    return (records_.noncausal_mask(m) >> j) & 1u;
  }

  /// The cost `sqrt(d^T N(n) d)` of the straight displacement `d` in the dual metric frozen at `n`:
  /// the exact distance for a tensor that is constant near `n`.
  FT distance(Node_index n, const Coordinates& d) const
  {
    if(selling_) return selling_->distance(n, d);
    return CGAL::sqrt(internal::bilinear<FT, D>(records_[n].n, d, d));
  }

  /// The dual tensor `N = M^-1` at node `n`.
  Eigen::Matrix<FT, D, D> dual_tensor(Node_index n) const
  {
    if(selling_) return selling_->dual_tensor(n);
    return internal::unpack<FT, D>(records_[n].n);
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
  typedef internal::Grid_stencil_tables<FT, D> Tables;

  const Discretization* grid_;
  internal::Grid_hopf_lax_kernel<FT, D> kernel_;         // stencil tables and the evaluate kernel
  internal::Grid_block_addressing<Discretization> addressing_;  // the nodes at the stencil's offsets
  internal::Grid_node_records<Discretization> records_;  // per node: N, bound factors, non-causal vertices
  std::shared_ptr<const Selling> selling_;  // with selling_stencil(): every operation goes there
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_REGULAR_GRID_HOPF_LAX_UPDATE_H
