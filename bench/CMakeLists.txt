find_package(benchmark REQUIRED)
file(GLOB UVMS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(REMOVE_ITEM UVMS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/engines_bench.cpp)
add_executable(uvms_bench ${UVMS_BENCH_SOURCES})
target_link_libraries(uvms_bench PRIVATE uvms::uvms benchmark::benchmark)

# Side by side with MuJoCo on the exported default robot: its own program, so that uvms_bench
# stays MuJoCo-free.
if(TARGET mujoco::mujoco)
  add_executable(uvms_mujoco_bench ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_bench.cpp)
  target_link_libraries(uvms_mujoco_bench PRIVATE uvms::uvms mujoco::mujoco benchmark::benchmark)
endif()

# Side by side with MuJoCo 4 and Pinocchio 4 as PyPI ships them (bench/README.md, "MuJoCo 4 and
# Pinocchio 4"; scripts/bench-engines.sh installs the wheels and configures these): built only when
# both locations are given, so that the default build and CI never need them.
#   UVMS_MUJOCO4_ROOT:   the mujoco-core wheel's package directory (site-packages/mujoco) or an
#                        unpacked MuJoCo release (cmake/FindMuJoCo4.cmake)
#   UVMS_PINOCCHIO_ROOT: a prefix with lib/cmake/pinocchio/pinocchioConfig.cmake and Pinocchio's
#                        dependencies (the libpinocchio wheel's site-packages/cmeel.prefix)
set(UVMS_MUJOCO4_ROOT "" CACHE PATH
  "MuJoCo 4 (wheel package directory or release) for uvms_engines_bench")
set(UVMS_PINOCCHIO_ROOT "" CACHE PATH
  "Pinocchio 4 prefix (the wheel's cmeel.prefix) for uvms_engines_bench")
if(UVMS_MUJOCO4_ROOT OR UVMS_PINOCCHIO_ROOT)
  if(NOT UVMS_MUJOCO4_ROOT OR NOT UVMS_PINOCCHIO_ROOT)
    message(FATAL_ERROR "uvms_engines_bench needs both UVMS_MUJOCO4_ROOT and UVMS_PINOCCHIO_ROOT "
      "(scripts/bench-engines.sh sets them)")
  endif()
  list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
  set(MuJoCo4_ROOT "${UVMS_MUJOCO4_ROOT}")
  find_package(MuJoCo4 4 REQUIRED)
  # Pinocchio's package config finds its dependencies (Boost, coal, urdfdom) in the same prefix
  list(APPEND CMAKE_PREFIX_PATH "${UVMS_PINOCCHIO_ROOT}")
  set(BOOST_ROOT "${UVMS_PINOCCHIO_ROOT}")
  set(Boost_NO_WARN_NEW_VERSIONS ON)  # CMake 3.25's FindBoost predates the wheel's Boost 1.90
  find_package(pinocchio 4 CONFIG REQUIRED PATHS "${UVMS_PINOCCHIO_ROOT}" NO_DEFAULT_PATH)

  # The door to Pinocchio in two shared libraries (bench/pinocchio_tree.hpp says why), each
  # exporting its factory alone, so that nothing of Eigen or Pinocchio compiled one way meets a
  # copy compiled the other way:
  # - uvms_pinocchio_wheel: the wheel's flags (generic x86-64) and its explicit instantiations, so
  #   that aba and rnea run in libpinocchio_default.so;
  # - uvms_pinocchio_native: Pinocchio's headers alone, with uvms's -march=native.
  set(_pinocchio_map ${CMAKE_CURRENT_BINARY_DIR}/pinocchio_tree.map)
  file(WRITE ${_pinocchio_map} "{ global: uvms_pinocchio_*; local: *; };\n")
  foreach(variant wheel native)
    add_library(uvms_pinocchio_${variant} SHARED ${CMAKE_CURRENT_SOURCE_DIR}/pinocchio_tree.cpp)
    target_compile_definitions(uvms_pinocchio_${variant} PRIVATE
      UVMS_PINOCCHIO_FACTORY=uvms_pinocchio_${variant})
    set_target_properties(uvms_pinocchio_${variant} PROPERTIES CXX_VISIBILITY_PRESET hidden
      VISIBILITY_INLINES_HIDDEN ON LINK_DEPENDS ${_pinocchio_map})
    target_link_options(uvms_pinocchio_${variant} PRIVATE -Wl,--version-script=${_pinocchio_map}
      -Wl,--no-undefined)
  endforeach()
  target_link_libraries(uvms_pinocchio_wheel PRIVATE pinocchio::pinocchio_default)
  target_link_libraries(uvms_pinocchio_native PRIVATE pinocchio::pinocchio_headers)
  if(UVMS_NATIVE)
    target_compile_options(uvms_pinocchio_native PRIVATE -march=native)
  endif()

  # MuJoCo 4's headers only here: this program never sees Debian's MuJoCo 2.2.2 (mujoco::mujoco)
  add_executable(uvms_engines_bench ${CMAKE_CURRENT_SOURCE_DIR}/engines_bench.cpp)
  target_link_libraries(uvms_engines_bench PRIVATE uvms::uvms MuJoCo4::mujoco benchmark::benchmark
    uvms_pinocchio_wheel uvms_pinocchio_native)
  target_compile_definitions(uvms_engines_bench PRIVATE
    UVMS_ENGINES_FLAGS="${CMAKE_CXX_FLAGS_RELEASE}$<$<BOOL:${UVMS_NATIVE}>: -march=native>")
  # the wheels' libraries are found through the program's run path (CMake's build rpath holds
  # their directories); print where they are for the README
  message(STATUS "uvms_engines_bench: MuJoCo ${MuJoCo4_VERSION} at ${MuJoCo4_LIBRARY}, "
    "Pinocchio ${pinocchio_VERSION} at ${UVMS_PINOCCHIO_ROOT}")
endif()

# Instruction counts (bench/callgrind_counts.sh): N calls of forward dynamics or of the RK4 step
# and nothing else; built only on request
add_executable(uvms_callgrind_probe EXCLUDE_FROM_ALL
  ${CMAKE_CURRENT_SOURCE_DIR}/callgrind_probe.cpp)
target_link_libraries(uvms_callgrind_probe PRIVATE uvms::uvms benchmark::benchmark)

# The integration-step study (bench/README.md): a plain program, not a Google Benchmark.
find_package(CLI11 REQUIRED)
add_executable(uvms_step_study ${CMAKE_CURRENT_SOURCE_DIR}/step_study.cpp)
target_link_libraries(uvms_step_study PRIVATE uvms::uvms CLI11::CLI11)
