// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The readers check everything they read: IO::read_triangle_mesh (OFF, OBJ, PLY read as a
// checked polygon soup) and IO::read_volume_image (INRIMAGE, Analyze, NIfTI, plain and gzipped:
// sizes against the data present before allocating, complete gzip streams, values that fit the
// voxel type), and the memory limit of Resource_limits.h. The references are the files written
// here byte by byte: their counts, coordinates and voxel values are known exactly.

#include "test_support.h"

#include <CGAL/Anisotropic_geodesic/IO/read_triangle_mesh.h>
#include <CGAL/Anisotropic_geodesic/IO/read_volume_image.h>
#include <CGAL/Anisotropic_geodesic/Resource_limits.h>
#include <CGAL/Anisotropic_geodesic/Anisotropic_geodesic_traits.h>
#include <CGAL/Anisotropic_geodesic/Discretization/Regular_grid.h>
#include <CGAL/Anisotropic_geodesic/Signature/match_shape_clusters.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace AG = CGAL::Anisotropic_geodesic;
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Mesh;

namespace {

std::string scratch(const std::string& file)
{
  static const std::string dir = [] {
    char tmpl[] = "/tmp/ag_test_readers_XXXXXX";
    const char* d = mkdtemp(tmpl);
    return std::string(d ? d : "/tmp");
  }();
  return dir + "/" + file;
}

std::string write_file(const std::string& name, const std::string& bytes)
{
  const std::string path = scratch(name);
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  return path;
}

std::string gzip(const std::string& bytes)
{
  const std::string tmp = scratch("gzip.tmp");
  gzFile f = gzopen(tmp.c_str(), "wb");
  gzwrite(f, bytes.data(), unsigned(bytes.size()));
  gzclose(f);
  std::ifstream in(tmp, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Mesh read_mesh(const std::string& name, const std::string& text)
{
  Mesh m;
  AG::IO::read_triangle_mesh(write_file(name, text), m);
  return m;
}

const std::string tetrahedron_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const std::string tetrahedron_obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

std::string ply_header(const std::string& format, int nv, int nf, const std::string& list = "uchar int")
{
  return "ply\nformat " + format + " 1.0\ncomment written by test_readers\nelement vertex " + std::to_string(nv) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(nf) +
         "\nproperty list " + list + " vertex_indices\nend_header\n";
}

template <class T>
void put(std::string& s, T v, bool big_endian)
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if(big_endian) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

std::string binary_tetrahedron_ply(bool big_endian)
{
  std::string s = ply_header(big_endian ? "binary_big_endian" : "binary_little_endian", 4, 4);
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for(const auto& q : p)
    for(float c : q) put(s, c, big_endian);
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for(const auto& t : f) {
    s.push_back(char(3));
    for(int i : t) put(s, std::int32_t(i), big_endian);
  }
  return s;
}

} // namespace

// ------------------------------------------------------------------ meshes

TEST(Mesh_reader, valid_tetrahedra_in_every_format_give_the_same_mesh)
{
  const std::vector<std::pair<std::string, std::string>> files = {
      {"tet.off", tetrahedron_off},
      {"tet.obj", tetrahedron_obj},
      {"tet_ascii.ply", ply_header("ascii", 4, 4) + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"tet_le.ply", binary_tetrahedron_ply(false)},
      {"tet_be.ply", binary_tetrahedron_ply(true)}};
  for(const auto& f : files) {
    SCOPED_TRACE(f.first);
    const Mesh m = read_mesh(f.first, f.second);
    EXPECT_EQ(m.number_of_vertices(), 4u);
    EXPECT_EQ(m.number_of_faces(), 4u);
    EXPECT_TRUE(CGAL::is_closed(m));
    // Vertex i of the file is vertex i of the mesh, at the coordinates written.
    EXPECT_EQ(m.point(Mesh::Vertex_index(1)), CGAL::Epick::Point_3(1, 0, 0));
    EXPECT_EQ(m.point(Mesh::Vertex_index(3)), CGAL::Epick::Point_3(0, 0, 1));
  }
  // OBJ's negative indices count from the end; texture and normal indices are skipped.
  const Mesh m = read_mesh("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf -3/1/1 -2/2/1 -1//1\n");
  EXPECT_EQ(m.number_of_faces(), 1u);
}

TEST(Mesh_reader, bad_indices_are_errors_naming_the_file_line_and_index)
{
  // CGAL 5.5's reader took OBJ's 0 as "one past the last vertex" and crashed in Euler::add_face.
  AG_EXPECT_INVALID(read_mesh("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "zero.obj'): line 4: vertex index 0 is invalid");
  AG_EXPECT_INVALID(read_mesh("past.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "line 4: vertex index 4 is out of range (3 vertices");
  AG_EXPECT_INVALID(read_mesh("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"), "vertex index -4 is out of range");
  AG_EXPECT_INVALID(read_mesh("past.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), "line 6: vertex index 3 is out of range");
  AG_EXPECT_INVALID(read_mesh("past.ply", ply_header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                    "element face 0: vertex index 3 is out of range (3 vertices");
  AG_EXPECT_INVALID(read_mesh("neg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n"), "vertex index -1 is out of range");
}

TEST(Mesh_reader, counts_are_checked_against_the_bytes_present_before_allocating)
{
  // 10^9 vertices announced in a file of 20 bytes: refused, nothing allocated.
  AG_EXPECT_INVALID(read_mesh("huge.off", "OFF\n1000000000 1 0\n0 0 0\n"), "truncated: the header announces 1000000000 vertices");
  AG_EXPECT_INVALID(read_mesh("huge.ply", ply_header("ascii", 2000000000, 1) + "0 0 0\n"),
                    "truncated: the header announces 2000000000 items of element vertex");
  // A binary list of size -1 (an int) was resized to 2^64 - 1 by CGAL's reader.
  std::string s = ply_header("binary_little_endian", 3, 1, "int int");
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(s, c, false);
  put(s, std::int32_t(-1), false);
  AG_EXPECT_INVALID(read_mesh("negative_list.ply", s), "list vertex_indices announces -1 items");
  AG_EXPECT_INVALID(read_mesh("short.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n"), "truncated");
  AG_EXPECT_INVALID(read_mesh("short.ply", binary_tetrahedron_ply(false).substr(0, 200)), "truncated");
}

TEST(Mesh_reader, values_and_structure_are_checked)
{
  AG_EXPECT_INVALID(read_mesh("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"), "line 4: coordinate x = nan is not finite");
  AG_EXPECT_INVALID(read_mesh("inf.obj", "v 0 0 0\nv 1 1e999 0\nv 0 1 0\nf 1 2 3\n"), "line 2: coordinate y = 1e999 is not finite");
  AG_EXPECT_INVALID(read_mesh("word.obj", "v 0 zero 0\n"), "coordinate y = 'zero' is not a number");
  AG_EXPECT_INVALID(read_mesh("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), "face 0 has 4 vertices");
  AG_EXPECT_INVALID(read_mesh("empty.obj", "# nothing\n"), "the mesh has no vertex");
  AG_EXPECT_INVALID(read_mesh("noface.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), "the mesh has no face");
  AG_EXPECT_INVALID(read_mesh("bin.off", "OFF BINARY\n"), "binary OFF is not supported");
  AG_EXPECT_INVALID(read_mesh("mesh.stl", "solid x\n"), "unknown extension");
  Mesh m;
  AG_EXPECT_INVALID(AG::IO::read_triangle_mesh(scratch("missing.off"), m), "missing.off'): cannot open the file");
  AG_EXPECT_INVALID(read_mesh("bad.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"),
                    "line 4: expected 'property TYPE NAME'");
  AG_EXPECT_INVALID(read_mesh("nofmt.ply", "ply\nelement vertex 0\nend_header\n"), "no 'format' line");
}

// ------------------------------------------------------------------ volumes

namespace {

// A NIfTI-1 single file (.nii): 348-byte header, 4 bytes of extension flag, float32 voxels 0, 1, 2, ...
std::string nifti_bytes(int nx, int ny, int nz, float slope = 0, std::size_t voxels_written = std::size_t(-1))
{
  std::string h(348, '\0');
  auto at = [&](std::size_t off, auto v) { std::memcpy(&h[off], &v, sizeof v); };
  at(0, std::int32_t(348));
  const std::int16_t dim[8] = {3, std::int16_t(nx), std::int16_t(ny), std::int16_t(nz), 1, 1, 1, 1};
  std::memcpy(&h[40], dim, sizeof dim);
  at(70, std::int16_t(16));  // DT_FLOAT32
  at(72, std::int16_t(32));
  for(int k = 0; k < 8; ++k) at(76 + 4 * std::size_t(k), 1.0f);
  at(108, 352.0f);
  at(112, slope);
  std::memcpy(&h[344], "n+1", 4);
  h.append(4, '\0');
  const std::size_t n = std::min<std::size_t>(std::size_t(nx) * std::size_t(ny) * std::size_t(nz), voxels_written);
  for(std::size_t i = 0; i < n; ++i) put(h, float(i), false);
  return h;
}

std::string inrimage_bytes(int nx, int ny, int nz, std::size_t voxels_written = std::size_t(-1))
{
  std::string h = "#INRIMAGE-4#{\nXDIM=" + std::to_string(nx) + "\nYDIM=" + std::to_string(ny) + "\nZDIM=" +
                  std::to_string(nz) + "\nVDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\nVX=1\nVY=1\nVZ=1\n";
  h.append(256 - h.size() - 4, '\n');
  h += "##}\n";
  const std::size_t n = std::min<std::size_t>(std::size_t(nx) * std::size_t(ny) * std::size_t(nz), voxels_written);
  for(std::size_t i = 0; i < n; ++i) put(h, float(i), false);
  return h;
}

} // namespace

TEST(Volume_reader, complete_files_read_every_voxel)
{
  for(const auto& f : {std::make_pair(std::string("v.nii"), nifti_bytes(4, 3, 2)),
                       std::make_pair(std::string("v.nii.gz"), gzip(nifti_bytes(4, 3, 2))),
                       std::make_pair(std::string("v.inr"), inrimage_bytes(4, 3, 2)),
                       std::make_pair(std::string("v.inr.gz"), gzip(inrimage_bytes(4, 3, 2))),
                       // CGAL_ImageIO writes gzip streams under a plain .inr name too, and reads them.
                       std::make_pair(std::string("gzipped.inr"), gzip(inrimage_bytes(4, 3, 2)))}) {
    SCOPED_TRACE(f.first);
    const auto img = AG::IO::read_volume_image<double>(write_file(f.first, f.second));
    ASSERT_EQ(img.size(), 24u);
    for(std::size_t i = 0; i < img.size(); ++i) EXPECT_EQ(img.values()[i], float(i));
  }
}

TEST(Volume_reader, truncated_files_and_streams_are_errors)
{
  // libnifti read a cut file as complete (the missing voxels zero); CGAL_ImageIO did likewise for gz.
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("cut.nii", nifti_bytes(4, 3, 2, 0, 20))),
                    "cut.nii'): truncated: dim[1..7] and vox_offset announce 24 voxels of 4 bytes after 352 header bytes (448 bytes), but the file holds 432 bytes");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("cut_data.nii.gz", gzip(nifti_bytes(4, 3, 2, 0, 20)))),
                    "but the file holds 432 bytes");
  const std::string gz = gzip(nifti_bytes(4, 3, 2));
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("cut_stream.nii.gz", gz.substr(0, gz.size() - 12))),
                    "cut_stream.nii.gz'): the gzip stream is incomplete or corrupt");
  std::string bad_crc = gz;
  bad_crc[bad_crc.size() - 6] = char(bad_crc[bad_crc.size() - 6] ^ 0x55);  // the CRC-32 of the trailer
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("bad_crc.nii.gz", bad_crc)), "incomplete or corrupt");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("cut.inr", inrimage_bytes(4, 3, 2, 23))),
                    "cut.inr'): truncated: XDIM, YDIM, ZDIM and VDIM announce 24 voxels");
  const std::string igz = gzip(inrimage_bytes(4, 3, 2));
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("cut.inr.gz", igz.substr(0, igz.size() - 9))),
                    "incomplete or corrupt");
  // Analyze: a header of 4 x 3 x 2 floats and an .img of 10 voxels.
  std::string hdr(348, '\0');
  const std::int32_t size = 348;
  std::memcpy(&hdr[0], &size, 4);
  const std::int16_t dim[8] = {4, 4, 3, 2, 1, 0, 0, 0};
  std::memcpy(&hdr[40], dim, sizeof dim);
  const std::int16_t type = 16, bits = 32;
  std::memcpy(&hdr[70], &type, 2);
  std::memcpy(&hdr[72], &bits, 2);
  write_file("an.hdr", hdr);
  write_file("an.img", std::string(40, '\0'));
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch("an.hdr")), "an.img holds 40 bytes");
  // Found by fuzz_volume_reader: orient = -121 overflowed CGAL 5.5's 2-character buffer for it.
  std::string bad_orient = hdr;
  bad_orient[252] = char(0x87);
  write_file("orient.hdr", bad_orient);
  write_file("orient.img", std::string(96, '\0'));
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch("orient.hdr")), "the Analyze header field orient = -121");
  std::string unterminated = hdr;
  std::fill(unterminated.begin() + 148, unterminated.end(), 'x');
  write_file("text.hdr", unterminated);
  write_file("text.img", std::string(96, '\0'));
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch("text.hdr")), "not terminated by a NUL byte");
  write_file("short.hdr", hdr.substr(0, 100));
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(scratch("short.hdr")), "fewer than the 348 of its format");
}

TEST(Volume_reader, header_sizes_are_refused_before_allocating)
{
  // 3 * 10^13 voxels announced by 456 bytes: an error naming the fields, not an allocation.
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("huge.nii", nifti_bytes(30000, 30000, 30000, 0, 10))),
                    "announce 27000000000000 voxels");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("huge.inr", inrimage_bytes(100000, 100000, 100000, 10))),
                    "announce 1e+15 voxels");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("nohdr.inr", "#INRIMAGE-4#{\nXDIM=3\n")), "no end mark");
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("neg.inr", "#INRIMAGE-4#{\nXDIM=-3\n##}\n")),
                    "XDIM = '-3' is not a non-negative integer");
}

TEST(Volume_reader, values_must_fit_the_voxel_type)
{
  // scl_slope 3e38 makes voxel 2 (stored 2) 6e38: finite in double, infinite as float.
  AG_EXPECT_INVALID(AG::IO::read_volume_image<double>(write_file("slope.nii", nifti_bytes(4, 3, 2, 3e38f))),
                    "voxel 2 = 6e+38 does not fit the voxel type");
  // As double voxels the same file is fine: the check is the type's range, not a fixed bound.
  const auto img = AG::IO::read_volume_image<double, double>(scratch("slope.nii"));
  EXPECT_DOUBLE_EQ(img.values()[2], 2.0 * double(3e38f));
}

// ------------------------------------------------------------------ limits

TEST(Resource_limits, estimates_above_the_memory_limit_throw_before_allocating)
{
  EXPECT_GT(AG::default_memory_limit(), std::uint64_t(1) << 26);
  if(AG::physical_memory() > 0) {
    EXPECT_EQ(AG::default_memory_limit(), AG::physical_memory() / 2);
  }
  AG::set_memory_limit(std::uint64_t(1) << 20);  // 1 MiB
  typedef AG::Volume_image<double, float> Image;
  // 100^3 floats = 3.8 MiB > 1 MiB: refused; 50^3 = 0.48 MiB: made.
  try {
    Image big(Image::Dimensions{{100, 100, 100}}, Image::Vector::Ones());
    ADD_FAILURE() << "no Resource_limit";
  } catch(const AG::Resource_limit& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("Volume_image needs about 3.81 MiB, more than the memory limit of 1 MiB"));
  }
  EXPECT_NO_THROW(Image(Image::Dimensions{{50, 50, 50}}, Image::Vector::Ones()));
  AG::set_memory_limit(0);
  EXPECT_EQ(AG::memory_limit(), AG::default_memory_limit());
  AG::set_work_limit(1e6);
  EXPECT_THROW(AG::internal::check_work_estimate("loop", 2e6), AG::Resource_limit);
  EXPECT_NO_THROW(AG::internal::check_work_estimate("loop", 5e5));
  AG::set_work_limit(0);
  EXPECT_EQ(AG::work_limit(), 1e12);
}

TEST(Resource_limits, grids_are_estimated_before_they_are_allocated)
{
  typedef AG::Regular_grid<AG::Anisotropic_geodesic_traits<CGAL::Simple_cartesian<double>>, 2> Grid;
  AG::set_memory_limit(std::uint64_t(1) << 20);
  // 100^2 nodes at solve_bytes_per_node() = 200 bytes: 1.91 MiB > 1 MiB; 50^2: 0.48 MiB.
  EXPECT_EQ(Grid::solve_bytes_per_node(), 200.0);
  try {
    Grid g({100, 100}, {0.1, 0.1}, Grid::Coordinates(0, 0));
    ADD_FAILURE() << "no Resource_limit";
  } catch(const AG::Resource_limit& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("Regular_grid of 100 x 100 nodes needs about 1.91 MiB"));
  }
  EXPECT_NO_THROW(Grid({50, 50}, {0.1, 0.1}, Grid::Coordinates(0, 0)));
  AG::set_memory_limit(0);
  // Spacings whose squared products overflow (or underflow) are refused by name, not solved into garbage.
  AG_EXPECT_INVALID(Grid({10, 10}, {1e70, 1.0}, Grid::Coordinates(0, 0)), "spacing 1e+70 along axis 0");
  AG_EXPECT_INVALID(Grid({10, 10}, {1.0, 1e-70}, Grid::Coordinates(0, 0)), "outside the supported range [1e-60, 1e60]");
}

TEST(Resource_limits, matching_is_estimated_and_scale_free)
{
  typedef AG::Shape_cluster_signature<double> Signature;
  std::vector<Signature> a(20), b(20);
  for(int i = 0; i < 20; ++i) {
    a[std::size_t(i)].label = b[std::size_t(i)].label = i;
    a[std::size_t(i)].eigenvalues = {{4.0 + i, 3.0, 2.0, 1.0}};
    b[std::size_t(i)].eigenvalues = {{4.0 + i, 3.0 + 0.1 * i, 2.0, 1.0}};
  }
  // 20 x 20 clusters: 20 shortest paths of 400 log2(42) steps, about 43000 > 1000.
  AG::set_work_limit(1e3);
  EXPECT_THROW(AG::match_shape_clusters(a, b), AG::Resource_limit);
  AG::set_work_limit(0);
  EXPECT_EQ(AG::match_shape_clusters(a, b).pairs.size(), 20u);
  // Eigenvalues of 1e200 squared overflowed into inf / inf = NaN; the distance is scale free.
  Signature x = a[3], y = b[7];
  const double d = AG::shape_cluster_signature_distance(x, y);
  for(auto& e : x.eigenvalues) e *= 1e200;
  for(auto& e : y.eigenvalues) e *= 1e200;
  EXPECT_NEAR(AG::shape_cluster_signature_distance(x, y), d, 1e-15);
  EXPECT_GT(d, 0.0);
}
