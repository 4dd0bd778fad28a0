// Shape clusters and signatures on a triangle mesh: the compound cylinder of paper Fig. 8
// (radii 1 and 2 joined by a smooth junction), sampled as a mesh. The difference-curvature
// metric (MDC) from jet-fitted curvatures makes the junction slow to cross, so the clusters are
// the two cylinders; each gets the signature of its transported curvature differences, weighted
// by the vertices' areas. The same segmentation ordered by |K| (MC) is shown for comparison.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <CGAL/property_map.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;
typedef CGAL::Simple_cartesian<double> K;
typedef AG::Anisotropic_geodesic_traits<K> Traits;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef AG::Triangle_mesh_domain<Mesh> Domain;

int main()
{
  // 48 vertices around, 41 along z in [0, 4]; any triangle mesh will do.
  const AG::Compound_cylinder<Traits> surface(1, 2, 4);
  const int nu = 48, nv = 41;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const auto S = surface.jet(2 * std::acos(-1.0) * i / nu, 4.0 * j / (nv - 1)).S;
      v.push_back(mesh.add_vertex(K::Point_3(S[0], S[1], S[2])));
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j + 1 < nv; ++j) {
      const int i1 = (i + 1) % nu;
      mesh.add_face(v[i * nv + j], v[i1 * nv + j], v[i1 * nv + j + 1]);
      mesh.add_face(v[i * nv + j], v[i1 * nv + j + 1], v[i * nv + j + 1]);
    }

  const Domain domain(mesh);
  // The curvatures once (2-ring jet fitting), for both metrics and the keys.
  const auto curvatures = AG::compute_mesh_principal_curvatures(domain);
  const double delta = 0.1, delta_dc = 0.1;
  const AG::Mesh_difference_curvature_tensor_metric<Domain> mdc(domain, curvatures, delta, delta_dc);

  // MDC: seeds in increasing g1 g2, the default key of this metric.
  AG::Shape_cluster_segmentation<Domain, AG::Mesh_difference_curvature_tensor_metric<Domain>> segmentation(domain, mdc);
  const auto clusters = segmentation.segment();
  const std::vector<double> areas = AG::mesh_vertex_areas(domain);
  const auto signatures = AG::shape_cluster_signatures(clusters, 0, AG::make_difference_curvature_map(mdc),
                                                       CGAL::make_property_map(areas));
  std::cout << "MDC: " << clusters.number_of_clusters(0) << " clusters\n";
  for(const auto& s : signatures) {
    const auto seed = domain.coordinates(clusters.clusters(0)[std::size_t(s.label)].seed);
    std::cout << "  cluster " << s.label << ": seed at z = " << seed[2] << ", " << s.number_of_nodes << " vertices, area "
              << s.area << ", signature (" << s.eigenvalues[0] << ", " << s.eigenvalues[1] << ", "
              << s.eigenvalues[2] << ", " << s.eigenvalues[3] << ")\n";
  }

  // MC: seeds in increasing |K| (Gaussian curvature), given as a key per node.
  const AG::Mesh_curvature_tensor_metric<Domain> mc(curvatures, delta);
  const std::vector<double> key = AG::mesh_gaussian_curvature_keys(curvatures);
  AG::Shape_cluster_segmentation<Domain, AG::Mesh_curvature_tensor_metric<Domain>> by_gaussian(domain, mc);
  const auto mc_clusters = by_gaussian.segment(CGAL::make_property_map(key));
  std::cout << "MC: " << mc_clusters.number_of_clusters(0) << " clusters (no barrier at the junction)\n";
  return clusters.number_of_clusters(0) == 2 ? 0 : 1;
}
