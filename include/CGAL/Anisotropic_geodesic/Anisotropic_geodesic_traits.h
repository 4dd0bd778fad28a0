// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_ANISOTROPIC_GEODESIC_TRAITS_H
#define CGAL_ANISOTROPIC_GEODESIC_ANISOTROPIC_GEODESIC_TRAITS_H

#include <Eigen/Core>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicTraitsClasses

\brief The default model of `AnisotropicGeodesicTraits`: the kernel `K` plus the
fixed-size linear-algebra types (Eigen) that the metrics and the solver use.

The traits class derives from `K`, so every kernel type and functor (`FT`,
`Point_2`, `Point_3`, `Vector_3`, `construct_point_3_object()`, ...) is reachable through it,
as in `CGAL::Surface_mesh_shortest_path_traits`.

\tparam K a model of `Kernel` whose `FT` is a model of `RealEmbeddable` and `FieldWithSqrt`
(for instance `CGAL::Simple_cartesian<double>` or
`CGAL::Exact_predicates_inexact_constructions_kernel`).

\cgalModels `AnisotropicGeodesicTraits`
*/
template <class K>
class Anisotropic_geodesic_traits : public K
{
public:
  /// The kernel.
  typedef K Kernel;
  /// The number type.
  typedef typename K::FT FT;
  /// The 2D point type of the kernel.
  typedef typename K::Point_2 Point_2;
  /// The 3D point type of the kernel.
  typedef typename K::Point_3 Point_3;
  /// The 3D vector type of the kernel.
  typedef typename K::Vector_3 Vector_3;

  /// A `D` x `D` matrix of `FT` (Eigen, fixed size); metric tensors use it.
  template <int D>
  using Matrix = Eigen::Matrix<FT, D, D>;

  /// A column vector of `D` coordinates of `FT` (Eigen, fixed size).
  template <int D>
  using Vector = Eigen::Matrix<FT, D, 1>;

  /// Default constructor.
  Anisotropic_geodesic_traits() {}
  /// Constructs the traits from a kernel object.
  explicit Anisotropic_geodesic_traits(const K& k) : K(k) {}
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_ANISOTROPIC_GEODESIC_TRAITS_H
