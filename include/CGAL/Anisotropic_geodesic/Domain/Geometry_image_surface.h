// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_GEOMETRY_IMAGE_SURFACE_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_GEOMETRY_IMAGE_SURFACE_H

#include <CGAL/Anisotropic_geodesic/Domain/Bspline_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
namespace internal {

// Interpolating uniform cubic B-spline coefficients of one line of samples p_0 .. p_{N-1}
// (N >= 4): c_{-1} .. c_N (returned as N + 2 values) with (c_{k-1} + 4 c_k + c_{k+1}) / 6 = p_k.
// End conditions: the spline's second difference at each end, c_{-1} - 2 c_0 + c_1, equals the
// samples' second difference extrapolated linearly from the two nearest interior ones
// (2 D_1 - D_2, D_k = p_{k-1} - 2 p_k + p_{k+1}): exact for cubic data, so the border keeps
// its curvature (a natural spline would force it to 0). The interior is a tridiagonal
// (1, 4, 1) system, solved by elimination (diagonally dominant: no pivoting needed).
template <class V>
std::vector<V> interpolating_bspline_line(const std::vector<V>& p)
{
  const std::size_t n = p.size();
  std::vector<V> c(n + 2);
  auto D = [&](std::size_t k) { return V(p[k - 1] - 2 * p[k] + p[k + 1]); };
  const V d0 = 2 * D(1) - D(2), d1 = 2 * D(n - 2) - D(n - 3);
  // c_0 and c_{N-1} from the end equations: (6 c_0 + d0) / 6 = p_0.
  const V c0 = p[0] - d0 / 6.0, cn = p[n - 1] - d1 / 6.0;
  // Interior unknowns c_1 .. c_{N-2}: c_{k-1} + 4 c_k + c_{k+1} = 6 p_k.
  const std::size_t m = n - 2;
  std::vector<double> diag(m);
  std::vector<V> rhs(m);
  for(std::size_t i = 0; i < m; ++i) rhs[i] = 6 * p[i + 1];
  rhs[0] -= c0;
  rhs[m - 1] -= cn;
  diag[0] = 4;
  for(std::size_t i = 1; i < m; ++i) {
    const double w = 1 / diag[i - 1];
    diag[i] = 4 - w;
    rhs[i] -= w * rhs[i - 1];
  }
  std::vector<V> x(m);
  x[m - 1] = rhs[m - 1] / diag[m - 1];
  for(std::size_t i = m - 1; i-- > 0;) x[i] = (rhs[i] - x[i + 1]) / diag[i];
  c[1] = c0;
  for(std::size_t i = 0; i < m; ++i) c[i + 2] = x[i];
  c[n] = cn;
  c[0] = 2 * c0 + d0 - c[2];
  c[n + 1] = 2 * cn + d1 - c[n - 1];
  return c;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief A geometry image: a disk-topology triangle mesh parameterized over the unit square and
resampled onto a regular grid, as a smooth parametric surface `S(u, v)`, `(u, v)` in
`[0, 1] x [0, 1]` (paper, Fig. 6). A model of `ParametricSurface_3`: everything that works on
parametric surfaces (curvature metrics, grids, paths) works on it.

Construction:
1. the mesh is parameterized with `CGAL::Surface_mesh_parameterization`: its border is mapped to
   the boundary of the unit square by arc length (`Square_border_arc_length_parameterizer_3`)
   and the interior by the discrete
   conformal map (`Discrete_conformal_map_parameterizer_3`, linear, angle preserving as far as
   the fixed border allows). The square's corners go to the four border vertices with the
   smallest interior angle (the sum of their faces' angles) when all four are below 135 degrees,
   as at the corners of a rectangular patch; otherwise the parameterizer splits the border in four
   by arc length. A corner in the middle of a side of the square would flatten its triangles
   (their three vertices on one straight side) and leave no parameter area there;
2. the square is sampled at `N x N` points `(i, j) / (N - 1)`, each located in the 2D parameter
   mesh (`CGAL::Polygon_mesh_processing::locate_with_AABB_tree()`) and mapped to 3D by the
   barycentric interpolation of its face's vertex positions;
3. the samples are interpolated by a tensor-product uniform cubic B-spline (`Bspline_surface`
   over a control net of `(N + 2) x (N + 2)` points): an *interpolating* fit, so the surface
   passes through every sample, with end conditions that extrapolate the samples' second
   differences at the border (the border keeps its curvature). Its jet is exact for the spline,
   so the curvatures are those of a C2 surface.

Accuracy: the samples lie on the piecewise-linear mesh, off the smooth surface it approximates by
`O(h_mesh^2)`; the spline's second derivatives amplify that by `1 / h_image^2`. Choose `N`
so that the image is a few times coarser than the mesh (curvatures then err by about
`(h_mesh / h_image)^2` relative, plus the spline's own `O(h_image^2)`); the mesh's own
faceting is not smoothed away.

The parameterization is not isometric: `G` varies over the square (the metrics account for it).

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Geometry_image_surface : public internal::Parametric_surface_base<Traits_, Geometry_image_surface<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Geometry_image_surface<Traits_>> Base;

public:
  /// \name Types
  /// @{

  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;
  /// The interpolating spline.
  typedef Bspline_surface<Traits> Spline;
  /// A point of the parameter square.
  typedef std::array<FT, 2> Parameter;

  /// @}

  /// \name Creation
  /// @{

  /*!
  Builds the geometry image of `tm` with `resolution x resolution` samples.

  Time: the parameterization (a sparse linear solve over the vertices), plus
  `O(resolution^2 log n)` for the resampling.

  \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
  \tparam NamedParameters a sequence of named parameters: `vertex_point_map` (default: the
  internal point map of `tm`)

  \throws Invalid_input if `resolution < 4`, if the mesh is empty, has a face that is not a
  triangle, is closed (no border), has several border cycles, is not a topological disk (Euler
  characteristic other than 1: a handle or several components), or if the parameterizer fails
  (its message is given).
  */
  template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Geometry_image_surface(const TriangleMesh& tm, int resolution = 65,
                                  const NamedParameters& np = CGAL::parameters::default_values())
    : Base(FT(0), FT(1), false, FT(0), FT(1), false), n_(resolution), spline_(build(tm, resolution, np))
  {
  }

  /// @}

  /// \name Access
  /// @{

  /// The number of samples along each axis.
  int resolution() const { return n_; }
  /// The sample `(i, j)` (at `(u, v) = (i, j) / (resolution() - 1)`), a point of the mesh.
  const Point_3& sample(int i, int j) const { return samples_[std::size_t(j) * std::size_t(n_) + std::size_t(i)]; }
  /// The parameters `(u, v)` of the mesh's vertices, indexed by their index in the mesh's vertex
  /// index map (`CGAL::get_initialized_vertex_index_map()`).
  const std::vector<Parameter>& vertex_parameters() const { return vertex_uv_; }
  /// The interpolating spline (its parameters are `1 + (resolution() - 1) * (u, v)`).
  const Spline& spline() const { return spline_; }

  /// The jet at `(u, v)`: the spline's, with the chain rule of the affine change of parameters.
  /// Constant time.
  Jet jet(const FT& u, const FT& v) const
  {
    const FT s = FT(n_ - 1);
    Jet j = spline_.jet(FT(1) + s * u, FT(1) + s * v);
    j.S_u *= s;
    j.S_v *= s;
    j.S_uu *= s * s;
    j.S_uv *= s * s;
    j.S_vv *= s * s;
    return j;
  }

  /// @}

  /// \cond SKIP_IN_MANUAL
private:
  template <class TriangleMesh, class NamedParameters>
  Spline build(const TriangleMesh& tm, int N, const NamedParameters& np)
  {
    namespace SMP = CGAL::Surface_mesh_parameterization;
    namespace PMP = CGAL::Polygon_mesh_processing;
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
    typedef typename boost::property_traits<VPM>::value_type Mesh_point;
    typedef typename CGAL::Kernel_traits<Mesh_point>::Kernel MK;
    typedef typename MK::Point_3 P3;
    typedef CGAL::Surface_mesh<P3> SM;
    typedef typename boost::graph_traits<SM>::vertex_descriptor sm_vertex;
    typedef typename boost::graph_traits<SM>::halfedge_descriptor sm_halfedge;
    typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor tm_vertex;

    const std::string who = "Geometry_image_surface: ";
    if(N < 4) throw Invalid_input(who + "resolution " + std::to_string(N) + " must be at least 4");
    if(num_vertices(tm) == 0 || num_faces(tm) == 0) throw Invalid_input(who + "the mesh is empty");
    if(!CGAL::is_triangle_mesh(tm)) throw Invalid_input(who + "the mesh has a face that is not a triangle");

    // A copy as a Surface_mesh: the parameterizer needs a mutable mesh with a uv map; the vertex
    // correspondence keeps the parameters of the caller's vertices.
    const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, tm));
    SM sm;
    std::vector<std::pair<tm_vertex, sm_vertex>> v2v;
    CGAL::copy_face_graph(tm, sm, CGAL::parameters::vertex_point_map(vpm).vertex_to_vertex_output_iterator(std::back_inserter(v2v)));

    // Topology: one border cycle and Euler characteristic 1.
    std::size_t cycles = 0;
    sm_halfedge border;
    {
      auto seen = sm.template add_property_map<sm_halfedge, bool>("h:ag_seen", false).first;
      for(sm_halfedge h : halfedges(sm)) {
        if(!is_border(h, sm) || seen[h]) continue;
        ++cycles;
        border = h;
        for(sm_halfedge g : halfedges_around_face(h, sm)) seen[g] = true;
      }
      sm.remove_property_map(seen);
    }
    if(cycles == 0) throw Invalid_input(who + "the mesh is closed (no border); a geometry image needs a topological disk");
    if(cycles > 1)
      throw Invalid_input(who + "the mesh has " + std::to_string(cycles) +
                          " border cycles; a geometry image needs a topological disk (one border)");
    const long euler = long(num_vertices(sm)) - long(num_edges(sm)) + long(num_faces(sm));
    if(euler != 1)
      throw Invalid_input(who + "the mesh has Euler characteristic " + std::to_string(euler) +
                          " (1 for a disk): it has a handle or several components");

    // Parameterization onto the unit square.
    typedef typename MK::Point_2 P2;
    auto uv = sm.template add_property_map<sm_vertex, P2>("v:ag_uv").first;
    typedef SMP::Square_border_arc_length_parameterizer_3<SM> Border;
    typedef SMP::Discrete_conformal_map_parameterizer_3<SM, Border> Parameterizer;
    // The interior angle of each border vertex, in border order: the four sharpest become the
    // square's corners if they are sharp enough (see the class documentation).
    std::vector<std::pair<double, std::size_t>> angles;
    std::vector<sm_vertex> ring;
    for(sm_halfedge h : halfedges_around_face(border, sm)) {
      const sm_vertex v = target(h, sm);
      double a = 0;
      for(sm_halfedge g : halfedges_around_target(v, sm)) {
        if(is_border(g, sm)) continue;
        const auto& x = sm.point(v);
        const auto& p = sm.point(source(g, sm));
        const auto& q = sm.point(target(next(g, sm), sm));
        a += CGAL::to_double(CGAL::approximate_angle(p, x, q)) * CGAL_PI / 180;
      }
      angles.push_back({a, ring.size()});
      ring.push_back(v);
    }
    std::sort(angles.begin(), angles.end());
    Parameterizer parameterizer;
    if(ring.size() >= 4 && angles[3].first < 0.75 * CGAL_PI) {
      std::array<std::size_t, 4> c{{angles[0].second, angles[1].second, angles[2].second, angles[3].second}};
      std::sort(c.begin(), c.end());
      parameterizer = Parameterizer(Border(ring[c[0]], ring[c[1]], ring[c[2]], ring[c[3]]));
    }
    const SMP::Error_code err = SMP::parameterize(sm, parameterizer, border, uv);
    if(err != SMP::OK) throw Invalid_input(who + "the parameterization failed: " + SMP::get_error_message(err));

    // The linear solve can fail without an error code (a singular system gives NaN).
    for(sm_vertex v : vertices(sm))
      if(!std::isfinite(CGAL::to_double(uv[v].x())) || !std::isfinite(CGAL::to_double(uv[v].y())))
        throw Invalid_input(who + "the parameterization failed: vertex " + std::to_string(std::size_t(v)) +
                            " of the mesh copy got a non-finite (u, v) (a degenerate or badly shaped triangle "
                            "near the border?)");
    auto vimap = CGAL::get_initialized_vertex_index_map(tm);
    vertex_uv_.assign(num_vertices(tm), Parameter{{FT(0), FT(0)}});
    for(const auto& p : v2v)
      vertex_uv_[get(vimap, p.first)] = Parameter{{FT(CGAL::to_double(uv[p.second].x())), FT(CGAL::to_double(uv[p.second].y()))}};

    // Resampling: locate each grid point in the parameter mesh, lifted to the plane z = 0.
    auto uv3 = sm.template add_property_map<sm_vertex, P3>("v:ag_uv3").first;
    for(sm_vertex v : vertices(sm)) uv3[v] = P3(uv[v].x(), uv[v].y(), 0);
    typedef decltype(uv3) UV3;
    typedef CGAL::AABB_face_graph_triangle_primitive<SM, UV3> Primitive;
    typedef CGAL::AABB_tree<CGAL::AABB_traits<MK, Primitive>> Tree;
    Tree tree;
    PMP::build_AABB_tree(sm, tree, CGAL::parameters::vertex_point_map(uv3));
    tree.accelerate_distance_queries();
    typedef Eigen::Matrix<double, 3, 1> V3;
    std::vector<V3> s(std::size_t(N) * std::size_t(N));
    for(int j = 0; j < N; ++j)
      for(int i = 0; i < N; ++i) {
        const P3 q(double(i) / (N - 1), double(j) / (N - 1), 0);
        const auto loc = PMP::locate_with_AABB_tree(q, tree, sm, CGAL::parameters::vertex_point_map(uv3));
        const P3 p = PMP::construct_point(loc, sm);
        s[std::size_t(j) * N + i] = V3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
        if(!s[std::size_t(j) * N + i].allFinite())
          throw Invalid_input(who + "the resampling failed at image sample (" + std::to_string(i) + ", " +
                              std::to_string(j) + "): its parameter-space triangle is degenerate");
      }
    samples_.clear();
    for(const V3& x : s) samples_.push_back(Point_3(FT(x[0]), FT(x[1]), FT(x[2])));

    // Interpolating control net: along u for each row, then along v for each column.
    const std::size_t M = std::size_t(N) + 2;
    std::vector<V3> rows(M * std::size_t(N));
    for(int j = 0; j < N; ++j) {
      const std::vector<V3> line(s.begin() + std::ptrdiff_t(j) * N, s.begin() + std::ptrdiff_t(j + 1) * N);
      const std::vector<V3> c = internal::interpolating_bspline_line(line);
      for(std::size_t i = 0; i < M; ++i) rows[std::size_t(j) * M + i] = c[i];
    }
    Bspline_control_net<Traits> net;
    net.number_of_u = int(M);
    net.number_of_v = int(M);
    net.points.resize(M * M);
    for(std::size_t i = 0; i < M; ++i) {
      std::vector<V3> line(static_cast<std::size_t>(N));
      for(int j = 0; j < N; ++j) line[std::size_t(j)] = rows[std::size_t(j) * M + i];
      const std::vector<V3> c = internal::interpolating_bspline_line(line);
      for(std::size_t j = 0; j < M; ++j) net.points[j * M + i] = Point_3(FT(c[j][0]), FT(c[j][1]), FT(c[j][2]));
    }
    return Spline(net);
  }

  int n_;
  std::vector<Point_3> samples_;
  std::vector<Parameter> vertex_uv_;
  Spline spline_;
  /// \endcond
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_GEOMETRY_IMAGE_SURFACE_H
