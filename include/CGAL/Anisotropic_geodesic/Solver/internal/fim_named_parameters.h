// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_FIM_NAMED_PARAMETERS_H
#define CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_FIM_NAMED_PARAMETERS_H

#include <CGAL/Anisotropic_geodesic/Named_parameters.h>
#include <CGAL/Anisotropic_geodesic/Solver/Fim_options.h>

#include <type_traits>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The one mapping of the solver's named parameters onto `Fim_options` (the defaults are those of
// the struct): `tolerance`, `stop_distance`, `number_of_iterations` (the cap on the iterations)
// and `callback` (the progress callback).
template <class FT, class NamedParameters>
Fim_options<FT> fim_options_from_named_parameters(const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  reject_renamed_parameters<NamedParameters>();
  Fim_options<FT> o;
  o.tolerance = choose_parameter(get_parameter(np, np_tags::tolerance), o.tolerance);
  o.stop_distance = choose_parameter(get_parameter(np, np_tags::stop_distance), o.stop_distance);
  o.max_iterations = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), o.max_iterations);
  auto cb = get_parameter(np, CGAL::internal_np::callback);
  if constexpr(!std::is_same<decltype(cb), CGAL::internal_np::Param_not_found>::value)
    o.progress = cb;
  return o;
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_SOLVER_INTERNAL_FIM_NAMED_PARAMETERS_H
