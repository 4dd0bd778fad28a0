// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_IO_READ_VOLUME_IMAGE_H
#define CGAL_ANISOTROPIC_GEODESIC_IO_READ_VOLUME_IMAGE_H

#include <CGAL/Anisotropic_geodesic/Domain/Volume_image.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <CGAL/Image_3.h>
#include <CGAL/ImageIO.h>

#ifdef CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI
#include <nifti1_io.h>
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace CGAL {
namespace Anisotropic_geodesic {

/// \cond SKIP_IN_MANUAL
namespace internal {

inline bool ends_with_ci(const std::string& s, const std::string& suffix)
{
  if(s.size() < suffix.size()) return false;
  for(std::size_t i = 0; i < suffix.size(); ++i)
    if(std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) !=
       std::tolower(static_cast<unsigned char>(suffix[i])))
      return false;
  return true;
}

[[noreturn]] inline void volume_error(const std::string& path, const std::string& what)
{
  throw Invalid_input("read_volume_image('" + path + "'): " + what);
}

template <class FT, class Value>
Volume_image<FT, Value> make_volume_image(const std::string& path,
                                          const typename Volume_image<FT, Value>::Dimensions& dims,
                                          const typename Volume_image<FT, Value>::Vector& spacing,
                                          const typename Volume_image<FT, Value>::Vector& origin,
                                          const typename Volume_image<FT, Value>::Matrix& direction)
{
  try {
    Volume_image<FT, Value> img(dims, spacing, origin, direction);
    img.set_source(path);
    return img;
  } catch(const Invalid_input& e) {
    volume_error(path, e.what());
  }
}

template <class Value>
void check_finite_value(const std::string& path, double v, std::size_t index)
{
  if(!std::isfinite(v)) {
    std::ostringstream os;
    os << "voxel " << index << " is not finite (" << v << ")";
    volume_error(path, os.str());
  }
}

// INRIMAGE (.inr, .inr.gz) and Analyze 7.5 (.hdr/.img) through CGAL::Image_3.
template <class FT, class Value>
Volume_image<FT, Value> read_with_image_3(const std::string& path)
{
  typedef Volume_image<FT, Value> Image;
#ifndef CGAL_USE_ZLIB
  if(ends_with_ci(path, ".gz"))
    volume_error(path, "compressed images need CGAL_ImageIO with zlib (CGAL_USE_ZLIB is not defined)");
#endif
  CGAL::Image_3 in;
  if(!in.read(path)) volume_error(path, "CGAL::Image_3 cannot read the file (missing, unreadable or corrupt)");
  const _image* im = in.image();
  if(im == nullptr || im->data == nullptr) volume_error(path, "CGAL::Image_3 returned no data");
  if(im->vdim != 1) {
    std::ostringstream os;
    os << "vectorial images are not supported (" << im->vdim << " components per voxel)";
    volume_error(path, os.str());
  }
  if(im->xdim < 2 || im->ydim < 2 || im->zdim < 2) {
    std::ostringstream os;
    os << "not a 3D image: dimensions " << im->xdim << " x " << im->ydim << " x " << im->zdim
       << " (each must be at least 2)";
    volume_error(path, os.str());
  }
  typename Image::Dimensions dims{{im->xdim, im->ydim, im->zdim}};
  // CGAL's mesh domains use (tx, ty, tz) as the world position of voxel (0,0,0); so do we.
  // INRIMAGE and Analyze carry no rotation that CGAL applies, so the direction is the identity.
  Image img = make_volume_image<FT, Value>(path, dims, typename Image::Vector(FT(im->vx), FT(im->vy), FT(im->vz)),
                                           typename Image::Vector(FT(im->tx), FT(im->ty), FT(im->tz)),
                                           Image::Matrix::Identity());
  const std::size_t n = img.size();
  bool supported = false;
  std::vector<Value>& out = img.values();
  // CGAL_IMAGE_IO_CASE defines `Word` for every word type that CGAL_ImageIO knows.
  CGAL_IMAGE_IO_CASE(im, {
    supported = true;
    for(std::size_t i = 0; i < n; ++i) {
      const double v = static_cast<double>(CGAL::IMAGEIO::static_evaluate<Word>(im, i));
      check_finite_value<Value>(path, v, i);
      out[i] = static_cast<Value>(v);
    }
  });
  if(!supported) {
    std::ostringstream os;
    os << "unsupported voxel type (word kind " << int(im->wordKind) << ", " << im->wdim << " bytes, sign "
       << int(im->sign) << ")";
    volume_error(path, os.str());
  }
  return img;
}

#ifdef CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI
template <class T>
inline double nifti_voxel(const void* data, std::size_t i)
{
  return static_cast<double>(static_cast<const T*>(data)[i]);
}

template <class FT, class Value>
Volume_image<FT, Value> read_with_nifti(const std::string& path)
{
  typedef Volume_image<FT, Value> Image;
  {
    std::ifstream probe(path, std::ios::binary);
    if(!probe) volume_error(path, "cannot open the file");
  }
  nifti_set_debug_level(0); // our exception carries the message
  std::unique_ptr<nifti_image, void (*)(nifti_image*)> nim(nifti_image_read(path.c_str(), 1), &nifti_image_free);
  if(!nim || nim->data == nullptr) volume_error(path, "libnifti cannot read the file (not NIfTI-1 or corrupt)");
  // dim[0] is the number of dimensions; trailing dimensions of size 1 are harmless.
  for(int d = 4; d <= nim->dim[0] && d <= 7; ++d)
    if(nim->dim[d] > 1) {
      std::ostringstream os;
      os << "not a 3D image: dimension " << d << " has size " << nim->dim[d] << " (dim[0] = " << nim->dim[0] << ")";
      volume_error(path, os.str());
    }
  if(nim->dim[0] < 3 || nim->nx < 2 || nim->ny < 2 || nim->nz < 2) {
    std::ostringstream os;
    os << "not a 3D image: dimensions " << nim->nx << " x " << nim->ny << " x " << nim->nz
       << " (dim[0] = " << nim->dim[0] << ", each must be at least 2)";
    volume_error(path, os.str());
  }

  // World map: sform if set, else qform, else the voxel sizes only (NIfTI "method 1").
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  if(nim->sform_code > 0 || nim->qform_code > 0) {
    const mat44& m = nim->sform_code > 0 ? nim->sto_xyz : nim->qto_xyz;
    for(int r = 0; r < 3; ++r) {
      for(int c = 0; c < 3; ++c) a(r, c) = m.m[r][c];
      o[r] = m.m[r][3];
    }
  } else {
    a.diagonal() << std::abs(nim->dx), std::abs(nim->dy), std::abs(nim->dz);
  }
  typename Image::Vector spacing, origin;
  typename Image::Matrix direction;
  for(int c = 0; c < 3; ++c) {
    const double h = a.col(c).norm();
    if(!(std::isfinite(h) && h > 0)) {
      std::ostringstream os;
      os << "voxel spacing along axis " << c << " is " << h << " (pixdim " << nim->pixdim[c + 1] << ")";
      volume_error(path, os.str());
    }
    spacing[c] = FT(h);
    origin[c] = FT(o[c]);
    for(int r = 0; r < 3; ++r) direction(r, c) = FT(a(r, c) / h);
  }
  typename Image::Dimensions dims{{std::size_t(nim->nx), std::size_t(nim->ny), std::size_t(nim->nz)}};
  Image img = make_volume_image<FT, Value>(path, dims, spacing, origin, direction);

  // Stored value * scl_slope + scl_inter when scl_slope is set (NIfTI-1 standard).
  const bool scaled = nim->scl_slope != 0 && std::isfinite(nim->scl_slope);
  const double slope = scaled ? nim->scl_slope : 1.0, inter = scaled && std::isfinite(nim->scl_inter) ? nim->scl_inter : 0.0;
  const std::size_t n = img.size();
  double (*get)(const void*, std::size_t) = nullptr;
  switch(nim->datatype) {
    case DT_INT8: get = &nifti_voxel<std::int8_t>; break;
    case DT_UINT8: get = &nifti_voxel<std::uint8_t>; break;
    case DT_INT16: get = &nifti_voxel<std::int16_t>; break;
    case DT_UINT16: get = &nifti_voxel<std::uint16_t>; break;
    case DT_INT32: get = &nifti_voxel<std::int32_t>; break;
    case DT_UINT32: get = &nifti_voxel<std::uint32_t>; break;
    case DT_INT64: get = &nifti_voxel<std::int64_t>; break;
    case DT_UINT64: get = &nifti_voxel<std::uint64_t>; break;
    case DT_FLOAT32: get = &nifti_voxel<float>; break;
    case DT_FLOAT64: get = &nifti_voxel<double>; break;
    default: {
      std::ostringstream os;
      os << "unsupported voxel type " << nifti_datatype_string(nim->datatype) << " (NIfTI datatype " << nim->datatype
         << "); scalar integer or floating-point voxels are needed";
      volume_error(path, os.str());
    }
  }
  if(std::size_t(nim->nvox) < n) volume_error(path, "fewer voxels stored than the dimensions announce");
  std::vector<Value>& out = img.values();
  for(std::size_t i = 0; i < n; ++i) {
    const double v = slope * get(nim->data, i) + inter;
    check_finite_value<Value>(path, v, i);
    out[i] = static_cast<Value>(v);
  }
  return img;
}
#endif

} // namespace internal
/// \endcond

namespace IO {

/*!
\ingroup PkgAnisotropicGeodesicIO

\brief Reads a scalar 3D volume image.

The format is chosen by the extension (case insensitive):
- `.inr`, `.inr.gz` (INRIMAGE), `.hdr` / `.img` (Analyze 7.5, also gzipped): through
  `CGAL::Image_3`. Spacing from the header (`VX`, `VY`, `VZ`), origin from `TX`, `TY`, `TZ`
  (the convention of CGAL's mesh domains), direction the identity. Compressed files need
  `CGAL_ImageIO` built with zlib (`CGAL_USE_ZLIB`).
- `.nii`, `.nii.gz` (NIfTI-1): through libnifti (Debian `libnifti-dev`; the CMake target
  `CGAL::Anisotropic_geodesic` links it and defines `CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI`
  when found). The world map is the `sform` if its code is set, else the `qform`, else the
  voxel sizes `pixdim` with origin 0; spacing is the column norms of its linear part and
  direction its normalised columns. Values are scaled by `scl_slope` and `scl_inter` when
  `scl_slope` is nonzero.

Every word type (8 to 64 bit integers, signed or not, 32 and 64 bit floats) is converted to
`Value`.

\tparam FT the number type of the geometry.
\tparam Value the stored voxel type (`float` by default).

\throws Invalid_input naming the file and the problem when the file is missing or unreadable,
the extension is unknown, the image is not 3D (fewer than 2 voxels along an axis, a 4th
dimension larger than 1, or several components per voxel), the voxel type is not supported,
the spacing is not positive, or a voxel value is not finite.
*/
template <class FT, class Value = float>
Volume_image<FT, Value> read_volume_image(const std::string& path)
{
  // Qualified: IO::internal (write_vtk_image.h) would hide the package's internal namespace.
  namespace detail = CGAL::Anisotropic_geodesic::internal;
  using detail::ends_with_ci;
  if(ends_with_ci(path, ".nii") || ends_with_ci(path, ".nii.gz")) {
#ifdef CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI
    return detail::read_with_nifti<FT, Value>(path);
#else
    detail::volume_error(path, "NIfTI support is not compiled in (install libnifti-dev and reconfigure; "
                                 "CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI is not defined)");
#endif
  }
  if(ends_with_ci(path, ".inr") || ends_with_ci(path, ".inr.gz") || ends_with_ci(path, ".hdr") ||
     ends_with_ci(path, ".img") || ends_with_ci(path, ".hdr.gz") || ends_with_ci(path, ".img.gz")) {
    {
      std::ifstream probe(path, std::ios::binary);
      if(!probe) detail::volume_error(path, "cannot open the file");
    }
    return detail::read_with_image_3<FT, Value>(path);
  }
  detail::volume_error(path, "unknown extension (expected .inr, .inr.gz, .hdr, .img, .nii or .nii.gz)");
}

} // namespace IO

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_IO_READ_VOLUME_IMAGE_H
