// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_HOPF_LAX_KERNEL_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_HOPF_LAX_KERNEL_H

#include <CGAL/Anisotropic_geodesic/Local_update/internal/grid_node_records.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/grid_stencil_tables.h>
#include <CGAL/Anisotropic_geodesic/Local_update/internal/hopf_lax_simplex.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The evaluate kernel of the grid update: the value of a node from the values at its stencil
// vertices, the minimum over the vertices, pairs and (3D) triples of the simplex solve
// (`hopf_lax_simplex`), skipping the simplices whose lower bound cannot go below the best value.
// It owns the stencil tables and, for a constant field, the simplices' inverse Gram matrices and
// exact distance bounds; the per-node data come in a `Grid_node_record`.
template <class FT, int D>
class Grid_hopf_lax_kernel
{
public:
  typedef Grid_stencil_tables<FT, D> Tables;
  typedef Grid_node_record<FT, D> Record;
  typedef Packed_symmetric<FT, D> Packed;
  static constexpr int max_vertices = Tables::max_vertices;

  explicit Grid_hopf_lax_kernel(const Tables& tables) : t_(tables) {}

  const Tables& tables() const { return t_; }

  // For a constant field of dual tensor N: precomputes the costs of the vertices and the inverse
  // Gram matrices and exact distance bounds of the simplices.
  void set_constant(const Packed& N)
  {
    constant_ = true;
    build_constant_tables(N);
    min_pair_lb_ = Tables::smallest(pair_lb_);
    min_triple_lb_ = Tables::smallest(triple_lb_);
  }

  // See `Hopf_lax_update<Regular_grid>::evaluate()`.
  FT evaluate(const Record& nd, const FT* v, FT best, std::uint32_t changed) const
  {
    changed &= t_.all_vertices;
    const FT scale = FT(nd.scale);
    Gram gram(nd.n);  // the Gram entries of this node, computed when first needed
    best = evaluate_vertices(gram, scale, v, best, changed);
    // The simplices that contain a changed vertex, as bit sets: each is visited once, in index
    // order, without a test per simplex (the branches of a scan were a fifth of the time).
    Simplex_bits pairs{0, 0}, triples{0, 0};
    for(std::uint32_t bits = changed; bits; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      for(int w = 0; w < 2; ++w) {
        pairs[w] |= t_.vertex_pairs[i][w];
        if constexpr(D == 3) triples[w] |= t_.vertex_triples[i][w];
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
      const int nv = t_.number_of_vertices();
      auto keep_reaching = [&](Simplex_bits& set, const std::vector<Simplex_bits>& of_vertex, FT lowest_bound) {
        const std::uint32_t low = below_mask(v, nv, FT(best - lowest_bound));
        Simplex_bits reach{0, 0};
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
      keep_reaching(triples, t_.vertex_triples,
                    constant_ ? min_triple_lb_ : lowest(bound, t_.min_triple_euclid, t_.min_triple_axis));
      for(int w = 0; w < 2; ++w)
        for(std::uint64_t b = triples[w]; b; b &= b - 1) {
          const std::size_t s = std::size_t(64 * w + __builtin_ctzll(b));
          const int clear = evaluate_triple(s, gram, bound, v, best);
          const auto& tp = t_.triple_pairs[s];
          for(int e = 0; e < 3; ++e)
            if((clear >> e) & 1) pairs[tp[e] >> 6] &= ~(std::uint64_t(1) << (tp[e] & 63));
        }
      keep_reaching(pairs, t_.vertex_pairs, constant_ ? min_pair_lb_ : lowest(bound, t_.min_pair_euclid, t_.min_pair_axis));
    }
    for(int w = 0; w < 2; ++w)
      for(std::uint64_t b = pairs[w]; b; b &= b - 1)
        evaluate_pair(std::size_t(64 * w + __builtin_ctzll(b)), gram, bound, v, best);
    return best;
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
    for(std::size_t h = 0; h < t_.half_pairs.size(); ++h) {
      const int k = t_.half_pairs[h];
      const FT o = dot(t_.pcoef[std::size_t(k)], N);
      gram.o[k] = o;
      mask |= t_.half_pair_mask[h] & (std::uint32_t(0) - std::uint32_t(o < FT(0)));
    }
    gram.o_valid[0] = t_.half_pairs_valid[0];
    gram.o_valid[1] = t_.half_pairs_valid[1];
    if constexpr(D == 3) {
      for(std::size_t s = 0; s < t_.stencil.triples.size(); ++s) {
        if(std::size_t(t_.opposite_triple[s]) < s) continue;
        const std::uint32_t both = t_.triple_mask[s] | t_.triple_mask[t_.opposite_triple[s]];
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

private:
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

  // The single vertices changed: their cost sqrt(y_i^T N y_i), compared squared with the room
  // below `best` so that the square root is taken only for a vertex that improves.
  FT evaluate_vertices(Gram& gram, FT scale, const FT* v, FT best, std::uint32_t changed) const
  {
    for(std::uint32_t bits = changed; bits; bits &= bits - 1) {
      const int i = __builtin_ctz(bits);
      if(constant_) {
        if(v[i] + vcost_[i] < best) best = v[i] + vcost_[i];
      } else {
        const FT room = best - v[i];
        if(room > scale * t_.ynorm[i]) {
          const FT d = diagonal(gram, i);
          if(d < room * room) best = (std::min)(best, FT(v[i] + CGAL::sqrt(d)));
        }
      }
    }
    return best;
  }

  static FT dot(const Packed& c, const Packed& n)
  {
    FT r = c[0] * n[0];
    for(std::size_t k = 1; k < c.size(); ++k) r += c[k] * n[k];
    return r;
  }

  FT diagonal(Gram& g, int i) const
  {
    if(!((g.d_valid >> i) & 1u)) {
      g.d[i] = dot(t_.dcoef[i], g.N);
      g.d_valid |= std::uint32_t(1) << i;
    }
    return g.d[i];
  }

  FT off_diagonal(Gram& g, int k) const
  {
    const std::uint64_t bit = std::uint64_t(1) << (k & 63);
    if(!(g.o_valid[k >> 6] & bit)) {
      g.o[k] = dot(t_.pcoef[std::size_t(k)], g.N);
      g.o_valid[k >> 6] |= bit;
    }
    return g.o[k];
  }

  void build_constant_tables(const Packed& N)
  {
    const auto& y = t_.y;
    for(const auto& yi : y)
      vcost_.push_back(CGAL::sqrt(bilinear<FT, D>(N, yi, yi)));
    for(const auto& p : t_.stencil.pairs) {
      // Exact N-distance from x to the segment: a sharp bound for skipping.
      const auto& a = y[p[0]];
      const auto& b = y[p[1]];
      typename Tables::Coordinates e = a - b;
      FT ee = bilinear<FT, D>(N, e, e);
      FT lam = -bilinear<FT, D>(N, b, e) / ee;
      lam = (std::max)(FT(0), (std::min)(FT(1), lam));
      typename Tables::Coordinates c = b + lam * e;
      pair_lb_.push_back(FT(1 - 1e-9) * CGAL::sqrt(bilinear<FT, D>(N, c, c)));
      FT q[4];
      bool ok = invert_gram_2(bilinear<FT, D>(N, y[p[0]], y[p[0]]), bilinear<FT, D>(N, y[p[0]], y[p[1]]),
                              bilinear<FT, D>(N, y[p[1]], y[p[1]]), q);
      CGAL_assertion(ok);
      CGAL_USE(ok);
      pair_q_.insert(pair_q_.end(), q, q + 4);
      pair_q_.push_back(q[0] + q[1]);
      pair_q_.push_back(q[2] + q[3]);
      pair_q_.push_back(q[0] + q[1] + q[2] + q[3]);
    }
    for(std::size_t k = 0; k < t_.stencil.triples.size(); ++k) {
      const auto& t = t_.stencil.triples[k];
      FT gm[9], q[9];
      for(int i = 0; i < 3; ++i)
        for(int j = 0; j < 3; ++j)
          gm[3 * i + j] = bilinear<FT, D>(N, y[t[i]], y[t[j]]);
      bool ok = invert_gram_3(gm, q);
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
          const int pe = t_.triple_pairs[k][e];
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
    const auto& p = t_.stencil.pairs[s];
    FT vv[2] = {v[p[0]], v[p[1]]};
    if(!(vv[0] < inf && vv[1] < inf)) return;
    if((std::min)(vv[0], vv[1]) + (constant_ ? pair_lb_[s] : distance_bound(bound, t_.pair_euclid[s], t_.pair_axis[s])) >= best)
      return;
    if(constant_) {
      const FT* q = &pair_q_[7 * s];
      hopf_lax_simplex<FT, 2>(q, q + 4, q[6], vv, FT(1), best, best);
      return;
    }
    FT adj[4];
    const FT det = adjugate_gram_2(diagonal(gram, p[0]), off_diagonal(gram, int(s)), diagonal(gram, p[1]), adj);
    if(!(det > FT(0))) return;
    hopf_lax_simplex<FT, 2>(adj, vv, det, best, best);
  }

  // Returns the edges of the triple (bit e for triple_pairs[s][e], the edge (t_e, t_e+1)) that
  // need no evaluation: all three if the interior solution was accepted (it is the minimum over
  // the closed triangle); the two edges at vertex t_j if the minimiser over the triangle's plane
  // has only its coordinate j negative (the minimum over the triangle is on the opposite edge,
  // see `hopf_lax_simplex`). On the brain band of the demo: 1.6 edge solves per evaluation
  // instead of 4.2, for 4.7 triangle solves (of which 0.4 are accepted).
  int evaluate_triple(std::size_t s, Gram& gram, const Bound& bound, const FT* v, FT& best) const
  {
    const FT inf = std::numeric_limits<FT>::infinity();
    const auto& t = t_.stencil.triples[s];
    FT vv[3] = {v[t[0]], v[t[1]], v[t[2]]};
    if(!(vv[0] < inf && vv[1] < inf && vv[2] < inf) ||
       (std::min)({vv[0], vv[1], vv[2]}) +
               (constant_ ? triple_lb_[s] : distance_bound(bound, t_.triple_euclid[s], t_.triple_axis[s])) >=
           best)
      return 0;
    std::uint32_t outside = 0;
    Simplex_solve r;
    if(constant_) {
      const FT* q = &triple_q_[13 * s];
      r = hopf_lax_simplex<FT, 3>(q, q + 9, q[12], vv, FT(1), best, best, &outside);
    } else {
      FT gm[9], adj[9];
      triple_gram(s, gram, gm);
      const FT det = adjugate_gram_3(gm, adj);
      if(!(det > FT(0))) return 0;
      r = hopf_lax_simplex<FT, 3>(adj, vv, det, best, best, &outside);
    }
    if(r != Simplex_solve::rejected) return 7;
    // One vertex j outside: the edges at t_j (bits j and j + 2 mod 3).
    static constexpr int edges_at[8] = {0, 5, 3, 0, 6, 0, 0, 0};
    return edges_at[outside & 7];
  }

  // The full 3 x 3 Gram matrix of triple s (row-major).
  void triple_gram(std::size_t s, Gram& gram, FT* gm) const
  {
    const auto& t = t_.stencil.triples[s];
    const auto& tp = t_.triple_pairs[s];  // edges (t0, t1), (t1, t2), (t2, t0)
    const FT o01 = off_diagonal(gram, tp[0]), o12 = off_diagonal(gram, tp[1]), o20 = off_diagonal(gram, tp[2]);
    gm[0] = diagonal(gram, t[0]);
    gm[1] = gm[3] = o01;
    gm[2] = gm[6] = o20;
    gm[4] = diagonal(gram, t[1]);
    gm[5] = gm[7] = o12;
    gm[8] = diagonal(gram, t[2]);
  }

  static FT distance_bound(const Bound& b, FT euclid, const typename Tables::Axis_offsets& c)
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

  Tables t_;
  bool constant_ = false;
  std::vector<FT> vcost_, pair_lb_, triple_lb_, pair_q_, triple_q_;  // constant field only
  FT min_pair_lb_ = 0, min_triple_lb_ = 0;
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_HOPF_LAX_KERNEL_H
