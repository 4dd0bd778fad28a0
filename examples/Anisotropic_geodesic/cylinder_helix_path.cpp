// The optimal path of the curvature metric (MC) on a cylinder is a helix: solve on the periodic
// (theta, z) grid, trace the characteristic back from a target, and compare with the closed form
// g = sqrt(s^2 (delta + 1/r) + z^2 delta) (method notes, section 7).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Cylinder<Traits> Surface;
typedef AG::Regular_grid_2<Traits> Grid;
typedef AG::Curvature_tensor_metric<Surface> Metric;

int main()
{
  const double r = 1.5, delta = 0.1;
  const Surface cylinder(r, 3.0);                         // theta periodic, z in [0, 3]
  const Grid grid = AG::make_parameter_grid(cylinder, 192, 121);
  const Metric mc(cylinder, delta);

  const std::vector<Grid::Coordinates> seeds = {Grid::Coordinates(0.0, 1.0)};
  AG::Fast_iterative_method<Grid, Metric> fim(grid, mc);
  fim.add_source(seeds[0]);
  const auto field = fim.solve();

  const Grid::Coordinates target(1.5708, 2.0);           // a quarter turn around, one unit up
  std::vector<Grid::Coordinates> path_uv;                // from the target to the seed
  const auto result = AG::trace_anisotropic_geodesic_path(field, mc, seeds, target, std::back_inserter(path_uv));
  std::vector<Traits::Point_3> path_3d;
  const double length_3d = AG::parametric_path_to_3d(cylinder, path_uv.begin(), path_uv.end(),
                                                     std::back_inserter(path_3d));

  const double s = r * 1.5708, z = 1.0;
  const double exact = std::sqrt(s * s * (delta + 1 / r) + z * z * delta);
  double deviation = 0;                                  // from the helix: a straight line in (theta, z)
  for(const auto& p : path_uv)
    deviation = std::max(deviation, std::abs((p[1] - 1.0) - (p[0] / 1.5708) * 1.0));
  std::cout << "distance at the target " << result.g_target << ", path AG length " << result.ag_length
            << ", exact " << exact << "\n3D length " << length_3d << " (helix " << std::hypot(s, z) << "), "
            << path_uv.size() << " points, largest deviation from the helix in z " << deviation << "\n";
  // First-order solver at 192 cells per turn: 1%; the path stays within about a cell of the helix.
  return result.reached && std::abs(result.ag_length - exact) < 0.01 * exact && deviation < 0.05 ? 0 : 1;
}
