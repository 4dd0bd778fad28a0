// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// libFuzzer harness: read_bspline_control_net on arbitrary text, then the surface of the net and
// its jet at a few parameters. Invalid_input is the expected outcome of bad input.

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Domain/Bspline_surface.h>

#include <CGAL/Simple_cartesian.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace AG = CGAL::Anisotropic_geodesic;
  typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    AG::Bspline_surface<Traits> s(AG::read_bspline_control_net<Traits>(in, "fuzz.net"));
    for(int k = 0; k <= 4; ++k) {
      const double u = s.parameter_min(0) + (s.parameter_max(0) - s.parameter_min(0)) * k / 4;
      const double v = s.parameter_min(1) + (s.parameter_max(1) - s.parameter_min(1)) * k / 4;
      (void)s.jet(u, v);
    }
  } catch(const AG::Invalid_input&) {
  }
  return 0;
}
