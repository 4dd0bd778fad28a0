// Distances on the plane for a rotated constant tensor, compared with the closed form.
//
// With a constant SPD tensor M, the solution of sqrt(grad g^T M grad g) = 1 from the origin is
// g(x) = sqrt(x^T M^-1 x): its isolines are ellipses, longest along the eigenvector of M with the
// largest eigenvalue.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace AG = CGAL::Anisotropic_geodesic;

typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid<Traits, 2> Grid;
typedef AG::Constant_tensor_field<Traits, 2> Metric;
typedef AG::Fast_iterative_method<Grid, Metric> Solver;
typedef Grid::Coordinates Point;

int main()
{
  // 101 x 101 nodes on [-1, 1]^2.
  const Grid grid({101, 101}, {0.02, 0.02}, Point(-1, -1));

  // Eigenvalue 10 along the direction at 30 degrees, 1 across: unit steps cost 1/sqrt(10) and 1.
  const double angle = 30 * CGAL_PI / 180;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Metric::Matrix M = rotation * Eigen::Vector2d(10, 1).asDiagonal() * rotation.transpose();
  const Metric metric(M);

  // The wide stencil keeps the error small for a strongly anisotropic, rotated tensor.
  Solver fim(grid, metric, AG::wide_stencil_2());
  fim.add_source(Point(0, 0));
  const Solver::Field field = fim.solve();

  const Metric::Matrix M_inverse = M.inverse();
  std::cout << "      x       y    computed       exact\n";
  for(const Point& x : {Point(0.5, 0), Point(0, 0.5), Point(0.6, 0.35), Point(-0.3, 0.8), Point(0.95, -0.95)}) {
    const double exact = std::sqrt(x.dot(M_inverse * x));
    std::printf("%7.3f %7.3f %11.6f %11.6f\n", x[0], x[1], field.value_at(x), exact);
  }
  const AG::Fim_statistics& st = field.statistics();
  std::cout << st.reached_nodes << " nodes reached in " << st.iterations << " iterations ("
            << st.node_updates << " local updates, " << st.threads << " threads)\n";

  // Any tensor field can be given as a functor of the node coordinates; the solver evaluates it
  // at every node and checks it. The same tensor given this way gives the same distances.
  auto functor = AG::make_tensor_field<Traits, 2>([&M](const Point&) { return M; });
  AG::Fast_iterative_method<Grid, decltype(functor)> fim2(grid, functor, AG::wide_stencil_2());
  fim2.add_source(Point(0, 0));
  const auto field2 = fim2.solve();
  double largest_difference = 0;
  for(Grid::Node_index n = 0; n < grid.number_of_slots(); ++n)
    if(grid.is_node(n))
      largest_difference = (std::max)(largest_difference, std::abs(field.value(n) - field2.value(n)));
  std::cout << "functor field: largest difference " << largest_difference << "\n";
  return largest_difference < 1e-12 ? EXIT_SUCCESS : EXIT_FAILURE;
}
