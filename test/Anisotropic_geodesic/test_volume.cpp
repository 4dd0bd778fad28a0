// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers
//
// Tests of the volume-image part: Volume_image, read_volume_image (INRIMAGE through CGAL::Image_3,
// NIfTI through libnifti) and Bspline_volume_oracle (cubic B-spline reconstruction). References:
// the analytic functions the synthetic images sample (sphere R - |x| and R^2 - |x|^2, whose
// curvature is 1/R), Boost.Math's cardinal B-splines, finite differences of the spline itself,
// the values written to a file, and the published headers of the real data sets (skull_2.9.inr
// of CGAL's demo data, ch2bet.nii.gz of mricron), fetched by scripts/fetch_data.sh.
//
// Every numeric comparison states beside it why its tolerance is what it is.

#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>

#include <CGAL/Anisotropic_geodesic/Domain/Bspline_volume_oracle.h>
#include <CGAL/Anisotropic_geodesic/Domain/Volume_image.h>
#include <CGAL/Anisotropic_geodesic/IO/read_volume_image.h>
#include <CGAL/Anisotropic_geodesic/IO/write_vtk_image.h> // its IO::internal must not hide ours

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <boost/math/special_functions/cardinal_b_spline.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace {

namespace AG = CGAL::Anisotropic_geodesic;

typedef AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>> Traits_sc;

// ------------------------------------------------------------------ helpers

// A scratch directory for written files, one per test binary run.
std::string scratch_dir()
{
  static std::string dir;
  if(dir.empty()) {
    char tmpl[] = "/tmp/ag_test_volume_XXXXXX";
    const char* d = mkdtemp(tmpl);
    dir = d ? std::string(d) : std::string("/tmp");
  }
  return dir;
}

// Removes the scratch directory when the program ends.
struct Scratch_cleanup : ::testing::Environment
{
  void TearDown() override
  {
    const std::string d = scratch_dir();
    if(d != "/tmp") std::filesystem::remove_all(d);
  }
};
const ::testing::Environment* const scratch_cleanup = ::testing::AddGlobalTestEnvironment(new Scratch_cleanup);

// Deterministic pseudo-random numbers in [-1, 1] (no dependence on the library's RNG).
struct Lcg
{
  unsigned long long s;
  explicit Lcg(unsigned long long seed) : s(seed) {}
  double operator()()
  {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double((s >> 11) & ((1ULL << 53) - 1)) / double(1ULL << 52) - 1.0;
  }
};

// Unit directions spread over the sphere (Fibonacci points).
std::vector<Eigen::Vector3d> sphere_directions(int n)
{
  std::vector<Eigen::Vector3d> d;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for(int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
    d.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return d;
}

// Principal curvatures of the level set through x, from the oracle's gradient and Hessian, written
// here independently of the library's Implicit_geometry: G = -P H P / |grad F| restricted to the
// tangent plane (F positive inside, so a sphere gives +1/R).
template <class Oracle>
Eigen::Vector2d principal_curvatures(const Oracle& o, const Eigen::Vector3d& x, Eigen::Vector3d* normal = nullptr)
{
  typename Oracle::Vector xx, g;
  typename Oracle::Matrix h;
  typename Oracle::FT f;
  for(int a = 0; a < 3; ++a) xx[a] = x[a];
  o.derivatives(xx, f, g, h);
  Eigen::Vector3d gd;
  Eigen::Matrix3d hd;
  for(int a = 0; a < 3; ++a) {
    gd[a] = CGAL::to_double(g[a]);
    for(int b = 0; b < 3; ++b) hd(a, b) = CGAL::to_double(h(a, b));
  }
  const double gn = gd.norm();
  const Eigen::Vector3d n = -gd / gn;
  if(normal) *normal = n;
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  Eigen::Matrix2d m;
  m << t1.dot(hd * t1), t1.dot(hd * t2), t2.dot(hd * t1), t2.dot(hd * t2);
  m *= -1.0 / gn;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
  return es.eigenvalues();
}

template <class Oracle>
double value_at(const Oracle& o, const Eigen::Vector3d& x)
{
  typename Oracle::Vector xx;
  for(int a = 0; a < 3; ++a) xx[a] = x[a];
  return CGAL::to_double(o.value(xx));
}

// The iso-surface crossing along the ray c + r d, by bisection on [r_lo, r_hi] (F changes sign).
template <class Oracle>
double iso_radius(const Oracle& o, const Eigen::Vector3d& c, const Eigen::Vector3d& d, double r_lo, double r_hi)
{
  const double iso = CGAL::to_double(o.iso_value());
  double flo = value_at(o, c + r_lo * d) - iso;
  for(int it = 0; it < 200 && r_hi - r_lo > 1e-15; ++it) {
    const double m = 0.5 * (r_lo + r_hi), fm = value_at(o, c + m * d) - iso;
    if((fm > 0) == (flo > 0)) {
      r_lo = m;
      flo = fm;
    } else {
      r_hi = m;
    }
  }
  return 0.5 * (r_lo + r_hi);
}

// Cubic grid of n^3 voxels covering [-half, half]^3 around `centre`.
template <class Value>
AG::Volume_image<double, Value> sample_cube(double (*f)(const Eigen::Vector3d&), std::size_t n, double half,
                                            const Eigen::Vector3d& centre = Eigen::Vector3d::Zero())
{
  const double h = 2 * half / double(n - 1);
  return AG::Volume_image<double, Value>::sample(f, {{n, n, n}}, Eigen::Vector3d::Constant(h),
                                                 centre - Eigen::Vector3d::Constant(half));
}

const double R = 1.0;
double sphere_distance(const Eigen::Vector3d& x) { return R - x.norm(); }
double sphere_quadric(const Eigen::Vector3d& x) { return R * R - x.squaredNorm(); }

// Kernel-templated fixture.
template <class K>
class Volume_oracle : public ::testing::Test
{
};
typedef ::testing::Types<CGAL::Simple_cartesian<double>, CGAL::Exact_predicates_inexact_constructions_kernel> Kernels;
TYPED_TEST_SUITE(Volume_oracle, Kernels);

// ------------------------------------------------------------------ 1D basis

// The closed-form weights of the oracle's hot path are Boost.Math's centred cubic B-spline and
// its derivatives at the four offsets. Both are polynomials of degree <= 3 evaluated in double:
// they agree to a few ulps (1e-14 absolute, values are <= 2/3).
TEST(Volume_bspline_basis, closed_form_weights_equal_boost_cardinal_b_spline)
{
  AG::internal::Cubic_bspline_weights w;
  double sum = 0, dsum = 0, ddsum = 0;
  for(int s = 0; s <= 64; ++s) {
    const double t = s / 64.0;
    w.set(t);
    sum = dsum = ddsum = 0;
    for(int m = 0; m < 4; ++m) {
      const double y = t - (m - 1);
      EXPECT_NEAR(w.w[m], boost::math::cardinal_b_spline<3>(y), 1e-14) << "t " << t << " m " << m;
      EXPECT_NEAR(w.d[m], boost::math::cardinal_b_spline_prime<3>(y), 1e-14) << "t " << t << " m " << m;
      EXPECT_NEAR(w.dd[m], boost::math::cardinal_b_spline_double_prime<3>(y), 1e-13) << "t " << t << " m " << m;
      sum += w.w[m];
      dsum += w.d[m];
      ddsum += w.dd[m];
    }
    // Partition of unity (and its derivatives vanish): exact up to rounding.
    EXPECT_NEAR(sum, 1.0, 1e-15);
    EXPECT_NEAR(dsum, 0.0, 1e-15);
    EXPECT_NEAR(ddsum, 0.0, 1e-14);
  }
}

// The prefilter inverts the sampled B-spline (1/6, 4/6, 1/6) with mirror boundary: applying that
// filter to the coefficients gives the data back. Lines of 2 to 70 samples cover the exact
// (short) and truncated (long) initialisations; random data, so no structure hides an error.
// The filter is stable (pole 0.27): 1e-13 absolute on data in [-1, 1]. The lines go through the
// filter as the oracle runs it, 8 interleaved at a time.
TEST(Volume_bspline_basis, prefilter_inverts_sampled_bspline_on_every_length)
{
  const int L = AG::internal::Batch_lines;
  Lcg rng(7);
  for(std::size_t n = 2; n <= 70; ++n) {
    std::vector<double> data(n * L), c(n * L), tmp(n * L);
    for(double& v : data) v = rng();
    c = data;
    AG::internal::bspline_prefilter_lines<AG::internal::Batch_lines>(c.data(), n, tmp.data());
    for(int l = 0; l < L; ++l)
      for(std::ptrdiff_t k = 0; k < std::ptrdiff_t(n); ++k) {
        const std::ptrdiff_t nn = std::ptrdiff_t(n);
        auto at = [&](std::ptrdiff_t m) { return c[std::size_t(AG::internal::mirror_index(m, nn)) * L + std::size_t(l)]; };
        const double back = (at(k - 1) + 4 * at(k) + at(k + 1)) / 6;
        EXPECT_NEAR(back, data[std::size_t(k) * L + std::size_t(l)], 1e-13) << "n " << n << " line " << l << " k " << k;
      }
  }
}

// ------------------------------------------------------------------ interpolation

// The interpolating spline reproduces the voxel values (random data on an anisotropic, shifted,
// non-cubic grid; tolerance 1e-10 as specified, the observed error is ~1e-15).
TYPED_TEST(Volume_oracle, interpolating_spline_reproduces_voxel_values)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef AG::Bspline_volume_oracle<Traits> Oracle;
  Lcg rng(11);
  AG::Volume_image<double, double> img({{9, 12, 7}}, Eigen::Vector3d(0.3, 0.5, 0.25), Eigen::Vector3d(-1, 2, 0.5));
  for(double& v : img.values()) v = rng();
  const Oracle o(img, 0.0);
  double worst = 0;
  for(std::size_t k = 0; k < img.nz(); ++k)
    for(std::size_t j = 0; j < img.ny(); ++j)
      for(std::size_t i = 0; i < img.nx(); ++i)
        worst = std::max(worst, std::abs(value_at(o, img.voxel_to_world(i, j, k)) - img(i, j, k)));
  EXPECT_LT(worst, 1e-10);

  // The approximating variant does not reproduce them (it is a smoothing): on random data the
  // difference is of the order of the data itself, far above 1e-2.
  AG::Bspline_volume_options approx;
  approx.interpolating = false;
  const Oracle oa(img, 0.0, approx);
  double diff = 0;
  for(std::size_t i = 0; i < img.nx(); ++i) diff = std::max(diff, std::abs(value_at(oa, img.voxel_to_world(i, 5, 3)) - img(i, 5, 3)));
  EXPECT_GT(diff, 1e-2);
}

// Gradient and Hessian are those of the spline: central differences of value() (step 1e-5 voxels:
// truncation ~1e-10 x third derivative, rounding ~1e-16/1e-5) and of the gradient (the Hessian is
// only piecewise linear, so the step also costs its jump across a knot, ~1e-5 x fourth-order
// jump). Tolerances 1e-6 and 1e-4 relative to the magnitude of the derivatives (~1 to 10 on random
// data with voxel size 0.3 to 0.5). Points inside, near the faces and outside the box (mirror
// continuation).
TYPED_TEST(Volume_oracle, derivatives_match_finite_differences_of_the_spline)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  typedef AG::Bspline_volume_oracle<Traits> Oracle;
  typedef typename Oracle::Vector Vector;
  typedef typename Oracle::Matrix Matrix;
  Lcg rng(5);
  // A rotated frame, so the general chain rule is exercised too.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for(int frame = 0; frame < 2; ++frame) {
    AG::Volume_image<double, double> img({{8, 10, 9}}, Eigen::Vector3d(0.3, 0.5, 0.4), Eigen::Vector3d(0.2, -1, 0.7),
                                         frame == 0 ? Eigen::Matrix3d::Identity() : rot);
    for(double& v : img.values()) v = rng();
    const Oracle o(img, 0.0);
    double worst_g = 0, worst_h = 0;
    for(int p = 0; p < 60; ++p) {
      // Voxel coordinates in [-1.5, n + 0.5]: outside, on the border cells and inside.
      const Eigen::Vector3d u(-1.5 + (img.nx() + 2) * 0.5 * (rng() + 1), -1.5 + (img.ny() + 2) * 0.5 * (rng() + 1),
                              -1.5 + (img.nz() + 2) * 0.5 * (rng() + 1));
      const Eigen::Vector3d x = img.voxel_to_world(u);
      Vector xv;
      for(int a = 0; a < 3; ++a) xv[a] = x[a];
      typename Oracle::FT f;
      Vector g;
      Matrix h;
      o.derivatives(xv, f, g, h);
      EXPECT_NEAR(CGAL::to_double(f), value_at(o, x), 1e-14);
      const double step = 1e-5 * 0.3;
      for(int a = 0; a < 3; ++a) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(a) * step;
        const double fd = (value_at(o, x + e) - value_at(o, x - e)) / (2 * step);
        worst_g = std::max(worst_g, std::abs(fd - CGAL::to_double(g[a])));
        Vector xp, xm, gp, gm;
        Matrix hp, hm;
        typename Oracle::FT fp, fm;
        for(int b = 0; b < 3; ++b) {
          xp[b] = x[b] + e[b];
          xm[b] = x[b] - e[b];
        }
        o.derivatives(xp, fp, gp, hp);
        o.derivatives(xm, fm, gm, hm);
        for(int b = 0; b < 3; ++b) {
          const double fdh = CGAL::to_double(gp[b] - gm[b]) / (2 * step);
          worst_h = std::max(worst_h, std::abs(fdh - CGAL::to_double(h(b, a))));
        }
        EXPECT_EQ(CGAL::to_double(h(a, (a + 1) % 3)), CGAL::to_double(h((a + 1) % 3, a))); // symmetric
      }
    }
    EXPECT_LT(worst_g, 1e-6) << "frame " << frame;
    EXPECT_LT(worst_h, 1e-4) << "frame " << frame;
    std::cout << "[ figures  ] frame " << frame << ": max |grad - FD| " << worst_g << ", max |Hessian - FD| " << worst_h
              << "\n";
  }
}

// ------------------------------------------------------------------ curvature of sampled spheres

struct Sphere_errors
{
  double curvature = 0, normal = 0, radius = 0;
};

template <class Oracle>
Sphere_errors sphere_errors(const Oracle& o, const Eigen::Vector3d& centre, double radius)
{
  Sphere_errors e;
  for(const Eigen::Vector3d& d : sphere_directions(60)) {
    const Eigen::Vector3d x = centre + radius * d;
    Eigen::Vector3d n;
    const Eigen::Vector2d k = principal_curvatures(o, x, &n);
    e.curvature = std::max(e.curvature, (k.array() - 1.0 / radius).abs().maxCoeff());
    e.normal = std::max(e.normal, (n - d).norm());
    e.radius = std::max(e.radius, std::abs(iso_radius(o, centre, d, 0.5 * radius, 1.5 * radius) - radius));
  }
  return e;
}

// F = R^2 - |x|^2 is a quadratic: the interpolating cubic spline reproduces it away from the faces
// (the mirror boundary differs from the quadratic; its effect decays like 0.268^d at d voxels).
// With the surface 15 voxels from the faces, curvature 1/R to 1e-7 relative, normals and radius
// to 1e-8.
TYPED_TEST(Volume_oracle, quadric_sphere_is_reproduced)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const auto img = sample_cube<double>(&sphere_quadric, 61, 2.0); // h = 1/15
  const AG::Bspline_volume_oracle<Traits> o(img, 0.0);
  const Sphere_errors e = sphere_errors(o, Eigen::Vector3d::Zero(), R);
  EXPECT_LT(e.curvature, 1e-7);
  EXPECT_LT(e.normal, 1e-8);
  EXPECT_LT(e.radius, 1e-8);
}

// F = R - |x| (signed distance) is not a polynomial: the spline interpolates it with error O(h^4)
// in value and O(h^2) in second derivatives, so the curvature error should fall with order 2.
// Three refinements h = 0.2, 0.1, 0.05; assert observed orders >= 1.6 for the curvature and >= 3
// for the iso-surface radius (expected 4), and the finest curvature error < 1% of 1/R.
TYPED_TEST(Volume_oracle, curvature_of_sampled_sphere_converges_with_order_two)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  std::vector<Sphere_errors> errs;
  for(std::size_t n : {17u, 33u, 65u}) { // h = 3.2 / (n - 1)
    const auto img = sample_cube<double>(&sphere_distance, n, 1.6);
    const AG::Bspline_volume_oracle<Traits> o(img, 0.0);
    errs.push_back(sphere_errors(o, Eigen::Vector3d::Zero(), R));
  }
  for(std::size_t r = 0; r + 1 < errs.size(); ++r) {
    const double ok = std::log2(errs[r].curvature / errs[r + 1].curvature);
    const double orad = std::log2(errs[r].radius / errs[r + 1].radius);
    std::cout << "[ figures  ] curvature error " << errs[r].curvature << " -> " << errs[r + 1].curvature << " order "
              << ok << "; radius error " << errs[r].radius << " -> " << errs[r + 1].radius << " order " << orad
              << "; normal error " << errs[r + 1].normal << "\n";
    EXPECT_GE(ok, 1.6);
    EXPECT_GE(orad, 3.0);
  }
  EXPECT_LT(errs.back().curvature, 1e-2);
}

// Anisotropic spacing, an offset origin and a rotated frame are respected: a sphere of centre c
// sampled with spacing (0.05, 0.08, 0.065) has curvature 1/R, normal (x - c)/R and radius R with
// the accuracy of an isotropic grid of the coarsest spacing (bounds: twice the errors measured at
// h = 0.1 in the test above, 1.4e-3 curvature, 3e-4 normal, 2e-5 radius). A mistake in the chain
// rule (spacing or frame ignored) gives errors of order 1.
TYPED_TEST(Volume_oracle, anisotropic_spacing_origin_and_frame_are_respected)
{
  typedef AG::Anisotropic_geodesic_traits<TypeParam> Traits;
  const Eigen::Vector3d c(0.7, -0.4, 1.3), h(0.05, 0.08, 0.065);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Eigen::Vector3d(-1, 2, 0.5).normalized()).toRotationMatrix();
  for(int frame = 0; frame < 2; ++frame) {
    const Eigen::Matrix3d d = frame == 0 ? Eigen::Matrix3d::Identity() : rot;
    const double half = 1.6;
    const std::size_t dims[3] = {std::size_t(2 * half / h[0]) + 1, std::size_t(2 * half / h[1]) + 1,
                                 std::size_t(2 * half / h[2]) + 1};
    // Origin such that the box of voxel centres is centred on c.
    const Eigen::Vector3d ext(h[0] * (dims[0] - 1), h[1] * (dims[1] - 1), h[2] * (dims[2] - 1));
    const Eigen::Vector3d origin = c - d * (0.5 * ext);
    const auto f = [&c](const Eigen::Vector3d& x) { return R - (x - c).norm(); };
    const auto img = AG::Volume_image<double, double>::sample(f, {{dims[0], dims[1], dims[2]}}, h, origin, d);
    EXPECT_LT((img.voxel_to_world(img.world_to_voxel(c)) - c).norm(), 1e-14);
    const AG::Bspline_volume_oracle<Traits> o(img, 0.0);
    const Sphere_errors e = sphere_errors(o, c, R);
    std::cout << "[ figures  ] frame " << frame << ": curvature " << e.curvature << " normal " << e.normal << " radius "
              << e.radius << "\n";
    EXPECT_LT(e.curvature, 2.8e-3);
    EXPECT_LT(e.normal, 6e-4);
    EXPECT_LT(e.radius, 4e-5);
    // The bounding box holds the voxel centres: the sphere is inside it.
    const auto box = o.bounding_box();
    for(int a = 0; a < 3; ++a) {
      EXPECT_LT(CGAL::to_double(box.first[a]), c[a] - R);
      EXPECT_GT(CGAL::to_double(box.second[a]), c[a] + R);
    }
  }
}

// The approximating spline shrinks the sphere by h^2/(3R) (the documented shift: the spline is
// v + h^2 Laplacian(v)/6 + O(h^4), Laplacian(R - r) = -2/r), and Gaussian pre-smoothing by
// sigma^2/R (v + sigma^2 Laplacian(v)/2). Measured shifts must match to 10% (the next terms are
// O(h^4) and O(sigma^4), and the curvature term varies across the support).
TEST(Volume_oracle_options, approximating_and_smoothed_splines_shift_the_iso_level_as_documented)
{
  const double half = 1.6;
  const std::size_t n = 65;
  const double h = 2 * half / double(n - 1);
  const auto img = sample_cube<double>(&sphere_distance, n, half);
  AG::Bspline_volume_options approx;
  approx.interpolating = false;
  const AG::Bspline_volume_oracle<Traits_sc> oa(img, 0.0, approx);
  AG::Bspline_volume_options smooth;
  smooth.smoothing_sigma = 0.1;
  const AG::Bspline_volume_oracle<Traits_sc> os(img, 0.0, smooth);
  const AG::Bspline_volume_oracle<Traits_sc> oi(img, 0.0);
  for(const Eigen::Vector3d& d : sphere_directions(8)) {
    const double ri = iso_radius(oi, Eigen::Vector3d::Zero(), d, 0.5, 1.5);
    const double ra = iso_radius(oa, Eigen::Vector3d::Zero(), d, 0.5, 1.5);
    const double rs = iso_radius(os, Eigen::Vector3d::Zero(), d, 0.5, 1.5);
    EXPECT_NEAR(ri - ra, h * h / (3 * R), 0.1 * h * h / (3 * R));
    EXPECT_NEAR(ri - rs, 0.01 / R, 0.1 * 0.01 / R);
  }
}

// The Gaussian pre-smoothing is the separable convolution with the sampled Gaussian of standard
// deviation sigma / h_a along axis a (truncated at 4 of them, renormalised), mirror boundary: with
// the approximating spline the coefficients are the smoothed samples, compared with a direct triple
// sum here. Sizes that are not multiples of the filters' batches of 8 lines, anisotropic spacing and
// a kernel longer than the shortest axis (mirror folding more than once). The two differ only in
// the order of the additions: 1e-14 on data in [-1, 1].
TEST(Volume_oracle_options, gaussian_smoothing_is_the_sampled_separable_convolution)
{
  Lcg rng(17);
  const std::array<std::size_t, 3> dims{{11, 9, 3}};
  const Eigen::Vector3d spacing(0.5, 0.4, 0.3);
  AG::Volume_image<double, double> img(dims, spacing, Eigen::Vector3d(0.1, -0.2, 0.3));
  for(double& v : img.values()) v = rng();
  AG::Bspline_volume_options opt;
  opt.interpolating = false;
  opt.smoothing_sigma = 0.6;
  const AG::Bspline_volume_oracle<Traits_sc> o(img, 0.0, opt);
  std::array<std::vector<double>, 3> kernel;
  for(int a = 0; a < 3; ++a) {
    const double s = opt.smoothing_sigma / spacing[a];
    const int r = int(std::ceil(4 * s));
    double sum = 0;
    for(int i = -r; i <= r; ++i) sum += std::exp(-0.5 * i * i / (s * s));
    for(int i = -r; i <= r; ++i) kernel[std::size_t(a)].push_back(std::exp(-0.5 * i * i / (s * s)) / sum);
  }
  auto mirror = [](long m, long n) {
    if(n == 1) return 0L;
    const long period = 2 * (n - 1);
    m = ((m % period) + period) % period;
    return m < n ? m : period - m;
  };
  EXPECT_GT(kernel[2].size(), 2 * dims[2]);  // folds more than once along z
  double worst = 0;
  for(long k = 0; k < long(dims[2]); ++k)
    for(long j = 0; j < long(dims[1]); ++j)
      for(long i = 0; i < long(dims[0]); ++i) {
        const long rx = long(kernel[0].size() / 2), ry = long(kernel[1].size() / 2), rz = long(kernel[2].size() / 2);
        double sum = 0;
        for(long c = -rz; c <= rz; ++c)
          for(long b = -ry; b <= ry; ++b)
            for(long a = -rx; a <= rx; ++a)
              sum += kernel[0][std::size_t(a + rx)] * kernel[1][std::size_t(b + ry)] * kernel[2][std::size_t(c + rz)] *
                     img(std::size_t(mirror(i + a, long(dims[0]))), std::size_t(mirror(j + b, long(dims[1]))),
                         std::size_t(mirror(k + c, long(dims[2]))));
        worst = std::max(worst, std::abs(o.coefficient(std::size_t(i), std::size_t(j), std::size_t(k)) - sum));
      }
  EXPECT_LT(worst, 1e-14);
}

// Smoothing is what makes noisy scans usable: 2% noise on the sphere image spoils curvature
// (amplified by 1/h^2), a Gaussian of 2 voxels brings the error down by more than 3x (observed
// 5 to 10x). The radius of the smoothed sphere is corrected by the sigma^2/R shift above.
TEST(Volume_oracle_options, gaussian_smoothing_reduces_curvature_noise)
{
  Lcg rng(3);
  auto img = sample_cube<double>(&sphere_distance, 65, 1.6);
  for(double& v : img.values()) v += 0.02 * rng();
  const AG::Bspline_volume_oracle<Traits_sc> raw(img, 0.0);
  AG::Bspline_volume_options smooth;
  smooth.smoothing_sigma = 0.1;
  const AG::Bspline_volume_oracle<Traits_sc> sm(img, 0.0, smooth);
  double e_raw = 0, e_sm = 0;
  for(const Eigen::Vector3d& d : sphere_directions(60)) {
    e_raw = std::max(e_raw, (principal_curvatures(raw, R * d).array() - 1.0 / R).abs().maxCoeff());
    const double rs = R - 0.01 / R;
    e_sm = std::max(e_sm, (principal_curvatures(sm, rs * d).array() - 1.0 / rs).abs().maxCoeff());
  }
  std::cout << "[ figures  ] noisy sphere: curvature error raw " << e_raw << ", smoothed " << e_sm << "\n";
  EXPECT_LT(3 * e_sm, e_raw);
}

// The filters run on the padded coefficient array itself for double coefficients and on a double
// copy for float ones: two code paths, which must give the same spline up to the rounding of the
// coefficients to float. A relative rounding of 2^-24 per coefficient, coefficients at most 27 times
// the largest sample (the interpolating prefilter's gain is 3 per axis), and weights whose absolute
// sums are at most 1 (value), 2 / h (gradient) and 4 / h^2 (Hessian) bound the differences; the
// points include the mirror region up to one voxel outside the box, where the padding is read.
TEST(Volume_oracle_options, float_coefficients_match_double_coefficients)
{
  const auto f = [](const Eigen::Vector3d& x) { return std::sin(3 * x[0]) + std::cos(2 * x[1]) * x[2] + 0.3 * x[0] * x[1]; };
  const Eigen::Vector3d spacing(0.1, 0.12, 0.09), origin(-1.1, -0.9, -0.8);
  const auto img = AG::Volume_image<double, double>::sample(f, {{23, 19, 17}}, spacing, origin);
  double vmax = 0;
  for(double v : img.values()) vmax = std::max(vmax, std::abs(v));
  const double u = 27 * vmax * std::ldexp(1.0, -24), h = spacing.minCoeff();
  for(int variant = 0; variant < 3; ++variant) {
    AG::Bspline_volume_options opt;
    opt.interpolating = variant != 2;
    opt.smoothing_sigma = variant == 0 ? 0.0 : 0.15;
    const AG::Bspline_volume_oracle<Traits_sc, double> od(img, 0.5, opt);
    const AG::Bspline_volume_oracle<Traits_sc, float> of(img, 0.5, opt);
    Lcg rng(11 + variant);
    const auto box = od.bounding_box();
    double ev = 0, eg = 0, eh = 0;
    for(int i = 0; i < 3000; ++i) {
      Eigen::Vector3d x;
      for(int a = 0; a < 3; ++a) {
        const double lo = box.first[a] - spacing[a], hi = box.second[a] + spacing[a];
        // Every third point lies within 1.5 voxels of a face of the box.
        const double t = 0.5 * (rng() + 1);
        x[a] = i % 3 == 0 ? (t < 0.5 ? lo + 3 * t * spacing[a] : hi - 3 * (t - 0.5) * spacing[a]) : lo + t * (hi - lo);
      }
      double fd, ff;
      Eigen::Vector3d gd, gf;
      Eigen::Matrix3d Hd, Hf;
      od.derivatives(x, fd, gd, Hd);
      of.derivatives(x, ff, gf, Hf);
      ev = std::max(ev, std::abs(fd - ff));
      eg = std::max(eg, (gd - gf).cwiseAbs().maxCoeff());
      eh = std::max(eh, (Hd - Hf).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(ev, u) << "variant " << variant;
    EXPECT_LT(eg, 2 * u / h) << "variant " << variant;
    EXPECT_LT(eh, 4 * u / (h * h)) << "variant " << variant;
  }
}

// value_and_gradient() (what the band rule calls) computes the value and gradient sums of
// derivatives() in the same order: the same values, bit for bit, inside the box and in its mirror
// region, for an axis-aligned image and for a rotated one (the other world transform), dark or
// bright inside.
// A smooth function sampled on an anisotropic 23 x 19 x 17 grid of spacing `sampled_spacing`:
// variant 0 axis-aligned and bright inside, variant 1 rotated and dark inside.
const Eigen::Vector3d sampled_spacing(0.1, 0.12, 0.09);

AG::Bspline_volume_oracle<Traits_sc> sampled_oracle(int variant, double smoothing_sigma = 0)
{
  const auto f = [](const Eigen::Vector3d& x) { return std::sin(3 * x[0]) + std::cos(2 * x[1]) * x[2] + 0.3 * x[0] * x[1]; };
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto img = AG::Volume_image<double, double>::sample(f, {{23, 19, 17}}, sampled_spacing, Eigen::Vector3d(-1.1, -0.9, -0.8),
                                                            variant == 0 ? Eigen::Matrix3d::Identity() : rotation);
  AG::Bspline_volume_options opt;
  opt.inside_is_above_iso = variant == 0;
  opt.smoothing_sigma = smoothing_sigma;
  return AG::Bspline_volume_oracle<Traits_sc>(img, 0.5, opt);
}

TEST(Volume_oracle_options, value_and_gradient_equals_derivatives)
{
  const Eigen::Vector3d& spacing = sampled_spacing;
  for(int variant = 0; variant < 2; ++variant) {
    const AG::Bspline_volume_oracle<Traits_sc> o = sampled_oracle(variant);
    const auto box = o.bounding_box();
    Lcg rng(5 + variant);
    int checked = 0;
    for(int i = 0; i < 2000; ++i) {
      Eigen::Vector3d x;
      for(int a = 0; a < 3; ++a) {
        const double pad = spacing.maxCoeff();
        x[a] = box.first[a] - pad + 0.5 * (rng() + 1) * (box.second[a] - box.first[a] + 2 * pad);
      }
      double fd, fv;
      Eigen::Vector3d gd, gv;
      Eigen::Matrix3d H;
      o.derivatives(x, fd, gd, H);
      o.value_and_gradient(x, fv, gv);
      ASSERT_EQ(fd, fv) << "variant " << variant << " at " << x.transpose();
      for(int a = 0; a < 3; ++a) ASSERT_EQ(gd[a], gv[a]) << "variant " << variant << " at " << x.transpose();
      ++checked;
    }
    EXPECT_EQ(checked, 2000);
  }
}

// The lattice evaluation of make_implicit_band gives, bit for bit, the values and gradients of
// value_and_gradient() at its nodes: lattices of 1 to 8 nodes per axis with random steps, some
// reaching one voxel outside the box (mirror continuation), and a rotated frame (evaluated node by
// node). ASSERT_EQ: the same sums in the same order, not a tolerance.
TEST(Volume_oracle_options, lattice_values_and_gradients_equal_value_and_gradient)
{
  const Eigen::Vector3d& spacing = sampled_spacing;
  for(int variant = 0; variant < 2; ++variant) {
    const AG::Bspline_volume_oracle<Traits_sc> o = sampled_oracle(variant, 0.1);
    const auto box = o.bounding_box();
    Lcg rng(21 + variant);
    int nodes = 0;
    for(int trial = 0; trial < 60; ++trial) {
      double c[3][8];
      int n[3];
      for(int a = 0; a < 3; ++a) {
        n[a] = 1 + (trial + 3 * a) % 8;
        const double step = spacing[a] * (0.3 + 0.6 * (rng() + 1));
        const double span = box.second[a] - box.first[a] + 2 * spacing[a];
        const double start = box.first[a] - spacing[a] + 0.5 * (rng() + 1) * (span - (n[a] - 1) * step);
        for(int t = 0; t < n[a]; ++t) c[a][t] = start + t * step;
      }
      double fl[512];
      Eigen::Vector3d gl[512];
      o.values_and_gradients_on_lattice(c[0], n[0], c[1], n[1], c[2], n[2], fl, gl);
      for(int k = 0; k < n[2]; ++k)
        for(int j = 0; j < n[1]; ++j)
          for(int i = 0; i < n[0]; ++i) {
            const Eigen::Vector3d x(c[0][i], c[1][j], c[2][k]);
            double fv;
            Eigen::Vector3d gv;
            o.value_and_gradient(x, fv, gv);
            const int l = i + 8 * (j + 8 * k);
            ASSERT_EQ(fl[l], fv) << "variant " << variant << " at " << x.transpose();
            for(int a = 0; a < 3; ++a) ASSERT_EQ(gl[l][a], gv[a]) << "variant " << variant << " at " << x.transpose();
            ++nodes;
          }
    }
    EXPECT_GT(nodes, 2000);
  }
  const AG::Bspline_volume_oracle<Traits_sc> o = sampled_oracle(0);
  double c[9] = {0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}, fl[512];
  Eigen::Vector3d gl[512];
  AG_EXPECT_INVALID((o.values_and_gradients_on_lattice(c, 9, c, 2, c, 2, fl, gl)), "x size 9");
  AG_EXPECT_INVALID((o.values_and_gradients_on_lattice(c, 2, c, 0, c, 2, fl, gl)), "y size 0");
}

// inside_is_above_iso = false (an image whose inside is dark): value and iso are negated, so
// value - iso is positive inside and the curvature of a sphere is +1/R, as for the bright case.
TEST(Volume_oracle_options, inside_below_iso_flips_the_sign)
{
  const auto img = sample_cube<double>([](const Eigen::Vector3d& x) { return x.norm(); }, 33, 1.6);
  AG::Bspline_volume_options dark;
  dark.inside_is_above_iso = false;
  const AG::Bspline_volume_oracle<Traits_sc> o(img, R, dark);
  EXPECT_DOUBLE_EQ(CGAL::to_double(o.iso_value()), -R);
  EXPECT_GT(value_at(o, Eigen::Vector3d(0.1, 0, 0)) - o.iso_value(), 0.8);   // |x| = 0.1: F = R - 0.1
  EXPECT_LT(value_at(o, Eigen::Vector3d(1.4, 0, 0)) - o.iso_value(), -0.3);  // F = R - 1.4
  const Eigen::Vector2d k = principal_curvatures(o, Eigen::Vector3d(0.6, 0.8, 0));
  EXPECT_NEAR(k[0], 1.0 / R, 4e-3); // h = 0.1: the bound of the convergence test
  EXPECT_NEAR(k[1], 1.0 / R, 4e-3);
}

TEST(Volume_oracle_options, invalid_inputs_are_reported)
{
  const auto img = sample_cube<double>(&sphere_distance, 9, 1.6);
  AG_EXPECT_INVALID((AG::Bspline_volume_oracle<Traits_sc>(img, 5.0)), "iso-value 5");
  AG_EXPECT_INVALID((AG::Bspline_volume_oracle<Traits_sc>(img, -1e9)), "not strictly inside the data range");
  AG_EXPECT_INVALID((AG::Bspline_volume_oracle<Traits_sc>(img, std::numeric_limits<double>::quiet_NaN())), "iso-value");
  AG::Bspline_volume_options bad;
  bad.smoothing_sigma = -1;
  AG_EXPECT_INVALID((AG::Bspline_volume_oracle<Traits_sc>(img, 0.0, bad)), "smoothing_sigma");
  AG::Volume_image<double, float> flat({{5, 5, 1}}, Eigen::Vector3d::Ones());
  flat(1, 1, 0) = 1;
  AG_EXPECT_INVALID((AG::Bspline_volume_oracle<Traits_sc>(flat, 0.5)), "at least 2 voxels");
  AG_EXPECT_INVALID((AG::Volume_image<double, float>({{5, 0, 3}}, Eigen::Vector3d::Ones())), "dimension 1 is zero");
  AG_EXPECT_INVALID((AG::Volume_image<double, float>({{5, 5, 3}}, Eigen::Vector3d(1, -1, 1))), "spacing 1");
  AG_EXPECT_INVALID((AG::Volume_image<double, float>({{5, 5, 3}}, Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero(),
                                                     Eigen::Matrix3d::Zero())),
                    "singular");
}

// Throughput figure (printed, not asserted: the machine is shared): derivatives at 10^6 points.
TEST(Volume_oracle_options, evaluation_throughput)
{
  const auto img = sample_cube<float>(&sphere_distance, 100, 1.6);
  const AG::Bspline_volume_oracle<Traits_sc> o(img, 0.0);
  Lcg rng(1);
  Traits_sc::Vector<3> x, g;
  Traits_sc::Matrix<3> hm;
  double f, acc = 0;
  const int count = 1000000;
  // CPU time of this thread: the wall clock of a shared machine says little.
  const std::clock_t t0 = std::clock();
  for(int i = 0; i < count; ++i) {
    x << 1.5 * rng(), 1.5 * rng(), 1.5 * rng();
    o.derivatives(x, f, g, hm);
    acc += f + hm(0, 0);
  }
  const double s = double(std::clock() - t0) / CLOCKS_PER_SEC;
  std::cout << "[ figures  ] derivatives: " << count / s / 1e6 << " M evaluations/s (checksum " << acc << ")\n";
  EXPECT_TRUE(std::isfinite(acc));
}

// ------------------------------------------------------------------ file round trips

// INRIMAGE written by CGAL_ImageIO's own writer (_writeImage), plain and gzipped, as float and as
// signed 16-bit words: dims, spacing, origin and values come back exactly (float spacing and
// origin are stored as decimal text with 6 digits in the header, so 1e-6 relative there).
TEST(Volume_io, inr_round_trip_through_cgal_image_io)
{
  for(const char* ext : {".inr", ".inr.gz"}) {
    for(int word = 0; word < 2; ++word) {
      const std::size_t nx = 5, ny = 4, nz = 3;
      _image* im = word == 0 ? _createImage(nx, ny, nz, 1, 0.5, 0.75, 1.25, 4, WK_FLOAT, SGN_SIGNED)
                             : _createImage(nx, ny, nz, 1, 0.5, 0.75, 1.25, 2, WK_FIXED, SGN_SIGNED);
      ASSERT_NE(im, nullptr);
      im->tx = 1.5f;
      im->ty = -2.0f;
      im->tz = 0.25f;
      for(std::size_t i = 0; i < nx * ny * nz; ++i) {
        if(word == 0)
          static_cast<float*>(im->data)[i] = float(i) * 0.5f - 7.0f;
        else
          static_cast<short*>(im->data)[i] = short(int(i) * 3 - 100);
      }
      const std::string path = scratch_dir() + "/round" + std::to_string(word) + ext;
      ASSERT_EQ(_writeImage(im, path.c_str()), 0) << path;
      _freeImage(im);
      const auto img = AG::IO::read_volume_image<double>(path);
      EXPECT_EQ(img.nx(), nx);
      EXPECT_EQ(img.ny(), ny);
      EXPECT_EQ(img.nz(), nz);
      EXPECT_NEAR(img.spacing()[0], 0.5, 1e-6);
      EXPECT_NEAR(img.spacing()[1], 0.75, 1e-6);
      EXPECT_NEAR(img.spacing()[2], 1.25, 1e-6);
      EXPECT_NEAR(img.origin()[0], 1.5, 1e-6);
      EXPECT_NEAR(img.origin()[1], -2.0, 1e-6);
      EXPECT_NEAR(img.origin()[2], 0.25, 1e-6);
      for(std::size_t i = 0; i < nx * ny * nz; ++i)
        ASSERT_EQ(img.values()[i], word == 0 ? float(i) * 0.5f - 7.0f : float(int(i) * 3 - 100)) << path << " " << i;
      EXPECT_EQ(img.source(), path);
      // Voxel (i,j,k) at origin + spacing * (i,j,k): the x-fastest layout of CGAL_ImageIO is kept.
      EXPECT_EQ(img(2, 1, 1), img.values()[2 + nx * (1 + ny * 1)]);
      EXPECT_NEAR(img.voxel_to_world(2, 1, 1)[1], -2.0 + 0.75, 1e-6);
    }
  }
}

#ifdef CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI
// NIfTI written by libnifti's nifti_image_write: int16 with scl_slope / scl_inter, and a world map
// given by (a) an sform with a permutation and flips, (b) a qform only (a rotation, qfac -1),
// (c) neither (pixdim only). Read back: values scaled exactly (slope 0.5, inter 10 are exact in
// binary), spacing, origin and direction to float precision (the header stores float32).
TEST(Volume_io, nifti_round_trip_through_libnifti)
{
  const int nx = 4, ny = 5, nz = 6;
  for(int form = 0; form < 3; ++form) {
    int dims[8] = {3, nx, ny, nz, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, DT_INT16, 1);
    ASSERT_NE(nim, nullptr);
    nim->pixdim[1] = nim->dx = 0.8f;
    nim->pixdim[2] = nim->dy = 1.2f;
    nim->pixdim[3] = nim->dz = 2.0f;
    nim->scl_slope = 0.5f;
    nim->scl_inter = 10.0f;
    for(int i = 0; i < nx * ny * nz; ++i) static_cast<short*>(nim->data)[i] = short(i - 50);
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d o(-10.0, 20.0, 5.5);
    if(form == 0) {
      // World x = -voxel j, world y = voxel k, world z = -voxel i (scaled by the pixdims).
      a(0, 1) = -1.2;
      a(1, 2) = 2.0;
      a(2, 0) = -0.8;
      nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
      nim->qform_code = 0;
      for(int r = 0; r < 4; ++r)
        for(int c = 0; c < 4; ++c) nim->sto_xyz.m[r][c] = 0;
      for(int r = 0; r < 3; ++r) {
        for(int c = 0; c < 3; ++c) nim->sto_xyz.m[r][c] = float(a(r, c));
        nim->sto_xyz.m[r][3] = float(o[r]);
      }
      nim->sto_xyz.m[3][3] = 1;
      nim->sto_ijk = nifti_mat44_inverse(nim->sto_xyz);
    } else if(form == 1) {
      nim->sform_code = 0;
      nim->qform_code = NIFTI_XFORM_ALIGNED_ANAT;
      nim->quatern_b = 0.0f;
      nim->quatern_c = 0.0f;
      nim->quatern_d = float(std::sin(0.3));
      nim->qoffset_x = float(o[0]);
      nim->qoffset_y = float(o[1]);
      nim->qoffset_z = float(o[2]);
      nim->qfac = -1.0f;
      nim->qto_xyz = nifti_quatern_to_mat44(nim->quatern_b, nim->quatern_c, nim->quatern_d, nim->qoffset_x,
                                            nim->qoffset_y, nim->qoffset_z, nim->dx, nim->dy, nim->dz, nim->qfac);
      nim->qto_ijk = nifti_mat44_inverse(nim->qto_xyz);
      for(int r = 0; r < 3; ++r) {
        for(int c = 0; c < 3; ++c) a(r, c) = nim->qto_xyz.m[r][c];
        o[r] = nim->qto_xyz.m[r][3];
      }
    } else {
      nim->sform_code = nim->qform_code = 0;
      a.diagonal() << 0.8, 1.2, 2.0;
      o.setZero();
    }
    const std::string path = scratch_dir() + "/round" + std::to_string(form) + (form == 1 ? ".nii" : ".nii.gz");
    ASSERT_EQ(nifti_set_filenames(nim, path.c_str(), 0, 1), 0);
    nifti_image_write(nim);
    nifti_image_free(nim);

    const auto img = AG::IO::read_volume_image<double>(path);
    ASSERT_EQ(img.nx(), std::size_t(nx));
    ASSERT_EQ(img.ny(), std::size_t(ny));
    ASSERT_EQ(img.nz(), std::size_t(nz));
    for(int i = 0; i < nx * ny * nz; ++i) ASSERT_EQ(img.values()[i], 0.5f * float(i - 50) + 10.0f) << path << " " << i;
    EXPECT_NEAR(img.spacing()[0], 0.8, 1e-6) << path;
    EXPECT_NEAR(img.spacing()[1], 1.2, 1e-6) << path;
    EXPECT_NEAR(img.spacing()[2], 2.0, 1e-6) << path;
    EXPECT_LT((img.voxel_to_world_matrix() - a).cwiseAbs().maxCoeff(), 1e-6) << path;
    EXPECT_LT((img.origin() - o).cwiseAbs().maxCoeff(), 1e-5) << path;
    EXPECT_LT((img.voxel_to_world(Eigen::Vector3d(1, 2, 3)) - (o + a * Eigen::Vector3d(1, 2, 3))).norm(), 1e-5);
    // The direction columns are unit vectors (a rotation for the forms above).
    EXPECT_LT((img.direction().transpose() * img.direction() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(Volume_io, nifti_errors_name_file_and_value)
{
  {
    int dims[8] = {4, 3, 3, 3, 2, 1, 1, 1}; // a time series of 2 volumes
    nifti_image* nim = nifti_make_new_nim(dims, DT_FLOAT32, 1);
    const std::string path = scratch_dir() + "/series.nii";
    nifti_set_filenames(nim, path.c_str(), 0, 1);
    nifti_image_write(nim);
    nifti_image_free(nim);
    AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(path), "series.nii");
    AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(path), "dimension 4 has size 2");
  }
  {
    int dims[8] = {3, 3, 3, 3, 1, 1, 1, 1};
    nifti_image* nim = nifti_make_new_nim(dims, DT_COMPLEX64, 1);
    const std::string path = scratch_dir() + "/complex.nii.gz";
    nifti_set_filenames(nim, path.c_str(), 0, 1);
    nifti_image_write(nim);
    nifti_image_free(nim);
    AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(path), "unsupported voxel type COMPLEX64");
  }
  {
    int dims[8] = {2, 6, 6, 1, 1, 1, 1, 1}; // a 2D slice
    nifti_image* nim = nifti_make_new_nim(dims, DT_UINT8, 1);
    const std::string path = scratch_dir() + "/slice.nii";
    nifti_set_filenames(nim, path.c_str(), 0, 1);
    nifti_image_write(nim);
    nifti_image_free(nim);
    AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(path), "not a 3D image");
  }
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch_dir() + "/missing.nii.gz"), "missing.nii.gz");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch_dir() + "/missing.nii.gz"), "cannot open");
  const std::string junk = scratch_dir() + "/junk.nii";
  std::ofstream(junk) << "this is not a NIfTI file";
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(junk), "libnifti cannot read");
}
#endif

TEST(Volume_io, errors_name_file_and_value)
{
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch_dir() + "/missing.inr"), "missing.inr");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch_dir() + "/missing.inr"), "cannot open");
  const std::string txt = scratch_dir() + "/volume.txt";
  std::ofstream(txt) << "1 2 3";
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(txt), "volume.txt");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(txt), "unknown extension");
  const std::string junk = scratch_dir() + "/junk.inr";
  std::ofstream(junk) << "not an inrimage header at all";
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(junk), "cannot read");
  // A 2D INRIMAGE (one plane) is not a volume.
  _image* im = _createImage(6, 5, 1, 1, 1.0, 1.0, 1.0, 1, WK_FIXED, SGN_UNSIGNED);
  const std::string flat = scratch_dir() + "/flat.inr";
  ASSERT_EQ(_writeImage(im, flat.c_str()), 0);
  _freeImage(im);
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(flat), "not a 3D image: dimensions 6 x 5 x 1");
  // Vector-valued voxels are refused.
  im = _createImage(3, 3, 3, 2, 1.0, 1.0, 1.0, 4, WK_FLOAT, SGN_SIGNED);
  const std::string vec = scratch_dir() + "/vector.inr";
  ASSERT_EQ(_writeImage(im, vec.c_str()), 0);
  _freeImage(im);
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(vec), "2 components per voxel");
}

// ------------------------------------------------------------------ real data

// Folder of the data fetched by scripts/fetch_data.sh: $AG_REAL_DATA_DIR, else the CMake definition
// AG_REAL_DATA_DIR if the build sets one, else <source>/data/cache.
std::string real_data_dir()
{
  if(const char* env = std::getenv("AG_REAL_DATA_DIR"))
    if(*env) return env;
#ifdef AG_REAL_DATA_DIR
  return AG_REAL_DATA_DIR;
#else
  return std::string(AG_SOURCE_DIR) + "/data/cache";
#endif
}

bool file_exists(const std::string& p)
{
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

#define AG_REQUIRE_REAL_DATA(path)                                                                        \
  if(!file_exists(path))                                                                                  \
  FAIL() << (path) << " not found: run scripts/fetch_data.sh (or set AG_REAL_DATA_DIR to the folder that " \
            "holds images/ and templates/)"

// The interpolating oracle of a real scan reproduces its voxels (a sample of 2000 voxels; the
// coefficients are double, the data float: 1e-9 of the value range).
template <class Image, class Oracle>
void expect_reproduces_voxels(const Image& img, const Oracle& o)
{
  const auto range = img.value_range();
  const double scale = double(range.second) - double(range.first);
  Lcg rng(17);
  double worst = 0;
  for(int s = 0; s < 2000; ++s) {
    const std::size_t i = std::size_t((rng() + 1) * 0.5 * (img.nx() - 1) + 0.5);
    const std::size_t j = std::size_t((rng() + 1) * 0.5 * (img.ny() - 1) + 0.5);
    const std::size_t k = std::size_t((rng() + 1) * 0.5 * (img.nz() - 1) + 0.5);
    worst = std::max(worst, std::abs(value_at(o, img.voxel_to_world(i, j, k)) - double(img(i, j, k))));
  }
  EXPECT_LT(worst, 1e-9 * scale);
}

// CGAL's skull_2.9.inr (libcgal-demo 5.5.1): its INRIMAGE header says XDIM=YDIM=ZDIM=64, TYPE=float,
// VX=VY=3.943050, VZ=3.650790 (decimal text: 1e-6), no TX (origin 0). The iso-value 2.9 of its
// name must lie inside the data range; the oracle reproduces the voxels.
TEST(Volume_real_data, skull_inr_loads_and_reconstructs)
{
  const std::string path = real_data_dir() + "/images/skull_2.9.inr";
  AG_REQUIRE_REAL_DATA(path);
  const auto img = AG::IO::read_volume_image<double>(path);
  std::cout << "[ figures  ] skull: " << img.nx() << " x " << img.ny() << " x " << img.nz() << ", spacing "
            << img.spacing().transpose() << ", origin " << img.origin().transpose() << ", range ["
            << img.value_range().first << ", " << img.value_range().second << "]\n";
  EXPECT_EQ(img.nx(), 64u);
  EXPECT_EQ(img.ny(), 64u);
  EXPECT_EQ(img.nz(), 64u);
  EXPECT_NEAR(img.spacing()[0], 3.943050, 1e-6);
  EXPECT_NEAR(img.spacing()[1], 3.943050, 1e-6);
  EXPECT_NEAR(img.spacing()[2], 3.650790, 1e-6);
  EXPECT_EQ(img.origin(), Eigen::Vector3d::Zero());
  EXPECT_LT(img.value_range().first, 2.9);
  EXPECT_GT(img.value_range().second, 2.9);
  const AG::Bspline_volume_oracle<Traits_sc> o(img, 2.9);
  expect_reproduces_voxels(img, o);
  // The box of voxel centres: 63 spacings along each axis.
  EXPECT_NEAR(o.bounding_box().second[0], 63 * 3.943050, 1e-4);
  EXPECT_NEAR(o.bounding_box().second[2], 63 * 3.650790, 1e-4);
}

// CGAL's liver.inr.gz: the gzipped path of CGAL_ImageIO (zlib). Header: 438 x 353 x 165, unsigned
// 8-bit, VX=VY=0.617188, VZ=1.33333.
TEST(Volume_real_data, liver_inr_gz_loads)
{
  const std::string path = real_data_dir() + "/images/liver.inr.gz";
  AG_REQUIRE_REAL_DATA(path);
#ifdef CGAL_USE_ZLIB
  const auto img = AG::IO::read_volume_image<double>(path);
  EXPECT_EQ(img.nx(), 438u);
  EXPECT_EQ(img.ny(), 353u);
  EXPECT_EQ(img.nz(), 165u);
  EXPECT_NEAR(img.spacing()[0], 0.617188, 1e-6);
  EXPECT_NEAR(img.spacing()[2], 1.33333, 1e-6);
  EXPECT_GE(img.value_range().first, 0.0f);
  EXPECT_LE(img.value_range().second, 255.0f);
  EXPECT_GT(img.value_range().second, img.value_range().first);
#else
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(path), "zlib");
#endif
}

#ifdef CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI
// mricron's ch2bet.nii.gz (the skull-stripped MNI "colin27" brain): NIfTI-1 header dim 181 x 217 x
// 181, uint8, pixdim 1 mm, sform (code 4, MNI) a translation to (-90, -125, -71), scl_slope 1.
TEST(Volume_real_data, brain_nifti_loads_and_reconstructs)
{
  const std::string path = real_data_dir() + "/templates/ch2bet.nii.gz";
  AG_REQUIRE_REAL_DATA(path);
  const auto img = AG::IO::read_volume_image<double>(path);
  std::cout << "[ figures  ] brain: " << img.nx() << " x " << img.ny() << " x " << img.nz() << ", spacing "
            << img.spacing().transpose() << ", origin " << img.origin().transpose() << ", range ["
            << img.value_range().first << ", " << img.value_range().second << "]\n";
  EXPECT_EQ(img.nx(), 181u);
  EXPECT_EQ(img.ny(), 217u);
  EXPECT_EQ(img.nz(), 181u);
  EXPECT_EQ(img.spacing(), Eigen::Vector3d::Ones());
  EXPECT_EQ(img.origin(), Eigen::Vector3d(-90, -125, -71));
  EXPECT_EQ(img.direction(), Eigen::Matrix3d::Identity());
  EXPECT_EQ(img.value_range().first, 0.0f);
  EXPECT_GT(img.value_range().second, 100.0f);
  const std::clock_t t0 = std::clock();
  const AG::Bspline_volume_oracle<Traits_sc> o(img, 0.5 * img.value_range().second);
  std::cout << "[ figures  ] brain: spline of " << img.size() << " voxels in "
            << double(std::clock() - t0) / CLOCKS_PER_SEC << " s CPU, "
            << o.memory_bytes() / 1e6 << " MB\n";
  expect_reproduces_voxels(img, o);
  // Outside the brain (a corner of the box) the image is 0, below any positive iso.
  EXPECT_LT(value_at(o, img.voxel_to_world(0, 0, 0)), CGAL::to_double(o.iso_value()));
}
#endif

} // namespace
