// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// CGAL's Heat_method_3, the reference of test_mesh, in a unit of its own. It holds no code of
// the package, so the one sanitizer check switched off for it (see CMakeLists.txt) hides nothing
// of ours: in CGAL 5.5 the default constructor of Eigen_sparse_matrix (CGAL/Eigen_sparse_matrix.h,
// line 55) leaves m_is_symmetric uninitialised, and Surface_mesh_geodesic_distances_3 swaps such a
// member with its mass matrix (Heat_method_3/Surface_mesh_geodesic_distances_3.h, line 522):
// UBSan reports a load of an invalid bool in Eigen_sparse_matrix::swap. The value is overwritten
// right away, so the distances are not affected.

#include "heat_method_reference.h"

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>

namespace ag_test {

template <class K>
std::vector<double> heat_method_distances(const CGAL::Surface_mesh<typename K::Point_3>& m,
                                          typename CGAL::Surface_mesh<typename K::Point_3>::Vertex_index source)
{
  typedef CGAL::Surface_mesh<typename K::Point_3> Mesh;
  std::vector<double> out(m.number_of_vertices());
  Mesh copy = m;  // for the property map (the const mesh cannot get one)
  auto dist = copy.template add_property_map<typename Mesh::Vertex_index, double>("v:heat", 0).first;
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh> hm(copy);
  hm.add_source(source);
  hm.estimate_geodesic_distances(dist);
  for(auto v : copy.vertices()) out[v.idx()] = dist[v];
  return out;
}

template std::vector<double> heat_method_distances<CGAL::Simple_cartesian<double>>(
  const CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>&,
  CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>::Vertex_index);
template std::vector<double> heat_method_distances<CGAL::Exact_predicates_inexact_constructions_kernel>(
  const CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>&,
  CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>::Vertex_index);

} // namespace ag_test
