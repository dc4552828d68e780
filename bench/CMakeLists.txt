find_package(benchmark REQUIRED)
file(GLOB UVMS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(REMOVE_ITEM UVMS_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_bench.cpp)
add_executable(uvms_bench ${UVMS_BENCH_SOURCES})
target_link_libraries(uvms_bench PRIVATE uvms::uvms benchmark::benchmark)

# Side by side with MuJoCo on the exported default robot: its own program, so that uvms_bench
# stays MuJoCo-free.
if(TARGET mujoco::mujoco)
  add_executable(uvms_mujoco_bench ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_bench.cpp)
  target_link_libraries(uvms_mujoco_bench PRIVATE uvms::uvms mujoco::mujoco benchmark::benchmark)
endif()

# The integration-step study (bench/README.md): a plain program, not a Google Benchmark.
find_package(CLI11 REQUIRED)
add_executable(uvms_step_study ${CMAKE_CURRENT_SOURCE_DIR}/step_study.cpp)
target_link_libraries(uvms_step_study PRIVATE uvms::uvms CLI11::CLI11)
