// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_FIELD_DISTANCE_FIELD_H
#define CGAL_ANISOTROPIC_GEODESIC_FIELD_DISTANCE_FIELD_H

#include <CGAL/Anisotropic_geodesic/Solver/Fim_options.h>

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicField

\brief The result of a solve: per node the distance, the label of the nearest source and
whether the node was reached, plus interpolation of the distance and its gradient at any point.

Values are indexed by the discretization's node indices (slots). Unreached nodes (beyond the
stop distance, or in a part of the domain no source connects to) have the value
`+infinity` and the label -1.

\tparam Discretization a model of `FimDiscretization`
*/
template <class Discretization>
class Distance_field
{
public:
  /// The number type.
  typedef typename Discretization::FT FT;
  /// The node index.
  typedef typename Discretization::Node_index Node_index;
  /// The coordinates.
  typedef typename Discretization::Coordinates Coordinates;

  /// Builds a field over `d` from per-slot values and labels (as the solver does).
  Distance_field(const Discretization& d, std::vector<FT> values, std::vector<std::int32_t> labels,
                 const Fim_statistics& statistics)
    : d_(&d), values_(std::move(values)), labels_(std::move(labels)), stats_(statistics)
  {}

  /// The discretization.
  const Discretization& discretization() const { return *d_; }
  /// The distance at node `n` (`+infinity` if unreached).
  FT value(Node_index n) const { return values_[n]; }
  /// The label of the nearest source of node `n` (-1 if unreached).
  std::int32_t label(Node_index n) const { return labels_[n]; }
  /// Whether node `n` was reached.
  bool is_reached(Node_index n) const { return values_[n] < std::numeric_limits<FT>::infinity(); }
  /// All values, indexed by slot.
  const std::vector<FT>& values() const { return values_; }
  /// All labels, indexed by slot.
  const std::vector<std::int32_t>& labels() const { return labels_; }
  /// What the solve did.
  const Fim_statistics& statistics() const { return stats_; }

  /*!
  Interpolates the distance and its gradient at `p` with the discretization's interpolation
  stencil (multilinear on grids). Returns `false`, leaving the outputs untouched, if `p` is
  outside the domain or a node the interpolation needs is missing or unreached.
  */
  bool interpolate(const Coordinates& p, FT& value, Coordinates& gradient) const
  {
    constexpr int max_nodes = 16;
    Node_index nodes[max_nodes];
    FT w[max_nodes];
    Coordinates gw[max_nodes];
    const int k = d_->interpolation_stencil(p, nodes, w, gw);
    if(k == 0)
      return false;
    FT v(0);
    Coordinates g = Coordinates::Zero();
    for(int i = 0; i < k; ++i) {
      if(w[i] == FT(0) && gw[i].isZero()) continue;
      if(nodes[i] == Discretization::null_node || !is_reached(nodes[i]))
        return false;
      v += w[i] * values_[nodes[i]];
      g += gw[i] * values_[nodes[i]];
    }
    value = v;
    gradient = g;
    return true;
  }

  /// The interpolated distance at `p`, or `+infinity` where `interpolate()` fails.
  FT value_at(const Coordinates& p) const
  {
    FT v;
    Coordinates g;
    return interpolate(p, v, g) ? v : std::numeric_limits<FT>::infinity();
  }

private:
  const Discretization* d_;
  std::vector<FT> values_;
  std::vector<std::int32_t> labels_;
  Fim_statistics stats_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_FIELD_DISTANCE_FIELD_H
