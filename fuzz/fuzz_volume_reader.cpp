// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// libFuzzer harness: IO::read_volume_image on arbitrary bytes written to a file in /dev/shm (the
// readers of libnifti and CGAL_ImageIO take file names). The first byte picks the format: INRIMAGE,
// gzipped INRIMAGE, NIfTI, gzipped NIfTI, or Analyze (the second byte then splits the rest into
// the .hdr and the .img). Invalid_input and Resource_limit are the expected outcomes of bad input.

#include <CGAL/Anisotropic_geodesic/IO/read_volume_image.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

std::string scratch_base()
{
  const char* shm = "/dev/shm";
  const std::string dir = (access(shm, W_OK) == 0 ? std::string(shm) : std::string("/tmp"));
  return dir + "/ag_fuzz_volume_" + std::to_string(getpid());
}

void write(const std::string& path, const std::uint8_t* data, std::size_t size)
{
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), std::streamsize(size));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace AG = CGAL::Anisotropic_geodesic;
  if(size < 2) return 0;
  static const bool limited = (AG::set_memory_limit(std::uint64_t(256) << 20), AG::set_work_limit(1e8), true);
  (void)limited;
  static const std::string base = scratch_base();
  static const char* ext[5] = {".inr", ".inr.gz", ".nii", ".nii.gz", ".hdr"};
  const int kind = data[0] % 5;
  std::string path = base + ext[kind];
  if(kind == 4) {
    const std::size_t split = std::min<std::size_t>(size - 2, std::size_t(data[1]) * 4);
    write(base + ".hdr", data + 2, split);
    write(base + ".img", data + 2 + split, size - 2 - split);
  } else {
    write(path, data + 1, size - 1);
  }
  try {
    const auto image = AG::IO::read_volume_image<double>(path);
    (void)image;
  } catch(const AG::Invalid_input&) {
  } catch(const AG::Resource_limit&) {
  }
  return 0;
}
