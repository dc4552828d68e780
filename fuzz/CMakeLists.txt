# libFuzzer harnesses (fuzz/README.md). Each also runs once over its seed corpus as a ctest test,
# so that every input that ever failed stays a regression test.
find_package(LibXml2 REQUIRED)
foreach(name model scenario state mjcf)
  add_executable(uvms_fuzz_${name} ${name}_fuzzer.cpp)
  target_link_libraries(uvms_fuzz_${name} PRIVATE uvms::uvms)
  target_compile_options(uvms_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(uvms_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  if(UVMS_BUILD_TESTS)
    add_test(NAME fuzz.${name}_corpus
      COMMAND uvms_fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endforeach()
target_link_libraries(uvms_fuzz_mjcf PRIVATE LibXml2::LibXml2)
