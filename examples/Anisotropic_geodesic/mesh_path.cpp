// An anisotropic geodesic path on a triangle mesh: the curvature metric (MC) on a mesh sampled
// from a cylinder, solved over the vertices, then traced face to face from a target back to the
// source. The optimal path is a helix whose cost has the closed form
// g = sqrt(s^2 (delta + 1/r) + z^2 delta) (method notes, section 7).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef AG::Triangle_mesh_domain<Mesh> Domain;
typedef AG::Mesh_curvature_tensor_metric<Domain> Metric;

int main()
{
  // A cylinder of radius r around z: 96 vertices around, z in [-0.5, 1.5] (any mesh will do).
  const double r = 1.5, delta = 0.1, pi = std::acos(-1.0);
  const int nu = 96, nz = 25;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j < nz; ++j)
    for(int i = 0; i < nu; ++i)
      v.push_back(mesh.add_vertex(K::Point_3(r * std::cos(2 * pi * i / nu), r * std::sin(2 * pi * i / nu),
                                             -0.5 + 2.0 * j / (nz - 1))));
  auto at = [&](int i, int j) { return v[std::size_t(j) * nu + i % nu]; };
  for(int j = 0; j + 1 < nz; ++j)
    for(int i = 0; i < nu; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }

  const Domain domain(mesh);
  const Metric mc(domain, delta);  // principal curvatures by jet fitting, then MC per vertex
  auto distance = mesh.add_property_map<Mesh::Vertex_index, double>("v:distance", 0).first;
  const Mesh::Vertex_index source = at(0, 6);  // (r, 0, 0)
  const auto field = AG::compute_anisotropic_geodesic_distances_on_mesh(domain, mc, std::vector<Mesh::Vertex_index>{source},
                                                                        distance);

  // The path from the vertex (0, r, 1) back to the source, as 3D points.
  const std::vector<Domain::Coordinates> sources = {domain.coordinates(domain.node(source))};
  const Domain::Coordinates target = domain.coordinates(domain.node(at(nu / 4, 18)));
  std::vector<Domain::Coordinates> path;
  const auto result = AG::trace_anisotropic_geodesic_path_on_mesh(field, mc, sources, target, std::back_inserter(path));
  if(!result.reached) {
    std::cerr << "the path did not reach the source: " << result.reason << "\n";
    return 1;
  }
  const double exact = std::sqrt(std::pow(r * pi / 2, 2) * (delta + 1 / r) + 1.0 * delta);
  std::cout << path.size() << " points; path cost " << result.ag_length << ", distance at the target "
            << result.g_target << ", closed form " << exact << "; 3D length " << result.coordinate_length << "\n";
  return std::abs(result.ag_length - exact) < 0.01 * exact ? 0 : 1;  // first order at 96 vertices per turn
}
