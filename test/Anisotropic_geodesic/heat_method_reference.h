// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// CGAL's Heat_method_3 as a reference for test_mesh, compiled in its own unit
// (heat_method_reference.cpp): see there why.

#ifndef AG_TEST_HEAT_METHOD_REFERENCE_H
#define AG_TEST_HEAT_METHOD_REFERENCE_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <vector>

namespace ag_test {

/// The heat-method distances from `source` to every vertex of `m`, indexed by vertex index.
template <class K>
std::vector<double> heat_method_distances(const CGAL::Surface_mesh<typename K::Point_3>& m,
                                          typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index source);

extern template std::vector<double> heat_method_distances<CGAL::Simple_cartesian<double>>(
  const CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>&,
  CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>::Vertex_index);
extern template std::vector<double> heat_method_distances<CGAL::Exact_predicates_inexact_constructions_kernel>(
  const CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>&,
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>::Vertex_index);

} // namespace ag_test

#endif // AG_TEST_HEAT_METHOD_REFERENCE_H
