// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_STENCIL_TABLES_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_STENCIL_TABLES_H

#include <CGAL/Anisotropic_geodesic/Discretization/Grid_stencil.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/symmetric_tensor.h>

#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// Bit sets of up to 128 simplices (the pairs or the triples of a stencil).
typedef std::array<std::uint64_t, 2> Simplex_bits;

inline void set_simplex_bit(Simplex_bits& b, std::size_t k) { b[k >> 6] |= std::uint64_t(1) << (k & 63); }

// What the grid update knows of its stencil, independent of the nodes and of the metric: the
// vertices as vectors y_i (offsets times the spacing), the opposite and pole-mirrored vertex of
// each, the simplices of each vertex as bit sets, the edges of each triple among the pairs, the
// Gram coefficients (y_i^T N y_j as a dot product with the packed N) and the metric-free parts of
// the lower bounds that let the update skip simplices (Euclidean distances, separating offsets).
// The constructor validates the stencil for the update (the messages name what is wrong).
template <class FT, int D>
struct Grid_stencil_tables
{
  typedef Eigen::Matrix<FT, D, 1> Coordinates;
  typedef Packed_symmetric<FT, D> Packed;
  // Per axis: c with every vertex of a simplex at x_a >= c > 0 (or <= -c); 0 if none.
  typedef std::array<FT, D> Axis_offsets;
  static constexpr int max_vertices = 32;

  // `azimuth_axis` is the azimuthal axis of a grid with poles, -1 without poles; the stencil's
  // radius must be below `max_radius` (half a block of the grid). An adaptive stencil
  // (`selling_stencil()`) has no fixed offsets: its tables stay empty.
  Grid_stencil_tables(const Grid_stencil<D>& s, const std::array<FT, D>& spacing, int azimuth_axis, int max_radius)
    : stencil(s)
  {
    if(stencil.adaptive) return;
    check(max_radius);
    const int nv = int(stencil.vertices.size());
    for(const auto& o : stencil.vertices) {
      Coordinates yo;
      for(int a = 0; a < D; ++a) yo[a] = FT(o[a]) * spacing[a];
      y.push_back(yo);
    }
    for(const auto& o : stencil.vertices) {
      opposite.push_back(index_of(negated(o)));
      if(azimuth_axis >= 0) {
        // Across a pole the chart is reflected: the way back keeps the polar step and negates
        // the azimuthal one.
        std::array<int, D> mirror = o;
        mirror[azimuth_axis] = -o[azimuth_axis];
        const int m = index_of(mirror);
        if(m == nv)
          throw Invalid_input("Hopf_lax_update: the stencil is not symmetric under the reflection of a pole");
        mirrored.push_back(m);
      }
    }
    all_vertices = nv == 32 ? ~std::uint32_t(0) : (std::uint32_t(1) << nv) - 1;
    build_incidences();
    build_halves();
    for(const auto& p : stencil.pairs)
      pair_euclid.push_back(FT(1 - 1e-9) * segment_distance(y[p[0]], y[p[1]]));
    for(const auto& t : stencil.triples)
      triple_euclid.push_back(FT(1 - 1e-9) * plane_distance(t));
    min_pair_euclid = smallest(pair_euclid);
    min_triple_euclid = smallest(triple_euclid);
    for(const auto& p : stencil.pairs) pair_axis.push_back(axis_offsets(p, spacing));
    for(const auto& t : stencil.triples) triple_axis.push_back(axis_offsets(t, spacing));
    min_pair_axis = smallest_separation(pair_axis);
    min_triple_axis = smallest_separation(triple_axis);
    for(const auto& yi : y) {
      dcoef.push_back(gram_coefficients(yi, yi));
      ynorm.push_back(FT(1 - 1e-9) * yi.norm());
      longest = (std::max)(longest, CGAL::to_double(yi.norm()));
    }
    for(const auto& p : stencil.pairs) pcoef.push_back(gram_coefficients(y[p[0]], y[p[1]]));
  }

  int number_of_vertices() const { return int(y.size()); }

  // The smallest entry (0 for none: no simplex, nothing is filtered).
  static FT smallest(const std::vector<FT>& x)
  {
    return x.empty() ? FT(0) : *std::min_element(x.begin(), x.end());
  }

  Grid_stencil<D> stencil;
  std::vector<Coordinates> y;            // the vertices in the grid's coordinates
  std::vector<int> opposite, mirrored;   // the vertex -o, and (poles) o mirrored on the azimuth
  std::uint32_t all_vertices = 0;
  std::vector<Simplex_bits> vertex_pairs, vertex_triples;  // per vertex: the simplices that contain it
  std::vector<std::array<int, 3>> triple_pairs;            // per triple: its edges (t0 t1, t1 t2, t2 t0)
  std::vector<std::uint32_t> pair_mask, triple_mask;       // per simplex: its vertices
  std::vector<int> opposite_pair, opposite_triple;         // the simplex of the opposite vertices
  // The pairs k with opposite_pair[k] >= k (one of each opposite couple: the same Gram entry),
  // the vertices of both, and the set of the first ones.
  std::vector<int> half_pairs;
  std::vector<std::uint32_t> half_pair_mask;
  Simplex_bits half_pairs_valid{0, 0};
  std::vector<FT> pair_euclid, triple_euclid;  // Euclidean distance from x, (1 - 1e-9) below
  FT min_pair_euclid = 0, min_triple_euclid = 0;
  std::vector<Axis_offsets> pair_axis, triple_axis;
  FT min_pair_axis = 0, min_triple_axis = 0;
  std::vector<Packed> dcoef, pcoef;  // Gram coefficients of the vertices and of the pairs
  std::vector<FT> ynorm;             // |y_i| (1 - 1e-9): cost_i >= scale * ynorm[i]
  double longest = 0;                // the largest |y_i|

private:
  void check(int max_radius) const
  {
    const int nv = int(stencil.vertices.size());
    if(nv == 0 || nv > max_vertices)
      throw Invalid_input("Hopf_lax_update: the stencil must have between 1 and 32 vertices");
    for(const auto& o : stencil.vertices)
      if(index_of(negated(o)) == nv)
        throw Invalid_input("Hopf_lax_update: the stencil is not symmetric");
    if(stencil.pairs.size() > 128 || stencil.triples.size() > 128)
      throw Invalid_input("Hopf_lax_update: the stencil has more than 128 pairs or 128 triples");
    if(stencil.radius >= max_radius)
      throw Invalid_input("Hopf_lax_update: the stencil is too wide for the grid's blocks");
  }

  static std::array<int, D> negated(const std::array<int, D>& o)
  {
    std::array<int, D> neg;
    for(int a = 0; a < D; ++a) neg[a] = -o[a];
    return neg;
  }

  // The index of vertex o (the number of vertices if it is not one).
  int index_of(const std::array<int, D>& o) const
  {
    return int(std::find(stencil.vertices.begin(), stencil.vertices.end(), o) - stencil.vertices.begin());
  }

  // The simplices of each vertex, the edges of each triple, the vertex sets of the simplices.
  void build_incidences()
  {
    const int nv = int(stencil.vertices.size());
    vertex_pairs.assign(nv, Simplex_bits{0, 0});
    vertex_triples.assign(nv, Simplex_bits{0, 0});
    for(std::size_t k = 0; k < stencil.pairs.size(); ++k)
      for(int i : stencil.pairs[k]) set_simplex_bit(vertex_pairs[i], k);
    for(std::size_t k = 0; k < stencil.triples.size(); ++k)
      for(int i : stencil.triples[k]) set_simplex_bit(vertex_triples[i], k);
    for(const auto& t : stencil.triples) {
      std::array<int, 3> tp{-1, -1, -1};
      for(int e = 0; e < 3; ++e) {
        const int u = (std::min)(t[e], t[(e + 1) % 3]), w = (std::max)(t[e], t[(e + 1) % 3]);
        for(std::size_t k = 0; k < stencil.pairs.size(); ++k)
          if((std::min)(stencil.pairs[k][0], stencil.pairs[k][1]) == u &&
             (std::max)(stencil.pairs[k][0], stencil.pairs[k][1]) == w)
            tp[e] = int(k);
      }
      if(tp[0] < 0 || tp[1] < 0 || tp[2] < 0)
        throw Invalid_input("Hopf_lax_update: an edge of a stencil triple is not among the stencil pairs");
      triple_pairs.push_back(tp);
    }
    for(const auto& p : stencil.pairs)
      pair_mask.push_back((std::uint32_t(1) << p[0]) | (std::uint32_t(1) << p[1]));
    for(const auto& t : stencil.triples)
      triple_mask.push_back((std::uint32_t(1) << t[0]) | (std::uint32_t(1) << t[1]) | (std::uint32_t(1) << t[2]));
  }

  // The simplex of the opposite vertices has the same Gram matrix, hence the same causality: the
  // causality test needs one simplex of each opposite couple.
  void build_halves()
  {
    const int nv = int(stencil.vertices.size());
    auto mirror_mask = [&](std::uint32_t mask) {
      std::uint32_t r = 0;
      for(int i = 0; i < nv; ++i)
        if((mask >> i) & 1u) r |= std::uint32_t(1) << opposite[i];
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
    opposite_pair = opposites(pair_mask);
    for(std::size_t k = 0; k < stencil.pairs.size(); ++k)
      if(std::size_t(opposite_pair[k]) >= k) {
        half_pairs.push_back(int(k));
        half_pair_mask.push_back(pair_mask[k] | pair_mask[std::size_t(opposite_pair[k])]);
        set_simplex_bit(half_pairs_valid, k);
      }
    opposite_triple = opposites(triple_mask);
  }

  // The coefficients c with y^T N z = dot(c, N) for packed N.
  static Packed gram_coefficients(const Coordinates& a, const Coordinates& b)
  {
    Packed c;
    for(int i = 0; i < D; ++i)
      for(int j = i; j < D; ++j)
        c[packed_index<D>(i, j)] = i == j ? a[i] * b[i] : a[i] * b[j] + a[j] * b[i];
    return c;
  }

  template <std::size_t m>
  Axis_offsets axis_offsets(const std::array<int, m>& simplex, const std::array<FT, D>& spacing) const
  {
    Axis_offsets c;
    for(int a = 0; a < D; ++a) {
      int lo = 1 << 20, hi = -(1 << 20);
      for(int i : simplex) {
        lo = (std::min)(lo, stencil.vertices[i][a]);
        hi = (std::max)(hi, stencil.vertices[i][a]);
      }
      const int k = lo > 0 ? lo : (hi < 0 ? -hi : 0);
      c[a] = FT(1 - 1e-9) * FT(k) * spacing[a];
    }
    return c;
  }

  static FT smallest_separation(const std::vector<Axis_offsets>& cs)
  {
    FT r = cs.empty() ? FT(0) : std::numeric_limits<FT>::infinity();
    for(const auto& c : cs) r = (std::min)(r, *std::max_element(c.begin(), c.end()));
    return r;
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
      Eigen::Matrix<FT, 3, 1> a = y[t[0]], b = y[t[1]], c = y[t[2]];
      Eigen::Matrix<FT, 3, 1> nrm = (b - a).cross(c - a);
      return CGAL::abs(nrm.dot(a)) / nrm.norm();
    } else {
      CGAL_USE(t);
      return FT(0);
    }
  }
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_INTERNAL_GRID_STENCIL_TABLES_H
