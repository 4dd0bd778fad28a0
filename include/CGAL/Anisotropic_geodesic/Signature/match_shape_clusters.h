// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_MATCH_SHAPE_CLUSTERS_H
#define CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_MATCH_SHAPE_CLUSTERS_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Named_parameters.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/Signature/internal/min_cost_assignment.h>
#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSignature

\brief The distance between two signatures: the Euclidean distance of their eigenvalue vectors
`lambda_C` relative to the sum of their norms,
\f[ d(a, b) = \frac{\| \lambda_a - \lambda_b \|}{\| \lambda_a \| + \| \lambda_b \|} \in [0, 1] \f]
(0 when both are zero). Relative, so that it compares the shapes of the curvature-change
distributions of clusters whose overall amount of change differs, and bounded, so that `1 - d` is
a similarity in `[0, 1]`.
\throws Invalid_input if an eigenvalue is not finite.
*/
template <class FT>
FT shape_cluster_signature_distance(const Shape_cluster_signature<FT>& a, const Shape_cluster_signature<FT>& b)
{
  // Scaled by the largest magnitude first: eigenvalues of 1e200 must not overflow the squares
  // into inf / inf (a NaN cost that the assignment then reports as a "negative weight").
  double scale = 0;
  for(int i = 0; i < 4; ++i) {
    const double x = CGAL::to_double(a.eigenvalues[std::size_t(i)]), y = CGAL::to_double(b.eigenvalues[std::size_t(i)]);
    if(!std::isfinite(x) || !std::isfinite(y))
      throw Invalid_input("shape_cluster_signature_distance: an eigenvalue of cluster " +
                          std::to_string(std::isfinite(x) ? b.label : a.label) + " is not finite");
    scale = std::max(scale, std::max(std::abs(x), std::abs(y)));
  }
  if(scale == 0) return FT(0);
  double diff = 0, na = 0, nb = 0;
  for(int i = 0; i < 4; ++i) {
    const double x = CGAL::to_double(a.eigenvalues[std::size_t(i)]) / scale,
                 y = CGAL::to_double(b.eigenvalues[std::size_t(i)]) / scale;
    diff += (x - y) * (x - y);
    na += x * x;
    nb += y * y;
  }
  const double s = std::sqrt(na) + std::sqrt(nb);
  return s > 0 ? FT(std::sqrt(diff) / s) : FT(0);
}

/*!
\ingroup PkgAnisotropicGeodesicSignature
\brief One matched pair of clusters.
*/
template <class FT>
struct Shape_cluster_match
{
  /// Index of the cluster in the first list.
  int first = -1;
  /// Index of the cluster in the second list.
  int second = -1;
  /// `shape_cluster_signature_distance()` of the two.
  FT distance = FT(0);
  /// `1 - distance`.
  FT similarity = FT(1);
};

/*!
\ingroup PkgAnisotropicGeodesicSignature
\brief The result of `match_shape_clusters()`.
*/
template <class FT>
struct Shape_cluster_matching
{
  /// The matched pairs, by increasing `first`.
  std::vector<Shape_cluster_match<FT>> pairs;
  /// The clusters of the first list left unmatched.
  std::vector<int> unmatched_first;
  /// The clusters of the second list left unmatched.
  std::vector<int> unmatched_second;
  /// The sum of the distances of the pairs: the minimum over all assignments.
  FT total_distance = FT(0);
  /// The mean similarity of the pairs, in `[0, 1]` (1: identical signatures); 0 without pairs.
  FT similarity = FT(0);
};

/*!
\ingroup PkgAnisotropicGeodesicSignature

\brief Matches the clusters of two shapes by their signatures (paper section 5.2).

Without a threshold: the optimal assignment, the `min(n, m)` pairs `(i, j)` that use each cluster
at most once and minimise the sum of `shape_cluster_signature_distance()`. The lists may have
different lengths (the extra clusters of the longer list stay unmatched).

With `maximum_distance` `D` (partial matching: "this part of A has a counterpart in B, those parts
have none"): only pairs of distance below `D` are allowed, and the assignment keeps a pair only
if it pays, minimising `sum over pairs (d(i, j) - D)`; that is the largest set of close pairs,
ties broken by the smaller total distance. Every cluster without a pair below `D` is reported
unmatched, on both sides. `D = 1` (the largest distance) allows every pair; the command line's
default 0.1 is measured in the manual (same part: below 0.03; different parts: above 0.15).

Solved exactly as a min-cost flow with Boost.Graph's
`successive_shortest_path_nonnegative_weights()` on the bipartite graph of the clusters (not a
greedy matching, which can miss the optimum), in `O(min(n, m) (n m) log(n + m))` time; with a
threshold every cluster of the first list gets a private "unmatched" column of cost `D`.

\param a the signatures of the first shape
\param b the signatures of the second shape
\param np an optional sequence of named parameters among the ones listed below
\cgalNamedParamsBegin
  \cgalParamNBegin{maximum_distance}
    \cgalParamDescription{the maximum distance `D` of a matched pair}
    \cgalParamType{`FT`}
    \cgalParamDefault{none: the `min(n, m)` pairs of the optimal assignment}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Invalid_input if an eigenvalue is not finite, or if the threshold is not in `(0, 1]`.
\throws Resource_limit if the cost matrix exceeds `memory_limit()` or the assignment's steps
`work_limit()`.
*/
template <class FT, class NamedParameters = parameters::Default_named_parameters>
Shape_cluster_matching<FT> match_shape_clusters(const std::vector<Shape_cluster_signature<FT>>& a,
                                                const std::vector<Shape_cluster_signature<FT>>& b,
                                                const NamedParameters& np = parameters::default_values())
{
  using parameters::get_parameter;
  const auto threshold = get_parameter(np, internal::np_tags::maximum_distance);
  constexpr bool partial = !std::is_same<std::decay_t<decltype(threshold)>, internal_np::Param_not_found>::value;
  double D = 1;
  if constexpr(partial) {
    D = CGAL::to_double(threshold);
    if(!(D > 0 && D <= 1))
      throw Invalid_input("match_shape_clusters: the maximum distance " + internal::number_to_string(D) +
                          " must lie in (0, 1] (signature distances are relative, in [0, 1])");
  }
  Shape_cluster_matching<FT> m;
  const double n = double(a.size()), k = double(b.size());
  const double columns = partial ? k + n : k;  // a partial matching adds one private column per row
  const std::string what = "match_shape_clusters of " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " clusters";
  // The cost matrix and the flow graph (about 100 bytes per pair); min(n, m) shortest paths of
  // n m log(n + m) steps each.
  internal::check_memory_estimate(what, n * columns * 100.0);
  internal::check_work_estimate(what, std::min(n, columns) * n * columns * std::log2(n + columns + 2));
  std::vector<std::vector<double>> d(a.size(), std::vector<double>(b.size(), 0.0));
  for(std::size_t i = 0; i < a.size(); ++i)
    for(std::size_t j = 0; j < b.size(); ++j) d[i][j] = CGAL::to_double(shape_cluster_signature_distance(a[i], b[j]));
  std::vector<int> match;
  if constexpr(partial) {
    // Columns 0..m-1 are B's clusters, m + i is "a_i unmatched" (cost D, private to row i); a
    // pair at or above D costs more than leaving both unmatched (2 > 1 >= D), so it is never kept.
    std::vector<std::vector<double>> cost(a.size(), std::vector<double>(b.size() + a.size(), 2.0));
    for(std::size_t i = 0; i < a.size(); ++i) {
      for(std::size_t j = 0; j < b.size(); ++j)
        if(d[i][j] < D) cost[i][j] = d[i][j];
      cost[i][b.size() + i] = D;
    }
    match = internal::min_cost_assignment(cost, b.size() + a.size());
    for(int& j : match)
      if(j >= int(b.size())) j = -1;
  } else {
    match = internal::min_cost_assignment(d, b.size());
  }
  std::vector<bool> used(b.size(), false);
  for(std::size_t i = 0; i < a.size(); ++i) {
    if(match[i] < 0) {
      m.unmatched_first.push_back(int(i));
      continue;
    }
    Shape_cluster_match<FT> p;
    p.first = int(i);
    p.second = match[i];
    p.distance = FT(d[i][std::size_t(match[i])]);
    p.similarity = FT(1) - p.distance;
    used[std::size_t(match[i])] = true;
    m.total_distance += p.distance;
    m.similarity += p.similarity;
    m.pairs.push_back(p);
  }
  for(std::size_t j = 0; j < b.size(); ++j)
    if(!used[j]) m.unmatched_second.push_back(int(j));
  if(!m.pairs.empty()) m.similarity /= FT(double(m.pairs.size()));
  return m;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_MATCH_SHAPE_CLUSTERS_H
