// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_COMPUTE_ANISOTROPIC_GEODESIC_DISTANCES_H
#define CGAL_ANISOTROPIC_GEODESIC_COMPUTE_ANISOTROPIC_GEODESIC_DISTANCES_H

#include <CGAL/Anisotropic_geodesic/Solver/Fast_iterative_method.h>
#include <CGAL/Anisotropic_geodesic/Solver/internal/fim_named_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicFunctions

\brief Computes the anisotropic geodesic distance `g` with `sqrt(grad g^T M grad g) = 1` from
point sources, in one call: the free-function form of `Fast_iterative_method`, with the default
local update and stencil of the discretization.

The `i`-th point of `sources` gets the label `i`, so the field's labels form the generalised
Voronoi diagram of the sources.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
\tparam Discretization a model of `FimDiscretization`
\tparam TensorField a model of `TensorField`
\tparam PointRange a range of `Discretization::Coordinates`
\tparam NamedParameters a sequence of named parameters

\param d the discretization
\param m the tensor field `M`
\param sources the source points
\param np an optional sequence of named parameters among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{tolerance}
    \cgalParamDescription{`Fim_options::tolerance`: a node whose value drops by more is revisited}
    \cgalParamType{`FT`}
    \cgalParamDefault{1e-12}
  \cgalParamNEnd
  \cgalParamNBegin{stop_distance}
    \cgalParamDescription{`Fim_options::stop_distance`: nodes farther stay unreached}
    \cgalParamType{`FT`}
    \cgalParamDefault{no limit}
  \cgalParamNEnd
  \cgalParamNBegin{number_of_iterations}
    \cgalParamDescription{`Fim_options::max_iterations`, the cap on the outer iterations}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{no cap}
  \cgalParamNEnd
  \cgalParamNBegin{callback}
    \cgalParamDescription{`Fim_options::progress`, a callback `bool(const Fim_progress&)`; returning `false` stops the solve}
    \cgalParamType{a functor}
    \cgalParamDefault{none}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the distance field
\throws Invalid_input on invalid input (see `Fast_iterative_method`)
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class Discretization, class TensorField,
          class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
Distance_field<Discretization>
compute_anisotropic_geodesic_distances(const Discretization& d, const TensorField& m, const PointRange& sources,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  const Fim_options<typename Discretization::FT> o = internal::fim_options_from_named_parameters<typename Discretization::FT>(np);
  Fast_iterative_method<Discretization, TensorField, ConcurrencyTag> fim(d, m);
  int label = 0;
  for(const auto& p : sources)
    fim.add_source(p, label++);
  return fim.solve(o);
}

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_COMPUTE_ANISOTROPIC_GEODESIC_DISTANCES_H
