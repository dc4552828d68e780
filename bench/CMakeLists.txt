find_package(benchmark REQUIRED)
file(GLOB UVMS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(uvms_bench ${UVMS_BENCH_SOURCES})
target_link_libraries(uvms_bench PRIVATE uvms::uvms benchmark::benchmark)
