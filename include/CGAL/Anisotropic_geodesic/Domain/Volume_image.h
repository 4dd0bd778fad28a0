// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_VOLUME_IMAGE_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_VOLUME_IMAGE_H

#include <CGAL/number_utils.h>

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/large_arrays.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief A scalar volume image: `nx` x `ny` x `nz` voxel values on a regular lattice in world space.

The voxel `(i,j,k)` sits at the world point
\f$ x = o + D \, \mathrm{diag}(h) \, (i,j,k)^T \f$ where \f$ o \f$ is `origin()`, \f$ h \f$ is
`spacing()` (possibly anisotropic) and \f$ D \f$ is `direction()`, whose columns are the unit
world directions of the three voxel axes (the identity for INRIMAGE and Analyze files; the
rotation or affine part of the `sform`/`qform` for NIfTI files). Voxel centres, not voxel
corners, are the sample positions.

Values are stored `x` fastest: the value of voxel `(i,j,k)` is `values()[i + nx*(j + ny*k)]`.

`IO::read_volume_image()` creates such images from files; `sample()` creates one from a function
(useful for tests and synthetic data). `Bspline_volume_oracle` reconstructs a smooth function
from it.

\tparam FT the number type of the geometry (spacing, origin, world coordinates).
\tparam Value the type in which voxel values are stored (`float` halves the memory of large
scans; use `double` when the samples must not be rounded).
*/
template <class FT, class Value = float>
class Volume_image
{
public:
  /// \name Types
  /// @{

  /// The number type of the geometry.
  typedef FT Geom_FT;
  /// The stored voxel value type.
  typedef Value Value_type;
  /// A world point or a vector of voxel coordinates.
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  /// A 3 x 3 matrix (the direction cosines).
  typedef Eigen::Matrix<FT, 3, 3> Matrix;
  /// Integer dimensions `(nx, ny, nz)`.
  typedef std::array<std::size_t, 3> Dimensions;

  /// @}

  /// \name Creation
  /// @{

  /// An empty image (0 voxels).
  Volume_image()
    : dims_{{0, 0, 0}}, spacing_(Vector::Ones()), origin_(Vector::Zero()), direction_(Matrix::Identity())
  {}

  /*!
  An image of `dims` voxels, all set to `fill`, with voxel spacing `spacing`, world position
  `origin` of voxel `(0,0,0)` and direction cosines `direction`.
  \throws Invalid_input if a dimension is zero, the voxel count overflows, a spacing is not
  positive and finite, the origin is not finite, or `direction` is singular or not finite.
  \throws Resource_limit if the voxels exceed `memory_limit()`.
  */
  Volume_image(const Dimensions& dims, const Vector& spacing, const Vector& origin = Vector::Zero(),
               const Matrix& direction = Matrix::Identity(), Value fill = Value(0))
    : dims_(dims), spacing_(spacing), origin_(origin), direction_(direction)
  {
    validate_geometry();
    internal::check_memory_estimate("Volume_image", double(dims_[0]) * double(dims_[1]) * double(dims_[2]) * sizeof(Value));
    internal::assign_large(values_, dims_[0] * dims_[1] * dims_[2], fill);
  }

  /*!
  Samples `f` at the voxel centres: the value of voxel `(i,j,k)` is `f(voxel_to_world(i,j,k))`.
  \tparam F a function object `Value_or_FT f(const Vector& world_point)`.
  \throws Invalid_input as the constructor, or if `f` returns a non-finite value.
  */
  template <class F>
  static Volume_image sample(const F& f, const Dimensions& dims, const Vector& spacing,
                             const Vector& origin = Vector::Zero(),
                             const Matrix& direction = Matrix::Identity())
  {
    Volume_image img(dims, spacing, origin, direction);
    for(std::size_t k = 0; k < dims[2]; ++k)
      for(std::size_t j = 0; j < dims[1]; ++j)
        for(std::size_t i = 0; i < dims[0]; ++i) {
          const double v = CGAL::to_double(f(img.voxel_to_world(i, j, k)));
          if(!std::isfinite(v)) {
            throw Invalid_input(internal::error_message("Volume_image::sample: the function is not finite (", v,
                ") at voxel (", i, ", ", j, ", ", k, ")"));
          }
          img(i, j, k) = static_cast<Value>(v);
        }
    return img;
  }

  /// @}

  /// \name Geometry
  /// @{

  /// Number of voxels along x.
  std::size_t nx() const { return dims_[0]; }
  /// Number of voxels along y.
  std::size_t ny() const { return dims_[1]; }
  /// Number of voxels along z.
  std::size_t nz() const { return dims_[2]; }
  /// `(nx, ny, nz)`.
  const Dimensions& dimensions() const { return dims_; }
  /// Total number of voxels.
  std::size_t size() const { return values_.size(); }
  /// Voxel spacing along the three voxel axes, in world units (all positive).
  const Vector& spacing() const { return spacing_; }
  /// World position of voxel `(0,0,0)`.
  const Vector& origin() const { return origin_; }
  /// Direction cosines: column `a` is the world direction of voxel axis `a` (identity by default).
  const Matrix& direction() const { return direction_; }
  /// The linear part of the voxel-to-world map, `direction() * diag(spacing())`.
  Matrix voxel_to_world_matrix() const { return direction_ * spacing_.asDiagonal(); }

  /// World position of the (possibly fractional) voxel coordinates `ijk`.
  Vector voxel_to_world(const Vector& ijk) const { return origin_ + voxel_to_world_matrix() * ijk; }
  /// World position of the centre of voxel `(i,j,k)`.
  Vector voxel_to_world(std::size_t i, std::size_t j, std::size_t k) const
  {
    return voxel_to_world(Vector(FT(double(i)), FT(double(j)), FT(double(k))));
  }
  /// Fractional voxel coordinates of the world point `x` (the inverse of `voxel_to_world()`).
  Vector world_to_voxel(const Vector& x) const
  {
    const Matrix a = voxel_to_world_matrix();
    return a.inverse() * (x - origin_);
  }

  /*!
  The axis-aligned world box of the voxel centres: the images of the corners of
  `[0,nx-1] x [0,ny-1] x [0,nz-1]`, as `(min corner, max corner)`.
  \pre the image is not empty.
  */
  std::pair<Vector, Vector> bounding_box() const
  {
    Vector lo = Vector::Constant(FT(std::numeric_limits<double>::infinity()));
    Vector hi = Vector::Constant(FT(-std::numeric_limits<double>::infinity()));
    for(int c = 0; c < 8; ++c) {
      const Vector ijk(FT(double((c & 1) ? dims_[0] - 1 : 0)), FT(double((c & 2) ? dims_[1] - 1 : 0)),
                       FT(double((c & 4) ? dims_[2] - 1 : 0)));
      const Vector x = voxel_to_world(ijk);
      for(int a = 0; a < 3; ++a) {
        if(x[a] < lo[a]) lo[a] = x[a];
        if(x[a] > hi[a]) hi[a] = x[a];
      }
    }
    return std::make_pair(lo, hi);
  }

  /// @}

  /// \name Values
  /// @{

  /// Linear index of voxel `(i,j,k)`.
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const { return i + dims_[0] * (j + dims_[1] * k); }
  /// Value of voxel `(i,j,k)`. \pre `i < nx()`, `j < ny()`, `k < nz()`.
  const Value& operator()(std::size_t i, std::size_t j, std::size_t k) const { return values_[index(i, j, k)]; }
  /// Writable value of voxel `(i,j,k)`. \pre `i < nx()`, `j < ny()`, `k < nz()`.
  Value& operator()(std::size_t i, std::size_t j, std::size_t k) { return values_[index(i, j, k)]; }
  /// All values, `x` fastest.
  const std::vector<Value>& values() const { return values_; }
  /// All values, writable (the size must not change).
  std::vector<Value>& values() { return values_; }

  /// `(min, max)` of the voxel values. \pre the image is not empty.
  std::pair<Value, Value> value_range() const
  {
    Value lo = values_.empty() ? Value(0) : values_[0], hi = lo;
    for(const Value& v : values_) {
      if(v < lo) lo = v;
      if(v > hi) hi = v;
    }
    return std::make_pair(lo, hi);
  }

  /// The file the image was read from (empty for a synthetic image); error messages use it.
  const std::string& source() const { return source_; }
  /// Sets `source()`.
  void set_source(const std::string& s) { source_ = s; }

  /// @}

private:
  void validate_geometry() const
  {
    const std::string who = source_.empty() ? std::string("Volume_image") : "Volume_image '" + source_ + "'";
    for(int a = 0; a < 3; ++a)
      if(dims_[a] == 0) {
        throw Invalid_input(internal::error_message(who, ": dimension ", a, " is zero (dims ", dims_[0], " x ",
                                dims_[1], " x ", dims_[2], ")"));
      }
    if(dims_[1] > std::numeric_limits<std::size_t>::max() / dims_[0] ||
       dims_[2] > std::numeric_limits<std::size_t>::max() / (dims_[0] * dims_[1])) {
      throw Invalid_input(internal::error_message(who, ": too many voxels (", dims_[0], " x ", dims_[1], " x ",
                              dims_[2], ")"));
    }
    for(int a = 0; a < 3; ++a) {
      const double h = CGAL::to_double(spacing_[a]);
      if(!(std::isfinite(h) && h > 0)) {
        throw Invalid_input(internal::error_message(who, ": voxel spacing ", a, " must be positive and finite, got ",
                                h));
      }
      if(!std::isfinite(CGAL::to_double(origin_[a]))) {
        throw Invalid_input(internal::error_message(who, ": origin coordinate ", a, " is not finite (",
                                CGAL::to_double(origin_[a]), ")"));
      }
    }
    Eigen::Matrix3d d;
    for(int r = 0; r < 3; ++r)
      for(int c = 0; c < 3; ++c) d(r, c) = CGAL::to_double(direction_(r, c));
    const double det = d.determinant();
    if(!std::isfinite(det) || std::abs(det) < 1e-12) {
      throw Invalid_input(internal::error_message(who,
                              ": the direction matrix is singular or not finite (determinant ", det, ")"));
    }
  }

  Dimensions dims_;
  Vector spacing_;
  Vector origin_;
  Matrix direction_;
  std::vector<Value> values_;
  std::string source_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_VOLUME_IMAGE_H
