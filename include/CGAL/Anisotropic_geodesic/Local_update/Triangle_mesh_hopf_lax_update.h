// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_TRIANGLE_MESH_HOPF_LAX_UPDATE_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_TRIANGLE_MESH_HOPF_LAX_UPDATE_H

#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/hopf_lax_simplex.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/optional_members.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <sstream>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The stencil of the mesh update: the 1-ring of each vertex (an empty tag; the ring
comes from the mesh).
*/
struct One_ring_stencil
{};

/*!
\ingroup PkgAnisotropicGeodesicLocalUpdate

\brief The Hopf-Lax update on the vertices of a triangle mesh (`Triangle_mesh_domain`), for a
field of 3 x 3 tangent tensors `M3` given per vertex.

The stencil of vertex `x` is its 1-ring; its simplices are the ring edges `[x, y]` and the
incident triangles `[x, a, b]`. The candidate of a triangle is the exact minimum over the
opposite edge `[a, b]` of the linear interpolation of the values plus the cost
\f$ \sqrt{d^T M3(x)^{-1} d} \f$ of the straight displacement `d` from the edge point to `x`:
`internal::hopf_lax_simplex()` with the edge vectors `Y = [a - x, b - x]` (3D vectors of the
triangle's plane) and the 2 x 2 Gram matrix `Y^T M3(x)^{-1} Y`. The 3D tensor is used as is:
the edges are tangent to the surface up to `O(h^2)`, so only the restriction of `M3` to the
tangent plane matters to first order; `M3` must nonetheless be positive definite on the whole
space (give the normal direction any positive value, see `Mesh_curvature_tensor_metric`).

Obtuse triangles: a triangle whose angle at `x` is obtuse in the metric (`(a - x)^T M3^{-1}
(b - x) < 0`) is not causal: its accepted value can lie below the value of `a` or `b`. The
update stays monotone and consistent there (it is the exact minimum of the interpolated values
plus the cost), so the solver still converges to the fixed point of the scheme, provided it
revisits `x` when `a` or `b` change even if they lie above `x`: `may_depend_downwind()` says so
for the ring vertices of the non-causal triangles of `x`. No edge is unfolded and the mesh is not modified.

Only the simplices that contain a neighbour whose value changed are evaluated: the solver
passes their ring positions (`reverse_index(n, i)`, the position of `n` in the ring of its
`i`-th neighbour, precomputed by the domain).

Every vertex must have at most `max_vertices` = 32 neighbours (the solver keeps one bit per
stencil vertex in a 32-bit mask): the constructor throws `Invalid_input` naming a vertex of
higher valence. Remesh or split such vertices
(`CGAL::Polygon_mesh_processing::isotropic_remeshing()`).

\cgalModels `FimLocalUpdate`
*/
template <class TriangleMesh, class Traits_, class VertexPointMap_, class TensorField>
class Hopf_lax_update<Triangle_mesh_domain<TriangleMesh, Traits_, VertexPointMap_>, TensorField>
{
public:
  /// The discretization.
  typedef Triangle_mesh_domain<TriangleMesh, Traits_, VertexPointMap_> Discretization;
  /// The number type.
  typedef typename Discretization::FT FT;
  /// The node index.
  typedef typename Discretization::Node_index Node_index;
  /// The coordinates.
  typedef typename Discretization::Coordinates Coordinates;
  /// The stencil type.
  typedef One_ring_stencil Stencil;
  /// The largest ring accepted.
  static constexpr int max_vertices = 32;

  /// The stencil: the 1-ring.
  static Stencil default_stencil() { return Stencil(); }

  /*!
  Prepares the update of the mesh domain `d` for the field `m` of 3 x 3 tensors: evaluates
  and inverts `m` at every vertex and precomputes the inverse Gram matrix of every incident
  triangle in that vertex's metric. Linear time.
  \throws Invalid_input if a tensor is not finite or not symmetric positive definite (naming
  the vertex), or if a vertex has more than 32 neighbours.
  */
  Hopf_lax_update(const Discretization& d, const TensorField& m, const Stencil& = default_stencil())
    : d_(&d)
  {
    const std::size_t nn = d.number_of_nodes();
    for(Node_index n = 0; n < Node_index(nn); ++n)
      if(d.ring_size(n) > std::size_t(max_vertices)) {
        throw Invalid_input(internal::error_message("Hopf_lax_update: ", d.describe(n), " has ", d.ring_size(n),
                                " neighbours; the mesh update supports at most ", max_vertices,
                                " (remesh, e.g. with Polygon_mesh_processing::isotropic_remeshing)"));
      }
    n_.resize(nn);
    head_.assign(nn + 1, Node_head());
    std::size_t ne = 0, nt = 0;
    for(Node_index n = 0; n < Node_index(nn); ++n) {
      ne += d.ring_size(n);
      nt += d.number_of_ring_triangles(n);
    }
    if(ne + 4 * nt >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
      throw Invalid_input("Hopf_lax_update: the mesh is too large for 32-bit offsets of the update's data");
    data_.reserve(ne + 4 * nt);
    tri_ij_.reserve(nt);
    constexpr bool constant = internal::is_constant_tensor_field<TensorField>;
    internal::Packed_symmetric<FT, 3> n_const{};
    if(constant) {
      const Eigen::Matrix<FT, 3, 3> M = m(Node_index(0), d.coordinates(0));
      n_const = internal::pack<FT, 3>(internal::checked_spd_inverse<FT, 3>(
          M, [] { return std::string("every vertex (constant field)"); }));
    }
    std::vector<Coordinates> y;  // the edge vectors of the current ring, reused
    y.reserve(max_vertices);
    for(Node_index n = 0; n < Node_index(nn); ++n) {
      if(constant) {
        n_[n] = n_const;
      } else {
        const Eigen::Matrix<FT, 3, 3> M = m(n, d.coordinates(n));
        n_[n] = internal::pack<FT, 3>(internal::checked_spd_inverse<FT, 3>(M, [&] { return d.describe(n); }));
      }
      const auto& N = n_[n];
      const Coordinates x = d.coordinates(n);
      const Node_index* r = d.ring(n);
      const std::size_t rs = d.ring_size(n);
      y.resize(rs);
      Node_head& h = head_[n];
      h.data = std::uint32_t(data_.size());
      h.tri = std::uint32_t(tri_ij_.size());
      h.number_of_edges = std::uint8_t(rs);
      h.number_of_triangles = std::uint8_t(d.number_of_ring_triangles(n));
      h.all = rs == 32 ? ~std::uint32_t(0) : (std::uint32_t(1) << rs) - 1;
      for(std::size_t i = 0; i < rs; ++i) {
        y[i] = d.coordinates(r[i]) - x;
        const FT c = CGAL::sqrt(internal::bilinear<FT, 3>(N, y[i], y[i]));
        data_.push_back(c);
        max_step_ = (std::max)(max_step_, CGAL::to_double(c));
      }
      const auto* t = d.ring_triangles(n);
      for(std::size_t k = 0; k < d.number_of_ring_triangles(n); ++k) {
        const Coordinates& ya = y[t[k][0]];
        const Coordinates& yb = y[t[k][1]];
        const FT g00 = internal::bilinear<FT, 3>(N, ya, ya), g01 = internal::bilinear<FT, 3>(N, ya, yb),
                 g11 = internal::bilinear<FT, 3>(N, yb, yb);
        Triangle tr;
        FT q[4];
        if(!internal::invert_gram_2(g00, g01, g11, q)) {
          // Numerically flat in this metric: the edges alone serve (an infinite lower bound
          // skips the triangle).
          tr.q00 = tr.q01 = tr.q11 = FT(0);
          tr.lb = std::numeric_limits<FT>::infinity();
        } else {
          // Q is symmetric (invert_gram_2 writes q[1] = q[2]): three entries suffice.
          tr.q00 = q[0];
          tr.q01 = q[1];
          tr.q11 = q[3];
          // The N-distance from x to the edge [a, b]: no candidate of the triangle is below
          // min(v_a, v_b) plus it, so triangles that cannot improve are skipped.
          const FT ee = g00 - 2 * g01 + g11;
          FT lam = (g11 - g01) / ee;  // weight of a at the point of [a, b] nearest to x
          lam = (std::max)(FT(0), (std::min)(FT(1), lam));
          const FT d2 = lam * lam * g00 + 2 * lam * (1 - lam) * g01 + (1 - lam) * (1 - lam) * g11;
          tr.lb = FT(1 - 1e-9) * CGAL::sqrt((std::max)(FT(0), d2));
        }
        if(g01 < FT(0))  // obtuse at x in the metric: Q_01 > 0
          h.noncausal |= (std::uint32_t(1) << t[k][0]) | (std::uint32_t(1) << t[k][1]);
        tri_ij_.push_back(t[k]);
        data_.push_back(tr.lb);
        data_.push_back(tr.q00);
        data_.push_back(tr.q01);
        data_.push_back(tr.q11);
      }
    }
  }

  /// The domain.
  const Discretization& discretization() const { return *d_; }

  /// Writes the 1-ring of `n` to `out` and returns its size (at most 32).
  int gather(Node_index n, Node_index* out) const
  {
    const Node_index* r = d_->ring(n);
    const int rs = int(d_->ring_size(n));
    for(int i = 0; i < rs; ++i) out[i] = r[i];  // (std::copy of a runtime length calls memmove: 6% of a solve)
    return rs;
  }

  /*!
  The new value of `n` from the values `v` of its ring (in the order of `gather()`): the minimum
  of `best`, of the edge candidates `v_i + |y_i - x|_N` and of the accepted triangle candidates,
  over the simplices that contain a ring vertex whose bit is set in `changed`; triangles whose
  lower bound is not below `best` are skipped.
  */
  FT evaluate(Node_index n, const FT* v, FT best, std::uint32_t changed = ~std::uint32_t(0)) const
  {
    const Node_head& h = head_[n];
    changed &= h.all;
    if(changed == 0) return best;
    const FT inf = std::numeric_limits<FT>::infinity();
    const FT* cost = data_.data() + h.data;
    // Branch-free minimum (the same result as `if(c < best) best = c`, NaN aside).
    for(std::uint32_t bits = changed; bits; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      best = (std::min)(best, FT(v[i] + cost[i]));
    }
    // The node's data is contiguous: the edge costs, then (lb, q00, q01, q11) per triangle;
    // the ring positions of the triangles are in their own compact array (the skip test).
    const Ring_triangle* ij = tri_ij_.data() + h.tri;
    const FT* tq = cost + h.number_of_edges;
    for(int k = 0; k < int(h.number_of_triangles); ++k) {
      const int ti = ij[k][0], tj = ij[k][1];
      if(!(((changed >> ti) | (changed >> tj)) & 1u)) continue;
      FT vv[2] = {v[ti], v[tj]};
      if(!(vv[0] < inf && vv[1] < inf)) continue;
      const FT* tr = tq + 4 * k;
      if(!((std::min)(vv[0], vv[1]) + tr[0] < best)) continue;
      const Triangle t{tr[1], tr[2], tr[3], tr[0]};
      // The full Q, its row sums and their sum, in the operation order of the precomputed
      // values they replace (the same bits).
      const FT q[4] = {t.q00, t.q01, t.q01, t.q11};
      const FT q1[2] = {FT(t.q00 + t.q01), FT(t.q01 + t.q11)};
      const FT a = q1[0] + q1[1];
      internal::hopf_lax_simplex<FT, 2>(q, q1, a, vv, FT(1), best, best);
    }
    return best;
  }

  /// The position of `n` in the ring of its `i`-th neighbour `gather(n)[i]`.
  int reverse_index(Node_index n, int i) const { return d_->ring_reverse(n)[i]; }

  /// Whether ring vertex `j` of `m` lies in a triangle that is obtuse at `m` in its metric (a
  /// non-causal simplex): then a new value of that vertex may lower `m` even if it is above
  /// `m`'s value.
  bool may_depend_downwind(Node_index m, int j) const { return (head_[m].noncausal >> j) & 1u; }

  /// The cost `sqrt(d^T M3(n)^-1 d)` of the straight displacement `d` from `n`.
  FT distance(Node_index n, const Coordinates& d) const
  {
    return CGAL::sqrt(internal::bilinear<FT, 3>(n_[n], d, d));
  }

  /// The largest edge cost over all vertices.
  double max_step_cost() const { return max_step_; }

  /// The dual tensor `M3^-1` at `n`.
  Eigen::Matrix<FT, 3, 3> dual_tensor(Node_index n) const { return internal::unpack<FT, 3>(n_[n]); }

  /// The number of vertices with a non-causal (metric-obtuse) incident triangle.
  std::size_t number_of_noncausal_vertices() const
  {
    return std::size_t(std::count_if(head_.begin(), head_.end() - 1, [](const Node_head& h) { return h.noncausal != 0; }));
  }

  /// \cond SKIP_IN_MANUAL
private:
  typedef typename Discretization::Ring_triangle Ring_triangle;
  // The inverse Gram matrix Q of a triangle (symmetric: three entries) and the lower bound of
  // its candidates.
  struct Triangle
  {
    FT q00, q01, q11;
    FT lb;
  };

  // Per node, 16 bytes: where its data starts, its sizes, and two ring masks (all ring bits; the
  // ring bits in non-causal triangles).
  struct Node_head
  {
    std::uint32_t data = 0, tri = 0;
    std::uint32_t all = 0, noncausal = 0;
    std::uint8_t number_of_edges = 0, number_of_triangles = 0;
  };

  const Discretization* d_;
  std::vector<internal::Packed_symmetric<FT, 3>> n_;
  std::vector<Node_head> head_;
  // Per node, contiguous (one evaluation reads one run of memory): the edge costs, then
  // (lb, q00, q01, q11) per incident triangle.
  std::vector<FT> data_;
  std::vector<Ring_triangle> tri_ij_;  // per triangle: the ring positions of its two other vertices
  double max_step_ = 0;
  /// \endcond
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_TRIANGLE_MESH_HOPF_LAX_UPDATE_H
