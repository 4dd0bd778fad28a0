// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CUBIC_BSPLINE_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CUBIC_BSPLINE_H

// Details of Bspline_volume_oracle: the 1D cubic B-spline weights, the interpolating prefilter
// and the Gaussian pre-smoothing, on strided lines of a 3D array. Not part of the public API.

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// Weights of the centred cubic B-spline beta3 (Boost's cardinal_b_spline<3>) at offsets
// -1, 0, 1, 2 from the cell start, for the position t in [0,1] inside the cell:
// w[m] = beta3(t - (m - 1)), with first and second derivatives. Closed forms (Horner) instead of
// four calls to boost::math::cardinal_b_spline<3> per axis and per order: the oracle runs this at
// every band node; the test compares the two.
struct Cubic_bspline_weights
{
  double w[4], d[4], dd[4];

  void set(double t)
  {
    const double s = 1.0 - t, t2 = t * t;
    w[0] = s * s * s / 6.0;
    w[1] = (0.5 * t - 1.0) * t2 + 2.0 / 3.0;
    w[2] = ((-0.5 * t + 0.5) * t + 0.5) * t + 1.0 / 6.0;
    w[3] = t2 * t / 6.0;
    d[0] = -0.5 * s * s;
    d[1] = (1.5 * t - 2.0) * t;
    d[2] = (-1.5 * t + 1.0) * t + 0.5;
    d[3] = 0.5 * t2;
    dd[0] = s;
    dd[1] = 3.0 * t - 2.0;
    dd[2] = 1.0 - 3.0 * t;
    dd[3] = t;
  }
};

// Mirror (whole-sample symmetric) extension of index m in [-(n-1), 2(n-1)] onto [0, n-1].
inline std::ptrdiff_t mirror_index(std::ptrdiff_t m, std::ptrdiff_t n)
{
  if(n == 1) return 0;
  const std::ptrdiff_t period = 2 * (n - 1);
  m %= period;
  if(m < 0) m += period;
  return m < n ? m : period - m;
}

// In-place interpolating cubic B-spline prefilter of one line c[0], c[stride], ..., c[(n-1)*stride]
// (recursive causal + anticausal filter with pole z = sqrt(3) - 2, gain 6, mirror boundary; the
// initial causal value is the exact mirror sum when the line is shorter than the horizon at which
// |z|^k drops under 1e-17, else the sum truncated there). Afterwards the spline sum_k c_k beta3(x-k)
// equals the input at every integer x. tmp: scratch of at least n doubles.
inline void bspline_prefilter_line(double* c, std::size_t n, std::size_t stride, double* tmp)
{
  if(n < 2) return;
  const double z = std::sqrt(3.0) - 2.0;
  const double gain = (1.0 - z) * (1.0 - 1.0 / z); // = 6
  for(std::size_t k = 0; k < n; ++k) tmp[k] = c[k * stride] * gain;
  const std::ptrdiff_t nn = std::ptrdiff_t(n);
  const std::ptrdiff_t period = 2 * (nn - 1);
  static const std::ptrdiff_t horizon = std::ptrdiff_t(std::ceil(std::log(1e-17) / std::log(std::abs(z))));
  double c0 = 0, zk = 1;
  if(period <= horizon) {
    // Exact: c+(0) = sum_{k<period} z^k s_ext(k) / (1 - z^period) for the periodic mirror extension.
    for(std::ptrdiff_t k = 0; k < period; ++k, zk *= z) c0 += zk * tmp[mirror_index(k, nn)];
    c0 /= (1.0 - zk);
  } else {
    // |z|^horizon < 1e-17: the rest of the mirror sum is below rounding. (Here horizon < period,
    // and the indices below n need no folding.)
    const std::ptrdiff_t direct = (std::min)(horizon, nn);
    std::ptrdiff_t k = 0;
    for(; k < direct; ++k, zk *= z) c0 += zk * tmp[k];
    for(; k < horizon; ++k, zk *= z) c0 += zk * tmp[mirror_index(k, nn)];
  }
  tmp[0] = c0;
  for(std::size_t k = 1; k < n; ++k) tmp[k] += z * tmp[k - 1];
  // Anticausal initialisation for the mirror boundary.
  tmp[n - 1] = (z / (z * z - 1.0)) * (tmp[n - 1] + z * tmp[n - 2]);
  for(std::size_t k = n - 1; k-- > 0;) tmp[k] = z * (tmp[k + 1] - tmp[k]);
  for(std::size_t k = 0; k < n; ++k) c[k * stride] = tmp[k];
}

// Normalised sampled Gaussian of standard deviation sigma (in samples), truncated at 4 sigma
// (the lost mass is below 1e-4 and is renormalised away). Empty when sigma <= 0.
inline std::vector<double> gaussian_kernel(double sigma)
{
  std::vector<double> k;
  if(!(sigma > 0)) return k;
  const int r = std::max(1, int(std::ceil(4.0 * sigma)));
  k.resize(2 * r + 1);
  double sum = 0;
  for(int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5 * (i / sigma) * (i / sigma));
  for(double& v : k) v /= sum;
  return k;
}

// Convolves one strided line with `kernel` (odd size), mirror boundary. tmp: >= n doubles.
// The line is first extended by mirror symmetry (no index folding in the inner loop); the sums
// are the same, term by term, as with folded indices.
inline void convolve_line(double* c, std::size_t n, std::size_t stride, const std::vector<double>& kernel,
                          double* tmp)
{
  const std::ptrdiff_t r = std::ptrdiff_t(kernel.size() / 2), nn = std::ptrdiff_t(n);
  std::vector<double> ext(std::size_t(nn + 2 * r));
  for(std::ptrdiff_t j = 0; j < nn + 2 * r; ++j) ext[std::size_t(j)] = c[mirror_index(j - r, nn) * std::ptrdiff_t(stride)];
  // Tap by tap over the whole line: each sum takes its terms in the same order as a sum per output
  // (the same values), and the loop over outputs vectorises.
  const double* e = ext.data();
  for(std::ptrdiff_t i = 0; i < nn; ++i) tmp[i] = 0;
  for(std::ptrdiff_t m = 0; m <= 2 * r; ++m) {
    const double km = kernel[std::size_t(m)];
    for(std::ptrdiff_t i = 0; i < nn; ++i) tmp[i] += km * e[i + m];
  }
  for(std::size_t i = 0; i < n; ++i) c[i * stride] = tmp[i];
}

// Applies `line_op(ptr, n, stride, tmp)` to every line along `axis` of the nx*ny*nz array at `a`
// with strides {1, stride_y, stride_z} (x fastest; strides larger than the sizes for an array
// embedded in a padded one). Lines along y and z are strided: they are copied in batches of
// adjacent lines (one cache line of each) to a contiguous buffer, processed there and copied
// back, which changes no value. With TBB the slices are processed in parallel (the lines are
// independent: same result).
template <class LineOp>
void for_each_line(double* a, const std::size_t dims[3], const std::size_t stride[3], int axis, LineOp line_op)
{
  CGAL_precondition(stride[0] == 1 && stride[1] >= dims[0] && stride[2] >= dims[1] * stride[1]);
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
  const std::size_t n = dims[axis], batch = 8;
  auto slices = [&](std::size_t q0, std::size_t q1) {
    std::vector<double> tmp(n), buf(axis == 0 ? 0 : batch * n);
    for(std::size_t q = q0; q < q1; ++q) {
      if(axis == 0) {
        for(std::size_t p = 0; p < dims[u]; ++p) line_op(a + p * stride[u] + q * stride[v], n, 1, tmp.data());
        continue;
      }
      for(std::size_t p0 = 0; p0 < dims[u]; p0 += batch) {
        const std::size_t nb = (std::min)(batch, dims[u] - p0);
        double* base = a + p0 * stride[u] + q * stride[v];
        for(std::size_t k = 0; k < n; ++k)
          for(std::size_t l = 0; l < nb; ++l) buf[l * n + k] = base[l + k * stride[axis]];
        for(std::size_t l = 0; l < nb; ++l) line_op(buf.data() + l * n, n, 1, tmp.data());
        for(std::size_t k = 0; k < n; ++k)
          for(std::size_t l = 0; l < nb; ++l) base[l + k * stride[axis]] = buf[l * n + k];
      }
    }
  };
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, dims[v]),
                    [&](const tbb::blocked_range<std::size_t>& r) { slices(r.begin(), r.end()); });
#else
  slices(0, dims[v]);
#endif
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CUBIC_BSPLINE_H
