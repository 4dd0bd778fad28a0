// The curvature-tensor (MC) distance on a torus, solved on its periodic (u, v) parameter grid,
// against the closed form along a meridian: r * dv * sqrt(delta + 1/r) (method notes, section 7).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <cmath>
#include <iostream>

namespace AG = CGAL::Anisotropic_geodesic;
typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Torus<Traits> Surface;
typedef AG::Regular_grid_2<Traits> Grid;
typedef AG::Curvature_tensor_metric<Surface> Metric;

int main()
{
  const double R = 2, r = 1, delta = 0.1;
  const Surface torus(R, r);                 // u around the axis, v around the tube; both periodic
  const int nu = 256, nv = 128;              // no duplicated seam node: spacing = period / n
  Grid grid({nu, nv}, {torus.period(0) / nu, torus.period(1) / nv}, Grid::Coordinates(0, 0), {true, true});

  const Metric mc(torus, delta);             // M_uv = alpha G^-1 + beta G^-1 B G^-1, exact curvatures
  AG::Fast_iterative_method<Grid, Metric> fim(grid, mc);
  fim.add_source(Grid::Coordinates(0, 0));   // on the outer equator
  const auto field = fim.solve();

  for(double dv : {0.25 * M_PI, 0.5 * M_PI, M_PI}) {
    const double computed = field.value_at(Grid::Coordinates(0, dv));
    const double exact = r * dv * std::sqrt(delta + 1 / r);
    std::cout << "meridian dv = " << dv << ": computed " << computed << ", exact " << exact
              << " (relative error " << std::abs(computed - exact) / exact << ")\n";
    if(!(std::abs(computed - exact) < 0.02 * exact)) return 1;  // first order at 128 cells per turn
  }
  std::cout << field.statistics().iterations << " iterations, " << field.statistics().node_updates
            << " node updates on " << grid.number_of_nodes() << " nodes\n";
  return 0;
}
