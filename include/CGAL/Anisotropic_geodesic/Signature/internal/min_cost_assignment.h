// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_INTERNAL_MIN_COST_ASSIGNMENT_H
#define CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_INTERNAL_MIN_COST_ASSIGNMENT_H

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/successive_shortest_path_nonnegative_weights.hpp>

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The optimal assignment of a rectangular n x m cost matrix (costs in [0, 1]): min(n, m) pairs
// (row, column), each row and column used at most once, of minimum total cost. Solved as a
// min-cost max-flow, source -> rows -> columns -> sink with unit capacities, by Boost.Graph's
// successive shortest paths (Dijkstra with potentials). The costs are scaled to integers so that
// the reduced costs stay exactly non-negative (with floating-point costs rounding can make them
// slightly negative, which Dijkstra rejects); 2^40 steps per unit cost lose nothing that matters.
// Returns, per row, the matched column or -1.
inline std::vector<int> min_cost_assignment(const std::vector<std::vector<double>>& cost, std::size_t columns)
{
  typedef boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS> Traits;
  typedef boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS, boost::no_property,
    boost::property<boost::edge_capacity_t, std::int64_t,
                    boost::property<boost::edge_residual_capacity_t, std::int64_t,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor,
                                                    boost::property<boost::edge_weight_t, std::int64_t>>>>>
    Graph;
  typedef boost::graph_traits<Graph>::edge_descriptor Edge;
  const std::size_t rows = cost.size();
  std::vector<int> match(rows, -1);
  if(rows == 0 || columns == 0) return match;
  const std::size_t source = rows + columns, sink = source + 1;
  Graph g(sink + 1);
  auto cap = get(boost::edge_capacity, g);
  auto rev = get(boost::edge_reverse, g);
  auto w = get(boost::edge_weight, g);
  auto add = [&](std::size_t a, std::size_t b, std::int64_t c) {
    const Edge e = add_edge(a, b, g).first, r = add_edge(b, a, g).first;
    cap[e] = 1;
    cap[r] = 0;
    rev[e] = r;
    rev[r] = e;
    w[e] = c;
    w[r] = -c;
    return e;
  };
  const double scale = 1099511627776.0;  // 2^40
  std::vector<std::vector<Edge>> pair_edges(rows);
  for(std::size_t i = 0; i < rows; ++i) {
    add(source, i, 0);
    for(std::size_t j = 0; j < columns; ++j)
      pair_edges[i].push_back(add(i, rows + j, std::int64_t(std::llround(cost[i][j] * scale))));
  }
  for(std::size_t j = 0; j < columns; ++j) add(rows + j, sink, 0);
  boost::successive_shortest_path_nonnegative_weights(g, source, sink);
  auto res = get(boost::edge_residual_capacity, g);
  for(std::size_t i = 0; i < rows; ++i)
    for(std::size_t j = 0; j < columns; ++j)
      if(res[pair_edges[i][j]] == 0) match[i] = int(j);  // saturated: the pair carries the flow
  return match;
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_INTERNAL_MIN_COST_ASSIGNMENT_H
