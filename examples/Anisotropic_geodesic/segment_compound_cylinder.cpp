// Segments the compound cylinder of the paper's Fig. 8 (radii 1 and 2 joined over [1.5, 2.5])
// into shape clusters with the difference-curvature metric MDC, in two levels, and prints the
// clusters of each level, their seeds, areas and signatures (sorted eigenvalues lambda_C).
// With MDC the first level has two clusters that meet inside the junction.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Parameter_grid.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Regular_grid_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Metric/Difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/parametric_grid_maps.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>
#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>

#include <iostream>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Compound_cylinder<Traits> Surface;
typedef AG::Regular_grid_2<Traits> Grid;
typedef AG::Difference_curvature_tensor_metric<Surface, Grid> Metric;

int main()
{
  const Surface cylinder(1, 2, 4);
  const Grid grid = AG::make_parameter_grid(cylinder, 64, 64);     // u periodic, v in [0, 4]
  const Metric mdc(cylinder, grid, /* delta */ 0.1, /* delta_DC */ 0.1);  // normalised mode

  // Labels of the finest level in a vector indexed by node; seeds in increasing g1 g2 (default).
  std::vector<int> labels(grid.number_of_slots(), -1);
  const auto clusters = AG::segment_into_shape_clusters(grid, mdc, CGAL::make_property_map(labels),
                                                        AG::parameters::number_of_levels(2));

  const std::vector<double> areas = AG::parametric_node_areas(cylinder, grid);
  for(int level = 0; level < clusters.number_of_levels(); ++level) {
    const auto signatures = AG::shape_cluster_signatures(clusters, level, AG::make_difference_curvature_map(mdc),
                                                         CGAL::make_property_map(areas));
    std::cout << "level " << level << ": " << clusters.number_of_clusters(level) << " clusters\n";
    for(const auto& c : clusters.clusters(level)) {
      const auto uv = grid.coordinates(c.seed);
      const auto& s = signatures[std::size_t(c.label)];
      std::cout << "  cluster " << c.label << " (parent " << c.parent << "): seed (u, v) = (" << uv[0] << ", " << uv[1]
                << "), epsilon " << c.epsilon << ", " << c.number_of_nodes << " nodes, area " << s.area
                << ", lambda_C = (" << s.eigenvalues[0] << ", " << s.eigenvalues[1] << ", " << s.eigenvalues[2] << ", "
                << s.eigenvalues[3] << ")\n";
    }
    for(const auto& ab : clusters.adjacency(level)) std::cout << "  clusters " << ab.first << " and " << ab.second << " touch\n";
  }
  // The junction splits the first level: two clusters, one below and one above.
  return clusters.number_of_clusters(0) == 2 ? 0 : 1;
}
