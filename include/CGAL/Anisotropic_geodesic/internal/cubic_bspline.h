// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CUBIC_BSPLINE_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CUBIC_BSPLINE_H

// Details of Bspline_volume_oracle: the 1D cubic B-spline weights, the interpolating prefilter
// and the Gaussian pre-smoothing, on strided lines of a 3D array. Not part of the public API.

#include <CGAL/Anisotropic_geodesic/internal/parallel_for.h>

#include <CGAL/assertions.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// In-place interpolating cubic B-spline prefilter of L interleaved lines: sample k of line l is
// c[k * L + l], k < n (recursive causal + anticausal filter with pole z = sqrt(3) - 2, gain 6,
// mirror boundary; the initial causal value is the exact mirror sum when the line is shorter than
// the horizon at which |z|^k drops under 1e-17, else the sum truncated there). Afterwards the spline
// sum_k c_k beta3(x-k) equals the input at every integer x. tmp: scratch of at least n * L doubles.
// Each line gets the same operations, in the same order, whatever L: with L = 8 the recursions of
// the lines overlap (each alone is a chain of dependent multiply-adds) and vectorise.
template <int L>
inline void bspline_prefilter_lines(double* c, std::size_t n, double* tmp)
{
  if(n < 2) return;
  const double z = std::sqrt(3.0) - 2.0;
  const double gain = (1.0 - z) * (1.0 - 1.0 / z); // = 6
  for(std::size_t k = 0; k < n; ++k)
    for(int l = 0; l < L; ++l) tmp[k * L + l] = c[k * L + l] * gain;
  const std::ptrdiff_t nn = std::ptrdiff_t(n);
  const std::ptrdiff_t period = 2 * (nn - 1);
  static const std::ptrdiff_t horizon = std::ptrdiff_t(std::ceil(std::log(1e-17) / std::log(std::abs(z))));
  double c0[L] = {}, zk = 1;
  if(period <= horizon) {
    // Exact: c+(0) = sum_{k<period} z^k s_ext(k) / (1 - z^period) for the periodic mirror extension.
    for(std::ptrdiff_t k = 0; k < period; ++k, zk *= z) {
      const double* t = tmp + std::size_t(mirror_index(k, nn)) * L;
      for(int l = 0; l < L; ++l) c0[l] += zk * t[l];
    }
    for(int l = 0; l < L; ++l) c0[l] /= (1.0 - zk);
  } else {
    // |z|^horizon < 1e-17: the rest of the mirror sum is below rounding. (Here horizon < period,
    // and the indices below n need no folding.)
    for(std::ptrdiff_t k = 0; k < horizon; ++k, zk *= z) {
      const double* t = tmp + std::size_t(k < nn ? k : mirror_index(k, nn)) * L;
      for(int l = 0; l < L; ++l) c0[l] += zk * t[l];
    }
  }
  for(int l = 0; l < L; ++l) tmp[l] = c0[l];
  for(std::size_t k = 1; k < n; ++k)
    for(int l = 0; l < L; ++l) tmp[k * L + l] += z * tmp[(k - 1) * L + l];
  // Anticausal initialisation for the mirror boundary.
  for(int l = 0; l < L; ++l)
    tmp[(n - 1) * L + l] = (z / (z * z - 1.0)) * (tmp[(n - 1) * L + l] + z * tmp[(n - 2) * L + l]);
  for(std::size_t k = n - 1; k-- > 0;)
    for(int l = 0; l < L; ++l) tmp[k * L + l] = z * (tmp[(k + 1) * L + l] - tmp[k * L + l]);
  for(std::size_t k = 0; k < n; ++k)
    for(int l = 0; l < L; ++l) c[k * L + l] = tmp[k * L + l];
}

// Normalised sampled Gaussian of standard deviation sigma (in samples), truncated at 4 sigma
// (the lost mass is below 1e-4 and is renormalised away). Empty when sigma <= 0.
inline std::vector<double> gaussian_kernel(double sigma)
{
  std::vector<double> k;
  if(!(sigma > 0)) return k;
  // The callers bound the radius (Bspline_volume_oracle::check_resources): no int overflow.
  CGAL_precondition(std::ceil(4.0 * sigma) < 1e9);
  const int r = std::max(1, int(std::ceil(4.0 * sigma)));
  k.resize(2 * r + 1);
  double sum = 0;
  for(int i = -r; i <= r; ++i) sum += k[i + r] = std::exp(-0.5 * (i / sigma) * (i / sigma));
  for(double& v : k) v /= sum;
  return k;
}

// Convolves L interleaved lines (sample k of line l at c[k * L + l], k < n) with `kernel` (odd
// size), mirror boundary. tmp: scratch of at least (n + kernel.size()) * L doubles.
// The lines are first extended by mirror symmetry (no index folding in the inner loop); the sums
// are the same, term by term and in the same order, as with folded indices, and the same for every
// L. The L sums of one sample stay in registers over the taps (vectorised across the lines).
template <int L>
inline void convolve_lines(double* c, std::size_t n, const std::vector<double>& kernel, double* tmp)
{
  const std::ptrdiff_t r = std::ptrdiff_t(kernel.size() / 2), nn = std::ptrdiff_t(n);
  double* e = tmp;  // the extended lines
  for(std::ptrdiff_t j = 0; j < nn + 2 * r; ++j) {
    const double* src = c + std::size_t(mirror_index(j - r, nn)) * L;
    for(int l = 0; l < L; ++l) e[std::size_t(j) * L + l] = src[l];
  }
  const double* km = kernel.data();
  const std::size_t taps = kernel.size();
#if defined(__SSE2__)
  if constexpr(L == 8) {
    for(std::size_t k = 0; k < n; ++k) {
      __m128d a0 = _mm_setzero_pd(), a1 = a0, a2 = a0, a3 = a0;
      const double* ek = e + k * L;
      for(std::size_t m = 0; m < taps; ++m) {
        const __m128d w = _mm_set1_pd(km[m]);
        const double* em = ek + m * L;
        a0 = _mm_add_pd(a0, _mm_mul_pd(w, _mm_loadu_pd(em)));
        a1 = _mm_add_pd(a1, _mm_mul_pd(w, _mm_loadu_pd(em + 2)));
        a2 = _mm_add_pd(a2, _mm_mul_pd(w, _mm_loadu_pd(em + 4)));
        a3 = _mm_add_pd(a3, _mm_mul_pd(w, _mm_loadu_pd(em + 6)));
      }
      double* ck = c + k * L;
      _mm_storeu_pd(ck, a0);
      _mm_storeu_pd(ck + 2, a1);
      _mm_storeu_pd(ck + 4, a2);
      _mm_storeu_pd(ck + 6, a3);
    }
    return;
  }
#endif
  for(std::size_t k = 0; k < n; ++k) {
    double acc[L] = {};
    const double* ek = e + k * L;
    for(std::size_t m = 0; m < taps; ++m)
      for(int l = 0; l < L; ++l) acc[l] += km[m] * ek[m * L + l];
    for(int l = 0; l < L; ++l) c[k * L + l] = acc[l];
  }
}

// Applies `lines_op(buf, n, tmp)` to every line along `axis` of the nx*ny*nz array at `a` with
// strides {1, stride_y, stride_z} (x fastest; strides larger than the sizes for an array embedded in
// a padded one), in batches of `Batch_lines` lines copied to `buf` interleaved (sample k of line l at
// buf[k * Batch_lines + l]; a short batch is padded with zero lines), processed there and copied
// back, which changes no value. `tmp` holds `scratch_per_line * Batch_lines` doubles. Along y and z
// a batch is 8 adjacent lines (one cache line of each sample); along x, 8 lines of consecutive y.
// With a parallel `ConcurrencyTag` the slices are processed on TBB threads (the lines are
// independent: same result).
constexpr int Batch_lines = 8;

template <class ConcurrencyTag, class LinesOp>
void for_each_line(double* a, const std::size_t dims[3], const std::size_t stride[3], int axis,
                   std::size_t scratch_per_line, LinesOp lines_op)
{
  CGAL_precondition(stride[0] == 1 && stride[1] >= dims[0] && stride[2] >= dims[1] * stride[1]);
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
  const std::size_t n = dims[axis], B = Batch_lines;
  auto slices = [&](std::size_t q0, std::size_t q1) {
    std::vector<double> tmp(scratch_per_line * B), buf(n * B);
    for(std::size_t q = q0; q < q1; ++q)
      for(std::size_t p0 = 0; p0 < dims[u]; p0 += B) {
        const std::size_t nb = (std::min)(B, dims[u] - p0);
        // line l starts at base + l * lstep, its samples are sstep apart
        double* base = a + p0 * stride[u] + q * stride[v];
        const std::size_t lstep = stride[u], sstep = stride[axis];
        for(std::size_t k = 0; k < n; ++k)
          for(std::size_t l = 0; l < B; ++l) buf[k * B + l] = l < nb ? base[l * lstep + k * sstep] : 0.0;
        lines_op(buf.data(), n, tmp.data());
        for(std::size_t k = 0; k < n; ++k)
          for(std::size_t l = 0; l < nb; ++l) base[l * lstep + k * sstep] = buf[k * B + l];
      }
  };
  parallel_for<ConcurrencyTag>(dims[v], [&](std::size_t q) { slices(q, q + 1); });
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_CUBIC_BSPLINE_H
