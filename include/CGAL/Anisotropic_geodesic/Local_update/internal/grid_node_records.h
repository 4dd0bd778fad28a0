// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_NODE_RECORDS_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_NODE_RECORDS_H

#include <CGAL/Anisotropic_geodesic/internal/large_arrays.h>
#include <CGAL/Anisotropic_geodesic/internal/parallel_for.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// What the grid update reads of a node, in one record: the dual tensor N = M^-1 and the factors of
// its distance bounds (see `Grid_simplex_bound`): sqrt(lambda_min(N)) and, in 3D, 1 / sqrt(M_aa).
// The bounds only decide which simplices are skipped, so they are stored in single precision,
// rounded down: in 3D the record keeps 64 bytes, and the square roots and divisions are not paid
// at every evaluation. (The non-causal vertices are in a separate array, see `Grid_node_records`:
// they are read for the neighbours of a changed node, where a dense array of 4 bytes per node is
// more cache-friendly.)
template <class FT, int D>
struct Grid_node_record
{
  typedef Packed_symmetric<FT, D> Packed;
  Grid_node_record() {}  // uninitialised (see `Grid_node_records`)
  explicit Grid_node_record(const Packed& p) : n(p), scale(0), r{} {}
  Packed n;
  float scale;
  float r[D == 3 ? 3 : 1];  // (unused in 2D)

  // The bound factors of a record whose tensor M has largest eigenvalue lmax.
  void set_bounds(double lmax)
  {
    scale = lower_float(1.0 / std::sqrt(lmax));
    if constexpr(D == 3) {
      FT f[3];
      axis_factors(n, f);
      for(int a = 0; a < 3; ++a) r[a] = lower_float(CGAL::to_double(f[a]));
    } else {
      r[0] = 0;
    }
  }

  // x rounded down to single precision (x >= 0): a lower bound stays one.
  static float lower_float(double x)
  {
    float f = float(x);
    if(double(f) > x) f = std::nextafter(f, 0.0f);
    return f;
  }

  // f[a] = 1 / sqrt(M_aa) = sqrt(det N / cofactor_aa(N)), 3D only (the 2D update does not use it).
  static void axis_factors(const Packed& p, FT* f)
  {
    static_assert(D == 3, "axis_factors: 3D only");
    const FT c0 = p[3] * p[5] - p[4] * p[4], c1 = p[0] * p[5] - p[2] * p[2], c2 = p[0] * p[3] - p[1] * p[1];
    const FT det = p[0] * c0 + p[1] * (p[4] * p[2] - p[1] * p[5]) + p[2] * (p[1] * p[4] - p[3] * p[2]);
    f[0] = CGAL::sqrt(det / c0);
    f[1] = CGAL::sqrt(det / c1);
    f[2] = CGAL::sqrt(det / c2);
  }
};

// The per-node records of the grid update and, beside them, a superset of each node's stencil
// vertices that lie in a non-causal simplex (4 bytes). A constant field has one record. On a grid
// whose blocks are at most three quarters full (a narrow band) the records are stored per node and
// found through a table of 4 bytes per slot: 68 bytes per band node in 3D instead of 68 per slot.
template <class Grid>
class Grid_node_records
{
public:
  typedef typename Grid::FT FT;
  typedef typename Grid::Node_index Node_index;
  static constexpr int D = Grid::dimension;
  typedef Grid_node_record<FT, D> Record;
  typedef Packed_symmetric<FT, D> Packed;

  // One record for every node: the tensor `n` (checked and inverted by the caller).
  void set_constant(const Packed& n, double lmax, std::uint32_t noncausal)
  {
    constant_ = true;
    const_data_ = Record(n);
    const_data_.set_bounds(lmax);
    const_mask_ = noncausal;
  }

  // Evaluates `tensor(n)` (the dual tensor, with its extreme eigenvalues: `Dual_tensor` returns
  // `Packed` and writes `lmax`, `lmin`) at every node, block by block with `ConcurrencyTag`, and
  // `noncausal(N)` (the vertex mask of the non-causal simplices) for the nodes that need it.
  // `longest` is the largest stencil vector: `max_step_cost()` is `longest / sqrt(lmin)` at worst.
  // An exception is that of the smallest node that throws, whatever the threads.
  template <class ConcurrencyTag, class Dual_tensor, class Noncausal>
  void build(const Grid& g, const Dual_tensor& tensor, const Noncausal& noncausal, std::uint32_t all_vertices,
             double longest)
  {
    const std::size_t nblocks = g.number_of_blocks();
    std::vector<std::uint32_t> first_record(nblocks + 1, 0);
    const bool compact = 4 * g.number_of_nodes() < 3 * g.number_of_slots() &&
                         g.number_of_nodes() < std::size_t(std::numeric_limits<std::uint32_t>::max());
    if(compact) {
      for(std::size_t b = 0; b < nblocks; ++b) {
        std::uint32_t count = 0;
        for(std::size_t l = 0; l < Grid::block_size; ++l)
          count += g.is_node(Node_index(b * Grid::block_size + l)) ? 1 : 0;
        first_record[b + 1] = first_record[b] + count;
      }
      resize_large(record_of_, g.number_of_slots());
    }
    // (Record's constructor leaves it uninitialised: the threads below write each record first,
    // so its pages are also mapped by them, not by this thread.)
    resize_large(data_, compact ? g.number_of_nodes() : g.number_of_slots());
    resize_large(mask_, data_.size());
    // (Filled with assign(): the sized constructor here draws a false -Wfree-nonheap-object from GCC 12.)
    std::vector<double> block_step;
    block_step.assign(nblocks, 0.0);
    parallel_for<ConcurrencyTag>(nblocks, [&](std::size_t b) {
      block_step[b] = build_block(g, b, first_record[b], compact, tensor, noncausal, all_vertices, longest);
    });
    for(double st : block_step) max_step_ = (std::max)(max_step_, st);
    // With the implicit metric every vertex of every node is in a non-causal simplex (its normal
    // direction is slow): then `may_depend_downwind()` need not read the masks.
    std::uint32_t all = all_vertices;
    for(std::size_t r = 0; r < data_.size(); ++r)
      if(compact || g.is_node(Node_index(r))) all &= mask_[r];
    all_noncausal_ = all == all_vertices;
  }

  bool is_constant() const { return constant_; }
  const Record& operator[](Node_index n) const { return constant_ ? const_data_ : data_[record(n)]; }
  std::uint32_t noncausal_mask(Node_index n) const { return constant_ ? const_mask_ : mask_[record(n)]; }
  // Every vertex of every node non-causal (the masks need not be read).
  bool all_noncausal() const { return all_noncausal_; }
  double max_step() const { return max_step_; }
  void set_max_step(double s) { max_step_ = s; }

private:
  // The records of block b; returns the largest step cost of its nodes.
  template <class Dual_tensor, class Noncausal>
  double build_block(const Grid& g, std::size_t b, std::uint32_t record, bool compact, const Dual_tensor& tensor,
                     const Noncausal& noncausal, std::uint32_t all_vertices, double longest)
  {
    const Node_index first = Node_index(b * Grid::block_size);
    const Node_index last = Node_index(first + Grid::block_size);
    double step = 0;
    int full_run = 0;  // consecutive nodes of this block with every vertex non-causal
    for(Node_index n = first; n != last; ++n) {
      const bool node = g.is_node(n);
      if(compact) record_of_[n] = node ? record : std::uint32_t(-1);
      if(!node) {
        if(!compact) {  // never read; defined all the same
          data_[n] = Record(Packed{});
          mask_[n] = 0;
        }
        continue;
      }
      const std::size_t r = compact ? std::size_t(record++) : std::size_t(n);
      Record& nd = data_[r];
      double lmax = 0, lmin = 0;
      nd.n = tensor(n, lmax, lmin);
      nd.set_bounds(lmax);
      step = (std::max)(step, longest / std::sqrt(lmin));
      // After `assumed_full_run` such nodes the rest of the block is taken to be alike without
      // the test (a superset of the non-causal vertices only adds revisits: see `mask_`).
      if(full_run >= assumed_full_run) {
        mask_[r] = all_vertices;
      } else {
        mask_[r] = noncausal(nd.n);
        full_run = mask_[r] == all_vertices ? full_run + 1 : 0;
      }
    }
    return step;
  }

  // The index of n's entries in data_ and mask_ (not for a constant field).
  std::size_t record(Node_index n) const { return record_of_.empty() ? std::size_t(n) : std::size_t(record_of_[n]); }

  bool constant_ = false;
  Record const_data_{Packed{}};
  std::uint32_t const_mask_ = 0;
  bool all_noncausal_ = false;
  std::vector<Record> data_;  // per slot, or per node with record_of_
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
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_NODE_RECORDS_H
