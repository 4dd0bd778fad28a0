// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_IO_INTERNAL_VOLUME_FILE_CHECKS_H
#define CGAL_ANISOTROPIC_GEODESIC_IO_INTERNAL_VOLUME_FILE_CHECKS_H

// Checks of volume files made before any reader allocates: the header's sizes against the bytes
// the file really holds (after decompression for .gz, whose stream must also be complete and its
// checksum right), so that a truncated file is an error naming the file and the field instead of
// voxels read as zeros, and a header announcing 10^12 voxels is refused before the allocation.
// INRIMAGE and Analyze headers are parsed here (CGAL_ImageIO allocates and reads in one call);
// NIfTI's header comes from libnifti's header-only read.

#include <CGAL/Anisotropic_geodesic/Errors.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>

#if defined(CGAL_USE_ZLIB) || defined(CGAL_ANISOTROPIC_GEODESIC_USE_NIFTI)
#define CGAL_ANISOTROPIC_GEODESIC_HAVE_ZLIB 1
#include <zlib.h>
#endif

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

[[noreturn]] inline void volume_file_error(const std::string& path, const std::string& what)
{
  throw Invalid_input("read_volume_image('" + path + "'): " + what);
}

inline bool ends_with_ci(const std::string& s, const std::string& suffix)
{
  if(s.size() < suffix.size()) return false;
  for(std::size_t i = 0; i < suffix.size(); ++i)
    if(std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) !=
       std::tolower(static_cast<unsigned char>(suffix[i])))
      return false;
  return true;
}

// The first `max_bytes` bytes of the file (fewer if it is shorter), decompressed when it is a
// gzip stream. `total` receives the whole (decompressed) length; a .gz stream that is cut short or
// corrupt is an error, so that callers can trust `total`.
inline std::vector<unsigned char> read_volume_file_prefix(const std::string& path, std::size_t max_bytes,
                                                          std::uint64_t& total)
{
  std::vector<unsigned char> head;
  total = 0;
  // Through zlib whenever it is there: gzread() reads plain files as they are, and CGAL_ImageIO
  // writes (and reads) gzip streams whatever the extension (its .inr files are compressed).
#ifdef CGAL_ANISOTROPIC_GEODESIC_HAVE_ZLIB
  const bool through_zlib = true;
#else
  const bool through_zlib = false;
#endif
  if(through_zlib || ends_with_ci(path, ".gz")) {
#ifdef CGAL_ANISOTROPIC_GEODESIC_HAVE_ZLIB
    gzFile f = gzopen(path.c_str(), "rb");
    if(f == nullptr) volume_file_error(path, "cannot open the file");
    std::vector<unsigned char> buffer(1 << 16);
    for(;;) {
      const int got = gzread(f, buffer.data(), unsigned(buffer.size()));
      if(got < 0) break;
      if(got == 0) break;
      if(head.size() < max_bytes)
        head.insert(head.end(), buffer.begin(),
                    buffer.begin() + std::ptrdiff_t(std::min<std::size_t>(std::size_t(got), max_bytes - head.size())));
      total += std::uint64_t(got);
    }
    int err = Z_OK;
    const char* msg = gzerror(f, &err);
    const std::string text = msg != nullptr ? msg : "";
    gzclose(f);
    if(err != Z_OK && err != Z_STREAM_END) {
      std::ostringstream s;
      s << "the gzip stream is incomplete or corrupt after " << total << " decompressed bytes (zlib: " << text << ")";
      volume_file_error(path, s.str());
    }
#else
    (void)max_bytes;
    volume_file_error(path, "compressed files need zlib (neither CGAL_USE_ZLIB nor NIfTI support is compiled in)");
#endif
  } else {
    std::ifstream in(path, std::ios::binary);
    if(!in) volume_file_error(path, "cannot open the file");
    head.resize(max_bytes);
    in.read(reinterpret_cast<char*>(head.data()), std::streamsize(max_bytes));
    head.resize(std::size_t(in.gcount()));
    in.clear();
    in.seekg(0, std::ios::end);
    const std::streamoff end = in.tellg();
    total = end > 0 ? std::uint64_t(end) : 0;
  }
  return head;
}

// product of the sizes in bytes, in double so that no header can overflow it.
inline void check_volume_data_present(const std::string& path, const std::string& data_file,
                                      const std::array<double, 4>& dims, double bytes_per_voxel,
                                      double offset, std::uint64_t present, const std::string& fields)
{
  const double voxels = dims[0] * dims[1] * dims[2] * dims[3];
  const double needed = offset + voxels * bytes_per_voxel;
  if(double(present) < needed) {
    std::ostringstream s;
    s.precision(15);
    s << "truncated: " << fields << " announce " << voxels << " voxels of " << bytes_per_voxel << " bytes";
    if(offset > 0) s << " after " << offset << " header bytes";
    s << " (" << needed << " bytes), but " << data_file << " holds " << present << " bytes";
    volume_file_error(path, s.str());
  }
  // Decoding makes the raw copy and the converted image: both must fit the memory limit.
  check_memory_estimate("read_volume_image('" + path + "')", voxels * (bytes_per_voxel + 16));
}

// INRIMAGE-4: a text header of a multiple of 256 bytes "#INRIMAGE-4#{\nXDIM=..\n...##}\n", then the data.
inline void check_inrimage_file(const std::string& path)
{
  std::uint64_t total = 0;
  const std::vector<unsigned char> head = read_volume_file_prefix(path, 1 << 16, total);
  const std::string text(head.begin(), head.end());
  if(text.compare(0, 12, "#INRIMAGE-4#") != 0) volume_file_error(path, "not an INRIMAGE-4 file (no '#INRIMAGE-4#' at the start)");
  const std::size_t end = text.find("##}");
  if(end == std::string::npos) volume_file_error(path, "the INRIMAGE header has no end mark '##}' in its first 64 KiB");
  const std::size_t header_bytes = ((end + 4 + 255) / 256) * 256;
  std::array<double, 4> dims{{0, 0, 1, 1}};
  double bits = 0;
  bool is_float = false;
  std::istringstream lines(text.substr(0, end));
  std::string line;
  auto value_of = [&](const std::string& key, double& out) {
    if(line.compare(0, key.size() + 1, key + "=") != 0) return;
    const std::string v = line.substr(key.size() + 1);
    char* e = nullptr;
    const double x = std::strtod(v.c_str(), &e);
    if(e == v.c_str() || !std::isfinite(x) || x < 0 || x != std::floor(x))
      volume_file_error(path, "INRIMAGE header field " + key + " = '" + v + "' is not a non-negative integer");
    out = x;
  };
  double pixsize = 0;
  while(std::getline(lines, line)) {
    value_of("XDIM", dims[0]);
    value_of("YDIM", dims[1]);
    value_of("ZDIM", dims[2]);
    value_of("VDIM", dims[3]);
    value_of("PIXSIZE", pixsize);
    if(line.compare(0, 5, "TYPE=") == 0) is_float = line.find("float") != std::string::npos;
  }
  bits = pixsize > 0 ? pixsize : (is_float ? 32 : 8);
  if(bits != 8 && bits != 16 && bits != 32 && bits != 64)
    volume_file_error(path, "INRIMAGE header field PIXSIZE = " + std::to_string(int(bits)) + " bits is not 8, 16, 32 or 64");
  check_volume_data_present(path, "the file", dims, bits / 8, double(header_bytes), total, "XDIM, YDIM, ZDIM and VDIM");
}

// Analyze 7.5: a 348-byte binary header (.hdr) and the raw data (.img), either gzipped.
inline void check_analyze_files(const std::string& path)
{
  std::string base = path, gz;
  if(ends_with_ci(base, ".gz")) {
    gz = ".gz";
    base.resize(base.size() - 3);
  }
  const std::string stem = base.substr(0, base.size() - 4);
  const std::string hdr = stem + ".hdr" + gz, img = stem + ".img" + gz;
  std::uint64_t header_total = 0;
  const std::vector<unsigned char> h = read_volume_file_prefix(hdr, 348, header_total);
  if(h.size() < 348) {
    std::ostringstream s;
    s << "the Analyze header " << hdr << " holds " << h.size() << " bytes, fewer than the 348 of its format";
    volume_file_error(path, s.str());
  }
  std::int32_t sizeof_hdr;
  std::memcpy(&sizeof_hdr, h.data(), 4);
  const bool swap = sizeof_hdr != 348;
  auto swap32 = [](std::uint32_t v) {
    return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
  };
  if(swap && std::int32_t(swap32(std::uint32_t(sizeof_hdr))) != 348)
    volume_file_error(path, "the Analyze header field sizeof_hdr is " + std::to_string(sizeof_hdr) + ", not 348");
  auto i16 = [&](std::size_t at) {
    std::uint16_t v;
    std::memcpy(&v, h.data() + at, 2);
    if(swap) v = std::uint16_t((v >> 8) | (v << 8));
    return double(std::int16_t(v));
  };
  // CGAL 5.5's Analyze reader copies the history fields with sprintf into buffers sized for them:
  // `orient` gets 2 characters (a value of -121 overflowed the heap, found by fuzz_volume_reader),
  // and the strings are read with strlen (a header without a NUL after them is read past its end).
  if(std::find(h.begin() + 303, h.begin() + 348, static_cast<unsigned char>(0)) == h.begin() + 348)
    volume_file_error(path, "the Analyze header's text fields (descrip ... exp_time) are not terminated by a NUL byte");
  const int orient = static_cast<signed char>(h[252]);
  if(orient < -9 || orient > 99)
    volume_file_error(path, "the Analyze header field orient = " + std::to_string(orient) + " is not an orientation (0 to 5)");
  std::array<double, 4> dims{{i16(42), i16(44), i16(46), 1}};
  const double ndim = i16(40);
  if(ndim >= 4 && i16(48) > 1) dims[3] = i16(48);
  const double bitpix = i16(72);
  for(int k = 0; k < 3; ++k)
    if(dims[std::size_t(k)] < 1)
      volume_file_error(path, "the Analyze header field dim[" + std::to_string(k + 1) + "] = " +
                                  std::to_string(int(dims[std::size_t(k)])) + " is not positive");
  if(bitpix != 8 && bitpix != 16 && bitpix != 32 && bitpix != 64)
    volume_file_error(path, "the Analyze header field bitpix = " + std::to_string(int(bitpix)) + " is not 8, 16, 32 or 64");
  // CGAL_ImageIO takes the data from the .img next to the header, gzipped or not.
  std::string data = img;
  if(!std::ifstream(data, std::ios::binary)) data = stem + (gz.empty() ? ".img.gz" : ".img");
  std::uint64_t data_total = 0;
  (void)read_volume_file_prefix(data, 0, data_total);
  check_volume_data_present(path, data, dims, bitpix / 8, 0, data_total, "dim[1..4]");
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_IO_INTERNAL_VOLUME_FILE_CHECKS_H
