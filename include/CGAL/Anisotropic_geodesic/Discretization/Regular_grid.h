// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_REGULAR_GRID_H
#define CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_REGULAR_GRID_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief A regular grid of dimension `D` (2 or 3) with per-axis spacing and optionally
periodic axes, possibly restricted to a sparse subset of its nodes (a narrow band).

Node `(i_0, ..., i_{D-1})` sits at `origin + (i_0 h_0, ..., i_{D-1} h_{D-1})`. A periodic
axis of `n` nodes has period `n h`: node `n - 1` is followed by node `0`, and no seam node is
duplicated.

A 2D grid may also have *poles* (`with_poles()`), for a sphere-like chart
`(theta, phi)` whose metric degenerates at both ends of the polar axis: the nodes are
staggered, half a cell away from each pole, and the neighbour across a pole of node `(0, i)`
is `(0, i + n_phi / 2)` (method notes, section 1). The azimuthal axis is periodic with an even
number of nodes. Every operation works in the reflected chart across a pole, so the local
update, the interpolation and the point sources need no special case.

Storage is organised in *blocks*: square (2D, 32 x 32) or cubic (3D, 8 x 8 x 8) bricks of
nodes. Only bricks that hold at least one node are allocated, so memory is proportional to
the number of nodes used (plus one 32-bit entry per brick of the bounding grid), and a
thin band inside a large bounding grid stays small. Node indices are *slots*: block
`b` owns slots `[b * block_size, (b + 1) * block_size)`; slots of a brick that lie outside
the grid or outside the node subset are not nodes (`is_node()` is false). The blocks are
also the unit of work of the block-based Fast Iterative Method.

\tparam Traits a model of `AnisotropicGeodesicTraits`
\tparam D the dimension, 2 or 3

\cgalModels `FimDiscretization`
*/
template <class Traits, int D>
class Regular_grid
{
  static_assert(D == 2 || D == 3, "Regular_grid: D must be 2 or 3");

public:
  /// \name Types
  /// @{

  /// The number type.
  typedef typename Traits::FT FT;
  /// Index of a node slot.
  typedef std::uint32_t Node_index;
  /// Integer grid coordinates `(i, j)` or `(i, j, k)`.
  typedef std::array<int, D> Grid_index;
  /// Integer offset between grid nodes.
  typedef std::array<int, D> Offset;
  /// Point coordinates in the grid's space.
  typedef Eigen::Matrix<FT, D, 1> Coordinates;
  /// @}

  /// The dimension of the grid.
  static constexpr int dimension = D;
  /// log2 of the side of a block.
  static constexpr int block_bits = (D == 2) ? 5 : 3;
  /// The number of nodes along each side of a block.
  static constexpr int block_side = 1 << block_bits;
  /// The number of slots in a block.
  static constexpr std::size_t block_size = std::size_t(1) << (D * block_bits);
  /// The solver's default number of passes per block visit when it uses a front window
  /// (`Fim_options::max_block_sweeps`): 2 in 2D, where the second, backward pass over a 32 x 32
  /// block halves the iterations, and 1 in 3D, where it raises the updates per node by half.
  static constexpr int default_block_sweeps = (D == 2) ? 2 : 1;
  /// The index returned for a missing node.
  static constexpr Node_index null_node = (std::numeric_limits<Node_index>::max)();

  /*!
  The axes of a grid with poles: the polar axis ends at a pole at each end (half a cell beyond
  its first and last node) and the azimuthal axis is periodic.
  */
  struct Poles
  {
    /// The polar axis (`theta`).
    int polar_axis = 0;
    /// The azimuthal axis (`phi`), periodic with an even number of nodes.
    int azimuth_axis = 1;
  };

  /// \name Creation
  /// @{

  /*!
  Creates the full grid of `sizes[a]` nodes along axis `a`, spaced by `spacing[a]`,
  whose node `(0, ..., 0)` is at `origin`.

  \throws Invalid_input if a size is below 2 (below 3 on a periodic axis), a spacing is not
  finite and positive, a spacing or extent is outside `[1e-60, 1e60]`, an origin coordinate
  is not finite, or the grid is too large for 32-bit node indices.
  \throws Resource_limit before allocating if a solve on the grid would need more than
  `memory_limit()` (`solve_bytes_per_node()` bytes per node; for a node subset, per node kept,
  checked as they are kept) or its bricks to visit exceed `work_limit()`.
  */
  Regular_grid(const Grid_index& sizes, const std::array<FT, D>& spacing,
               const Coordinates& origin,
               const std::array<bool, D>& periodic = std::array<bool, D>())
  {
    init(sizes, spacing, origin, periodic, [](const Grid_index&) { return true; });
  }

  /*!
  Creates the grid restricted to the nodes `idx` for which `keep(idx)` is `true`.
  `keep` is called once per node of the bounding grid, brick by brick; bricks without a kept
  node are not allocated. If `keep` also has a member `bool may_keep_brick(const Grid_index& first)
  const` that returns `false` for the brick whose first node is `first` (indices multiples of
  `block_side`), `keep` is not called for that brick's nodes, none of which is kept: a narrow band
  in a large bounding grid then costs its candidate bricks only (`make_implicit_band()` does so).

  \tparam Keep a predicate `bool(const Grid_index&)`
  \throws Invalid_input as the full-grid constructor, and if no node is kept.
  */
  template <class Keep>
  Regular_grid(const Grid_index& sizes, const std::array<FT, D>& spacing,
               const Coordinates& origin, const std::array<bool, D>& periodic, Keep keep)
  {
    init(sizes, spacing, origin, periodic, keep);
    if(number_of_nodes_ == 0)
      throw Invalid_input("Regular_grid: the node subset is empty (no node kept)");
  }

  /*!
  Creates the full 2D grid with poles `poles`: the poles lie at `origin - h/2` and at
  `origin + (n - 1/2) h` along the polar axis (for a sphere in `(theta, phi)` with `n` polar
  nodes: spacing `pi / n` and origin `pi / (2 n)`); the azimuthal axis is periodic.

  \throws Invalid_input as the full-grid constructor, if `D` is not 2, if the axes are not 0 and 1
  in some order, or if the azimuthal axis has an odd number of nodes.
  */
  static Regular_grid with_poles(const Grid_index& sizes, const std::array<FT, D>& spacing,
                                 const Coordinates& origin, const Poles& poles = Poles())
  {
    if(D != 2 || poles.polar_axis == poles.azimuth_axis || poles.polar_axis < 0 || poles.polar_axis > 1 ||
       poles.azimuth_axis < 0 || poles.azimuth_axis > 1)
      throw Invalid_input("Regular_grid: poles need a 2D grid with a polar axis and an azimuthal axis (0 and 1)");
    if(sizes[poles.azimuth_axis] % 2 != 0) {
      throw Invalid_input(internal::error_message("Regular_grid: the azimuthal axis of a grid with poles has ",
                              sizes[poles.azimuth_axis],
                              " nodes; an even number is needed (the node across a pole is half a turn away)"));
    }
    Regular_grid g;
    g.pole_axis_ = poles.polar_axis;
    g.azimuth_axis_ = poles.azimuth_axis;
    std::array<bool, D> periodic{};
    periodic[g.azimuth_axis_] = true;
    g.init(sizes, spacing, origin, periodic, [](const Grid_index&) { return true; });
    return g;
  }
  /// @}

  /// \name Access
  /// @{

  /// The number of nodes along each axis of the bounding grid.
  const Grid_index& sizes() const { return sizes_; }
  /// The spacing along each axis.
  const std::array<FT, D>& spacing() const { return spacing_; }
  /// The coordinates of node `(0, ..., 0)`.
  const Coordinates& origin() const { return origin_; }
  /// Whether axis `a` is periodic.
  bool is_periodic(int a) const { return periodic_[a]; }
  /// Whether the grid has poles (see `Poles`).
  bool has_poles() const { return pole_axis_ >= 0; }
  /// The polar axis, or -1 without poles.
  int pole_axis() const { return pole_axis_; }
  /// The azimuthal axis, or -1 without poles.
  int azimuth_axis() const { return azimuth_axis_; }
  /// Whether the move by `o` from node `n` crosses a pole.
  bool crosses_pole(Node_index n, const Offset& o) const
  {
    if(pole_axis_ < 0) return false;
    const int v = grid_index(n)[pole_axis_] + o[pole_axis_];
    return v < 0 || v >= sizes_[pole_axis_];
  }
  /// The period of axis `a` (`sizes()[a] * spacing()[a]`); meaningful on periodic axes.
  FT period(int a) const { return FT(sizes_[a]) * spacing_[a]; }


  /// The number of nodes (slots that are nodes).
  std::size_t number_of_nodes() const { return number_of_nodes_; }
  /// The number of slots: node indices are below this bound.
  std::size_t number_of_slots() const { return present_.size(); }
  /// Whether slot `n` is a node.
  bool is_node(Node_index n) const { return n < present_.size() && present_[n] != 0; }

  /// The number of allocated blocks.
  std::size_t number_of_blocks() const { return brick_origin_.size(); }
  /// The block that owns slot `n`.
  static std::size_t block_of(Node_index n) { return std::size_t(n) >> (D * block_bits); }

  /*!
  The block adjacent to block `b` in direction `code` (`code = sum_a (d_a + 1) 3^a` with
  `d_a` in {-1, 0, 1}), wrapped on periodic axes: its index, -1 if there is none (outside the grid,
  or not allocated), or -2 if the move must go through `neighbor()` (a periodic axis whose
  size is not a multiple of the block side).
  */
  std::int32_t neighbor_block(std::size_t b, int code) const { return neighbor_blocks_[b * codes + std::size_t(code)]; }

  /// The number of direction codes of `neighbor_block()`: `3^D`.
  static constexpr int codes = (D == 2) ? 9 : 27;

  /// Whether moves out of slots of block `b` may need the wrap of a periodic axis whose size is not
  /// a multiple of the block side (then only `neighbor()` gives them right).
  bool needs_wrapping(std::size_t b) const { return wrap_[b] != 0; }

  /// Whether every slot of block `b` is a node (no slot outside the grid or the node subset).
  bool is_full_block(std::size_t b) const { return full_[b] != 0; }

  /// The grid coordinates of slot `n`.
  Grid_index grid_index(Node_index n) const
  {
    CGAL_precondition(n < present_.size());
    const Grid_index& o = brick_origin_[block_of(n)];
    std::size_t local = std::size_t(n) & (block_size - 1);
    Grid_index r;
    for(int a = 0; a < D; ++a)
      r[a] = o[a] + int((local >> (a * block_bits)) & (block_side - 1));
    return r;
  }

  /// The position of slot `n` inside its block, per axis, in `[0, block_side)`.
  static Grid_index local_index(Node_index n)
  {
    std::size_t local = std::size_t(n) & (block_size - 1);
    Grid_index r;
    for(int a = 0; a < D; ++a)
      r[a] = int((local >> (a * block_bits)) & (block_side - 1));
    return r;
  }

  /// The slot increment of a move by `o` that stays inside one block.
  static std::ptrdiff_t in_block_delta(const Offset& o)
  {
    std::ptrdiff_t d = 0;
    for(int a = 0; a < D; ++a)
      d += std::ptrdiff_t(o[a]) * (std::ptrdiff_t(1) << (a * block_bits));  // o[a] may be negative
    return d;
  }

  /// The node at grid coordinates `idx`, or `null_node` if `idx` is outside the grid or not
  /// a node. Periodic axes are *not* wrapped here (see `neighbor()`).
  Node_index node(const Grid_index& idx) const
  {
    for(int a = 0; a < D; ++a)
      if(idx[a] < 0 || idx[a] >= sizes_[a])
        return null_node;
    return slot_of(idx);
  }

  /// The node at `grid_index(n) + o`, wrapped on periodic axes, or `null_node` if that falls
  /// outside the grid or on a slot that is not a node.
  Node_index neighbor(Node_index n, const Offset& o) const
  {
    Grid_index idx = grid_index(n);
    for(int a = 0; a < D; ++a) idx[a] += o[a];
    return canonical(idx) ? slot_of(idx) : null_node;
  }

  /*!
  Maps the grid index `idx`, which may lie beyond the grid, to the node it stands for: wrapped on
  periodic axes, reflected across a pole (with half a turn on the azimuthal axis). Returns
  `false` if `idx` is outside a non-periodic axis.
  */
  bool canonical(Grid_index& idx) const
  {
    if(pole_axis_ >= 0) {
      int& v = idx[pole_axis_];
      const int np = sizes_[pole_axis_];
      if(v < 0 || v >= np) {
        v = v < 0 ? -1 - v : 2 * np - 1 - v;
        if(v < 0 || v >= np) return false;
        idx[azimuth_axis_] += sizes_[azimuth_axis_] / 2;
      }
    }
    for(int a = 0; a < D; ++a) {
      int v = idx[a];
      if(v < 0 || v >= sizes_[a]) {
        if(!periodic_[a])
          return false;
        v %= sizes_[a];
        if(v < 0)
          v += sizes_[a];
      }
      idx[a] = v;
    }
    return true;
  }

  /// The coordinates of slot `n`.
  Coordinates coordinates(Node_index n) const { return coordinates(grid_index(n)); }

  /// The coordinates of grid index `idx` (not wrapped).
  Coordinates coordinates(const Grid_index& idx) const
  {
    Coordinates x;
    for(int a = 0; a < D; ++a)
      x[a] = origin_[a] + FT(idx[a]) * spacing_[a];
    return x;
  }

  /// A human-readable description of node `n` for error messages: its grid index and position.
  std::string describe(Node_index n) const
  {
    std::ostringstream s;
    s.precision(17);
    Grid_index idx = grid_index(n);
    Coordinates x = coordinates(idx);
    s << "node (";
    for(int a = 0; a < D; ++a) s << (a ? ", " : "") << idx[a];
    s << ") at (";
    for(int a = 0; a < D; ++a) s << (a ? ", " : "") << CGAL::to_double(x[a]);
    s << ")";
    return s.str();
  }

  /*!
  Whether `p` lies in the grid's domain: within `[origin_a, origin_a + (sizes_a - 1) h_a]` on a
  non-periodic axis (any value on a periodic one). Not-a-number coordinates are outside.
  */
  bool contains(const Coordinates& p) const
  {
    for(int a = 0; a < D; ++a) {
      if(!(std::isfinite(CGAL::to_double(p[a]))))
        return false;
      if(!periodic_[a]) {
        FT t = (p[a] - origin_[a]) / spacing_[a];
        // With poles, the polar axis reaches the poles, half a cell beyond its end nodes.
        const FT margin = a == pole_axis_ ? FT(0.5) : FT(0);
        if(t < -margin || t > FT(sizes_[a] - 1) + margin)
          return false;
      }
    }
    return true;
  }

  /*!
  Multilinear interpolation stencil at `p`: writes the `2^D` corners of the cell that contains
  `p` to `nodes` (`null_node` for corners that are not nodes), their weights to `weights` and
  the gradients of the weights (with respect to `p`) to `gradients`. Returns the number of
  corners, `2^D`, or 0 if `p` is outside the domain.
  */
  int interpolation_stencil(const Coordinates& p, Node_index* nodes, FT* weights,
                            Coordinates* gradients) const
  {
    if(!contains(p))
      return 0;
    Grid_index base;
    FT t[D];
    for(int a = 0; a < D; ++a) {
      FT u = (p[a] - origin_[a]) / spacing_[a];
      if(periodic_[a]) {
        FT per = FT(sizes_[a]);
        u = u - per * FT(std::floor(CGAL::to_double(u / per)));
        int i = int(std::floor(CGAL::to_double(u)));
        if(i >= sizes_[a]) i = sizes_[a] - 1;
        if(i < 0) i = 0;
        base[a] = i;
        t[a] = u - FT(i);
      } else {
        int i = int(std::floor(CGAL::to_double(u)));
        // Between a pole and the end node, the cell reaches across the pole (index -1 or n).
        const int lo = a == pole_axis_ ? -1 : 0;
        const int hi = a == pole_axis_ ? sizes_[a] - 1 : sizes_[a] - 2;
        if(i > hi) i = hi;
        if(i < lo) i = lo;
        base[a] = i;
        t[a] = u - FT(i);
      }
    }
    const int corners = 1 << D;
    for(int c = 0; c < corners; ++c) {
      Grid_index idx;
      FT w(1);
      Coordinates g;
      for(int a = 0; a < D; ++a) {
        int bit = (c >> a) & 1;
        idx[a] = base[a] + bit;
        w *= bit ? t[a] : FT(1) - t[a];
      }
      const bool inside = canonical(idx);
      for(int a = 0; a < D; ++a) {
        FT ga(1);
        for(int b = 0; b < D; ++b) {
          int bit = (c >> b) & 1;
          if(b == a) ga *= (bit ? FT(1) : FT(-1)) / spacing_[a];
          else ga *= bit ? t[b] : FT(1) - t[b];
        }
        g[a] = ga;
      }
      nodes[c] = inside ? node(idx) : null_node;
      weights[c] = w;
      gradients[c] = g;
    }
    return corners;
  }
  /*!
  The displacement `x_n - p` from point `p` to node `n`, taking on every periodic axis the
  shortest of its images.
  */
  Coordinates displacement(const Coordinates& p, Node_index n) const
  {
    Coordinates d = nearest_image(coordinates(n) - p);
    if(pole_axis_ >= 0) {
      // The reflected images of the node across either pole.
      const int pa = pole_axis_, az = azimuth_axis_;
      const std::pair<FT, FT> poles = pole_coordinates();
      for(const FT& pole : {poles.first, poles.second}) {
        Coordinates x = coordinates(n);
        x[pa] = FT(2) * pole - x[pa];
        x[az] += period(az) / FT(2);
        const Coordinates e = nearest_image(x - p);
        if(e.squaredNorm() < d.squaredNorm()) d = e;
      }
    }
    return d;
  }

  /*!
  Calls `f(n, d)` for every node `n` near the point `p`, with `d` the displacement `x_n - p`
  (shortest image on periodic axes): the corners of the cell that contains `p` and every node
  within Euclidean distance `radius` of `p`. Each node is visited once. The solver
  initialises these nodes of a point source with the exact distance of the metric frozen at
  the source.
  \pre `contains(p)`
  */
  template <class F>
  void for_each_node_near(const Coordinates& p, FT radius, F f) const
  {
    CGAL_precondition(contains(p));
    std::vector<Node_index> seen;
    Node_index corners[1 << D];
    FT w[1 << D];
    Coordinates gw[1 << D];
    const int nc = interpolation_stencil(p, corners, w, gw);
    for(int c = 0; c < nc; ++c)
      if(corners[c] != null_node && std::find(seen.begin(), seen.end(), corners[c]) == seen.end()) {
        seen.push_back(corners[c]);
        f(corners[c], displacement(p, corners[c]));
      }
    if(!(radius > FT(0)))
      return;
    Grid_index lo, hi;
    for(int a = 0; a < D; ++a) {
      lo[a] = int(std::floor(CGAL::to_double((p[a] - radius - origin_[a]) / spacing_[a])));
      hi[a] = int(std::ceil(CGAL::to_double((p[a] + radius - origin_[a]) / spacing_[a])));
      if(a == pole_axis_) {
        lo[a] = (std::max)(lo[a], -sizes_[a]);
        hi[a] = (std::min)(hi[a], 2 * sizes_[a] - 1);
      } else if(!periodic_[a]) {
        lo[a] = (std::max)(lo[a], 0);
        hi[a] = (std::min)(hi[a], sizes_[a] - 1);
      } else if(hi[a] - lo[a] + 1 > sizes_[a]) {
        hi[a] = lo[a] + sizes_[a] - 1;
      }
    }
    Grid_index idx = lo;
    while(true) {
      Grid_index w_idx = idx;
      Node_index n = canonical(w_idx) ? node(w_idx) : null_node;
      if(n != null_node) {
        // The displacement to this image of the node (reflected across a pole if idx is beyond one).
        Coordinates d = nearest_image(coordinates(idx) - p);
        if(d.norm() <= radius && std::find(seen.begin(), seen.end(), n) == seen.end()) {
          seen.push_back(n);
          f(n, d);
        }
      }
      int a = 0;
      for(; a < D; ++a) {
        if(++idx[a] <= hi[a]) break;
        idx[a] = lo[a];
      }
      if(a == D) break;
    }
  }

  /// @}

  /// \name Chart Operations
  /// A periodic axis and a pole make several coordinates stand for one point of the domain. The
  /// solver, the interpolation and the path tracer agree on the images through these operations.
  /// @{

  /*!
  The nearest periodic image of the displacement `d`: on every periodic axis `a` the multiple of
  `period(a)` nearest to `d[a] / period(a)` is subtracted, so that `d[a]` lies in
  `[-period(a) / 2, period(a) / 2]`; other axes are unchanged. For `d = q - p` it is the shortest
  displacement from `p` to an image of `q`.
  */
  Coordinates nearest_image(Coordinates d) const
  {
    for(int a = 0; a < D; ++a)
      if(periodic_[a]) {
        const FT per = period(a);
        d[a] -= per * FT(std::floor(CGAL::to_double(d[a] / per) + 0.5));
      }
    return d;
  }

  /*!
  The polar coordinates of the two poles of a grid with poles: half a cell before the first node
  and half a cell after the last one along `pole_axis()`.
  \pre `has_poles()`
  */
  std::pair<FT, FT> pole_coordinates() const
  {
    CGAL_precondition(has_poles());
    const FT lo = origin_[pole_axis_] - spacing_[pole_axis_] / FT(2);
    return std::make_pair(lo, lo + period(pole_axis_));
  }

  /*!
  Brings a point beyond a pole back into the grid's chart: its polar coordinate is reflected across
  the pole it passed and its azimuth turns by half a period (the same point of the surface).
  Returns whether `x` was beyond a pole; `x` is unchanged otherwise, and on a grid without poles.
  */
  bool reflect_across_pole(Coordinates& x) const
  {
    if(pole_axis_ < 0) return false;
    const std::pair<FT, FT> poles = pole_coordinates();
    if(x[pole_axis_] < poles.first || x[pole_axis_] > poles.second) {
      x[pole_axis_] = FT(2) * (x[pole_axis_] < poles.first ? poles.first : poles.second) - x[pole_axis_];
      x[azimuth_axis_] += period(azimuth_axis_) / FT(2);
      return true;
    }
    return false;
  }

  /// @}

private:
  Regular_grid() = default;

  Node_index slot_of(const Grid_index& idx) const
  {
    std::size_t b = 0, stride = 1;
    for(int a = 0; a < D; ++a) {
      b += std::size_t(idx[a] >> block_bits) * stride;
      stride *= std::size_t(nbricks_[a]);
    }
    std::int32_t brick = directory_[b];
    if(brick < 0)
      return null_node;
    std::size_t local = 0;
    for(int a = 0; a < D; ++a)
      local |= std::size_t(idx[a] & (block_side - 1)) << (a * block_bits);
    Node_index n = Node_index(std::size_t(brick) * block_size + local);
    return present_[n] ? n : null_node;
  }

  // Before anything is allocated: the box's bricks are visited (the work) and get a directory
  // entry; a full grid keeps every node, whose solve needs about solve_bytes_per_node() bytes each.
  // In doubles: no product of the sizes overflows.
  void check_resources(bool subset) const
  {
    double nodes = 1, bricks = 1;
    std::ostringstream what;
    what << "Regular_grid of ";
    for(int a = 0; a < D; ++a) {
      nodes *= double(sizes_[a]);
      bricks *= std::ceil(double(sizes_[a]) / double(block_side));
      what << (a ? " x " : "") << sizes_[a];
    }
    what << " nodes";
    internal::check_work_estimate(what.str(), subset ? bricks : nodes);
    internal::check_memory_estimate(what.str(), subset ? bricks * 4 : nodes * solve_bytes_per_node());
  }

public:
  /// \cond SKIP_IN_MANUAL
  // The memory of a solve per node: the grid's slots, the distances, labels, states, metric
  // tensors and update records (about 200 bytes per node in 2D and 300 in 3D, measured as the
  // maximum resident size of the command line on 2000^2 and 160^3 grids, rounded up).
  static constexpr double solve_bytes_per_node() { return D == 2 ? 200.0 : 300.0; }
  /// \endcond

private:
  template <class Keep>
  void init(const Grid_index& sizes, const std::array<FT, D>& spacing, const Coordinates& origin,
            const std::array<bool, D>& periodic, const Keep& keep)
  {
    sizes_ = sizes;
    spacing_ = spacing;
    origin_ = origin;
    periodic_ = periodic;
    std::size_t total_bricks = 1;
    for(int a = 0; a < D; ++a) {
      const int minimum = periodic_[a] ? 3 : 2;
      if(sizes_[a] < minimum) {
        throw Invalid_input(internal::error_message("Regular_grid: axis ", a, " has ", sizes_[a], " nodes; at least ",
                                minimum, (periodic_[a] ? " are needed on a periodic axis" : " are needed")));
      }
      double h = CGAL::to_double(spacing_[a]);
      if(!(std::isfinite(h) && h > 0)) {
        throw Invalid_input(internal::error_message("Regular_grid: spacing along axis ", a, " is ", h,
                                "; it must be finite and positive"));
      }
      // The local updates square lengths and tensors: an extent of 1e300 would overflow them into
      // a "converged" solve that reaches one node. Lengths from 1e-60 to 1e60 keep every square
      // and product of the updates finite and normal.
      const double length = h * double(sizes_[a]);
      if(!(h >= 1e-60 && length <= 1e60)) {
        std::ostringstream s;
        s << "Regular_grid: spacing " << h << " along axis " << a << " (extent " << length
          << ") is outside the supported range [1e-60, 1e60]; rescale the coordinates";
        throw Invalid_input(s.str());
      }
      if(!std::isfinite(CGAL::to_double(origin_[a]))) {
        throw Invalid_input(internal::error_message("Regular_grid: origin coordinate ", a, " is ",
            CGAL::to_double(origin_[a])));
      }
      nbricks_[a] = (sizes_[a] + block_side - 1) >> block_bits;
      total_bricks *= std::size_t(nbricks_[a]);
    }
    check_resources(Has_brick_filter<Keep>::value);
    directory_.assign(total_bricks, -1);
    brick_origin_.clear();
    full_.clear();
    wrap_.clear();
    present_.clear();
    number_of_nodes_ = 0;

    std::vector<std::uint8_t> mask(block_size);
    Grid_index bidx{};
    for(std::size_t b = 0; b < total_bricks; ++b) {
      std::size_t r = b;
      for(int a = 0; a < D; ++a) {
        bidx[a] = int(r % std::size_t(nbricks_[a])) << block_bits;
        r /= std::size_t(nbricks_[a]);
      }
      if constexpr(internal::has_member<internal::optional_member::may_keep_brick, Keep, Grid_index>)
        if(!keep.may_keep_brick(static_cast<const Grid_index&>(bidx))) continue;
      std::size_t count = 0;
      for(std::size_t l = 0; l < block_size; ++l) {
        Grid_index idx;
        bool inside = true;
        for(int a = 0; a < D; ++a) {
          idx[a] = bidx[a] + int((l >> (a * block_bits)) & (block_side - 1));
          inside = inside && idx[a] < sizes_[a];
        }
        mask[l] = (inside && keep(static_cast<const Grid_index&>(idx))) ? 1 : 0;
        count += mask[l];
      }
      if(count == 0)
        continue;
      if(present_.size() + block_size > std::size_t(null_node))
        throw Invalid_input("Regular_grid: too many nodes for 32-bit node indices");
      directory_[b] = std::int32_t(brick_origin_.size());
      brick_origin_.push_back(bidx);
      full_.push_back(count == block_size ? 1 : 0);
      bool wrap = false;
      for(int a = 0; a < D; ++a)
        wrap = wrap || ((a == pole_axis_ || (periodic_[a] && sizes_[a] % block_side != 0)) &&
                        (bidx[a] + block_side >= sizes_[a] || bidx[a] == 0));
      wrap_.push_back(wrap ? 1 : 0);
      present_.insert(present_.end(), mask.begin(), mask.end());
      number_of_nodes_ += count;
      // A subset's solve: checked as its slots grow (a brick's worth at a time), before they are too many.
      if((brick_origin_.size() & 1023) == 0)
        internal::check_memory_estimate("Regular_grid: the " + std::to_string(number_of_nodes_) + " nodes kept so far",
                                        double(present_.size()) * solve_bytes_per_node());
    }
    internal::check_memory_estimate("Regular_grid of " + std::to_string(number_of_nodes_) + " nodes",
                                    double(present_.size()) * solve_bytes_per_node());
    // Adjacent blocks, for the fast neighbour look-up of the local updates.
    neighbor_blocks_.assign(brick_origin_.size() * codes, -1);
    for(std::size_t b = 0; b < brick_origin_.size(); ++b)
      for(int code = 0; code < codes; ++code) {
        std::int32_t& out = neighbor_blocks_[b * codes + std::size_t(code)];
        std::size_t dir = 0, stride = 1;
        bool ok = true;
        for(int a = 0, c = code; a < D; ++a, c /= 3) {
          int bi = (brick_origin_[b][a] >> block_bits) + (c % 3) - 1;
          if(bi < 0 || bi >= nbricks_[a]) {
            if(a == pole_axis_) { out = -2; ok = false; break; }
            if(!periodic_[a]) { ok = false; break; }
            if(sizes_[a] % block_side != 0) { out = -2; ok = false; break; }
            bi = (bi + nbricks_[a]) % nbricks_[a];
          }
          dir += std::size_t(bi) * stride;
          stride *= std::size_t(nbricks_[a]);
        }
        if(ok) out = directory_[dir];
      }
    CGAL_postcondition(present_.size() == brick_origin_.size() * block_size);
  }

  Grid_index sizes_;
  std::array<FT, D> spacing_;
  Coordinates origin_;
  std::array<bool, D> periodic_;
  int pole_axis_ = -1, azimuth_axis_ = -1;
  std::array<int, D> nbricks_;
  std::vector<std::int32_t> directory_;
  std::vector<Grid_index> brick_origin_;
  std::vector<std::uint8_t> full_, wrap_;
  std::vector<std::int32_t> neighbor_blocks_;
  std::vector<std::uint8_t> present_;
  std::size_t number_of_nodes_ = 0;
};

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations
A regular 2D grid, possibly with periodic axes: `Regular_grid<Traits, 2>`.
*/
template <class Traits>
using Regular_grid_2 = Regular_grid<Traits, 2>;

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations
A regular 3D grid, full or restricted to a sparse node set such as a narrow band:
`Regular_grid<Traits, 3>`.
*/
template <class Traits>
using Regular_grid_3 = Regular_grid<Traits, 3>;

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_REGULAR_GRID_H
