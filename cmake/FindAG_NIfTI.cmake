# FindAG_NIfTI: the NIfTI-1 reader (Debian: libnifti-dev).
# Debian bookworm's NIFTIConfig.cmake points at /usr/lib/libznz.so.3.0.0, which
# does not exist, so `find_package(NIFTI CONFIG)` fails; this module finds the
# header and the libraries directly.
#
# Defines AG_NIfTI_FOUND and the imported target AG::NIfTI (niftiio + znz + zlib + libm).
find_path(AG_NIfTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti)
find_library(AG_NIfTI_niftiio_LIBRARY NAMES niftiio)
find_library(AG_NIfTI_znz_LIBRARY NAMES znz)
find_package(ZLIB QUIET)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(AG_NIfTI
  REQUIRED_VARS AG_NIfTI_niftiio_LIBRARY AG_NIfTI_znz_LIBRARY AG_NIfTI_INCLUDE_DIR ZLIB_FOUND)

if(AG_NIfTI_FOUND AND NOT TARGET AG::NIfTI)
  add_library(AG::NIfTI INTERFACE IMPORTED)
  set_target_properties(AG::NIfTI PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${AG_NIfTI_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${AG_NIfTI_niftiio_LIBRARY};${AG_NIfTI_znz_LIBRARY};ZLIB::ZLIB;m")
endif()
mark_as_advanced(AG_NIfTI_INCLUDE_DIR AG_NIfTI_niftiio_LIBRARY AG_NIfTI_znz_LIBRARY)
