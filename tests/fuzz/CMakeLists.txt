# libFuzzer harnesses (PROPLOAD_FUZZ=ON, clang): the input readers, the table loaders and the
# lookups. Every library of the build is instrumented (top-level CMakeLists.txt); each harness
# is also a ctest test that runs for PROPLOAD_FUZZ_SECONDS from seeds made of the test data.
set(PROPLOAD_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz harness runs under ctest")

find_package(HDF5 REQUIRED COMPONENTS C)

set(harnesses fuzz_case_file fuzz_grid_spec fuzz_polar_file fuzz_rt_binary fuzz_hdf5_table fuzz_lookup)
foreach(h ${harnesses})
  add_executable(${h} ${h}.cpp)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${h} PRIVATE ${PROJECT_SOURCE_DIR}/generator ${PROJECT_SOURCE_DIR}/runtime/src)
endforeach()
foreach(h fuzz_case_file fuzz_grid_spec fuzz_polar_file)
  target_link_libraries(${h} PRIVATE propload_table)
endforeach()
target_link_libraries(fuzz_rt_binary PRIVATE propload_rt)
target_link_libraries(fuzz_lookup PRIVATE propload_rt)
target_link_libraries(fuzz_hdf5_table PRIVATE propload_rt ${HDF5_C_LIBRARIES})
target_include_directories(fuzz_hdf5_table PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})

# Seeds: the bundled and the bad test inputs, and a small table in both forms.
set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz_seeds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.sh $<TARGET_FILE:propload>
         ${PROJECT_SOURCE_DIR} ${seeds})
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)
foreach(h ${harnesses})
  string(REPLACE "fuzz_" "" kind ${h})
  add_test(NAME ${h} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${h}>
           ${PROPLOAD_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/corpus/${kind} ${seeds}/${kind})
  set_tests_properties(${h} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz)
endforeach()
# HDF5 1.10.8 itself leaks on damaged object headers, reads out of bounds through damaged
# attribute data, object headers and chunked storage, and allocates sizes read from the file
# (README, "What is not protected"): under ctest this harness runs in fork mode past those, so
# that HDF5's defects do not fail every run; their inputs still land in corpus/findings.
set_tests_properties(fuzz_hdf5_table PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0;PROPLOAD_FUZZ_EXTRA=-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1")
