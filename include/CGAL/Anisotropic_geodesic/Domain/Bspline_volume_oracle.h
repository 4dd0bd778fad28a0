// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_DOMAIN_BSPLINE_VOLUME_ORACLE_H
#define CGAL_ANISOTROPIC_GEODESIC_DOMAIN_BSPLINE_VOLUME_ORACLE_H

#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <CGAL/Anisotropic_geodesic/Domain/Volume_image.h>
#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/internal/check_parameters.h>
#include <CGAL/Anisotropic_geodesic/internal/cubic_bspline.h>
#include <CGAL/Anisotropic_geodesic/internal/large_arrays.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief Options of `Bspline_volume_oracle`.
*/
struct Bspline_volume_options
{
  /*!
  `true` (default): interpolating cubic B-spline. The coefficients are obtained by the recursive
  prefilter of Unser (pole \f$ z = \sqrt 3 - 2 \f$, mirror boundary) along each axis, so that the
  spline reproduces the voxel values exactly.
  `false`: approximating cubic B-spline, the voxel values used directly as coefficients. It is a
  smoothing (the voxel values are not reproduced: at a voxel the spline is
  \f$ (v_{k-1} + 4 v_k + v_{k+1})/6 \f$ per axis, about \f$ v + h^2 \Delta v / 6 \f$), so the
  iso-surface moves, by about \f$ h^2 (\kappa_1 + \kappa_2)/6 \f$ towards the inside of a convex
  part for voxel size \f$ h \f$ on a distance-like image (a sphere of radius \f$ R \f$ shrinks by
  \f$ h^2/(3R) \f$). Use it only on noisy data.
  */
  bool interpolating = true;

  /*!
  Standard deviation, in world units, of a Gaussian applied to the voxel values before the
  spline is built (separable, per axis \f$ \sigma / h_a \f$ voxels, truncated at 4 standard
  deviations, mirror boundary). 0 (default) disables it. Use it for noisy scans: curvature is
  a second derivative and amplifies voxel noise by \f$ 1/h^2 \f$. Smoothing shifts a curved
  iso-surface too (by about \f$ \sigma^2 (\kappa_1 + \kappa_2)/2 \f$ for a distance-like image).
  */
  double smoothing_sigma = 0;

  /*!
  `true` (default): the inside of the surface is where the image is above the iso-value (bone in
  CT, brain tissue in a skull-stripped MRI). `false`: the inside is below it; the oracle then
  returns the negated spline and the negated iso-value, so that `value(x) - iso_value()` is
  positive inside in both cases, as `ImplicitSurfaceOracle_3` requires.
  */
  bool inside_is_above_iso = true;
};

/*!
\ingroup PkgAnisotropicGeodesicDomains

\brief The implicit surface \f$ s(x) = c \f$ of a volume image, where \f$ s \f$ is the tensor
product cubic B-spline reconstruction of the voxel values.

With voxel coordinates \f$ u = A^{-1}(x - o) \f$ (\f$ A = D\,\mathrm{diag}(h) \f$ from the
image's direction cosines and anisotropic spacing, \f$ o \f$ its origin),
\f$ s(x) = \sum_{ijk} c_{ijk}\, \beta^3(u_1 - i)\, \beta^3(u_2 - j)\, \beta^3(u_3 - k) \f$ with
\f$ \beta^3 \f$ the centred cubic B-spline (`boost::math::cardinal_b_spline<3>`). The gradient and
Hessian are those of this spline, exactly (tensor products of \f$ \beta^3, \beta^{3\prime},
\beta^{3\prime\prime} \f$, then the chain rule \f$ \nabla_x s = A^{-T} \nabla_u s \f$,
\f$ H_x = A^{-T} H_u A^{-1} \f$); \f$ s \f$ is \f$ C^2 \f$, its Hessian is continuous and piecewise
linear.

Outside the box of voxel centres the image is continued by mirror symmetry about its faces
(the same boundary as the prefilter), so queries slightly outside `bounding_box()` are
defined; the normal derivative vanishes on the faces.

Evaluation touches the 4 x 4 x 4 coefficients around the point, with weights computed in
closed form; it allocates nothing, and costs about 200 multiply-adds with derivatives.
Construction is linear in the number of voxels (three passes of the recursive prefilter, plus
\f$ O(\sigma/h) \f$ per voxel for the optional smoothing; the passes run on TBB threads when
TBB is linked, with the same result); the coefficients take
`(nx+2)(ny+2)(nz+2) * sizeof(Coefficient)` bytes, shared by the copies of the oracle (they are
immutable), so that copying it (as `Implicit_curvature_tensor_metric` does) costs no memory.
With `double` coefficients the filters work in that array (construction needs no other array of
the image's size); with `float` they work on a double copy, rounded once at the end.

\tparam GeomTraits a model of `AnisotropicGeodesicTraits`.
\tparam Coefficient the storage type of the spline coefficients (`double` by default; `float`
halves the memory of very large images and rounds values to about 1e-7 relative).

\cgalModels `ImplicitSurfaceOracle_3`
*/
template <class GeomTraits, class Coefficient = double>
class Bspline_volume_oracle
{
public:
  /// \name Types
  /// @{

  /// The traits class.
  typedef GeomTraits Traits;
  /// The number type.
  typedef typename Traits::FT FT;
  /// A point or vector of \f$ \mathbb{R}^3 \f$.
  typedef Eigen::Matrix<FT, 3, 1> Vector;
  /// A 3 x 3 matrix (the Hessian).
  typedef Eigen::Matrix<FT, 3, 3> Matrix;

  /// @}

  /// \name Creation
  /// @{

  /*!
  Builds the spline of `image` and the surface \f$ s = \f$ `iso`. The prefilter runs on TBB
  threads with a parallel `ConcurrencyTag` (`CGAL::Parallel_tag`, or the default
  `CGAL::Parallel_if_available_tag` when TBB is linked), serially with `CGAL::Sequential_tag`; the
  coefficients are the same.
  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
  \throws Invalid_input if the image has fewer than 2 voxels along an axis, `iso` is not finite
  or not strictly inside the range of the voxel values (the surface would be empty), or
  `options.smoothing_sigma` is negative or not finite. The messages name the image's
  `source()`.
  \throws Resource_limit if the coefficients exceed `memory_limit()` or the smoothing's taps
  (the voxels times \f$ 2 \lceil 4\sigma/h \rceil + 1 \f$ per axis) exceed `work_limit()`.
  */
  template <class ImageFT, class Value, class ConcurrencyTag = CGAL::Parallel_if_available_tag>
  Bspline_volume_oracle(const Volume_image<ImageFT, Value>& image, FT iso,
                        const Bspline_volume_options& options = Bspline_volume_options(),
                        ConcurrencyTag = ConcurrencyTag())
    : options_(options)
  {
    const std::string who =
        "Bspline_volume_oracle(" + (image.source().empty() ? std::string("image") : "'" + image.source() + "'") + ")";
    for(int a = 0; a < 3; ++a) {
      n_[a] = image.dimensions()[a];
      if(n_[a] < 2) {
        throw Invalid_input(internal::error_message(who, ": the image needs at least 2 voxels along each axis, got ",
            image.nx(), " x ", image.ny(), " x ", image.nz()));
      }
    }
    const double c = CGAL::to_double(iso);
    const std::pair<Value, Value> range = image.value_range();
    const double lo = double(range.first), hi = double(range.second);
    if(!std::isfinite(c) || !(lo < c && c < hi)) {
      throw Invalid_input(internal::error_message(who, ": iso-value ", c, " is not strictly inside the data range [",
          lo, ", ", hi, "]: the iso-surface would be empty"));
    }
    if(!(std::isfinite(options.smoothing_sigma) && options.smoothing_sigma >= 0)) {
      throw Invalid_input(internal::error_message(who, ": smoothing_sigma must be finite and >= 0, got ",
          options.smoothing_sigma));
    }
    check_resources(who, image, options);
    sign_ = options.inside_is_above_iso ? 1.0 : -1.0;
    iso_ = sign_ * c;

    // World <-> voxel maps in double (the hot path runs in double whatever FT is).
    Eigen::Matrix3d a;
    for(int r = 0; r < 3; ++r) {
      origin_[r] = CGAL::to_double(image.origin()[r]);
      for(int k = 0; k < 3; ++k) a(r, k) = CGAL::to_double(image.voxel_to_world_matrix()(r, k));
    }
    to_voxel_ = a.inverse();
    axis_aligned_ = (to_voxel_ - Eigen::Matrix3d(to_voxel_.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0;
    const std::pair<typename Volume_image<ImageFT, Value>::Vector, typename Volume_image<ImageFT, Value>::Vector>
        box = image.bounding_box();
    for(int k = 0; k < 3; ++k) {
      box_.first[k] = FT(CGAL::to_double(box.first[k]));
      box_.second[k] = FT(CGAL::to_double(box.second[k]));
    }

    build_coefficients<ConcurrencyTag>(image);
  }

  /// @}

  /// \name ImplicitSurfaceOracle_3 interface
  /// @{

  /// The reconstructed function at the world point `x` (negated if `inside_is_above_iso` is `false`).
  FT value(const Vector& x) const
  {
    double u[3], s[3];
    locate(x, u, s);
    double v;
    evaluate<0>(u, v, nullptr, nullptr);
    return FT(sign_ * v);
  }

  /*!
  Value `f`, world gradient and world Hessian at `x`, exact for the spline (negated as
  `value()` is).
  */
  void derivatives(const Vector& x, FT& f, Vector& gradient, Matrix& hessian) const
  {
    double u[3], s[3];
    locate(x, u, s);
    double v, g[3], h[6]; // h: xx, xy, xz, yy, yz, zz in voxel coordinates
    evaluate<2>(u, v, g, h);
    // Mirror continuation flips the derivative along reflected axes.
    h[1] *= s[0] * s[1];
    h[2] *= s[0] * s[2];
    h[4] *= s[1] * s[2];
    Eigen::Matrix3d hu;
    hu << h[0], h[1], h[2], h[1], h[3], h[4], h[2], h[4], h[5];
    Eigen::Matrix3d hx;
    if(axis_aligned_) {
      const Eigen::Vector3d b = to_voxel_.diagonal();
      hx = b.asDiagonal() * hu * b.asDiagonal();
    } else {
      hx = to_voxel_.transpose() * hu * to_voxel_;
    }
    hx = (0.5 * (hx + hx.transpose())).eval(); // exactly symmetric despite rounding
    f = FT(sign_ * v);
    world_gradient(g, s, gradient);
    for(int r = 0; r < 3; ++r)
      for(int k = 0; k < 3; ++k) hessian(r, k) = FT(sign_ * hx(r, k));
  }

  /// Value and world gradient at `x`, the same values as `derivatives()` without the Hessian
  /// (about 40% fewer multiply-adds): what the band rule needs.
  void value_and_gradient(const Vector& x, FT& f, Vector& gradient) const
  {
    double u[3], s[3];
    locate(x, u, s);
    double v, g[3];
    evaluate<1>(u, v, g, nullptr);
    f = FT(sign_ * v);
    world_gradient(g, s, gradient);
  }

  /*!
  Values and world gradients at the nodes `(xs[i], ys[j], zs[k])` of a tensor-product lattice,
  `i < nx <= 8`, `j < ny <= 8`, `k < nz <= 8`, written to `f[i + 8 (j + 8 k)]` and
  `gradient[i + 8 (j + 8 k)]`: the same values, bit for bit, as `value_and_gradient()` at each
  node. The nodes share most of their coefficients, and each sum over x, then y, then z is made
  once for all the nodes that need it, in the same order as for one node: for a brick of
  \f$ 8^3 \f$ nodes about 3.5 times fewer multiply-adds. `make_implicit_band()` evaluates its
  candidate bricks so. (With a frame that is not axis-aligned the nodes are evaluated one by one.)
  \pre the coordinates are finite.
  \throws Invalid_input naming the size if `nx`, `ny` or `nz` is not between 1 and 8.
  */
  void values_and_gradients_on_lattice(const FT* xs, int nx, const FT* ys, int ny, const FT* zs, int nz, FT* f,
                                       Vector* gradient) const
  {
    if(!(nx >= 1 && nx <= 8 && ny >= 1 && ny <= 8 && nz >= 1 && nz <= 8)) {
      const char axis = nx < 1 || nx > 8 ? 'x' : (ny < 1 || ny > 8 ? 'y' : 'z');
      throw Invalid_input(internal::error_message("Bspline_volume_oracle::values_and_gradients_on_lattice: ", axis,
          " size ", (axis == 'x' ? nx : (axis == 'y' ? ny : nz)), " is not between 1 and 8"));
    }
    const FT* coords[3] = {xs, ys, zs};
    const int n[3] = {nx, ny, nz};
    // Per axis and node: the mirror sign of the folded voxel coordinate, its cell and weights.
    double sg[3][8];
    internal::Cubic_bspline_weights wt[3][8];
    std::size_t cell[3][8], lo[3], len[3];
    bool separable = axis_aligned_;
    for(int a = 0; a < 3 && separable; ++a) {
      lo[a] = std::numeric_limits<std::size_t>::max();
      std::size_t hi = 0;
      for(int t = 0; t < n[a]; ++t) {
        const double u = fold(a, (CGAL::to_double(coords[a][t]) - origin_[a]) * to_voxel_(a, a), sg[a][t]);
        cell[a][t] = cell_start(a, u, wt[a][t]);
        lo[a] = (std::min)(lo[a], cell[a][t]);
        hi = (std::max)(hi, cell[a][t]);
      }
      len[a] = hi - lo[a] + 4;  // padded indices lo .. hi + 3
      separable = len[a] <= 16;  // (a lattice folded across the mirror: one by one)
    }
    if(!separable) {
      for(int k = 0; k < nz; ++k)
        for(int j = 0; j < ny; ++j)
          for(int i = 0; i < nx; ++i) {
            const std::size_t o = std::size_t(i + 8 * (j + 8 * k));
            value_and_gradient(Vector(xs[i], ys[j], zs[k]), f[o], gradient[o]);
          }
      return;
    }
    // Sums over x: per node column i and coefficient row (Y, Z).
    double A[8][16][16], AX[8][16][16];
    for(int i = 0; i < nx; ++i)
      for(std::size_t Z = 0; Z < len[2]; ++Z)
        for(std::size_t Y = 0; Y < len[1]; ++Y) {
          const Coefficient* row = coef_->data() + cell[0][i] + stride_[1] * (lo[1] + Y) + stride_[2] * (lo[2] + Z);
          double sa = 0, sx = 0;
          for(int mx = 0; mx < 4; ++mx) {
            const double cv = double(row[mx]);
            sa += cv * wt[0][i].w[mx];
            sx += cv * wt[0][i].d[mx];
          }
          A[i][Y][Z] = sa;
          AX[i][Y][Z] = sx;
        }
    // Sums over y: per node (i, j) and coefficient plane Z.
    double Bv[8][8][16], BX[8][8][16], BY[8][8][16];
    for(int j = 0; j < ny; ++j) {
      const std::size_t y0 = cell[1][j] - lo[1];
      const internal::Cubic_bspline_weights& wy = wt[1][j];
      for(int i = 0; i < nx; ++i)
        for(std::size_t Z = 0; Z < len[2]; ++Z) {
          double b = 0, bx = 0, by = 0;
          for(int my = 0; my < 4; ++my) {
            const double a = A[i][y0 + std::size_t(my)][Z], ax = AX[i][y0 + std::size_t(my)][Z];
            b += a * wy.w[my];
            bx += ax * wy.w[my];
            by += a * wy.d[my];
          }
          Bv[i][j][Z] = b;
          BX[i][j][Z] = bx;
          BY[i][j][Z] = by;
        }
    }
    // Sums over z, and the world values.
    for(int k = 0; k < nz; ++k) {
      const std::size_t z0 = cell[2][k] - lo[2];
      const internal::Cubic_bspline_weights& wz = wt[2][k];
      for(int j = 0; j < ny; ++j)
        for(int i = 0; i < nx; ++i) {
          double v = 0, g[3] = {0, 0, 0};
          for(int mz = 0; mz < 4; ++mz) {
            const std::size_t Z = z0 + std::size_t(mz);
            const double w0 = wz.w[mz], w1 = wz.d[mz];
            v += Bv[i][j][Z] * w0;
            g[0] += BX[i][j][Z] * w0;
            g[1] += BY[i][j][Z] * w0;
            g[2] += Bv[i][j][Z] * w1;
          }
          const std::size_t o = std::size_t(i + 8 * (j + 8 * k));
          const double s3[3] = {sg[0][i], sg[1][j], sg[2][k]};
          f[o] = FT(sign_ * v);
          world_gradient(g, s3, gradient[o]);
        }
    }
  }

  /// The iso-value (negated if `inside_is_above_iso` is `false`): `value(x) - iso_value()` is positive inside.
  FT iso_value() const { return FT(iso_); }

  /// The world box of the voxel centres, `(min corner, max corner)`.
  std::pair<Vector, Vector> bounding_box() const { return box_; }

  /*!
  Bounds of the function (as `value()` returns it) and of the norm of its world gradient over the
  axis-aligned world box `[lo, hi]`: `fmin <= value(x) <= fmax` and `|grad value(x)| <= gmax` for
  every `x` of the box. They follow from the convex-hull property of B-splines: the spline at a
  point is a convex combination of the 4 x 4 x 4 coefficients of its support, and its derivative
  along a voxel axis a convex combination of the differences of consecutive coefficients along
  that axis. `make_implicit_band()` uses them to cull bricks exactly, sharp edges included.
  Linear in the number of coefficients whose support meets the box.
  */
  void bounds_on_box(const Vector& lo, const Vector& hi, FT& fmin, FT& fmax, FT& gmax) const
  {
    // Voxel-coordinate range of the box (the 8 corners), folded by the mirror continuation.
    double ulo[3], uhi[3];
    for(int a = 0; a < 3; ++a) {
      ulo[a] = std::numeric_limits<double>::infinity();
      uhi[a] = -ulo[a];
    }
    for(int c = 0; c < 8; ++c) {
      Eigen::Vector3d d;
      for(int a = 0; a < 3; ++a) d[a] = CGAL::to_double(((c >> a) & 1) ? hi[a] : lo[a]) - origin_[a];
      const Eigen::Vector3d u = to_voxel_ * d;
      for(int a = 0; a < 3; ++a) {
        ulo[a] = (std::min)(ulo[a], u[a]);
        uhi[a] = (std::max)(uhi[a], u[a]);
      }
    }
    std::size_t first[3], last[3];
    for(int a = 0; a < 3; ++a) {
      const double end = double(n_[a] - 1);
      double l = (std::max)(0.0, (std::min)(ulo[a], 2.0 * end - uhi[a]));
      double h = (std::min)(end, (std::max)(uhi[a], -ulo[a]));
      if(!(l <= h)) {  // beyond one mirror period, or not finite: the whole image
        l = 0;
        h = end;
      }
      // Cells as in support(): start in [0, n-2]; the support of cell i spans padded i..i+3.
      const double top = double(n_[a] - 2);
      first[a] = std::size_t((std::min)(top, std::floor(l)));
      last[a] = std::size_t((std::min)(top, std::floor(h))) + 3;
    }
    double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin, dmax[3] = {0, 0, 0};
    for(std::size_t k = first[2]; k <= last[2]; ++k)
      for(std::size_t j = first[1]; j <= last[1]; ++j) {
        const Coefficient* row = coef_->data() + stride_[1] * j + stride_[2] * k;
        for(std::size_t i = first[0]; i <= last[0]; ++i) {
          const double v = double(row[i]);
          vmin = (std::min)(vmin, v);
          vmax = (std::max)(vmax, v);
          if(i > first[0]) dmax[0] = (std::max)(dmax[0], std::abs(v - double(row[i - 1])));
          if(j > first[1]) dmax[1] = (std::max)(dmax[1], std::abs(v - double(row[i - stride_[1]])));
          if(k > first[2]) dmax[2] = (std::max)(dmax[2], std::abs(v - double(row[i - stride_[2]])));
        }
      }
    // World gradient A^-T g_u: |.| <= |A^-1|_F |g_u| (exactly the per-axis scaling when axis-aligned).
    double g2 = 0;
    if(axis_aligned_) {
      for(int a = 0; a < 3; ++a) g2 += (to_voxel_(a, a) * dmax[a]) * (to_voxel_(a, a) * dmax[a]);
    } else {
      g2 = to_voxel_.squaredNorm() * (dmax[0] * dmax[0] + dmax[1] * dmax[1] + dmax[2] * dmax[2]);
    }
    // A little slack for the rounding of the evaluation itself.
    const double slack = 1e-12 * (std::max)(std::abs(vmin), std::abs(vmax));
    const double lo_v = sign_ > 0 ? vmin : -vmax, hi_v = sign_ > 0 ? vmax : -vmin;
    fmin = FT(lo_v - slack);
    fmax = FT(hi_v + slack);
    gmax = FT(std::sqrt(g2) * (1 + 1e-12));
  }

  /// @}

  /// \name Access
  /// @{

  /// The options used at construction.
  const Bspline_volume_options& options() const { return options_; }
  /// The image dimensions `(nx, ny, nz)`.
  std::array<std::size_t, 3> dimensions() const { return {{n_[0], n_[1], n_[2]}}; }
  /// Memory held by the coefficients, in bytes.
  std::size_t memory_bytes() const { return coef_->capacity() * sizeof(Coefficient); }
  /// The spline coefficient of voxel `(i,j,k)` (before any sign flip). \pre `i < nx`, `j < ny`, `k < nz`.
  double coefficient(std::size_t i, std::size_t j, std::size_t k) const
  {
    return double((*coef_)[(i + 1) + stride_[1] * (j + 1) + stride_[2] * (k + 1)]);
  }

  /// @}

private:
  // The coefficient arrays, and the taps of the smoothing (4 sigma / h voxels on each side along
  // every axis: sigma = 1e10 is 10^10 taps per voxel, refused here rather than overflowing the
  // radius or running for days).
  template <class ImageFT, class Value>
  static void check_resources(const std::string& who, const Volume_image<ImageFT, Value>& image,
                              const Bspline_volume_options& options)
  {
    const double voxels = double(image.size());
    const double padded = double(image.dimensions()[0] + 2) * double(image.dimensions()[1] + 2) * double(image.dimensions()[2] + 2);
    internal::check_memory_estimate(who + ": the spline coefficients", padded * (sizeof(Coefficient) + sizeof(double)));
    if(!(options.smoothing_sigma > 0)) return;
    for(int a = 0; a < 3; ++a) {
      const double radius = std::ceil(4.0 * options.smoothing_sigma / CGAL::to_double(image.spacing()[a]));
      std::ostringstream os;
      os.precision(6);
      os << who << ": Gaussian smoothing with smoothing_sigma = " << options.smoothing_sigma << " (a kernel of "
         << 2 * radius + 1 << " taps along axis " << a << ", whose image has " << image.dimensions()[std::size_t(a)]
         << " voxels)";
      internal::check_memory_estimate(os.str(), (2 * radius + 1) * sizeof(double) * 64);
      internal::check_work_estimate(os.str(), voxels * (2 * radius + 1));
    }
  }

  template <class ConcurrencyTag, class ImageFT, class Value>
  void build_coefficients(const Volume_image<ImageFT, Value>& image)
  {
    // Padded by one voxel on each side with mirrored coefficients, so that the 4 x 4 x 4 support of
    // any point of the box is inside the array (no index tests in the evaluation).
    const std::size_t p[3] = {n_[0] + 2, n_[1] + 2, n_[2] + 2};
    stride_[0] = 1;
    stride_[1] = p[0];
    stride_[2] = p[0] * p[1];
    auto coef = std::make_shared<std::vector<Coefficient>>();
    // (Large arrays, written at once: in huge pages where the system gives them, see large_arrays.h.)
    internal::assign_large(*coef, p[0] * p[1] * p[2], Coefficient(0));

    // The filters run in double: on the interior of the padded array itself when it holds
    // doubles (no second array of the image's size to fill), else on a double copy rounded once.
    constexpr bool in_place = std::is_same<Coefficient, double>::value;
    std::vector<double> copy;
    double* c;
    std::size_t cs[3];
    if constexpr(in_place) {
      c = coef->data() + 1 + stride_[1] + stride_[2];
      for(int a = 0; a < 3; ++a) cs[a] = stride_[a];
      auto v = image.values().begin();
      for(std::size_t k = 0; k < n_[2]; ++k)
        for(std::size_t j = 0; j < n_[1]; ++j) {
          double* row = c + cs[1] * j + cs[2] * k;
          for(std::size_t i = 0; i < n_[0]; ++i, ++v) row[i] = double(*v);
        }
    } else {
      internal::assign_large(copy, image.values().begin(), image.values().end(), image.values().size());
      c = copy.data();
      cs[0] = 1;
      cs[1] = n_[0];
      cs[2] = n_[0] * n_[1];
    }
    const std::size_t dims[3] = {n_[0], n_[1], n_[2]};
    if(options_.smoothing_sigma > 0) {
      for(int a = 0; a < 3; ++a) {
        const double h = CGAL::to_double(image.spacing()[a]);
        const std::vector<double> kernel = internal::gaussian_kernel(options_.smoothing_sigma / h);
        if(kernel.size() > 1)
          internal::for_each_line<ConcurrencyTag>(c, dims, cs, a, dims[a] + kernel.size(), [&kernel](double* q, std::size_t n, double* tmp) {
            internal::convolve_lines<internal::Batch_lines>(q, n, kernel, tmp);
          });
      }
    }
    if(options_.interpolating)
      for(int a = 0; a < 3; ++a)
        internal::for_each_line<ConcurrencyTag>(c, dims, cs, a, dims[a], [](double* q, std::size_t n, double* tmp) {
          internal::bspline_prefilter_lines<internal::Batch_lines>(q, n, tmp);
        });

    // Every padded row is its mirrored interior row, with the two ends mirrored along x (the
    // interior rows of a double array are already in place).
    const std::size_t si0 = std::size_t(internal::mirror_index(-1, std::ptrdiff_t(n_[0])));
    const std::size_t si1 = std::size_t(internal::mirror_index(std::ptrdiff_t(n_[0]), std::ptrdiff_t(n_[0])));
    for(std::size_t k = 0; k < p[2]; ++k) {
      const std::size_t sk = std::size_t(internal::mirror_index(std::ptrdiff_t(k) - 1, std::ptrdiff_t(n_[2])));
      for(std::size_t j = 0; j < p[1]; ++j) {
        const std::size_t sj = std::size_t(internal::mirror_index(std::ptrdiff_t(j) - 1, std::ptrdiff_t(n_[1])));
        const double* src = c + cs[1] * sj + cs[2] * sk;
        Coefficient* dst = coef->data() + stride_[1] * j + stride_[2] * k;
        if(!in_place || sj + 1 != j || sk + 1 != k)
          for(std::size_t i = 0; i < n_[0]; ++i) dst[i + 1] = Coefficient(src[i]);
        dst[0] = Coefficient(src[si0]);
        dst[n_[0] + 1] = Coefficient(src[si1]);
      }
    }
    coef_ = std::move(coef);
  }

  // Voxel coordinates of x, folded into [0, n-1] by mirror symmetry; s[a] = -1 where the fold
  // reversed the axis.
  void locate(const Vector& x, double u[3], double s[3]) const
  {
    const Eigen::Vector3d d(CGAL::to_double(x[0]) - origin_[0], CGAL::to_double(x[1]) - origin_[1],
                            CGAL::to_double(x[2]) - origin_[2]);
    Eigen::Vector3d v;
    if(axis_aligned_)
      v = d.cwiseProduct(to_voxel_.diagonal());
    else
      v = to_voxel_ * d;
    for(int a = 0; a < 3; ++a) u[a] = fold(a, v[a], s[a]);
  }

  // Voxel coordinate w along axis a folded into [0, n - 1] by the mirror continuation; s: -1 where
  // the fold reverses the axis, else 1.
  double fold(int a, double w, double& s) const
  {
    s = 1.0;
    const double last = double(n_[a] - 1);
    if(!(w >= 0.0 && w <= last)) {
      CGAL_precondition(std::isfinite(w));
      const double period = 2.0 * last;
      w = std::fmod(w, period);
      if(w < 0) w += period;
      if(w > last) {
        w = period - w;
        s = -1.0;
      }
    }
    return w;
  }

  // Cell start i0 in [0, n-2] of voxel coordinate u along axis a, so that t = u - i0 is in [0, 1]
  // (the padded index of i0 - 1 is i0), with the weights at t.
  std::size_t cell_start(int a, double u, internal::Cubic_bspline_weights& wt) const
  {
    double f = std::floor(u);
    const double top = double(n_[a] - 2);
    if(f > top) f = top;
    if(f < 0) f = 0;
    wt.set(u - f);
    return std::size_t(f);
  }

  // Base index of the support (padded array) and the per-axis weights.
  std::size_t support(const double u[3], internal::Cubic_bspline_weights wt[3]) const
  {
    std::size_t base = 0;
    for(int a = 0; a < 3; ++a) base += cell_start(a, u[a], wt[a]) * stride_[a];
    return base;
  }

  // The world gradient (negated as `value()` is) of the voxel-coordinate gradient g at a point
  // whose fold reversed the axes with s[a] = -1 (mirror continuation flips the derivative).
  void world_gradient(const double g[3], const double s[3], Vector& gradient) const
  {
    const Eigen::Vector3d gu(g[0] * s[0], g[1] * s[1], g[2] * s[2]);
    const Eigen::Vector3d gx = axis_aligned_ ? Eigen::Vector3d(gu.cwiseProduct(to_voxel_.diagonal()))
                                             : Eigen::Vector3d(to_voxel_.transpose() * gu);
    for(int r = 0; r < 3; ++r) gradient[r] = FT(sign_ * gx[r]);
  }

  // The spline's value, and up to `Order` 1 its voxel-coordinate gradient, up to 2 its Hessian
  // (xx, xy, xz, yy, yz, zz): sums over x first, then y, then z, carrying only the products each
  // later derivative needs. Each sum takes its terms in the same order whatever `Order` is (the
  // same values from value(), value_and_gradient() and derivatives()).
  template <int Order>
  void evaluate(const double u[3], double& v, double g[3], double h[6]) const
  {
    internal::Cubic_bspline_weights wt[3];
    const Coefficient* c0 = coef_->data() + support(u, wt);
    const internal::Cubic_bspline_weights &wx = wt[0], &wy = wt[1], &wz = wt[2];
    v = 0;
    if constexpr(Order >= 1) g[0] = g[1] = g[2] = 0;
    if constexpr(Order >= 2)
      for(int q = 0; q < 6; ++q) h[q] = 0;
    for(int mz = 0; mz < 4; ++mz) {
      double b = 0, bx = 0, by = 0, bxx = 0, bxy = 0, byy = 0;
      for(int my = 0; my < 4; ++my) {
        const Coefficient* row = c0 + mz * stride_[2] + my * stride_[1];
        double a = 0, ax = 0, axx = 0;
        for(int mx = 0; mx < 4; ++mx) {
          const double cv = double(row[mx]);
          a += cv * wx.w[mx];
          if constexpr(Order >= 1) ax += cv * wx.d[mx];
          if constexpr(Order >= 2) axx += cv * wx.dd[mx];
        }
        b += a * wy.w[my];
        if constexpr(Order >= 1) {
          bx += ax * wy.w[my];
          by += a * wy.d[my];
        }
        if constexpr(Order >= 2) {
          bxx += axx * wy.w[my];
          bxy += ax * wy.d[my];
          byy += a * wy.dd[my];
        }
      }
      const double z0 = wz.w[mz];
      v += b * z0;
      if constexpr(Order >= 1) {
        const double z1 = wz.d[mz];
        g[0] += bx * z0;
        g[1] += by * z0;
        g[2] += b * z1;
        if constexpr(Order >= 2) {
          const double z2 = wz.dd[mz];
          h[0] += bxx * z0;
          h[1] += bxy * z0;
          h[2] += bx * z1;
          h[3] += byy * z0;
          h[4] += by * z1;
          h[5] += b * z2;
        }
      }
    }
  }

  Bspline_volume_options options_;
  std::size_t n_[3];
  std::size_t stride_[3];
  // Shared, immutable after construction: copies of the oracle (the metric keeps one) cost nothing.
  std::shared_ptr<const std::vector<Coefficient>> coef_;
  double sign_ = 1.0;
  double iso_ = 0;
  double origin_[3];
  Eigen::Matrix3d to_voxel_;
  bool axis_aligned_ = true;
  std::pair<Vector, Vector> box_;
};

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_DOMAIN_BSPLINE_VOLUME_ORACLE_H
