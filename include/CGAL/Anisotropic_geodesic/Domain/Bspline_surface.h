// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_BSPLINE_SURFACE_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_BSPLINE_SURFACE_H

#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surface_jet.h>
#include <CGAL/Anisotropic_geodesic/Domain/Parametric_surfaces.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <boost/math/special_functions/cardinal_b_spline.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The control net of a tensor-product cubic B-spline surface (`Bspline_surface`):
`number_of_u` times `number_of_v` control points and the periodicity of each axis.

Control point `(i, j)`, `0 <= i < number_of_u`, `0 <= j < number_of_v`, is
`points[j * number_of_u + i]` (the `u` index runs fastest).

\tparam Traits a model of `AnisotropicGeodesicTraits`
*/
template <class Traits>
struct Bspline_control_net
{
  /// The 3D point type.
  typedef typename Traits::Point_3 Point_3;

  int number_of_u = 0;      ///< The number of control points along `u`.
  int number_of_v = 0;      ///< The number of control points along `v`.
  bool periodic_u = false;  ///< `true` if the net is closed (periodic) along `u`.
  bool periodic_v = false;  ///< `true` if the net is closed (periodic) along `v`.
  std::vector<Point_3> points; ///< The control points, `u` index fastest.

  /// The control point `(i, j)`. \pre `0 <= i < number_of_u`, `0 <= j < number_of_v`.
  const Point_3& operator()(int i, int j) const
  {
    CGAL_precondition(i >= 0 && i < number_of_u && j >= 0 && j < number_of_v);
    return points[std::size_t(j) * std::size_t(number_of_u) + std::size_t(i)];
  }
};

namespace internal {

inline std::string bspline_where(const std::string& name, int line)
{
  return "read_bspline_control_net: " + name + ":" + std::to_string(line) + ": ";
}

// Splits `line` (its '#' comment removed) into whitespace-separated tokens.
inline std::vector<std::string> bspline_tokens(const std::string& line)
{
  std::istringstream s(line.substr(0, line.find('#')));
  std::vector<std::string> t;
  std::string w;
  while(s >> w) t.push_back(w);
  return t;
}

// The whole token as a double (strtod: accepts "nan" and "inf", which are then rejected by name).
inline bool bspline_parse_double(const std::string& t, double& x)
{
  const char* b = t.c_str();
  char* e = nullptr;
  errno = 0;
  x = std::strtod(b, &e);
  return e != b && *e == '\0' && errno != ERANGE;
}

inline bool bspline_parse_int(const std::string& t, long& x)
{
  const char* b = t.c_str();
  char* e = nullptr;
  errno = 0;
  x = std::strtol(b, &e, 10);
  return e != b && *e == '\0' && errno != ERANGE;
}

// Fewer than 4 control points along an axis leave no complete span of the cubic spline.
inline void check_bspline_net_size(const std::string& where, const char* name, long n)
{
  if(n < 4)
    throw Invalid_input(where + name + " = " + std::to_string(n) + " must be at least 4 (one cubic span)");
}

} // namespace internal

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Reads the control net of a cubic B-spline surface from a text stream.

Format (plain text; `#` starts a comment that runs to the end of the line; blank lines are ignored):
\code
bspline 3 <nu> <nv> [<periodic_u> <periodic_v>]
x y z        # nu * nv lines, one control point each
...
\endcode
The header names the degree (only 3 is supported), the numbers of control points along `u` and
`v` (each at least 4), and optionally whether each axis is periodic (`0` or `1`, default `0 0`).
Then come exactly `nu * nv` lines of three coordinates, control point `(i, j)` on the
`(j * nu + i)`-th of them (the `u` index runs fastest).

\param in the stream
\param name the name of the stream in error messages (the file name)
\throws Invalid_input naming `name`, the line and the offending text for a missing or malformed
header, a degree other than 3, fewer than 4 points along an axis, a line without exactly three
numbers, a coordinate that is not finite (NaN, infinite), or a number of points other than `nu * nv`.
*/
template <class Traits>
Bspline_control_net<Traits> read_bspline_control_net(std::istream& in, const std::string& name = "<stream>")
{
  typedef typename Traits::FT FT;
  typedef typename Traits::Point_3 Point_3;
  Bspline_control_net<Traits> net;
  std::string line;
  int line_number = 0;
  bool have_header = false;
  std::size_t expected = 0;
  static const char* axis_names[3] = {"x", "y", "z"};
  while(std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> t = internal::bspline_tokens(line);
    if(t.empty()) continue;
    const std::string where = internal::bspline_where(name, line_number);
    if(!have_header) {
      long degree = 0, nu = 0, nv = 0, pu = 0, pv = 0;
      const bool ok = (t.size() == 4 || t.size() == 6) && t[0] == "bspline" &&
                      internal::bspline_parse_int(t[1], degree) && internal::bspline_parse_int(t[2], nu) &&
                      internal::bspline_parse_int(t[3], nv) &&
                      (t.size() == 4 || (internal::bspline_parse_int(t[4], pu) && internal::bspline_parse_int(t[5], pv)));
      if(!ok)
        throw Invalid_input(where + "expected the header 'bspline 3 <nu> <nv> [<periodic_u> <periodic_v>]', got '" +
                            line + "'");
      if(degree != 3)
        throw Invalid_input(where + "degree " + t[1] + " is not supported (only cubic B-splines, degree 3)");
      internal::check_bspline_net_size(where, "nu", nu);
      internal::check_bspline_net_size(where, "nv", nv);
      if((pu != 0 && pu != 1) || (pv != 0 && pv != 1))
        throw Invalid_input(where + "the periodicity flags must be 0 or 1, got '" + t[4] + " " + t[5] + "'");
      if(nu > 100000 || nv > 100000 || nu * nv > 100000000L)
        throw Invalid_input(where + "control net " + t[2] + " x " + t[3] + " is too large (at most 1e8 points)");
      net.number_of_u = int(nu);
      net.number_of_v = int(nv);
      net.periodic_u = (pu == 1);
      net.periodic_v = (pv == 1);
      expected = std::size_t(nu) * std::size_t(nv);
      net.points.reserve(std::min<std::size_t>(expected, 1000000));
      have_header = true;
      continue;
    }
    if(net.points.size() == expected)
      throw Invalid_input(where + "more than nu * nv = " + std::to_string(expected) + " control points: '" + line + "'");
    double c[3];
    if(t.size() != 3)
      throw Invalid_input(where + "expected three coordinates 'x y z', got '" + line + "'");
    for(int k = 0; k < 3; ++k) {
      if(!internal::bspline_parse_double(t[std::size_t(k)], c[k]))
        throw Invalid_input(where + "coordinate " + axis_names[k] + " = '" + t[std::size_t(k)] + "' is not a number");
      if(!std::isfinite(c[k]))
        throw Invalid_input(where + "coordinate " + axis_names[k] + " = " + t[std::size_t(k)] + " is not finite");
    }
    net.points.push_back(Point_3(FT(c[0]), FT(c[1]), FT(c[2])));
  }
  if(!have_header)
    throw Invalid_input("read_bspline_control_net: " + name +
                        ": no header 'bspline 3 <nu> <nv> [<periodic_u> <periodic_v>]' (empty or unreadable input)");
  if(net.points.size() != expected)
    throw Invalid_input("read_bspline_control_net: " + name + ": expected nu * nv = " + std::to_string(expected) +
                        " control points, found " + std::to_string(net.points.size()));
  return net;
}

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Reads the control net of a cubic B-spline surface from the file `filename`, in the format
of `read_bspline_control_net(std::istream&, const std::string&)`.
\throws Invalid_input naming the file if it cannot be opened, or naming the file, the line and the
value for any error of the format.
*/
template <class Traits>
Bspline_control_net<Traits> read_bspline_control_net(const std::string& filename)
{
  std::ifstream in(filename);
  if(!in)
    throw Invalid_input("read_bspline_control_net: cannot open the file '" + filename + "'");
  return read_bspline_control_net<Traits>(in, filename);
}

/*!
\ingroup PkgAnisotropicGeodesicDiscretizations

\brief The tensor-product cubic B-spline surface of a control net `P_ij` with uniform knots,
\f[ S(u, v) = \sum_{i, j} P_{ij}\, B_3(u - i)\, B_3(v - j), \f]
\f$B_3\f$ the centred cardinal cubic B-spline (support `[-2, 2]`, Boost.Math's
`cardinal_b_spline<3>`; its first and second derivatives give the exact jet).

Along each axis with `n` control points:
- open (non-periodic) axis: the parameter interval is `[1, n - 2]`, the `n - 3` spans on which all
  four basis functions are present (there they sum to 1, so the surface is affine-invariant). The
  knots are uniform, not clamped: the surface starts near, not at, the border control points (as
  for any uniform B-spline, it passes through the border point if that point is repeated 3 times,
  but then `S_u = 0` there).
- periodic axis: indices are taken modulo `n`, the parameter interval is `[0, n)` with period `n`;
  the surface is C2 across the seam.

The surface is C2 (piecewise bicubic, knots at integer parameters); the orientation is that of
`S_u x S_v`. Uniform cubic B-splines reproduce affine functions: the net `P_ij = O + i a + j b`
gives the plane `S(u, v) = O + u a + v b`.

\tparam Traits a model of `AnisotropicGeodesicTraits`

\cgalModels `ParametricSurface_3`
*/
template <class Traits_>
class Bspline_surface : public internal::Parametric_surface_base<Traits_, Bspline_surface<Traits_>>
{
  typedef internal::Parametric_surface_base<Traits_, Bspline_surface<Traits_>> Base;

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
  typedef Bspline_control_net<Traits> Control_net;

  /// Creates the surface of `net`.
  /// Throws `Invalid_input` unless each axis has at least 4 control points, `net.points` holds
  /// `number_of_u * number_of_v` of them, and all their coordinates are finite.
  explicit Bspline_surface(const Control_net& net)
    : Base(FT(net.periodic_u ? 0 : 1), FT(net.periodic_u ? net.number_of_u : net.number_of_u - 2), net.periodic_u,
           FT(net.periodic_v ? 0 : 1), FT(net.periodic_v ? net.number_of_v : net.number_of_v - 2), net.periodic_v),
      net_(net)
  {
    internal::check_bspline_net_size("Bspline_surface: ", "number_of_u", net.number_of_u);
    internal::check_bspline_net_size("Bspline_surface: ", "number_of_v", net.number_of_v);
    const std::size_t n = std::size_t(net.number_of_u) * std::size_t(net.number_of_v);
    if(net.points.size() != n)
      throw Invalid_input("Bspline_surface: the control net has " + std::to_string(net.points.size()) +
                          " points, expected number_of_u * number_of_v = " + std::to_string(n));
    for(std::size_t k = 0; k < n; ++k)
      for(int c = 0; c < 3; ++c)
        if(!std::isfinite(CGAL::to_double(net.points[k][c])))
          throw Invalid_input("Bspline_surface: control point " + std::to_string(k) + " (i = " +
                              std::to_string(k % std::size_t(net.number_of_u)) + ", j = " +
                              std::to_string(k / std::size_t(net.number_of_u)) + ") has the coordinate " +
                              internal::number_to_string(net.points[k][c]) + ", which is not finite");
  }

  /// Creates the surface of the control net read from the file `filename` by
  /// `read_bspline_control_net()`; throws `Invalid_input` as it does.
  explicit Bspline_surface(const std::string& filename)
    : Bspline_surface(read_bspline_control_net<Traits>(filename))
  {
  }

  /// The control net.
  const Control_net& control_net() const { return net_; }

  /// The jet at `(u, v)`: 16 control points, each weighted by the basis and its derivatives.
  /// Constant time. \pre along an open axis the parameter lies in its interval `[1, n - 2]`
  /// (outside it the basis functions of the border span are not those of the spline).
  Jet jet(const FT& u, const FT& v) const
  {
    int iu[4], iv[4];
    double wu[3][4], wv[3][4];
    basis(CGAL::to_double(u), net_.number_of_u, net_.periodic_u, iu, wu);
    basis(CGAL::to_double(v), net_.number_of_v, net_.periodic_v, iv, wv);
    typedef typename Jet::Vector Vector;
    Vector s[6];
    for(auto& x : s) x.setZero();
    for(int b = 0; b < 4; ++b)
      for(int a = 0; a < 4; ++a) {
        const Point_3& p = net_(iu[a], iv[b]);
        const Vector q = internal::vec3(FT(p.x()), FT(p.y()), FT(p.z()));
        s[0] += FT(wu[0][a] * wv[0][b]) * q;
        s[1] += FT(wu[1][a] * wv[0][b]) * q;
        s[2] += FT(wu[0][a] * wv[1][b]) * q;
        s[3] += FT(wu[2][a] * wv[0][b]) * q;
        s[4] += FT(wu[1][a] * wv[1][b]) * q;
        s[5] += FT(wu[0][a] * wv[2][b]) * q;
      }
    Jet j;
    j.S = s[0];
    j.S_u = s[1];
    j.S_v = s[2];
    j.S_uu = s[3];
    j.S_uv = s[4];
    j.S_vv = s[5];
    return j;
  }

private:
  // The four control indices of the span containing x and their weights B3(x - i), B3', B3''
  // (the basis is evaluated in double, like the trigonometric functions of the analytic models).
  static void basis(double x, int n, bool periodic, int index[4], double w[3][4])
  {
    // A periodic parameter is first reduced to [0, n), so that any value is accepted; a
    // non-finite one gets a valid span and NaN weights (and so a NaN jet, which
    // compute_parametric_geometry() rejects) instead of an out-of-range index.
    if(periodic && std::isfinite(x)) x -= double(n) * std::floor(x / double(n));
    double k = std::isfinite(x) ? std::floor(x) : 1.;
    // On an open axis the upper end n - 2 belongs to the last span [n - 3, n - 2], and the span
    // is clamped so that the four indices k - 1 .. k + 2 stay in [0, n - 1].
    if(!periodic) k = std::min(std::max(k, 1.), double(n - 3));
    for(int a = 0; a < 4; ++a) {
      const long i = long(k) - 1 + a;
      index[a] = periodic ? int(((i % n) + n) % n) : int(i);
      const double t = x - double(i);
      w[0][a] = boost::math::cardinal_b_spline<3>(t);
      w[1][a] = boost::math::cardinal_b_spline_prime<3>(t);
      w[2][a] = boost::math::cardinal_b_spline_double_prime<3>(t);
    }
  }

  Control_net net_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_BSPLINE_SURFACE_H
