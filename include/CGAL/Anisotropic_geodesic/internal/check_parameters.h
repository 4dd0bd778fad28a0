// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CHECK_PARAMETERS_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CHECK_PARAMETERS_H

// The text of the package's error messages, and the validation of the scalar parameters of the
// domain models (surfaces and oracles): one wording for every message, `<who>: <name> = <value>
// ...`, so that users and tests see the same text.

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The message of an `Invalid_input`: the arguments written in order to a stream with its default
// settings (numbers with 6 significant digits).
template <class... Args>
std::string error_message(const Args&... args)
{
  std::ostringstream s;
  (s << ... << args);
  return s.str();
}

// The same with 17 significant digits, for values the user must be able to recognise or give back.
template <class... Args>
std::string precise_error_message(const Args&... args)
{
  std::ostringstream s;
  s.precision(17);
  (s << ... << args);
  return s.str();
}

template <class FT>
std::string number_to_string(const FT& x)
{
  std::ostringstream s;
  s.precision(17);
  s << CGAL::to_double(x);
  return s.str();
}

// A point (an Eigen vector) in messages: "(x, y[, z])", with all 17 digits so that it can be
// given back.
template <class Point>
std::string point_to_string(const Point& p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(";
  for(int a = 0; a < int(p.size()); ++a) s << (a ? ", " : "") << CGAL::to_double(p[a]);
  s << ")";
  return s.str();
}

template <class FT>
void check_finite_parameter(const char* who, const char* name, const FT& x)
{
  if(!std::isfinite(CGAL::to_double(x)))
    throw Invalid_input(std::string(who) + ": " + name + " = " + number_to_string(x) + " is not finite");
}

template <class FT>
void check_positive_parameter(const char* who, const char* name, const FT& x)
{
  check_finite_parameter(who, name, x);
  // `!(x > 0)` and not `x <= 0` so that the message is right whatever the number type does.
  if(!(x > FT(0)))
    throw Invalid_input(std::string(who) + ": " + name + " = " + number_to_string(x) + " must be positive");
}

template <class FT>
void check_parameter_interval(const char* who, const char* lo_name, const FT& lo,
                              const char* hi_name, const FT& hi)
{
  check_finite_parameter(who, lo_name, lo);
  check_finite_parameter(who, hi_name, hi);
  if(!(lo < hi))
    throw Invalid_input(std::string(who) + ": empty parameter interval, " + lo_name + " = " +
                        number_to_string(lo) + " must be smaller than " + hi_name + " = " + number_to_string(hi));
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CHECK_PARAMETERS_H
