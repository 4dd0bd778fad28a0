// Several labelled sources in one solve: each node gets the distance to its nearest source and
// that source's label, a Voronoi diagram of the (anisotropic) distance.
//
// The free function compute_anisotropic_geodesic_distances() gives source i the label i.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <cstdlib>
#include <iostream>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;

typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
typedef AG::Regular_grid<Traits, 2> Grid;
typedef AG::Constant_tensor_field<Traits, 2> Metric;
typedef Grid::Coordinates Point;

int main()
{
  // 121 x 61 nodes on [-2, 2] x [-1, 1].
  const Grid grid({121, 61}, {4.0 / 120, 2.0 / 60}, Point(-2, -1));

  // Moving along x costs a third of moving along y (eigenvalues 9 and 1): a source reaches
  // three times as far in x as in y for the same distance.
  Metric::Matrix M;
  M << 9, 0, 0, 1;
  const Metric metric(M);

  const std::vector<Point> sources = {Point(-1.2, -0.4), Point(0.3, 0.5), Point(1.5, -0.6)};
  const auto field = AG::compute_anisotropic_geodesic_distances(grid, metric, sources);

  // The labels, one character per 4 x 4 nodes, top row first.
  std::vector<std::size_t> area(sources.size(), 0);
  for(int j = grid.sizes()[1] - 1; j >= 0; j -= 4) {
    for(int i = 0; i < grid.sizes()[0]; i += 4)
      std::cout << char('A' + field.label(grid.node({i, j})));
    std::cout << "\n";
  }
  for(std::size_t n = 0; n < grid.number_of_slots(); ++n)
    if(grid.is_node(Grid::Node_index(n)) && field.is_reached(Grid::Node_index(n)))
      ++area[field.label(Grid::Node_index(n))];
  for(std::size_t s = 0; s < sources.size(); ++s)
    std::cout << "source " << char('A' + s) << " at (" << sources[s][0] << ", " << sources[s][1]
              << "): " << area[s] << " nodes\n";
  std::cout << "distance at (0, 0): " << field.value_at(Point(0, 0)) << "\n";
  return EXIT_SUCCESS;
}
