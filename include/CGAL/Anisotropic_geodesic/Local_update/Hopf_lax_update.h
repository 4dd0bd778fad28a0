// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_HOPF_LAX_UPDATE_H
#define CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_HOPF_LAX_UPDATE_H

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicLocalUpdate

\brief The Hopf-Lax local update of a discretization for a tensor field: the default model
of `FimLocalUpdate`.

The primary template is only declared; each discretization provides a partial
specialization in the same folder (`Regular_grid` in `Local_update/Regular_grid_hopf_lax_update.h`,
`Triangle_mesh_domain` in `Local_update/Triangle_mesh_hopf_lax_update.h`). All of them reduce the
update to the same simplex solve (`Local_update/internal/`), so one local solver serves 2D grids,
3D bands and meshes.

\tparam Discretization a model of `FimDiscretization`
\tparam TensorField a model of `TensorField` for that discretization
*/
template <class Discretization, class TensorField>
class Hopf_lax_update;

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_LOCAL_UPDATE_HOPF_LAX_UPDATE_H
