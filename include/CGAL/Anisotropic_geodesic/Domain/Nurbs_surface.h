// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_NURBS_SURFACE_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_NURBS_SURFACE_H

#include <CGAL/Anisotropic_geodesic/Domain/Bspline_surface.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/internal/nurbs_basis.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <istream>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The data of a tensor-product NURBS surface (`Nurbs_surface`): the degrees, the knot
vectors, the control points with their weights and the periodicity of each axis.

Control point `(i, j)`, `0 <= i < number_of_u`, `0 <= j < number_of_v`, is
`points[i * number_of_v + j]` with weight `weights[i * number_of_v + j]` (the `v` index runs
fastest, as in the file format of `read_nurbs_control_net()`). `knots_u` holds
`number_of_u + degree_u + 1` non-decreasing knots, `knots_v` likewise.

\tparam Traits a model of `AnisotropicGeodesicTraits`
*/
template <class Traits>
struct Nurbs_control_net
{
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;

  int degree_u = 0;            ///< The degree along `u` (1 to 10).
  int degree_v = 0;            ///< The degree along `v` (1 to 10).
  int number_of_u = 0;         ///< The number of control points along `u` (more than `degree_u`).
  int number_of_v = 0;         ///< The number of control points along `v` (more than `degree_v`).
  bool periodic_u = false;     ///< `true` if the surface is closed along `u` (see `Nurbs_surface`).
  bool periodic_v = false;     ///< `true` if the surface is closed along `v`.
  std::vector<FT> knots_u;     ///< The `number_of_u + degree_u + 1` knots along `u`.
  std::vector<FT> knots_v;     ///< The `number_of_v + degree_v + 1` knots along `v`.
  std::vector<Point_3> points; ///< The Cartesian control points, `v` index fastest.
  std::vector<FT> weights;     ///< Their weights (positive), `v` index fastest.

  /// The control point `(i, j)`. \pre `0 <= i < number_of_u`, `0 <= j < number_of_v`.
  const Point_3& operator()(int i, int j) const
  {
    CGAL_precondition(i >= 0 && i < number_of_u && j >= 0 && j < number_of_v);
    return points[std::size_t(i) * std::size_t(number_of_v) + std::size_t(j)];
  }
  /// The weight of control point `(i, j)`. \pre as for `operator()`.
  const FT& weight(int i, int j) const
  {
    CGAL_precondition(i >= 0 && i < number_of_u && j >= 0 && j < number_of_v);
    return weights[std::size_t(i) * std::size_t(number_of_v) + std::size_t(j)];
  }
};

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Reads a NURBS surface from a text stream.

Format (plain text; `#` starts a comment that runs to the end of the line; blank lines are ignored):
\code
nurbs DEG_U DEG_V NU NV [periodic_u] [periodic_v]
KNOTS_U              # one line of NU + DEG_U + 1 numbers
KNOTS_V              # one line of NV + DEG_V + 1 numbers
x y z w              # NU * NV lines, u index varying slowest: the Cartesian point and its weight
...
\endcode
Control point `(i, j)` is on the `(i * NV + j)`-th point line. The periodicity flags are `0` or
`1` (default `0`).

\param in the stream
\param name the name of the stream in error messages (the file name)
\throws Invalid_input naming `name`, the line and the offending value for a malformed header, a
degree outside 1..10, too few control points for the degree, a knot line of the wrong length,
knots that are not finite or decrease, a line without four numbers, a coordinate that is not
finite, a weight that is not positive, or a number of points other than `NU * NV`. The surface
itself (an empty domain, an interior knot of multiplicity above the degree, a periodic axis that
does not close) is checked by the constructor of `Nurbs_surface`.
*/
template <class Traits>
Nurbs_control_net<Traits> read_nurbs_control_net(std::istream& in, const std::string& name = "<stream>")
{
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_3 Point_3;
  Nurbs_control_net<Traits> net;
  std::string line;
  int line_number = 0, stage = 0; // 0 header, 1 knots u, 2 knots v, 3 points
  std::size_t expected = 0;
  static const char* component[4] = {"x", "y", "z", "w"};
  const std::string header = "'nurbs DEG_U DEG_V NU NV [periodic_u] [periodic_v]'";
  auto where = [&] { return "read_nurbs_control_net: " + name + ":" + std::to_string(line_number) + ": "; };
  while(std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> t = internal::bspline_tokens(line);
    if(t.empty()) continue;
    if(stage == 0) {
      long d[4] = {0, 0, 0, 0}, p[2] = {0, 0};
      bool ok = t.size() >= 5 && t.size() <= 7 && t[0] == "nurbs";
      for(std::size_t k = 1; ok && k < t.size(); ++k)
        ok = internal::bspline_parse_int(t[k], k < 5 ? d[k - 1] : p[k - 5]);
      if(!ok) throw Invalid_input(where() + "expected the header " + header + ", got '" + line + "'");
      const char* names[4] = {"DEG_U", "DEG_V", "NU", "NV"};
      for(int a = 0; a < 2; ++a) {
        if(d[a] < 1 || d[a] > internal::nurbs_max_degree)
          throw Invalid_input(where() + names[a] + " = " + std::to_string(d[a]) + " must be in 1.." +
                              std::to_string(internal::nurbs_max_degree));
        if(d[a + 2] <= d[a] || d[a + 2] > 100000)
          throw Invalid_input(where() + names[a + 2] + " = " + std::to_string(d[a + 2]) + " must be more than " +
                              names[a] + " = " + std::to_string(d[a]) + " and at most 100000");
        if(p[a] != 0 && p[a] != 1)
          throw Invalid_input(where() + "the periodicity flag of " + (a == 0 ? "u" : "v") + " must be 0 or 1, got " +
                              std::to_string(p[a]));
      }
      if(d[2] * d[3] > 100000000L)
        throw Invalid_input(where() + "control net " + t[3] + " x " + t[4] + " is too large (at most 1e8 points)");
      net.degree_u = int(d[0]);
      net.degree_v = int(d[1]);
      net.number_of_u = int(d[2]);
      net.number_of_v = int(d[3]);
      net.periodic_u = p[0] == 1;
      net.periodic_v = p[1] == 1;
      expected = std::size_t(d[2]) * std::size_t(d[3]);
      net.points.reserve(std::min<std::size_t>(expected, 1000000));
      net.weights.reserve(std::min<std::size_t>(expected, 1000000));
      stage = 1;
    } else if(stage <= 2) {
      const int a = stage - 1;
      const std::size_t count = std::size_t((a == 0 ? net.number_of_u + net.degree_u : net.number_of_v + net.degree_v) + 1);
      const char* axis = a == 0 ? "u" : "v";
      if(t.size() != count)
        throw Invalid_input(where() + "expected the " + std::to_string(count) + " knots along " + axis + " (N" +
                            (a == 0 ? "U + DEG_U" : "V + DEG_V") + " + 1) on one line, got " +
                            std::to_string(t.size()) + " numbers");
      std::vector<FT>& knots = a == 0 ? net.knots_u : net.knots_v;
      double previous = -std::numeric_limits<double>::infinity();
      for(std::size_t k = 0; k < count; ++k) {
        double x = 0;
        if(!internal::bspline_parse_double(t[k], x) || !std::isfinite(x))
          throw Invalid_input(where() + "knot " + std::to_string(k) + " along " + axis + " = '" + t[k] +
                              "' is not a finite number");
        if(x < previous)
          throw Invalid_input(where() + "knot " + std::to_string(k) + " along " + axis + " = " + t[k] +
                              " is smaller than the knot before it (knots must not decrease)");
        previous = x;
        knots.push_back(FT(x));
      }
      ++stage;
    } else {
      if(net.points.size() == expected)
        throw Invalid_input(where() + "more than NU * NV = " + std::to_string(expected) + " control points: '" + line + "'");
      if(t.size() != 4) throw Invalid_input(where() + "expected 'x y z w', got '" + line + "'");
      double c[4];
      for(int k = 0; k < 4; ++k)
        if(!internal::bspline_parse_double(t[std::size_t(k)], c[k]) || !std::isfinite(c[k]))
          throw Invalid_input(where() + component[k] + " = '" + t[std::size_t(k)] + "' is not a finite number");
      if(!(c[3] > 0)) throw Invalid_input(where() + "weight w = " + t[3] + " must be positive");
      net.points.push_back(Point_3(FT(c[0]), FT(c[1]), FT(c[2])));
      net.weights.push_back(FT(c[3]));
    }
  }
  if(stage == 0)
    throw Invalid_input("read_nurbs_control_net: " + name + ": no header " + header + " (empty or unreadable input)");
  if(stage < 3)
    throw Invalid_input("read_nurbs_control_net: " + name + ": the knot vector along " + (stage == 1 ? "u" : "v") +
                        " is missing");
  if(net.points.size() != expected)
    throw Invalid_input("read_nurbs_control_net: " + name + ": expected NU * NV = " + std::to_string(expected) +
                        " control points, found " + std::to_string(net.points.size()));
  return net;
}

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Reads a NURBS surface from the file `filename`, in the format of
`read_nurbs_control_net(std::istream&, const std::string&)`.
\throws Invalid_input naming the file if it cannot be opened, or as the stream version does.
*/
template <class Traits>
Nurbs_control_net<Traits> read_nurbs_control_net(const std::string& filename)
{
  std::ifstream in(filename);
  if(!in) throw Invalid_input("read_nurbs_control_net: cannot open the file '" + filename + "'");
  return read_nurbs_control_net<Traits>(in, filename);
}

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The tensor-product NURBS surface
\f[ S(u, v) = \frac{\sum_{i, j} w_{ij} P_{ij} N_{i,p}(u) N_{j,q}(v)}{\sum_{i, j} w_{ij} N_{i,p}(u) N_{j,q}(v)} \f]
of degrees `(p, q)` over non-uniform knot vectors `U` (`n_u + p + 1` knots) and `V`, the
parametric input class of the paper (its implicit functions are B-spline, that is NURBS, reconstructions; section 6).

The derivatives are exact: the B-spline basis and its first two derivatives by the recurrence of
Cox and de Boor (Piegl and Tiller, The NURBS Book, algorithm A2.3), the rational quotient by the
Leibniz rule (`A = sum w P N N`, `W = sum w N N`, `S = A / W`,
`S_u = (A_u - W_u S) / W`, `S_uu = (A_uu - 2 W_u S_u - W_uu S) / W`,
`S_uv = (A_uv - W_u S_v - W_v S_u - W_uv S) / W`), so that the curvatures are those of the surface up to rounding: the
exact rational sphere and torus give `1 / R`, `1 / r` and `cos v / (R + r cos v)` to about
`1e-14`.

Along each axis of degree `p` with `n` control points the parameter interval is
`[U_p, U_n]` (the span where the basis sums to one). A periodic axis (flag set) is one along
which the surface closes, `S(U_p, v) = S(U_n, v)` (checked), such as the rational circle of
nine control points with the first repeated last: the parameter is then reduced modulo
`U_n - U_p`, so any value is accepted. The surface is `C^(p - m)` across a knot of multiplicity
`m`; at a knot where the parameterization is only C1 (the double knots of the rational circle),
`jet()` evaluates the span to the right of the knot: the second derivatives jump there but the
curvatures, properties of the surface, do not.

Poles: if both ends of an axis are clamped (`p + 1` equal knots) and each end row of control
points collapses to a single point, while the other axis is periodic, `has_poles()` reports
the axis so that `make_parameter_grid()` puts its nodes half a cell away from the poles (as for
`Sphere`); the grid links a node across a pole to the node half a period around, which needs
`S(u, v + P/2)` to leave the pole in the opposite direction of `S(u, v)` (checked, true for
surfaces of revolution built on the rational circle).

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Nurbs_surface : public internal::Parametric_surface_base<Traits_, Nurbs_surface<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Nurbs_surface<Traits_>> Base;

public:
  /// The traits class.
  typedef Traits_ Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;
  /// The jet type.
  typedef Parametric_surface_jet<Traits> Jet;
  /// The control net type.
  typedef Nurbs_control_net<Traits> Control_net;

  /// Creates the surface of `net`. Throws `Invalid_input` for inconsistent sizes, a degree
  /// outside 1..10, knots that are not finite or decrease, an empty parameter interval, an
  /// interior knot of multiplicity above the degree (the surface would break there), a
  /// coordinate that is not finite, a weight that is not positive, a periodic axis along which
  /// the surface does not close, or poles that the pole grid cannot link (see above).
  explicit Nurbs_surface(const Control_net& net)
    : Base(FT(end_knot(net, 0, 0)), FT(end_knot(net, 0, 1)), net.periodic_u, FT(end_knot(net, 1, 0)),
           FT(end_knot(net, 1, 1)), net.periodic_v),
      net_(net)
  {
    check_net();
    for(int a = 0; a < 2; ++a) {
      lo_[a] = knots_[a][std::size_t(degree(a))];
      hi_[a] = knots_[a][std::size_t(count(a))];
    }
    for(int a = 0; a < 2; ++a)
      if(is_periodic_axis(a)) check_closed(a);
    for(int a = 0; a < 2; ++a) poles_[a] = detect_poles(a);
  }

  /// Creates the surface read from the file `filename` by `read_nurbs_control_net()`; throws
  /// `Invalid_input` as it and the other constructor do.
  explicit Nurbs_surface(const std::string& filename) : Nurbs_surface(read_nurbs_control_net<Traits>(filename)) {}

  /// The control net.
  const Control_net& control_net() const { return net_; }

  /// `true` if both ends of `axis` are poles (see the class description).
  bool has_poles(int axis) const { return poles_[axis == 0 ? 0 : 1]; }

  /// The jet at `(u, v)`: the `(p + 1)(q + 1)` control points of the span, weighted by the
  /// basis functions and their derivatives, and the rational quotient. Time `O(p q + p^2 + q^2)`.
  /// \pre along an open axis the parameter lies in its interval (outside it the polynomial of the
  /// border span is continued).
  Jet jet(const FT& u, const FT& v) const
  {
    return evaluate(reduce(0, CGAL::to_double(u)), reduce(1, CGAL::to_double(v)));
  }

private:
  // The jet at (u, v), both already in their intervals (or beyond an open end).
  Jet evaluate(double u, double v) const
  {
    const int p = net_.degree_u, q = net_.degree_v;
    double bu[3][internal::nurbs_max_degree + 1], bv[3][internal::nurbs_max_degree + 1];
    const int su = internal::nurbs_basis_derivatives(u, p, knots_[0], bu);
    const int sv = internal::nurbs_basis_derivatives(v, q, knots_[1], bv);
    typedef Eigen::Matrix<double, 4, 1> H;
    // Homogeneous sums (w P, w) of the six derivatives 0, u, v, uu, uv, vv.
    H h[6];
    for(H& x : h) x.setZero();
    for(int a = 0; a <= p; ++a)
      for(int b = 0; b <= q; ++b) {
        const int i = su - p + a, j = sv - q + b;
        const double w = CGAL::to_double(net_.weight(i, j));
        const Point_3& P = net_(i, j);
        const H c(w * CGAL::to_double(P.x()), w * CGAL::to_double(P.y()), w * CGAL::to_double(P.z()), w);
        h[0] += (bu[0][a] * bv[0][b]) * c;
        h[1] += (bu[1][a] * bv[0][b]) * c;
        h[2] += (bu[0][a] * bv[1][b]) * c;
        h[3] += (bu[2][a] * bv[0][b]) * c;
        h[4] += (bu[1][a] * bv[1][b]) * c;
        h[5] += (bu[0][a] * bv[2][b]) * c;
      }
    typedef Eigen::Vector3d V;
    const double W = h[0][3];
    const V S = h[0].head<3>() / W;
    const V Su = (h[1].head<3>() - h[1][3] * S) / W;
    const V Sv = (h[2].head<3>() - h[2][3] * S) / W;
    const V Suu = (h[3].head<3>() - 2 * h[1][3] * Su - h[3][3] * S) / W;
    const V Suv = (h[4].head<3>() - h[1][3] * Sv - h[2][3] * Su - h[4][3] * S) / W;
    const V Svv = (h[5].head<3>() - 2 * h[2][3] * Sv - h[5][3] * S) / W;
    Jet j;
    j.S = S.cast<FT>();
    j.S_u = Su.cast<FT>();
    j.S_v = Sv.cast<FT>();
    j.S_uu = Suu.cast<FT>();
    j.S_uv = Suv.cast<FT>();
    j.S_vv = Svv.cast<FT>();
    return j;
  }

  // Knot p (end 0) or knot n (end 1) of axis a, 0 while the net is not valid (check_net() then
  // throws before the value is used).
  static double end_knot(const Control_net& net, int a, int end)
  {
    const int p = a == 0 ? net.degree_u : net.degree_v, n = a == 0 ? net.number_of_u : net.number_of_v;
    const std::vector<FT>& k = a == 0 ? net.knots_u : net.knots_v;
    const int i = end == 0 ? p : n;
    return (p >= 0 && n > p && k.size() == std::size_t(n + p + 1)) ? CGAL::to_double(k[std::size_t(i)]) : 0.;
  }

  int degree(int a) const { return a == 0 ? net_.degree_u : net_.degree_v; }
  int count(int a) const { return a == 0 ? net_.number_of_u : net_.number_of_v; }
  bool is_periodic_axis(int a) const { return a == 0 ? net_.periodic_u : net_.periodic_v; }

  // A periodic parameter reduced to [lo, hi); a non-finite one is kept (its NaN jet is rejected
  // by compute_parametric_geometry()).
  double reduce(int a, double x) const
  {
    if(!is_periodic_axis(a) || !std::isfinite(x)) return x;
    const double P = hi_[a] - lo_[a];
    x -= P * std::floor((x - lo_[a]) / P);
    return x < hi_[a] ? x : lo_[a];
  }

  void check_net()
  {
    const std::string who = "Nurbs_surface: ";
    const char* axis[2] = {"u", "v"};
    for(int a = 0; a < 2; ++a) {
      const int p = degree(a), n = count(a);
      if(p < 1 || p > internal::nurbs_max_degree)
        throw Invalid_input(who + "degree along " + axis[a] + " = " + std::to_string(p) + " must be in 1.." +
                            std::to_string(internal::nurbs_max_degree));
      if(n <= p)
        throw Invalid_input(who + std::to_string(n) + " control points along " + axis[a] +
                            " are too few for degree " + std::to_string(p) + " (at least degree + 1)");
      const std::vector<FT>& k = a == 0 ? net_.knots_u : net_.knots_v;
      if(k.size() != std::size_t(n + p + 1))
        throw Invalid_input(who + std::to_string(k.size()) + " knots along " + axis[a] + ", expected " +
                            std::to_string(n + p + 1) + " (control points + degree + 1)");
      std::vector<double>& t = knots_[a];
      t.clear();
      for(std::size_t i = 0; i < k.size(); ++i) {
        t.push_back(CGAL::to_double(k[i]));
        if(!std::isfinite(t.back()) || (i > 0 && t[i] < t[i - 1]))
          throw Invalid_input(who + "knot " + std::to_string(i) + " along " + axis[a] + " = " +
                              internal::number_to_string(k[i]) + " is not finite or smaller than the one before");
      }
      if(!(t[std::size_t(p)] < t[std::size_t(n)]))
        throw Invalid_input(who + "the parameter interval [knot " + std::to_string(p) + ", knot " + std::to_string(n) +
                            "] along " + axis[a] + " is empty");
      for(int i = p + 1; i < n; ++i) {
        int m = 1;
        while(i + m < n && t[std::size_t(i + m)] == t[std::size_t(i)]) ++m;
        if(m > p)
          throw Invalid_input(who + "the interior knot " + internal::number_to_string(k[std::size_t(i)]) + " along " +
                              axis[a] + " has multiplicity " + std::to_string(m) + ", more than the degree " +
                              std::to_string(p) + " (the surface would break there)");
        i += m - 1;
      }
    }
    const std::size_t n = std::size_t(net_.number_of_u) * std::size_t(net_.number_of_v);
    if(net_.points.size() != n || net_.weights.size() != n)
      throw Invalid_input(who + "the net has " + std::to_string(net_.points.size()) + " points and " +
                          std::to_string(net_.weights.size()) + " weights, expected number_of_u * number_of_v = " +
                          std::to_string(n));
    for(std::size_t k = 0; k < n; ++k) {
      const std::string which = "control point " + std::to_string(k) + " (i = " +
                                std::to_string(k / std::size_t(net_.number_of_v)) + ", j = " +
                                std::to_string(k % std::size_t(net_.number_of_v)) + ")";
      for(int c = 0; c < 3; ++c)
        if(!std::isfinite(CGAL::to_double(net_.points[k][c])))
          throw Invalid_input(who + which + " has the coordinate " + internal::number_to_string(net_.points[k][c]) +
                              ", which is not finite");
      if(!(CGAL::to_double(net_.weights[k]) > 0) || !std::isfinite(CGAL::to_double(net_.weights[k])))
        throw Invalid_input(who + which + " has the weight " + internal::number_to_string(net_.weights[k]) +
                            ", which is not positive and finite");
    }
  }

  double scale() const
  {
    double s = 0;
    for(const Point_3& P : net_.points)
      for(int c = 0; c < 3; ++c) s = (std::max)(s, std::abs(CGAL::to_double(P[c])));
    return (std::max)(s, 1e-300);
  }

  // A periodic axis must close: the two ends of the interval give the same curve (17 samples
  // along the other axis, to a relative 1e-9). The upper end is evaluated on the last span, without
  // the periodic reduction that would map it to the lower end.
  void check_closed(int a) const
  {
    const double tol = 1e-9 * scale();
    for(int k = 0; k <= 16; ++k) {
      const double s = lo_[1 - a] + (hi_[1 - a] - lo_[1 - a]) * k / 16.;
      const Eigen::Vector3d x0 = (a == 0 ? evaluate(lo_[0], s) : evaluate(s, lo_[1])).S.template cast<double>();
      const Eigen::Vector3d x1 = (a == 0 ? evaluate(hi_[0], s) : evaluate(s, hi_[1])).S.template cast<double>();
      if(!((x0 - x1).norm() <= tol))
        throw Invalid_input(std::string("Nurbs_surface: the surface is marked periodic along ") + (a == 0 ? "u" : "v") +
                            " but does not close: S at the two ends of the interval differ by " +
                            std::to_string((x0 - x1).norm()) + " (at the other parameter " + std::to_string(s) + ")");
    }
  }

  // Axis a has poles if both its ends are clamped, each end row of control points is one point,
  // and the other axis is periodic; the pole grid then needs the directions leaving a pole at
  // v and v + P/2 to be opposite (checked on 8 samples).
  bool detect_poles(int a) const
  {
    const int p = degree(a), n = count(a), m = count(1 - a);
    const std::vector<double>& t = knots_[a];
    if(!is_periodic_axis(1 - a) || is_periodic_axis(a)) return false;
    for(int i = 0; i < p; ++i)
      if(t[std::size_t(i)] != t[std::size_t(p)] || t[std::size_t(n + 1 + i)] != t[std::size_t(n)]) return false;
    const double tol = 1e-12 * scale();
    for(int end : {0, n - 1})
      for(int j = 1; j < m; ++j) {
        const Point_3& P0 = a == 0 ? net_(end, 0) : net_(0, end);
        const Point_3& Pj = a == 0 ? net_(end, j) : net_(j, end);
        for(int c = 0; c < 3; ++c)
          if(std::abs(CGAL::to_double(Pj[c]) - CGAL::to_double(P0[c])) > tol) return false;
      }
    const double half = (hi_[1 - a] - lo_[1 - a]) / 2;
    for(double end : {lo_[a], hi_[a]})
      for(int k = 0; k < 8; ++k) {
        const double s = lo_[1 - a] + half * k / 4.;
        auto leave = [&](double r) {
          const Jet j = a == 0 ? evaluate(end, reduce(1, r)) : evaluate(reduce(0, r), end);
          const Eigen::Vector3d d = (a == 0 ? j.S_u : j.S_v).template cast<double>();
          return Eigen::Vector3d(d / d.norm());
        };
        if(leave(s).dot(leave(s + half)) > -1 + 1e-9)
          throw Invalid_input(std::string("Nurbs_surface: the ends of ") + (a == 0 ? "u" : "v") +
                              " are poles, but the surface does not leave a pole in opposite directions half a "
                              "period apart along " + (a == 0 ? "v" : "u") +
                              " (the pole grid links those nodes); reparameterize the periodic axis");
      }
    return true;
  }

  Control_net net_;
  std::vector<double> knots_[2];
  double lo_[2] = {0, 0}, hi_[2] = {1, 1};
  bool poles_[2] = {false, false};
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_NURBS_SURFACE_H
