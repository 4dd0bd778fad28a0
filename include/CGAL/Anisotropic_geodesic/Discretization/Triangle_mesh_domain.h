// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_TRIANGLE_MESH_DOMAIN_H
#define CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_TRIANGLE_MESH_DOMAIN_H

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The vertices of a triangle mesh as the nodes of `Fast_iterative_method`: the native mesh
domain (a model of `FimDiscretization` whose coordinates are 3D positions).

Nodes are the mesh vertices, renumbered along a Hilbert curve of their positions
(`CGAL::hilbert_sort()`, deterministic) so that the blocks of `block_size` consecutive slots
are compact patches of the surface: a block is the unit of work of the solver's threads, and
compact blocks exchange few messages. `node()` and `vertex()` translate between vertices and
slots; the slots past the last vertex (up to a multiple of `block_size`) are holes.

The domain also stores, per node, its 1-ring (the adjacent vertices, in the order of
`CGAL::halfedges_around_target()`) and its incident triangles as pairs of ring positions:
`Hopf_lax_update<Triangle_mesh_domain, TensorField>` reads them.

Point sources and interpolation locate points on the mesh with an AABB tree
(`CGAL::Polygon_mesh_processing::locate_with_AABB_tree()`) built in the constructor: a point is
in the domain if its distance to the mesh is at most `1e-6` times the bounding-box diagonal, and
it is interpolated linearly (barycentric weights) in the face nearest to it.

The mesh must outlive the domain and must not change while the domain exists.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph` (for instance
`CGAL::Surface_mesh<Point_3>`), whose faces are triangles
\tparam Traits a model of `AnisotropicGeodesicTraits`; the default is
`Anisotropic_geodesic_traits` of the kernel of the mesh's point type
\tparam VertexPointMap a readable property map from the vertices to the points; the default is
the internal `vertex_point` map of the mesh

\cgalModels `FimDiscretization`
*/
template <class TriangleMesh, class Traits_ = CGAL::Default, class VertexPointMap_ = CGAL::Default>
class Triangle_mesh_domain
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh>::const_type Default_vpm;

public:
  /// \name Types
  /// @{

  /// The vertex point map.
  typedef typename CGAL::Default::Get<VertexPointMap_, Default_vpm>::type Vertex_point_map;
  /// The point type of the mesh.
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;
  /// The kernel of the mesh's points (used by the AABB tree).
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Mesh_kernel;
  /// The traits class.
  typedef typename CGAL::Default::Get<Traits_, Anisotropic_geodesic_traits<Mesh_kernel>>::type Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The index of a slot.
  typedef std::uint32_t Node_index;
  /// A 3D position.
  typedef Eigen::Matrix<FT, 3, 1> Coordinates;
  /// The mesh type.
  typedef TriangleMesh Triangle_mesh;
  /// The vertex descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// The face descriptor of the mesh.
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// An incident triangle of a node: the positions of its two other vertices in the node's ring.
  typedef std::array<std::uint8_t, 2> Ring_triangle;
  /// A point of the mesh as a face and its barycentric coordinates, in the order of
  /// `CGAL::Polygon_mesh_processing::Face_location` (`source(halfedge(f))`, `target(halfedge(f))`,
  /// `target(next(halfedge(f)))`).
  typedef CGAL::Polygon_mesh_processing::Face_location<TriangleMesh, FT> Face_location;

  /// @}

  /// \name Constants
  /// @{

  /// The index of no node.
  static constexpr Node_index null_node = (std::numeric_limits<Node_index>::max)();
  /// The number of slots per block: larger blocks exchange fewer messages, smaller ones share
  /// better among threads (the manual's section Performance has the measurements).
  static constexpr std::size_t block_size = 256;
  /// The largest ring this class stores (the positions of `Ring_triangle` are bytes).
  static constexpr std::size_t max_ring_size = 255;

  /// @}

  /// \name Creation
  /// @{

  /*!
  Builds the domain of the mesh `tm`, with the positions of `vpm`. Linear time plus the Hilbert
  sort and the AABB tree, `O(n log n)`.

  Several connected components are allowed: a component without a source stays unreached.
  \throws Invalid_input naming the element if the mesh has no vertex, a face that is not a
  triangle, an isolated vertex (no incident edge), a non-manifold vertex (its incident faces do
  not form one fan), a vertex with more than `max_ring_size` neighbours, a non-finite
  coordinate, a degenerate (zero-area, relative to its size) triangle, or a bounding-box
  diagonal outside `[1e-60, 1e60]`.
  */
  explicit Triangle_mesh_domain(const TriangleMesh& tm, Vertex_point_map vpm)
    : tm_(&tm), vpm_(vpm)
  {
    init();
  }

  /*!
  Builds the domain of the mesh `tm` with its internal vertex point map.
  \throws Invalid_input as the constructor above.
  */
  explicit Triangle_mesh_domain(const TriangleMesh& tm)
    : tm_(&tm), vpm_(get_const_property_map(CGAL::vertex_point, tm))
  {
    init();
  }

  /// @}

  /// \name Nodes and Blocks
  /// @{

  /// The number of nodes: the number of vertices.
  std::size_t number_of_nodes() const { return vertices_.size(); }
  /// The number of slots, a multiple of `block_size`.
  std::size_t number_of_slots() const { return slots_; }
  /// The number of blocks.
  std::size_t number_of_blocks() const { return slots_ / block_size; }
  /// Whether `n` is a node.
  bool is_node(Node_index n) const { return n < vertices_.size(); }
  /// The block of slot `n`.
  static std::size_t block_of(Node_index n) { return std::size_t(n) / block_size; }
  /// The position of node `n`.
  Coordinates coordinates(Node_index n) const { return positions_[n]; }
  /// The mesh.
  const TriangleMesh& mesh() const { return *tm_; }
  /// The vertex of node `n`.
  vertex_descriptor vertex(Node_index n) const { return vertices_[n]; }
  /// The node of vertex `v`.
  Node_index node(vertex_descriptor v) const { return slot_of_[get(vimap_, v)]; }
  /// A description of node `n` for messages: its vertex index in the mesh and its position.
  std::string describe(Node_index n) const
  {
    std::ostringstream s;
    s.precision(17);
    s << "vertex " << get(vimap_, vertices_[n]) << " (" << CGAL::to_double(positions_[n][0]) << ", "
      << CGAL::to_double(positions_[n][1]) << ", " << CGAL::to_double(positions_[n][2]) << ")";
    return s.str();
  }

  /// @}

  /// \name Rings
  /// @{

  /// The number of neighbours of node `n`.
  std::size_t ring_size(Node_index n) const { return ring_begin_[n + 1] - ring_begin_[n]; }
  /// The neighbours of node `n` (`ring_size(n)` nodes).
  const Node_index* ring(Node_index n) const { return ring_.data() + ring_begin_[n]; }
  /// For each neighbour `ring(n)[i]`, the position of `n` in that neighbour's ring.
  const std::uint8_t* ring_reverse(Node_index n) const { return ring_reverse_.data() + ring_begin_[n]; }
  /// The number of triangles incident to node `n`.
  std::size_t number_of_ring_triangles(Node_index n) const { return tri_begin_[n + 1] - tri_begin_[n]; }
  /// The triangles incident to node `n`, as pairs of positions in `ring(n)`.
  const Ring_triangle* ring_triangles(Node_index n) const { return tris_.data() + tri_begin_[n]; }

  /// @}

  /// \name Sources and Interpolation
  /// @{

  /*!
  Whether `p` lies on the mesh: its distance to the nearest point of the mesh is at most `1e-6`
  times the bounding-box diagonal. `O(log n)` (AABB tree).
  */
  bool contains(const Coordinates& p) const
  {
    Location loc;
    return locate(p, loc);
  }

  /*!
  Calls `f(n, d)` for the three vertices of the face nearest to `p` and for every vertex within
  Euclidean distance `radius` of `p` connected to them through such vertices, with
  `d = coordinates(n) - p`. The straight displacements to the face's vertices lie in the face,
  so the solver's frozen-metric initialisation is exact there for a constant tensor.
  \pre `contains(p)`
  */
  template <class F>
  void for_each_node_near(const Coordinates& p, FT radius, F f) const
  {
    Location loc;
    if(!locate(p, loc)) return;
    std::vector<Node_index> seen(loc.nodes.begin(), loc.nodes.end());
    for(Node_index n : loc.nodes) f(n, Coordinates(positions_[n] - p));
    if(!(radius > FT(0))) return;
    const FT r2 = radius * radius;
    // Breadth-first over the rings, keeping the vertices within the ball.
    for(std::size_t k = 0; k < seen.size(); ++k) {
      const Node_index n = seen[k];
      const Node_index* r = ring(n);
      for(std::size_t i = 0; i < ring_size(n); ++i) {
        const Node_index m = r[i];
        if(std::find(seen.begin(), seen.end(), m) != seen.end()) continue;
        if((positions_[m] - p).squaredNorm() > r2) continue;
        seen.push_back(m);
        f(m, Coordinates(positions_[m] - p));
      }
    }
  }

  /*!
  The linear interpolation stencil at `p`: the three vertices of the face nearest to `p`, their
  barycentric weights there and the 3D gradients of the barycentric coordinates (vectors of the
  face's plane). Returns 3, or 0 if `p` is not on the mesh.
  */
  int interpolation_stencil(const Coordinates& p, Node_index* nodes, FT* weights, Coordinates* gradients) const
  {
    Location loc;
    if(!locate(p, loc)) return 0;
    const Coordinates& x0 = positions_[loc.nodes[0]];
    const Coordinates& x1 = positions_[loc.nodes[1]];
    const Coordinates& x2 = positions_[loc.nodes[2]];
    const Coordinates c = (x1 - x0).cross(x2 - x0);  // 2 * area * unit normal
    const FT c2 = c.squaredNorm();
    // grad lambda_i = n x (x_k - x_j) / (2 A) for (i, j, k) in the face's order.
    const Coordinates* x[3] = {&x0, &x1, &x2};
    for(int i = 0; i < 3; ++i) {
      nodes[i] = loc.nodes[i];
      weights[i] = loc.weights[i];
      gradients[i] = c.cross(Coordinates(*x[(i + 2) % 3] - *x[(i + 1) % 3])) / c2;
    }
    return 3;
  }

  /*!
  Locates `p` on the mesh: `loc` receives the face nearest to `p` and the barycentric coordinates
  of the point of that face nearest to `p`. Returns whether `p` lies on the mesh (see
  `contains()`); `loc` is set in both cases when the coordinates of `p` are finite. `O(log n)`.
  */
  bool face_location(const Coordinates& p, Face_location& loc) const
  {
    Location l;
    const bool on = locate(p, l, &loc.first);
    loc.second = {l.weights[0], l.weights[1], l.weights[2]};
    return on;
  }

  /// @}

  /// \cond SKIP_IN_MANUAL
private:
  typedef typename CGAL::GetInitializedVertexIndexMap<TriangleMesh>::const_type Vertex_index_map;
  typedef typename CGAL::GetInitializedFaceIndexMap<TriangleMesh>::const_type Face_index_map;
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Vertex_point_map> Primitive;
  typedef CGAL::AABB_traits<Mesh_kernel, Primitive> AABB_traits_;
  typedef CGAL::AABB_tree<AABB_traits_> Tree;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;

  struct Location
  {
    std::array<Node_index, 3> nodes;
    std::array<FT, 3> weights;
  };

  static FT to_ft(const typename Mesh_kernel::FT& x)
  {
    if constexpr(std::is_same<typename Mesh_kernel::FT, FT>::value) return x;
    else return FT(CGAL::to_double(x));
  }

  Coordinates position(vertex_descriptor v) const
  {
    const Point_3& p = get(vpm_, v);
    return Coordinates(to_ft(p.x()), to_ft(p.y()), to_ft(p.z()));
  }

  std::string vertex_name(vertex_descriptor v) const
  {
    std::ostringstream s;
    s << "vertex " << get(vimap_, v);
    return s.str();
  }

  std::string face_name(face_descriptor f) const
  {
    std::ostringstream s;
    s << "face " << get(fimap_, f);
    return s.str();
  }

  bool locate(const Coordinates& p, Location& loc, face_descriptor* face = nullptr) const
  {
    for(int a = 0; a < 3; ++a)
      if(!std::isfinite(CGAL::to_double(p[a]))) {
        loc.weights = {FT(0), FT(0), FT(0)};
        return false;
      }
    const Point_3 q(CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2]));
    const auto fl = CGAL::Polygon_mesh_processing::locate_with_AABB_tree(
        q, *tree_, *tm_, CGAL::parameters::vertex_point_map(vpm_));
    const halfedge_descriptor h = halfedge(fl.first, *tm_);
    if(face) *face = fl.first;
    // The barycentric coordinates refer to source(h), target(h), target(next(h)).
    loc.nodes = {node(source(h, *tm_)), node(target(h, *tm_)), node(target(next(h, *tm_), *tm_))};
    Coordinates closest = Coordinates::Zero();
    for(int i = 0; i < 3; ++i) {
      loc.weights[i] = to_ft(fl.second[i]);
      closest += loc.weights[i] * positions_[loc.nodes[i]];
    }
    return (closest - p).squaredNorm() <= tolerance2_;
  }

  void init()
  {
    const TriangleMesh& tm = *tm_;
    vimap_ = CGAL::get_initialized_vertex_index_map(tm);
    fimap_ = CGAL::get_initialized_face_index_map(tm);
    const std::size_t nv = num_vertices(tm);
    if(nv == 0) throw Invalid_input("Triangle_mesh_domain: the mesh has no vertex");
    if(nv >= std::size_t(null_node) - block_size)
      throw Invalid_input("Triangle_mesh_domain: the mesh has too many vertices for 32-bit node indices");

    // Faces: triangles only.
    for(face_descriptor f : faces(tm)) {
      std::size_t deg = 0;
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm)) {
        CGAL_USE(h);
        ++deg;
      }
      if(deg != 3) {
        throw Invalid_input(internal::error_message("Triangle_mesh_domain: ", face_name(f), " has ", deg,
                                " vertices; only triangles are supported"));
      }
    }
    // Vertices: finite, not isolated, manifold (the fan around the vertex holds every
    // halfedge that ends there).
    std::vector<std::size_t> incoming(nv, 0);
    for(halfedge_descriptor h : halfedges(tm)) ++incoming[get(vimap_, target(h, tm))];
    std::vector<vertex_descriptor> by_index(nv);
    for(vertex_descriptor v : vertices(tm)) {
      by_index[get(vimap_, v)] = v;
      const Coordinates x = position(v);
      for(int a = 0; a < 3; ++a)
        if(!std::isfinite(CGAL::to_double(x[a])))
          throw Invalid_input("Triangle_mesh_domain: " + vertex_name(v) + " has a non-finite coordinate");
      const halfedge_descriptor h = halfedge(v, tm);
      if(h == boost::graph_traits<TriangleMesh>::null_halfedge() || target(h, tm) != v)
        throw Invalid_input("Triangle_mesh_domain: " + vertex_name(v) + " is isolated (no incident edge)");
      std::size_t fan = 0, borders = 0;
      for(halfedge_descriptor g : halfedges_around_target(h, tm)) {
        ++fan;
        if(is_border(g, tm)) ++borders;
      }
      // A second border halfedge in the cycle: the cycle joins several fans through the border.
      if(fan != incoming[get(vimap_, v)] || borders > 1) {
        throw Invalid_input(internal::error_message("Triangle_mesh_domain: ", vertex_name(v), " is non-manifold (its ",
            incoming[get(vimap_, v)], " incident edges form more than one fan)"));
      }
      if(fan > max_ring_size) {
        throw Invalid_input(internal::error_message("Triangle_mesh_domain: ", vertex_name(v), " has ", fan,
            " neighbours (at most ", max_ring_size, ")"));
      }
    }
    // Degenerate faces: collinear vertices (the kernel's predicate), or a zero cross product
    // in FT (the local update could not invert the triangle's Gram matrix).
    for(face_descriptor f : faces(tm)) {
      const halfedge_descriptor h = halfedge(f, tm);
      const vertex_descriptor a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
      const bool collinear = a == b || b == c || a == c ||
                             Mesh_kernel().collinear_3_object()(get(vpm_, a), get(vpm_, b), get(vpm_, c));
      const Coordinates xa = position(a), xb = position(b), xc = position(c);
      // Relative to the triangle's size, so that units do not matter: a mesh scaled by 1e-80
      // has cross products whose squares underflow to 0 though its triangles are fine.
      const FT scale = (std::max)((xb - xa).cwiseAbs().maxCoeff(), (xc - xa).cwiseAbs().maxCoeff());
      if(collinear || !(scale > FT(0)) || !(((xb - xa) / scale).cross((xc - xa) / scale).squaredNorm() > FT(0)))
        throw Invalid_input("Triangle_mesh_domain: " + face_name(f) + " is degenerate (zero area)");
    }

    // Slots along a Hilbert curve of the positions.
    std::vector<Point_3> points(nv);
    for(std::size_t i = 0; i < nv; ++i) points[i] = get(vpm_, by_index[i]);
    std::vector<std::size_t> order(nv);
    for(std::size_t i = 0; i < nv; ++i) order[i] = i;
    typedef typename CGAL::Pointer_property_map<Point_3>::type Point_pmap;
    CGAL::Spatial_sort_traits_adapter_3<Mesh_kernel, Point_pmap> sort_traits(CGAL::make_property_map(points));
    CGAL::hilbert_sort(order.begin(), order.end(), sort_traits);
    vertices_.resize(nv);
    positions_.resize(nv);
    slot_of_.assign(nv, null_node);
    for(std::size_t s = 0; s < nv; ++s) {
      vertices_[s] = by_index[order[s]];
      positions_[s] = position(vertices_[s]);
      slot_of_[order[s]] = Node_index(s);
    }
    slots_ = (nv + block_size - 1) / block_size * block_size;

    // Rings and incident triangles.
    ring_begin_.assign(nv + 1, 0);
    tri_begin_.assign(nv + 1, 0);
    std::vector<Node_index> local;
    for(std::size_t s = 0; s < nv; ++s) {
      const vertex_descriptor v = vertices_[s];
      local.clear();
      auto pos = [&](Node_index m) {
        auto it = std::find(local.begin(), local.end(), m);
        if(it == local.end()) {
          local.push_back(m);
          return std::uint8_t(local.size() - 1);
        }
        return std::uint8_t(it - local.begin());
      };
      for(halfedge_descriptor h : halfedges_around_target(halfedge(v, tm), tm)) pos(node(source(h, tm)));
      for(halfedge_descriptor h : halfedges_around_target(halfedge(v, tm), tm)) {
        if(is_border(h, tm)) continue;
        const std::uint8_t i = pos(node(source(h, tm))), j = pos(node(target(next(h, tm), tm)));
        tris_.push_back(Ring_triangle{{i, j}});
      }
      ring_.insert(ring_.end(), local.begin(), local.end());
      ring_begin_[s + 1] = ring_.size();
      tri_begin_[s + 1] = tris_.size();
    }
    ring_reverse_.assign(ring_.size(), 0);
    for(std::size_t s = 0; s < nv; ++s)
      for(std::size_t k = ring_begin_[s]; k < ring_begin_[s + 1]; ++k) {
        const Node_index m = ring_[k];
        const Node_index* rm = ring(m);
        const std::size_t pos = std::find(rm, rm + ring_size(m), Node_index(s)) - rm;
        CGAL_assertion(pos < ring_size(m));
        ring_reverse_[k] = std::uint8_t(pos);
      }

    // Locator.
    Coordinates lo = positions_[0], hi = positions_[0];
    for(const Coordinates& x : positions_) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    const FT diag = (hi - lo).norm();
    // The local updates and CGAL's point location multiply squared lengths (Gram determinants,
    // barycentric coordinates): the fourth power of the size must stay finite and normal. Within
    // that range every tolerance here is relative to the size, so units do not matter.
    if(!(CGAL::to_double(diag) >= 1e-60 && CGAL::to_double(diag) <= 1e60)) {
      std::ostringstream s;
      s << "Triangle_mesh_domain: the bounding-box diagonal " << CGAL::to_double(diag)
        << " is outside the supported range [1e-60, 1e60] (products of squared lengths would overflow or "
           "underflow); rescale the mesh";
      throw Invalid_input(s.str());
    }
    tolerance2_ = FT(1e-12) * diag * diag;
    tree_ = std::make_shared<Tree>();
    CGAL::Polygon_mesh_processing::build_AABB_tree(tm, *tree_, CGAL::parameters::vertex_point_map(vpm_));
    tree_->accelerate_distance_queries();  // built now: queries from several threads only read
  }

  const TriangleMesh* tm_;
  Vertex_point_map vpm_;
  Vertex_index_map vimap_;
  Face_index_map fimap_;
  std::vector<vertex_descriptor> vertices_;
  std::vector<Coordinates> positions_;
  std::vector<Node_index> slot_of_;  // by vertex index
  std::size_t slots_ = 0;
  std::vector<std::size_t> ring_begin_, tri_begin_;
  std::vector<Node_index> ring_;
  std::vector<std::uint8_t> ring_reverse_;
  std::vector<Ring_triangle> tris_;
  FT tolerance2_ = FT(0);
  std::shared_ptr<Tree> tree_;
  /// \endcond
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DISCRETIZATION_TRIANGLE_MESH_DOMAIN_H
