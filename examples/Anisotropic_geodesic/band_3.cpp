// A 3D grid restricted to a spherical shell: only the nodes kept by a predicate are stored, so
// memory follows the shell, not the bounding box. The distance inside the shell between two
// points of the unit sphere lies between the straight chord (which leaves the shell) and the
// great-circle arc (which stays in it), up to the discretization error.
// The field is written to band_3.vti for ParaView (threshold on "reached" to see the shell).

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace AG = CGAL::Anisotropic_geodesic;

typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid<Traits, 3> Grid;
typedef AG::Constant_tensor_field<Traits, 3> Metric;
typedef AG::Fast_iterative_method<Grid, Metric> Solver;
typedef Grid::Coordinates Point;

int main()
{
  const int n = 61;
  const double h = 2.4 / (n - 1), half_width = 0.1;
  const Point origin(-1.2, -1.2, -1.2);
  // Keep the nodes within half_width of the unit sphere.
  auto in_shell = [&](const Grid::Grid_index& idx) {
    const Point x = origin + h * Point(idx[0], idx[1], idx[2]);
    return std::abs(x.norm() - 1) <= half_width;
  };
  const Grid shell({n, n, n}, {h, h, h}, origin, {false, false, false}, in_shell);
  std::cout << shell.number_of_nodes() << " nodes in the shell, " << n * n * n << " in the bounding grid\n";

  const Metric metric(Metric::Matrix::Identity());
  Solver fim(shell, metric);
  fim.add_source(Point(1, 0, 0));
  const Solver::Field field = fim.solve();

  std::cout << "angle   chord  computed     arc\n";
  for(double degrees : {30, 60, 90, 120, 150}) {
    const double t = degrees * CGAL_PI / 180;
    const Point x(std::cos(t), std::sin(t), 0);
    std::printf("%5.0f %7.4f %9.4f %7.4f\n", degrees, 2 * std::sin(t / 2), field.value_at(x), t);
  }

  AG::IO::write_vtk_image("band_3.vti", field);
  std::cout << "wrote band_3.vti\n";
  return EXIT_SUCCESS;
}
