// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#include "render/iso_surface.h"

#include "render/cimg.h"

namespace ag_cli {

Surface_panel iso_surface_panel(const std::function<float(float, float, float)>& f, const Vec3& lo, const Vec3& hi,
                                const std::array<int, 3>& cells)
{
  Surface_panel panel;
#ifdef AG_HAVE_CIMG
  cimg_library::CImgList<unsigned int> faces;
  const cimg_library::CImg<float> v = cimg_library::CImg<float>::isosurface3d(
      faces, f, 0.f, float(lo[0]), float(lo[1]), float(lo[2]), float(hi[0]), float(hi[1]), float(hi[2]), cells[0],
      cells[1], cells[2]);
  panel.vertices.reserve(v.width());
  for(int i = 0; i < v.width(); ++i) panel.vertices.push_back(Vec3{v(i, 0), v(i, 1), v(i, 2)});
  panel.triangles.reserve(faces.size());
  for(const auto& t : faces)
    if(t.size() >= 3) panel.triangles.push_back({int(t[0]), int(t[1]), int(t[2])});
#else
  (void)f;
  (void)lo;
  (void)hi;
  (void)cells;
#endif
  return panel;
}

} // namespace ag_cli
