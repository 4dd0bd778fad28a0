// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Rotated constant tensors shared by the grid tests (solver, Selling update, discretization), so that
// their closed forms use one convention.

#ifndef AG_TEST_TENSORS_H
#define AG_TEST_TENSORS_H

#include <Eigen/Core>

#include <cmath>

namespace ag_test {

// R(deg) diag(l1, l2) R(deg)^T
inline Eigen::Matrix2d rotated_2(double deg, double l1, double l2)
{
  const double t = deg * 3.14159265358979323846 / 180;
  Eigen::Matrix2d r;
  r << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return r * Eigen::Vector2d(l1, l2).asDiagonal() * r.transpose();
}

// Rx(20 deg) Rz(30 deg) diag(l1, l2, l3) (.)^T, the convention of the JSON's space_constant_3d.
inline Eigen::Matrix3d rotated_3(double l1, double l2, double l3)
{
  const double a = 20 * 3.14159265358979323846 / 180, b = 30 * 3.14159265358979323846 / 180;
  Eigen::Matrix3d rx, rz;
  rx << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  rz << std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b), 0, 0, 0, 1;
  const Eigen::Matrix3d r = rx * rz;
  return r * Eigen::Vector3d(l1, l2, l3).asDiagonal() * r.transpose();
}

} // namespace ag_test

#endif // AG_TEST_TENSORS_H
