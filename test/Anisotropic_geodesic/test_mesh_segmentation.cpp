// Shape clusters and signatures on triangle meshes: the difference-curvature metric of a mesh
// (`Mesh_difference_curvature_tensor_metric`) against the closed forms of the sampled surfaces,
// and the generic segmentation and signature code run unchanged on a `Triangle_mesh_domain`.
//   (a) MDC on a mesh sampled from a cylinder: no transported difference (closed form 0) away
//       from the border, the residual falling under refinement; the compound cylinder's junction
//       stands out.
//   (b) The compound cylinder (paper Fig. 8) as a mesh: two clusters meeting at the junction.
//   (c) Signatures of given clusters: invariant under a rigid motion and (normalised mode, delta
//       scaled) under uniform scaling of the mesh.
//   (d) Cluster areas add up to the mesh area; bad curvature input is rejected.

#include "test_support.h"

#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Local_update/Triangle_mesh_hopf_lax_update.h>
#include <CGAL/Anisotropic_geodesic/Domain/Compound_cylinder.h>
#include <CGAL/Anisotropic_geodesic/Domain/Height_field_surface.h>
#include <CGAL/Anisotropic_geodesic/Metric/Mesh_difference_curvature_tensor.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/mesh_vertex_maps.h>
#include <CGAL/Anisotropic_geodesic/Segmentation/segment_into_shape_clusters.h>
#include <CGAL/Anisotropic_geodesic/Signature/shape_cluster_signature.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;

template <class K>
using Mesh = CGAL::Surface_mesh<typename K::Point_3>;

// The surface sampled on an nu x nv grid of its parameters (periodic u wraps), each quad split
// along a diagonal; `map` moves the points (a rigid motion or a scaling).
template <class K, class Surface>
Mesh<K> sampled_mesh(const Surface& s, int nu, int nv, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& map)
{
  Mesh<K> m;
  const bool pu = s.is_periodic(0);
  std::vector<typename Mesh<K>::Vertex_index> id(std::size_t(nu) * nv);
  const double u0 = CGAL::to_double(s.parameter_min(0)), u1 = CGAL::to_double(s.parameter_max(0));
  const double v0 = CGAL::to_double(s.parameter_min(1)), v1 = CGAL::to_double(s.parameter_max(1));
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = u0 + (u1 - u0) * i / (pu ? nu : nu - 1), v = v0 + (v1 - v0) * j / (nv - 1);
      const auto S = s.jet(typename Surface::FT(u), typename Surface::FT(v)).S;
      const Eigen::Vector3d q = map(Eigen::Vector3d(CGAL::to_double(S[0]), CGAL::to_double(S[1]), CGAL::to_double(S[2])));
      id[std::size_t(i) * nv + j] = m.add_vertex(typename K::Point_3(q[0], q[1], q[2]));
    }
  const int cu = pu ? nu : nu - 1;
  for(int i = 0; i < cu; ++i)
    for(int j = 0; j + 1 < nv; ++j) {
      const auto a = id[std::size_t(i) * nv + j], b = id[std::size_t((i + 1) % nu) * nv + j];
      const auto c = id[std::size_t((i + 1) % nu) * nv + j + 1], d = id[std::size_t(i) * nv + j + 1];
      m.add_face(a, b, c);
      m.add_face(a, c, d);
    }
  return m;
}

Eigen::Vector3d identity_map(const Eigen::Vector3d& p) { return p; }

template <class K>
struct Mesh_segmentation : ::testing::Test
{
};

typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(Mesh_segmentation, Kernels);

// (a) On a cylinder the transported difference is 0 (method notes, section 2); on the mesh the jet
// fits leave a residual of the order of the fit error, which must fall under refinement (the
// vertices of the two border rows, where the fits are one-sided, are left out).
TYPED_TEST(Mesh_segmentation, DifferenceVanishesOnACylinderAndMarksTheJunction)
{
  typedef TypeParam K;
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Mesh_difference_curvature_tensor_metric<Domain> Mdc;
  const AG::Compound_cylinder<Traits> straight(1, 1 + 1e-12, 4), compound(1, 2, 4);
  std::vector<double> residual;
  for(int n : {32, 64}) {
    const Mesh<K> m = sampled_mesh<K>(straight, n, n + 1, identity_map);
    const Domain d(m);
    const Mdc mdc(d, 0.1, 0.1);
    double worst = 0;
    for(std::size_t v = 0; v < d.number_of_nodes(); ++v) {
      const double z = CGAL::to_double(d.coordinates(typename Domain::Node_index(v))[2]);
      if(z < 2 * 4.0 / n || z > 4 - 2 * 4.0 / n) continue;
      worst = (std::max)(worst, CGAL::to_double(mdc.eigenvalues(typename Domain::Node_index(v))[0]));
    }
    residual.push_back(worst);
  }
  const Mesh<K> m = sampled_mesh<K>(compound, 64, 65, identity_map);
  const Domain d(m);
  const Mdc mdc(d, 0.1, 0.1);
  double junction = 0;
  for(std::size_t v = 0; v < d.number_of_nodes(); ++v)
    junction = (std::max)(junction, CGAL::to_double(mdc.eigenvalues(typename Domain::Node_index(v))[0]));
  std::cout << "max g1 on the cylinder (interior): " << residual[0] << " (32 x 33), " << residual[1]
            << " (64 x 65); at the compound cylinder's junction: " << junction << "\n";
  EXPECT_LT(residual[1], residual[0]);
  EXPECT_LT(residual[1], 0.01 * junction);
}

// (b) Paper Fig. 8 on a mesh: with MDC the two radii are two clusters and the label changes once
// along every vertical line, inside the junction (widened by two rows for the stencil's reach).
TYPED_TEST(Mesh_segmentation, CompoundCylinderMeshSplitsAtTheJunction)
{
  typedef TypeParam K;
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Mesh_difference_curvature_tensor_metric<Domain> Mdc;
  const AG::Compound_cylinder<Traits> s(1, 2, 4);
  const int nu = 48, nv = 65;
  const Mesh<K> m = sampled_mesh<K>(s, nu, nv, identity_map);
  const Domain d(m);
  const Mdc mdc(d, 0.1, 0.1);
  AG::Shape_cluster_segmentation<Domain, Mdc, CGAL::Sequential_tag> seg(d, mdc);
  const auto r = seg.segment();
  ASSERT_EQ(r.number_of_clusters(0), 2u);
  const double h = 4.0 / (nv - 1);
  const double lo = CGAL::to_double(s.junction_begin()) - 2 * h, hi = CGAL::to_double(s.junction_end()) + 2 * h;
  int below = -1, above = -1;
  for(std::size_t v = 0; v < d.number_of_nodes(); ++v) {
    const auto node = typename Domain::Node_index(v);
    const double z = CGAL::to_double(d.coordinates(node)[2]);
    const int l = r.label(0, node);
    if(z < lo) {
      if(below < 0) below = l;
      EXPECT_EQ(l, below) << d.describe(node);
    } else if(z > hi) {
      if(above < 0) above = l;
      EXPECT_EQ(l, above) << d.describe(node);
    }
  }
  EXPECT_NE(below, above);
  ASSERT_EQ(r.adjacency(0).size(), 1u);
}

// (c) Signatures of the same clusters (the labels of the original mesh, the vertices correspond):
// a rigid motion changes no difference (the jet fit, the normals and the minimal rotations are
// equivariant), and scaling by 2 with delta halved leaves the normalised differences unchanged;
// both up to the rounding of the fits, 1e-6 relative with margin.
TYPED_TEST(Mesh_segmentation, SignaturesAreInvariantUnderRigidMotionAndScaling)
{
  typedef TypeParam K;
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Mesh_difference_curvature_tensor_metric<Domain> Mdc;
  const AG::Face_like_surface<Traits> face;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Mesh<K> m0 = sampled_mesh<K>(face, 50, 50, identity_map);
  const Mesh<K> m1 = sampled_mesh<K>(face, 50, 50, [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(R * p + Eigen::Vector3d(3, -1, 2));
  });
  const Mesh<K> m2 = sampled_mesh<K>(face, 50, 50, [](const Eigen::Vector3d& p) { return Eigen::Vector3d(2 * p); });
  const Domain d0(m0), d1(m1), d2(m2);
  const Mdc mdc0(d0, 0.1, 0.1), mdc1(d1, 0.1, 0.1), mdc2(d2, 0.05, 0.1);
  AG::Shape_cluster_segmentation<Domain, Mdc, CGAL::Sequential_tag> seg(d0, mdc0);
  const auto r0 = seg.segment();
  ASSERT_GE(r0.number_of_clusters(0), 2u);
  const std::vector<double> a0 = AG::mesh_vertex_areas(d0), a1 = AG::mesh_vertex_areas(d1), a2 = AG::mesh_vertex_areas(d2);
  // Vertex v of one mesh is vertex v of the others, but the Hilbert order of the nodes may differ:
  // go through the vertices.
  auto labels_on = [&](const Domain& d) {
    std::vector<std::vector<typename Domain::Node_index>> members(r0.number_of_clusters(0));
    for(auto v : d.mesh().vertices()) {
      const auto l = r0.label(0, d0.node(v));
      members[std::size_t(l)].push_back(d.node(v));
    }
    return members;
  };
  const auto g0 = AG::shape_cluster_signatures(r0, 0, AG::make_difference_curvature_map(mdc0), CGAL::make_property_map(a0));
  for(int which = 1; which <= 2; ++which) {
    const Domain& d = which == 1 ? d1 : d2;
    const Mdc& mdc = which == 1 ? mdc1 : mdc2;
    const std::vector<double>& a = which == 1 ? a1 : a2;
    const auto members = labels_on(d);
    for(std::size_t c = 0; c < members.size(); ++c) {
      const auto g = AG::shape_cluster_signature(members[c], AG::make_difference_curvature_map(mdc), CGAL::make_property_map(a), int(c));
      const double scale = g0[c].eigenvalues[0];
      for(int k = 0; k < 4; ++k)
        EXPECT_NEAR(g.eigenvalues[std::size_t(k)], g0[c].eigenvalues[std::size_t(k)], 1e-6 * scale)
            << (which == 1 ? "rigid motion" : "scaling") << ", cluster " << c << ", eigenvalue " << k;
      // Areas: unchanged by the motion, times 4 by the scaling (rounding only).
      EXPECT_NEAR(g.area, (which == 1 ? 1.0 : 4.0) * g0[c].area, 1e-9 * g.area);
    }
  }
}

// (d) The barycentric vertex areas add up to the area of the mesh (each triangle counted three
// times a third): exact up to rounding; and given curvatures must match the vertices.
TYPED_TEST(Mesh_segmentation, AreasAddUpAndBadInputIsRejected)
{
  typedef TypeParam K;
  typedef AG::Anisotropic_geodesic_traits<K> Traits;
  typedef AG::Triangle_mesh_domain<Mesh<K>> Domain;
  typedef AG::Mesh_difference_curvature_tensor_metric<Domain> Mdc;
  const AG::Compound_cylinder<Traits> s(1, 2, 4);
  const Mesh<K> m = sampled_mesh<K>(s, 24, 25, identity_map);
  const Domain d(m);
  double total = 0, faces = 0;
  for(double a : AG::mesh_vertex_areas(d)) total += a;
  for(auto f : m.faces()) {
    auto h = m.halfedge(f);
    const auto& p = m.point(m.source(h));
    const auto& q = m.point(m.target(h));
    const auto& r = m.point(m.target(m.next(h)));
    faces += std::sqrt(CGAL::to_double(CGAL::squared_area(p, q, r)));
  }
  EXPECT_NEAR(total, faces, 1e-12 * faces);
  AG_EXPECT_INVALID(Mdc(d, 0.1, -1.0), "delta_DC = -1");
  AG_EXPECT_INVALID(Mdc(d, std::nan(""), 0.1), "delta");
  std::vector<AG::Mesh_principal_curvatures<double>> few(3);
  AG_EXPECT_INVALID(Mdc(d, few, 0.1, 0.1), "3 curvatures for");
}

} // namespace
