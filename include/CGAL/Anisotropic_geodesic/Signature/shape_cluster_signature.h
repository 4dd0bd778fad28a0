// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_SHAPE_CLUSTER_SIGNATURE_H
#define CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_SHAPE_CLUSTER_SIGNATURE_H

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>

#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicSignature

\brief The signature of one shape cluster (paper section 5.2, method notes section 8): the
centred, area-weighted 4 x 4 covariance of the per-node vectors `v_x = (l_u^+, l_u^-, l_v^+, l_v^-)`
of transported curvature-tensor differences over the cluster's nodes, and its eigenvalues
`lambda_C` in decreasing order.

The eigenvalues do not change when the parameter directions are swapped or reversed (that
permutes the entries of every `v_x`, a similarity of the covariance), nor under a rigid motion
(the differences are Frobenius norms of transported tensors). In the normalised mode of
`Difference_curvature_tensor_metric` they are dimensionless: a uniformly scaled copy has the same
signature. Area weights make them approximate surface integrals, so that a change of
parameterization that keeps the parameter lines changes them only by the discretization error.

\tparam FT the number type
*/
template <class FT>
struct Shape_cluster_signature
{
  /// The 4-vector type.
  typedef Eigen::Matrix<FT, 4, 1> Vector4;
  /// The 4 x 4 matrix type.
  typedef Eigen::Matrix<FT, 4, 4> Matrix4;

  /// The label of the cluster.
  int label = -1;
  /// Its number of nodes.
  std::size_t number_of_nodes = 0;
  /// Its area (the sum of the weights).
  FT area = FT(0);
  /// The weighted mean of `v_x`.
  Vector4 mean = Vector4::Zero();
  /// The weighted, centred covariance of `v_x`: `sum w (v - mean)(v - mean)^T / sum w`.
  Matrix4 covariance = Matrix4::Zero();
  /// The eigenvalues `lambda_C` of the covariance, largest first (clamped at 0 below: the
  /// covariance is positive semi-definite, only rounding makes one negative).
  std::array<FT, 4> eigenvalues{{FT(0), FT(0), FT(0), FT(0)}};
};

/*!
\ingroup PkgAnisotropicGeodesicSignature

\brief A readable property map from the nodes of a `Difference_curvature_tensor_metric` to their
differences `(l_u^+, l_u^-, l_v^+, l_v^-)` (`metric.differences(n)`): the input of
`shape_cluster_signature()` for parametric surfaces.

\tparam Metric `Difference_curvature_tensor_metric<Surface, Grid>` (or any class with
`differences(n)` returning four numbers)
*/
template <class Metric>
struct Difference_curvature_map
{
  /// The key type.
  typedef typename Metric::Node_index key_type;
  /// The value type.
  typedef typename Metric::Differences value_type;
  /// The reference type.
  typedef const value_type& reference;
  /// The category.
  typedef boost::readable_property_map_tag category;
  /// The metric (not owned).
  const Metric* metric;
  /// The differences at node `n`.
  friend reference get(const Difference_curvature_map& m, key_type n) { return m.metric->differences(n); }
};

/*!
\ingroup PkgAnisotropicGeodesicSignature
\brief Makes the `Difference_curvature_map` of `metric` (which must outlive it).
*/
template <class Metric>
Difference_curvature_map<Metric> make_difference_curvature_map(const Metric& metric)
{
  return Difference_curvature_map<Metric>{&metric};
}

/*!
\ingroup PkgAnisotropicGeodesicSignature

\brief The signature of the cluster made of the nodes `nodes`: weighted mean, centred covariance
and sorted eigenvalues of `get(differences, n)`, with the weights `get(weights, n)`.

Linear time in the number of nodes (two passes, so that the centring loses no digits), plus a
4 x 4 eigen-decomposition.

\tparam NodeRange a range of node indices
\tparam DifferenceMap a readable property map from a node to four numbers (indexable by `[0..3]`),
e.g. `Difference_curvature_map`
\tparam WeightMap a readable property map from a node to its weight (its area, e.g. from
`parametric_node_areas()`)
\param nodes the nodes of the cluster
\param differences the differences of every node
\param weights the weight of every node
\param label the label stored in the result
\throws Invalid_input if the range is empty, a weight is negative or not finite, the weights sum to
zero, or a difference is not finite (naming the node).
*/
template <class NodeRange, class DifferenceMap, class WeightMap>
Shape_cluster_signature<typename boost::property_traits<WeightMap>::value_type>
shape_cluster_signature(const NodeRange& nodes, DifferenceMap differences, WeightMap weights, int label = -1)
{
  typedef typename boost::property_traits<WeightMap>::value_type FT;
  typedef Shape_cluster_signature<FT> Signature;
  typedef typename Signature::Vector4 Vector4;
  typedef typename Signature::Matrix4 Matrix4;
  Signature s;
  s.label = label;
  auto vec = [&](const auto& n) {
    const auto& l = get(differences, n);
    Vector4 v;
    for(int i = 0; i < 4; ++i) {
      v[i] = FT(l[i]);
      if(!std::isfinite(CGAL::to_double(v[i])))
        throw Invalid_input("shape_cluster_signature: difference " + std::to_string(i) + " of node " +
                            std::to_string(std::size_t(n)) + " is not finite");
    }
    return v;
  };
  FT total(0);
  Vector4 sum = Vector4::Zero();
  for(const auto& n : nodes) {
    const FT w = FT(get(weights, n));
    if(!std::isfinite(CGAL::to_double(w)) || w < FT(0))
      throw Invalid_input("shape_cluster_signature: the weight " + std::to_string(CGAL::to_double(w)) + " of node " +
                          std::to_string(std::size_t(n)) + " must be finite and >= 0");
    total += w;
    sum += w * vec(n);
    ++s.number_of_nodes;
  }
  if(s.number_of_nodes == 0) throw Invalid_input("shape_cluster_signature: the cluster has no node");
  if(!(total > FT(0))) throw Invalid_input("shape_cluster_signature: the weights of the cluster sum to 0");
  s.area = total;
  s.mean = sum / total;
  Matrix4 C = Matrix4::Zero();
  for(const auto& n : nodes) {
    const Vector4 d = vec(n) - s.mean;
    C += FT(get(weights, n)) * (d * d.transpose());
  }
  s.covariance = C / total;
  Eigen::SelfAdjointEigenSolver<Matrix4> es(s.covariance, Eigen::EigenvaluesOnly);
  for(int i = 0; i < 4; ++i) {
    const FT e = es.eigenvalues()[3 - i];  // Eigen sorts increasingly
    s.eigenvalues[std::size_t(i)] = e > FT(0) ? e : FT(0);
  }
  return s;
}

/*!
\ingroup PkgAnisotropicGeodesicSignature

\brief The signatures of every cluster of level `level` of a segmentation, indexed by label
(`shape_cluster_signature()` of each cluster's nodes). Linear time in the number of slots.

\tparam Discretization a model of `FimDiscretization`
\tparam DifferenceMap as in `shape_cluster_signature()`
\tparam WeightMap as in `shape_cluster_signature()`
\throws Invalid_input if `level` is not a level of `clusters`, or as `shape_cluster_signature()`.
*/
template <class Discretization, class DifferenceMap, class WeightMap>
std::vector<Shape_cluster_signature<typename Discretization::FT>>
shape_cluster_signatures(const Shape_clusters<Discretization>& clusters, int level, DifferenceMap differences,
                         WeightMap weights)
{
  typedef typename Discretization::Node_index Node_index;
  if(level < 0 || level >= clusters.number_of_levels())
    throw Invalid_input("shape_cluster_signatures: level " + std::to_string(level) + " is not in 0.." +
                        std::to_string(clusters.number_of_levels() - 1));
  const std::vector<std::int32_t>& l = clusters.labels(level);
  std::vector<std::vector<Node_index>> members(clusters.number_of_clusters(level));
  for(std::size_t n = 0; n < l.size(); ++n)
    if(l[n] >= 0) members[std::size_t(l[n])].push_back(Node_index(n));
  std::vector<Shape_cluster_signature<typename Discretization::FT>> out;
  for(std::size_t c = 0; c < members.size(); ++c)
    out.push_back(shape_cluster_signature(members[c], differences, weights, int(c)));
  return out;
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SIGNATURE_SHAPE_CLUSTER_SIGNATURE_H
