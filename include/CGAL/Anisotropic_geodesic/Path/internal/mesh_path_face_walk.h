// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_MESH_PATH_FACE_WALK_H
#define CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_MESH_PATH_FACE_WALK_H

// Details of trace_anisotropic_geodesic_path_on_mesh(): the face-to-face walk along -M grad g.
// Not part of the public API.

#include <CGAL/Anisotropic_geodesic/Discretization/Triangle_mesh_domain.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Field/Distance_field.h>
#include <CGAL/Anisotropic_geodesic/Path/Path_result.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_point_to_string.h>
#include <CGAL/Anisotropic_geodesic/Path/internal/path_tracer_skeleton.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/StdVector>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

/// \cond SKIP_IN_MANUAL
namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

template <class FT>
struct Mesh_path_options
{
  Path_direction direction = Path_direction::CHARACTERISTIC;
  std::size_t max_steps = 1000;
  FT step_fraction = FT(0.5);
};

// The integral of sqrt(s^T M(t)^-1 s) over t in [0, 1] for M(t) = (1 - t) Ma + t Mb (M is linear
// along a segment inside a face): composite midpoint rule, pieces doubled until two levels agree
// to 1e-4 (at most 64 pieces, `midpoint_segment_cost`); exact at the first level for a constant M.
template <class FT, class Matrix, class Vector>
FT linear_tensor_segment_cost(const Vector& s, const Matrix& ma, const Matrix& mb)
{
  auto piece = [&](FT t, FT dt) {
    const Matrix m = (FT(1) - t) * ma + t * mb;
    return dt * CGAL::sqrt((std::max)(FT(0), FT(s.dot(m.inverse() * s))));
  };
  return midpoint_segment_cost<FT>([&](int i, int n) { return piece((FT(i) + FT(0.5)) / FT(n), FT(1) / FT(n)); },
                                   (ma - mb).norm() <= FT(1e-14) * ma.norm());
}

template <class Domain, class TensorField>
class Mesh_path_face_walk
{
public:
  typedef typename Domain::FT FT;
  typedef typename Domain::Coordinates Vector;
  typedef typename Domain::Node_index Node_index;
  typedef typename Domain::Triangle_mesh TM;
  typedef typename Domain::Face_location Location;
  typedef typename Domain::face_descriptor face_descriptor;
  typedef typename Domain::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TM>::halfedge_descriptor halfedge_descriptor;
  typedef Eigen::Matrix<FT, 3, 3> Matrix;

  Mesh_path_face_walk(const Distance_field<Domain>& field, const TensorField& metric, const Mesh_path_options<FT>& o)
    : f_(field), d_(field.discretization()), tm_(d_.mesh()), m_(metric), o_(o)
  {
    if(!(std::isfinite(CGAL::to_double(o.step_fraction)) && o.step_fraction > FT(0))) {
      throw Invalid_input(internal::error_message("trace_anisotropic_geodesic_path_on_mesh: path_step (the step, as a fraction of the longest edge) is ",
                              CGAL::to_double(o.step_fraction), "; it must be finite and positive"));
    }
  }

  void add_source(const Vector& p)
  {
    Source s;
    s.p = p;
    s.loc = locate(p, "source " + std::to_string(sources_.size()));
    const auto nodes = face_nodes(s.loc.first);
    // The vertices of the source's face that carry weight: the vertex itself for a vertex source.
    for(int i = 0; i < 3; ++i)
      if(s.loc.second[i] > FT(1e-12)) s.core.push_back(nodes[i]);
    s.m = tensor_in_face(s.loc);
    sources_.push_back(s);
  }

  template <class OutputIterator>
  Path_result<FT> trace(const Vector& target, OutputIterator& out)
  {
    if(sources_.empty())
      throw Invalid_input("trace_anisotropic_geodesic_path_on_mesh: no source was given");
    Location loc = locate(target, "target");
    FT g_target(0);
    {
      const auto nodes = face_nodes(loc.first);
      for(int i = 0; i < 3; ++i) {
        if(loc.second[i] > FT(0) && !f_.is_reached(nodes[i]))
          throw Invalid_input("trace_anisotropic_geodesic_path_on_mesh: the field is not reached at the target " +
                              path_point_to_string(target) + " (" + d_.describe(nodes[i]) +
                              " is unreached: is the target on a connected component without a source?)");
        if(loc.second[i] > FT(0)) g_target += loc.second[i] * f_.value(nodes[i]);
      }
    }
    Path_tracer_skeleton<FT, Vector, OutputIterator> path(out, o_.max_steps);
    Vector x = target;
    path.start(target, g_target, longest_edge_cost(loc));
    auto emit = [&](const Vector& to, const Matrix& ma, const Matrix& mb) {
      const Vector s = to - x;
      path.emit(to, linear_tensor_segment_cost<FT>(s, ma, mb), CGAL::sqrt(FT(s.squaredNorm())));
      x = to;
    };
    auto fail = [&](Path_status st, const std::string& why) { return path.fail(st, why, x, label_at(loc)); };
    Path_result<FT>& res = path.result();

    for(;;) {
      const int s = source_in_reach(loc);
      if(s >= 0) {
        const Source& src = sources_[std::size_t(s)];
        return path.finish(s, label_at(loc), value(loc), [&] { emit(src.p, tensor_in_face(loc), src.m); });
      }
      if(path.stopped(x, [&] { return label_at(loc); }))
        return res;

      const int zeros = number_of_zeros(loc);
      if(zeros >= 2) {
        // At a vertex: the incident face whose angle holds the velocity, else a discrete step.
        const vertex_descriptor w = vertex_at(loc);
        if(!choose_face_at_vertex(w, loc)) {
          Location next;
          if(!discrete_step(w, next))
            return fail(Path_status::STALLED, "the distance stopped decreasing far from every source");
          const Matrix ma = tensor_in_face(loc);
          emit(point(next), ma, tensor_in_face(next));
          loc = next;
          ++res.number_of_discrete_steps;
          continue;
        }
      }

      // Inside the face (or on one of its edges): one straight step.
      Face_frame fr;
      if(!frame(loc.first, fr))
        return fail(Path_status::LEFT_FIELD, "the path entered the unreached region of the field");
      Vector v = velocity(fr, loc.second);
      std::array<FT, 3> db = rates(fr, v);
      // The velocity leaves through an edge the point is on: cross it without moving.
      const int leaving = leaving_edge(loc.second, db);
      if(leaving >= 0) {
        Location across;
        const int r = cross_edge(loc, leaving, across);
        if(r == 1) {
          loc = across;
          continue;
        }
        // Border or valley: slide along the edge to its lower endpoint.
        Location end;
        if(!slide_along_edge(loc, leaving, end))
          return fail(Path_status::STALLED, "the distance stopped decreasing along an edge far from every source");
        emit(point(end), tensor_in_face(loc), tensor_in_face(end));
        loc = end;
        continue;
      }
      const FT vn = CGAL::sqrt(FT(v.squaredNorm()));
      if(!(vn > FT(0)) || !std::isfinite(CGAL::to_double(vn)))
        return fail(Path_status::LEFT_FIELD, "the gradient of the distance vanishes");
      const FT t_cap = o_.step_fraction * fr.longest / vn;
      FT t;
      int exit_i = exit_parameter(loc.second, db, t);
      // Midpoint rule: the velocity at the middle of the tentative step.
      {
        const FT th = (exit_i >= 0 ? (std::min)(t, t_cap) : t_cap) / FT(2);
        std::array<FT, 3> bm;
        for(int i = 0; i < 3; ++i) bm[i] = (std::max)(FT(0), loc.second[i] + th * db[i]);
        normalize(bm);
        const Vector vm = velocity(fr, bm);
        const FT vmn = CGAL::sqrt(FT(vm.squaredNorm()));
        if(vmn > FT(0) && std::isfinite(CGAL::to_double(vmn))) {
          const std::array<FT, 3> dbm = rates(fr, vm);
          if(leaving_edge(loc.second, dbm) < 0) {
            v = vm;
            db = dbm;
            exit_i = exit_parameter(loc.second, db, t);
          }
        }
      }
      const FT cap = o_.step_fraction * fr.longest / CGAL::sqrt(FT(v.squaredNorm()));
      Location next = loc;
      if(exit_i < 0 || t > cap) {
        for(int i = 0; i < 3; ++i) next.second[i] = (std::max)(FT(0), loc.second[i] + cap * db[i]);
        normalize(next.second);
      } else {
        for(int i = 0; i < 3; ++i) next.second[i] = (std::max)(FT(0), loc.second[i] + t * db[i]);
        next.second[std::size_t(exit_i)] = FT(0);
        snap(next.second);
      }
      if(!(value(next) < value(loc)))
        return fail(Path_status::STALLED, "the distance stopped decreasing far from every source");
      emit(point(next), tensor_in_face(loc), tensor_in_face(next));
      loc = next;
    }
  }

private:
  struct Source
  {
    Vector p;
    Location loc;
    std::vector<Node_index> core;
    Matrix m;
  };

  // The geometry of a face: its nodes, positions, unit normal, the gradients of the barycentric
  // coordinates, the gradient of g and the longest edge.
  struct Face_frame
  {
    std::array<Node_index, 3> n;
    std::array<Vector, 3> x, grad_lambda;
    Vector normal, grad;
    FT longest;
  };

  std::array<Node_index, 3> face_nodes(face_descriptor f) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    return {d_.node(source(h, tm_)), d_.node(target(h, tm_)), d_.node(target(next(h, tm_), tm_))};
  }

  Location locate(const Vector& p, const std::string& what) const
  {
    for(int a = 0; a < 3; ++a)
      if(!std::isfinite(CGAL::to_double(p[a])))
        throw Invalid_input("trace_anisotropic_geodesic_path_on_mesh: " + what + " " + path_point_to_string(p) +
                            " has a non-finite coordinate");
    Location loc;
    if(!d_.face_location(p, loc))
      throw Invalid_input("trace_anisotropic_geodesic_path_on_mesh: " + what + " " + path_point_to_string(p) +
                          " is not on the mesh");
    for(auto& b : loc.second) b = (std::max)(FT(0), b);
    snap(loc.second);
    return loc;
  }

  // Barycentric coordinates below 1e-12 are set to 0, so PMP's location predicates (which test
  // exact zeros) see vertices and edges.
  static void snap(std::array<FT, 3>& b)
  {
    for(auto& x : b)
      if(x < FT(1e-12)) x = FT(0);
    normalize(b);
  }
  static void normalize(std::array<FT, 3>& b)
  {
    const FT s = b[0] + b[1] + b[2];
    for(auto& x : b) x /= s;
    for(int i = 0; i < 3; ++i)
      if(b[i] > FT(1) - FT(1e-12)) {
        b = {FT(0), FT(0), FT(0)};
        b[i] = FT(1);
      }
  }
  static int number_of_zeros(const Location& l)
  {
    return int(l.second[0] == FT(0)) + int(l.second[1] == FT(0)) + int(l.second[2] == FT(0));
  }

  Vector point(const Location& l) const
  {
    const auto n = face_nodes(l.first);
    return l.second[0] * d_.coordinates(n[0]) + l.second[1] * d_.coordinates(n[1]) + l.second[2] * d_.coordinates(n[2]);
  }

  FT value(const Location& l) const
  {
    const auto n = face_nodes(l.first);
    FT g(0);
    for(int i = 0; i < 3; ++i)
      if(l.second[i] > FT(0)) g += l.second[i] * f_.value(n[i]);
    return g;
  }

  const Matrix& nodal(Node_index n) const
  {
    auto it = cache_.find(n);
    if(it != cache_.end()) return tensors_[it->second];
    cache_.emplace(n, tensors_.size());
    tensors_.push_back(Matrix(m_(n, d_.coordinates(n))));
    return tensors_.back();
  }

  Matrix tensor_in_face(const Location& l) const
  {
    const auto n = face_nodes(l.first);
    Matrix m = Matrix::Zero();
    for(int i = 0; i < 3; ++i)
      if(l.second[i] > FT(0)) m += l.second[i] * nodal(n[i]);
    return m;
  }

  Matrix tensor_at(const Face_frame& fr, const std::array<FT, 3>& b) const
  {
    Matrix m = Matrix::Zero();
    for(int i = 0; i < 3; ++i)
      if(b[i] > FT(0)) m += b[i] * nodal(fr.n[i]);
    return m;
  }

  // False if a vertex of the face is unreached.
  bool frame(face_descriptor f, Face_frame& fr) const
  {
    fr.n = face_nodes(f);
    for(int i = 0; i < 3; ++i) {
      if(!f_.is_reached(fr.n[i])) return false;
      fr.x[i] = d_.coordinates(fr.n[i]);
    }
    const Vector c = (fr.x[1] - fr.x[0]).cross(fr.x[2] - fr.x[0]);
    const FT c2 = c.squaredNorm();
    fr.normal = c / CGAL::sqrt(c2);
    fr.grad = Vector::Zero();
    fr.longest = FT(0);
    for(int i = 0; i < 3; ++i) {
      // grad lambda_i = n x (x_k - x_j) / (2 A) for (i, j, k) in the face's order.
      fr.grad_lambda[i] = c.cross(Vector(fr.x[(i + 2) % 3] - fr.x[(i + 1) % 3])) / c2;
      fr.grad += f_.value(fr.n[i]) * fr.grad_lambda[i];
      fr.longest = (std::max)(fr.longest, FT((fr.x[(i + 1) % 3] - fr.x[i]).norm()));
    }
    return true;
  }

  // The velocity at barycentric b, in the face's plane (not normalised).
  Vector velocity(const Face_frame& fr, const std::array<FT, 3>& b) const
  {
    Vector v;
    if(o_.direction == Path_direction::CHARACTERISTIC) v = -(tensor_at(fr, b) * fr.grad);
    else v = -fr.grad;
    return v - fr.normal * fr.normal.dot(v);
  }

  static std::array<FT, 3> rates(const Face_frame& fr, const Vector& v)
  {
    return {fr.grad_lambda[0].dot(v), fr.grad_lambda[1].dot(v), fr.grad_lambda[2].dot(v)};
  }

  static FT rate_tolerance(const std::array<FT, 3>& db)
  {
    return FT(1e-12) * (std::max)({CGAL::abs(db[0]), CGAL::abs(db[1]), CGAL::abs(db[2])});
  }

  // The coordinate that is 0 and whose rate is negative (the velocity leaves through the edge
  // opposite it), or -1.
  static int leaving_edge(const std::array<FT, 3>& b, const std::array<FT, 3>& db)
  {
    const FT tol = rate_tolerance(db);
    int best = -1;
    for(int i = 0; i < 3; ++i)
      if(b[i] == FT(0) && db[i] < -tol && (best < 0 || db[i] < db[std::size_t(best)])) best = i;
    return best;
  }

  // The smallest t > 0 at which a positive coordinate reaches 0, and its index (-1 if none).
  static int exit_parameter(const std::array<FT, 3>& b, const std::array<FT, 3>& db, FT& t)
  {
    const FT tol = rate_tolerance(db);
    int best = -1;
    FT tbest(0);  // (a local: GCC cannot see that `t` is read only once written)
    for(int i = 0; i < 3; ++i) {
      if(!(b[i] > FT(0)) || !(db[i] < -tol)) continue;
      const FT ti = -b[i] / db[i];
      if(best < 0 || ti < tbest) {
        best = i;
        tbest = ti;
      }
    }
    if(best >= 0) t = tbest;
    return best;
  }

  // The halfedge of face f opposite its local vertex i.
  halfedge_descriptor edge_opposite(face_descriptor f, int i) const
  {
    const halfedge_descriptor h = halfedge(f, tm_);
    return i == 2 ? h : (i == 0 ? next(h, tm_) : prev(h, tm_));
  }

  // Crosses the edge opposite local vertex i of l.first: 1 and `across` if the neighbour face's
  // velocity enters it, 0 at a border or a valley.
  int cross_edge(const Location& l, int i, Location& across) const
  {
    const halfedge_descriptor he = edge_opposite(l.first, i);
    const halfedge_descriptor ho = opposite(he, tm_);
    if(is_border(ho, tm_)) return 0;
    const face_descriptor g = face(ho, tm_);
    across = CGAL::Polygon_mesh_processing::locate_in_adjacent_face(l, g, tm_);
    Face_frame fr;
    if(!frame(g, fr)) return 0;
    const std::array<FT, 3> db = rates(fr, velocity(fr, across.second));
    return leaving_edge(across.second, db) < 0 ? 1 : 0;
  }

  // Moves along the edge opposite local vertex i to its endpoint of lower g (g is linear along
  // the edge, so it decreases there); false if the endpoint is not lower.
  bool slide_along_edge(const Location& l, int i, Location& end) const
  {
    const auto n = face_nodes(l.first);
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const int k = f_.value(n[a]) <= f_.value(n[b]) ? a : b;
    end = l;
    end.second = {FT(0), FT(0), FT(0)};
    end.second[k] = FT(1);
    return f_.value(n[k]) < value(l);
  }

  vertex_descriptor vertex_at(const Location& l) const
  {
    const halfedge_descriptor h = halfedge(l.first, tm_);
    const int k = l.second[0] == FT(1) ? 0 : (l.second[1] == FT(1) ? 1 : 2);
    return k == 0 ? source(h, tm_) : (k == 1 ? target(h, tm_) : target(next(h, tm_), tm_));
  }

  // Among the faces incident to w, the one whose angle at w contains its velocity (the steepest
  // in the metric); `loc` is set to w in it.
  bool choose_face_at_vertex(vertex_descriptor w, Location& loc) const
  {
    const Matrix mw = nodal(d_.node(w));
    const Matrix mwi = mw.inverse();
    bool found = false;
    FT best(0);
    Location chosen;
    for(face_descriptor g : faces_around_target(halfedge(w, tm_), tm_)) {
      if(g == boost::graph_traits<TM>::null_face()) continue;
      Face_frame fr;
      if(!frame(g, fr)) continue;
      std::array<FT, 3> b = {FT(0), FT(0), FT(0)};
      for(int i = 0; i < 3; ++i)
        if(fr.n[i] == d_.node(w)) b[i] = FT(1);
      const Vector v = velocity(fr, b);
      const std::array<FT, 3> db = rates(fr, v);
      if(leaving_edge(b, db) >= 0) continue;
      const FT cost = CGAL::sqrt((std::max)(FT(0), FT(v.dot(mwi * v))));
      if(!(cost > FT(0))) continue;
      const FT rate = -fr.grad.dot(v) / cost;  // decrease of g per unit of cost
      if(!found || rate > best) {
        found = true;
        best = rate;
        chosen = Location(g, b);
      }
    }
    if(found) loc = chosen;
    return found;
  }

  // The ring vertex m of w with g(m) < g(w) minimising g(m) + |m - w| (M frozen at w).
  bool discrete_step(vertex_descriptor w, Location& next) const
  {
    const Node_index nw = d_.node(w);
    const Matrix mwi = nodal(nw).inverse();
    const FT gw = f_.value(nw);
    bool found = false;
    FT best(0);
    halfedge_descriptor hb;
    for(halfedge_descriptor h : halfedges_around_target(halfedge(w, tm_), tm_)) {
      const Node_index m = d_.node(source(h, tm_));
      if(!f_.is_reached(m) || !(f_.value(m) < gw)) continue;
      const Vector e = d_.coordinates(m) - d_.coordinates(nw);
      const FT c = f_.value(m) + CGAL::sqrt((std::max)(FT(0), FT(e.dot(mwi * e))));
      if(!found || c < best) {
        found = true;
        best = c;
        hb = h;
      }
    }
    if(!found) return false;
    const halfedge_descriptor h = is_border(hb, tm_) ? opposite(hb, tm_) : hb;
    const face_descriptor g = face(h, tm_);
    const auto n = face_nodes(g);
    next = Location(g, {FT(0), FT(0), FT(0)});
    const Node_index m = d_.node(source(hb, tm_));
    for(int i = 0; i < 3; ++i)
      if(n[i] == m) next.second[i] = FT(1);
    return true;
  }

  // The nearest source (metric at the current point) whose core vertices touch the current face,
  // or, at a vertex, its ring; -1 if none.
  int source_in_reach(const Location& l) const
  {
    const auto n = face_nodes(l.first);
    std::vector<Node_index> near(n.begin(), n.end());
    if(number_of_zeros(l) >= 2) {
      const Node_index w = d_.node(vertex_at(l));
      const Node_index* r = d_.ring(w);
      near.insert(near.end(), r, r + d_.ring_size(w));
    }
    const Vector x = point(l);
    const Matrix mi = tensor_in_face(l).inverse();
    int best = -1;
    FT best_cost(0);
    for(std::size_t s = 0; s < sources_.size(); ++s) {
      bool in = false;
      for(Node_index c : sources_[s].core)
        if(std::find(near.begin(), near.end(), c) != near.end()) in = true;
      if(!in) continue;
      const Vector e = sources_[s].p - x;
      const FT c = e.dot(mi * e);
      if(best < 0 || c < best_cost) {
        best = int(s);
        best_cost = c;
      }
    }
    return best;
  }

  std::int32_t label_at(const Location& l) const
  {
    const auto n = face_nodes(l.first);
    int k = 0;
    for(int i = 1; i < 3; ++i)
      if(l.second[i] > l.second[k]) k = i;
    return f_.is_reached(n[k]) ? f_.label(n[k]) : -1;
  }

  // The largest edge cost of the face of l, in the metric there: the slack of the cost cap.
  FT longest_edge_cost(const Location& l) const
  {
    const auto n = face_nodes(l.first);
    const Matrix mi = tensor_in_face(l).inverse();
    FT c(0);
    for(int i = 0; i < 3; ++i) {
      const Vector e = d_.coordinates(n[(i + 1) % 3]) - d_.coordinates(n[i]);
      c = (std::max)(c, CGAL::sqrt((std::max)(FT(0), FT(e.dot(mi * e)))));
    }
    return c;
  }

  const Distance_field<Domain>& f_;
  const Domain& d_;
  const TM& tm_;
  const TensorField& m_;
  Mesh_path_options<FT> o_;
  std::vector<Source, Eigen::aligned_allocator<Source>> sources_;
  mutable std::unordered_map<Node_index, std::size_t> cache_;
  mutable std::vector<Matrix, Eigen::aligned_allocator<Matrix>> tensors_;
};

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL
/// \endcond

#endif // CGAL_ANISOTROPIC_GEODESIC_PATH_INTERNAL_MESH_PATH_FACE_WALK_H
