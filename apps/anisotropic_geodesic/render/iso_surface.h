// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The iso-surface of a function as a triangle mesh for the pictures, by CImg's marching cubes.

#ifndef AG_CLI_RENDER_ISO_SURFACE_H
#define AG_CLI_RENDER_ISO_SURFACE_H

#include "render/surface_picture.h"

#include <array>
#include <functional>

namespace ag_cli {

/*!
The surface `f = 0` in the box [`lo`, `hi`], by CImg's marching cubes on `cells[a]` samples along
axis `a`, as a panel with only vertices and triangles filled. Without CImg (AG_HAVE_CIMG
undefined) the panel is empty.
*/
Surface_panel iso_surface_panel(const std::function<float(float, float, float)>& f, const Vec3& lo, const Vec3& hi,
                                const std::array<int, 3>& cells);

} // namespace ag_cli

#endif // AG_CLI_RENDER_ISO_SURFACE_H
