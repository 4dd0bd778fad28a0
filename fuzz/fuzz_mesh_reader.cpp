// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// libFuzzer harness: IO::read_triangle_mesh on arbitrary bytes. The first byte picks the format
// (OFF, OBJ, PLY); the rest is the file. Invalid_input and Resource_limit are the expected
// outcomes of bad input; anything else (a crash, a sanitizer report, another exception) is a bug.

#include <CGAL/Anisotropic_geodesic/IO/read_triangle_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace AG = CGAL::Anisotropic_geodesic;
  if(size < 1) return 0;
  static const bool limited = (AG::set_memory_limit(std::uint64_t(256) << 20), true);
  (void)limited;
  static const char* names[3] = {"fuzz.off", "fuzz.obj", "fuzz.ply"};
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  CGAL::Surface_mesh<CGAL::Epick::Point_3> mesh;
  try {
    AG::internal::read_triangle_mesh_from_bytes(bytes, names[data[0] % 3], mesh);
  } catch(const AG::Invalid_input&) {
  } catch(const AG::Resource_limit&) {
  }
  return 0;
}
