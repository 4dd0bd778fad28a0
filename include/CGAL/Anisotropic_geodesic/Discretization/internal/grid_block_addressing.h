// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_INTERNAL_GRID_BLOCK_ADDRESSING_H
#define CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_INTERNAL_GRID_BLOCK_ADDRESSING_H

#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The nodes at a stencil's offsets from a node of a `Regular_grid`, found without the grid's
// general `neighbor()` for most nodes: inside a block (away from its border by the stencil's
// radius) a neighbour is a fixed slot difference; near the border, a table per (slot in the block,
// offset) gives the direction code of the target block and the slot in it, and the grid's table
// of adjacent blocks does the rest. Only nodes of a wrapping block (periodic axis or pole) within
// the radius of the grid's edge need `neighbor()`.
template <class Grid>
class Grid_block_addressing
{
public:
  typedef typename Grid::Node_index Node_index;
  static constexpr int D = Grid::dimension;
  static_assert(D == 2 || D == 3, "Grid_block_addressing: 2D or 3D grids");

  Grid_block_addressing() = default;

  Grid_block_addressing(const std::vector<std::array<int, D>>& offsets, int radius)
    : offsets_(offsets), radius_(radius)
  {
    const std::size_t nv = offsets_.size();
    for(const auto& o : offsets_) delta_.push_back(Grid::in_block_delta(o));
    border_code_.assign(Grid::block_size * nv, 0);
    border_local_.assign(Grid::block_size * nv, 0);
    interior_.assign(Grid::block_size, 0);
    for(std::size_t l = 0; l < Grid::block_size; ++l) {
      const auto li = Grid::local_index(Node_index(l));
      for(std::size_t i = 0; i < nv; ++i) {
        int code = 0, pow3 = 1;
        std::size_t target = 0;
        for(int a = 0; a < D; ++a, pow3 *= 3) {
          const int t = li[a] + offsets_[i][a];
          const int d = t < 0 ? -1 : (t >= Grid::block_side ? 1 : 0);
          code += (d + 1) * pow3;
          target |= std::size_t(t - d * Grid::block_side) << (a * Grid::block_bits);
        }
        border_code_[l * nv + i] = std::uint8_t(code);
        border_local_[l * nv + i] = std::uint16_t(target);
      }
      bool in = true;
      for(int a = 0; a < D; ++a) in = in && li[a] >= radius_ && li[a] < Grid::block_side - radius_;
      interior_[l] = in;
    }
  }

  // Writes the node at each offset of `n` to `out` (`null_node` where there is none: outside the
  // grid or outside the node subset) and returns the number of offsets.
  int gather(const Grid& g, Node_index n, Node_index* out) const
  {
    const int nv = int(offsets_.size());
    const std::size_t b = Grid::block_of(n);
    const std::size_t local = std::size_t(n) & (Grid::block_size - 1);
    if(g.needs_wrapping(b) && near_wrap(g, n)) {
      for(int i = 0; i < nv; ++i) out[i] = g.neighbor(n, offsets_[i]);
    } else if(interior_[local]) {
      if(g.is_full_block(b)) {
        for(int i = 0; i < nv; ++i) out[i] = Node_index(std::ptrdiff_t(n) + delta_[i]);
      } else {
        for(int i = 0; i < nv; ++i) {
          const Node_index id = Node_index(std::ptrdiff_t(n) + delta_[i]);
          out[i] = g.is_node(id) ? id : Grid::null_node;
        }
      }
    } else {
      // Near the block border: the target block from the grid's table of adjacent blocks.
      const std::uint8_t* code = &border_code_[local * std::size_t(nv)];
      const std::uint16_t* target = &border_local_[local * std::size_t(nv)];
      for(int i = 0; i < nv; ++i) {
        const std::int32_t nb = g.neighbor_block(b, code[i]);
        if(nb == -2) {
          out[i] = g.neighbor(n, offsets_[i]);
        } else if(nb < 0) {
          out[i] = Grid::null_node;
        } else {
          const Node_index id = Node_index(std::size_t(nb) * Grid::block_size + target[i]);
          out[i] = g.is_node(id) ? id : Grid::null_node;
        }
      }
    }
    return nv;
  }

private:
  // Whether an offset of n may leave the grid on some axis (where a periodic axis or a pole wraps
  // it): only those nodes of a wrapping block need `neighbor()`; the others take the block tables
  // like any node (moves out of the grid are `null_node` there, as without wrapping).
  bool near_wrap(const Grid& g, Node_index n) const
  {
    const auto gi = g.grid_index(n);
    for(int a = 0; a < D; ++a)
      if(gi[a] < radius_ || gi[a] + radius_ >= g.sizes()[a]) return true;
    return false;
  }

  std::vector<std::array<int, D>> offsets_;
  int radius_ = 0;
  std::vector<std::ptrdiff_t> delta_;         // per offset: the slot difference inside a block
  std::vector<std::uint8_t> interior_;        // per local slot: all offsets stay in the block
  std::vector<std::uint8_t> border_code_;     // per (local slot, offset): direction of the target block
  std::vector<std::uint16_t> border_local_;   // per (local slot, offset): slot in the target block
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_INTERNAL_GRID_BLOCK_ADDRESSING_H
