# Finds MuJoCo 4 (or 3) in one directory given by MuJoCo4_ROOT, without looking anywhere else, so
# that Debian's MuJoCo 2.2.2 (/usr/include/mujoco, found by find_package(mujoco) as
# mujoco::mujoco) is never picked up instead. MuJoCo4_ROOT may be
#   - the PyPI wheel's package directory (mujoco-core: site-packages/mujoco, holding
#     libmujoco.so.<version> and include/mujoco/mujoco.h), or
#   - an unpacked release archive (lib/libmujoco.so.<version>, include/mujoco/mujoco.h).
# Defines MuJoCo4_FOUND, MuJoCo4_VERSION, MuJoCo4_LIBRARY, MuJoCo4_INCLUDE_DIR and the imported
# target MuJoCo4::mujoco (a name of its own: it must not meet mujoco::mujoco in one target, whose
# headers and symbols have the same names).

find_path(MuJoCo4_INCLUDE_DIR mujoco/mujoco.h
  PATHS "${MuJoCo4_ROOT}" PATH_SUFFIXES include NO_DEFAULT_PATH)

# the wheel ships only the versioned file (no libmujoco.so link), which find_library ignores
file(GLOB _mujoco4_candidates "${MuJoCo4_ROOT}/libmujoco.so.*" "${MuJoCo4_ROOT}/lib/libmujoco.so.*"
  "${MuJoCo4_ROOT}/libmujoco.so" "${MuJoCo4_ROOT}/lib/libmujoco.so")
list(SORT _mujoco4_candidates)
set(MuJoCo4_LIBRARY "")
if(_mujoco4_candidates)
  list(GET _mujoco4_candidates 0 MuJoCo4_LIBRARY)
endif()

# mjVERSION_HEADER is major * 1000000 + minor * 1000 + patch (4001000 for 4.1.0)
if(MuJoCo4_INCLUDE_DIR)
  file(STRINGS "${MuJoCo4_INCLUDE_DIR}/mujoco/mujoco.h" _mujoco4_version_line
    REGEX "^#define mjVERSION_HEADER [0-9]+")
  string(REGEX REPLACE "^#define mjVERSION_HEADER ([0-9]+).*" "\\1" _mujoco4_code
    "${_mujoco4_version_line}")
  if(_mujoco4_code GREATER_EQUAL 1000000)
    math(EXPR _major "${_mujoco4_code} / 1000000")
    math(EXPR _minor "(${_mujoco4_code} / 1000) % 1000")
    math(EXPR _patch "${_mujoco4_code} % 1000")
    set(MuJoCo4_VERSION "${_major}.${_minor}.${_patch}")
  endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MuJoCo4
  REQUIRED_VARS MuJoCo4_LIBRARY MuJoCo4_INCLUDE_DIR MuJoCo4_VERSION
  VERSION_VAR MuJoCo4_VERSION)

if(MuJoCo4_FOUND AND NOT TARGET MuJoCo4::mujoco)
  # the soname is the file's own (libmujoco.so.4.1.0): programs find it through their rpath
  add_library(MuJoCo4::mujoco SHARED IMPORTED)
  set_target_properties(MuJoCo4::mujoco PROPERTIES
    IMPORTED_LOCATION "${MuJoCo4_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MuJoCo4_INCLUDE_DIR}")
endif()
