find_package(GTest REQUIRED)
# libxml2 reads the exported MJCF back as a strict XML 1.0 parser (tests/io/mjcf_export_test.cpp)
find_package(LibXml2 REQUIRED)
# liburdfdom (ROS's URDF parser) reads every URDF of the tests beside uvms's own reader, as an
# independent check of what the import takes from the file (tests/io/urdf_import_test.cpp)
find_package(urdfdom CONFIG REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE UVMS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER UVMS_TEST_SOURCES EXCLUDE REGEX "/mujoco/")  # their own program, below
add_executable(uvms_tests ${UVMS_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_models.cpp)
target_include_directories(uvms_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uvms_tests PRIVATE uvms::uvms GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  LibXml2::LibXml2 urdfdom::urdfdom_model)
target_include_directories(uvms_tests PRIVATE ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(uvms_tests PRIVATE
  UVMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UVMS_TEST_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
if(TARGET uvms_app)
  target_compile_definitions(uvms_tests PRIVATE UVMS_APP_PATH="$<TARGET_FILE:uvms_app>")
  add_dependencies(uvms_tests uvms_app)
endif()
gtest_discover_tests(uvms_tests DISCOVERY_TIMEOUT 60)

# The allocation test replaces the allocator (malloc, or operator new under ASan), so it is its
# own program.
add_executable(uvms_alloc_tests ${CMAKE_CURRENT_SOURCE_DIR}/alloc/no_allocation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_models.cpp)
target_include_directories(uvms_alloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uvms_alloc_tests PRIVATE uvms::uvms GTest::gtest GTest::gtest_main)
target_compile_definitions(uvms_alloc_tests PRIVATE
  UVMS_TEST_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
gtest_discover_tests(uvms_alloc_tests DISCOVERY_TIMEOUT 60)

# A tiny program built against the installed package: find_package(uvms) must work. (Not in a
# sanitizer or fuzzer build: the installed library would need the same instrumentation flags.)
if(NOT UVMS_SANITIZE AND NOT UVMS_BUILD_FUZZERS)
  add_test(NAME install.find_package_consumer
    COMMAND ${CMAKE_COMMAND}
      -DUVMS_BINARY_DIR=${PROJECT_BINARY_DIR}
      -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
  set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)
endif()

# The cross-check against MuJoCo (design §9: an independent engine) is its own program, the only
# one that links MuJoCo.
if(TARGET mujoco::mujoco)
  file(GLOB UVMS_MUJOCO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/*_test.cpp)
  add_executable(uvms_mujoco_tests ${UVMS_MUJOCO_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_models.cpp)
  target_include_directories(uvms_mujoco_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(uvms_mujoco_tests PRIVATE uvms::uvms mujoco::mujoco GTest::gtest GTest::gtest_main)
  target_compile_definitions(uvms_mujoco_tests PRIVATE
    UVMS_TEST_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
  gtest_discover_tests(uvms_mujoco_tests DISCOVERY_TIMEOUT 60)
endif()

# The bad-input corpus (tests/robustness/README.md): several hundred hostile inputs run through the
# tool, each result classified; fails unless every one is a clear error or a sound result.
if(TARGET uvms_app)
  add_test(NAME robustness.corpus
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/robustness/corpus.py
      --uvms $<TARGET_FILE:uvms_app> --jobs 1)
  set_tests_properties(robustness.corpus PROPERTIES TIMEOUT 300)
endif()
