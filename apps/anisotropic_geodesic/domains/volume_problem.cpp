// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// `--volume FILE --iso V`: a volume image (INR, Analyze, NIfTI) reconstructed by cubic B-splines,
// its iso-surface run through the band's adapter.

#include "domains/implicit_problem.h"

#include "commands/cli_error.h"
#include "domains/band_adapter.h"

#include <CGAL/Anisotropic_geodesic/Domain/Bspline_volume_oracle.h>
#include <CGAL/Anisotropic_geodesic/IO/read_volume_image.h>

#include <chrono>

namespace ag_cli {

namespace AG = CGAL::Anisotropic_geodesic;

Json run_volume_problem(const Implicit_problem& p, const Output_target& out, const std::string& subcommand)
{
  if(!p.iso) throw Usage_error("missing --iso: give the iso-value of the surface in the volume image");
  const auto t0 = std::chrono::steady_clock::now();
  const auto image = AG::IO::read_volume_image<double>(p.volume_file);
  AG::Bspline_volume_options bo;
  bo.smoothing_sigma = p.smoothing;
  const AG::Bspline_volume_oracle<Surface_traits> o(image, *p.iso, bo);
  const double reconstruction = seconds_since(t0);
  const auto range = image.value_range();
  Json domain = {{"type", "volume"},
                 {"spec", p.volume_file + " iso " + format_number(*p.iso)},
                 {"file", p.volume_file},
                 {"iso", *p.iso},
                 {"dimensions", {image.dimensions()[0], image.dimensions()[1], image.dimensions()[2]}},
                 {"spacing", vec3_json(image.spacing())},
                 {"value_range", {double(range.first), double(range.second)}},
                 {"reconstruction", "cubic B-spline, interpolating prefilter"},
                 {"smoothing_sigma", p.smoothing},
                 {"bounding_box", band::box_json(o.bounding_box())}};
  return run_band_problem(o, p, out, subcommand, domain, reconstruction);
}

} // namespace ag_cli
