// A geometry image: a disk-like triangle mesh (here a sampled Gaussian bump) is parameterized
// over the unit square (discrete conformal map with a square border), resampled on a 17 x 17
// grid and fitted with an interpolating cubic B-spline; the result is a parametric surface, so
// exact curvatures and every parametric metric apply. The curvature-metric distance between two
// points of the mesh is compared with the same distance on the analytic bump.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Anisotropic_geodesic.h>

#include <cmath>
#include <iostream>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;
typedef CGAL::Simple_cartesian<double> K;
typedef AG::Anisotropic_geodesic_traits<K> Traits;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef AG::Regular_grid_2<Traits> Grid;

struct Bump
{
  template <class T>
  T operator()(const T& x, const T& y) const
  {
    using std::exp;
    return 0.5 * exp(-2.0 * (x * x + y * y));
  }
};

int main()
{
  // The bump over [-1, 1]^2 as a 48 x 48 mesh.
  const int n = 48;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      v.push_back(mesh.add_vertex(K::Point_3(x, y, Bump()(x, y))));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const auto a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1], c = v[(j + 1) * (n + 1) + i + 1],
                 d = v[(j + 1) * (n + 1) + i];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }

  const AG::Geometry_image_surface<Traits> image(mesh, 17);
  const double delta = 0.5;
  const AG::Curvature_tensor_metric<AG::Geometry_image_surface<Traits>> mc(image, delta);
  // From the vertex at (-0.5, -0.5) to the vertex at (0.5, 0.25), through their (u, v) images.
  const auto& s = image.vertex_parameters()[std::size_t(v[12 * (n + 1) + 12])];
  const auto& t = image.vertex_parameters()[std::size_t(v[30 * (n + 1) + 36])];
  const Grid grid({161, 161}, {1.0 / 160, 1.0 / 160}, Grid::Coordinates(0, 0));
  AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<AG::Geometry_image_surface<Traits>>> fim(grid, mc);
  fim.add_source(Grid::Coordinates(s[0], s[1]));
  const double g_image = fim.solve().value_at(Grid::Coordinates(t[0], t[1]));

  // The same distance on the analytic height field.
  const auto bump = AG::make_height_field_surface<Traits>(Bump());
  const AG::Curvature_tensor_metric<std::remove_const_t<decltype(bump)>> bump_mc(bump, delta);
  const Grid xy({161, 161}, {2.0 / 160, 2.0 / 160}, Grid::Coordinates(-1, -1));
  AG::Fast_iterative_method<Grid, AG::Curvature_tensor_metric<std::remove_const_t<decltype(bump)>>> exact(xy, bump_mc);
  exact.add_source(Grid::Coordinates(-0.5, -0.5));
  const double g_bump = exact.solve().value_at(Grid::Coordinates(0.5, 0.25));

  const auto top = AG::compute_parametric_geometry(image, 0.5, 0.5);
  std::cout << "geometry image: principal curvatures at (u, v) = (0.5, 0.5): " << top.k1 << ", " << top.k2
            << " (bump top: -2, -2 up to the orientation)\n"
            << "MC distance " << g_image << " on the geometry image, " << g_bump << " on the analytic bump\n";
  return std::abs(g_image - g_bump) < 0.01 * g_bump ? 0 : 1;
}
