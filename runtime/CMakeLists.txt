# propload's runtime: the interpolation core (standard library only), the C ABI on top, and the
# HDF5 loader as a separate unit. Libraries:
#   propload_rt         static, C ABI, reads HDF5 tables and rt-binary tables (links HDF5's C library)
#   propload_rt_shared  the same as a shared library (libpropload_rt.so)
#   propload_rt_nohdf5  static, C ABI, rt-binary tables only: nothing beyond the C/C++ runtime
#   propload_rt_baseline_isa  (with the tests) propload_rt without the AVX2 clones, for tests/isa
find_package(HDF5 REQUIRED COMPONENTS C)

add_library(propload_rt_core OBJECT src/grid_axis.cpp src/lookup_table.cpp src/table_set.cpp src/rt_binary.cpp
                                    src/table_file.cpp src/sha256.cpp src/file_digest.cpp src/flag_text.cpp)
# The C ABI apart: its lookups are compiled for baseline x86-64 and for AVX2 (src/isa_clones.hpp),
# and the tests build it once more with the baseline only, to compare the two bit for bit.
add_library(propload_rt_c_api OBJECT src/c_api.cpp)
set(c_api_parts propload_rt_c_api)
if(PROPLOAD_BUILD_TESTS) # the same C ABI without the clones (tests/isa), in propload_rt_baseline_isa
  add_library(propload_rt_c_api_baseline OBJECT src/c_api.cpp)
  target_compile_definitions(propload_rt_c_api_baseline PRIVATE PROPLOAD_RT_NO_ISA_CLONES)
  list(APPEND c_api_parts propload_rt_c_api_baseline)
endif()
foreach(part propload_rt_core ${c_api_parts})
  set_target_properties(${part} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${part} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>)
  target_link_libraries(${part} PRIVATE propload_warnings)
endforeach()
# No contraction into fused multiply-adds, whatever the compiler's default (clang's is on): the
# clones' arithmetic is the baseline's, operation for operation. No errno from the math
# functions (the runtime never reads it): a square root is one instruction, with no call for a
# negative argument that would make the lookups' common case save registers.
foreach(part ${c_api_parts})
  target_compile_options(${part} PRIVATE -ffp-contract=off -fno-math-errno)
endforeach()

add_library(propload_rt_hdf5_loader OBJECT src/hdf5_table_reader.cpp src/hdf5_attributes.cpp
                                           src/hdf5_global_heap.cpp src/hdf5_storage.cpp)
set_target_properties(propload_rt_hdf5_loader PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(propload_rt_hdf5_loader PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(propload_rt_hdf5_loader PRIVATE ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
target_link_libraries(propload_rt_hdf5_loader PRIVATE propload_warnings)
if(PROPLOAD_MPI) # the parallel HDF5's headers include mpi.h
  target_link_libraries(propload_rt_hdf5_loader PRIVATE MPI::MPI_C)
endif()

add_library(propload_rt_nohdf5_loader OBJECT src/hdf5_table_unavailable.cpp)
set_target_properties(propload_rt_nohdf5_loader PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(propload_rt_nohdf5_loader PRIVATE propload_warnings)

set(hdf5_libraries propload_rt propload_rt_shared)
if(PROPLOAD_BUILD_TESTS)
  list(APPEND hdf5_libraries propload_rt_baseline_isa)
endif()
foreach(lib ${hdf5_libraries})
  set(c_api propload_rt_c_api)
  if(lib STREQUAL propload_rt_shared)
    add_library(${lib} SHARED)
    set_target_properties(${lib} PROPERTIES OUTPUT_NAME propload_rt VERSION ${PROJECT_VERSION} SOVERSION 1)
  else()
    add_library(${lib} STATIC)
    if(lib STREQUAL propload_rt_baseline_isa)
      set(c_api propload_rt_c_api_baseline)
    endif()
  endif()
  target_sources(${lib} PRIVATE $<TARGET_OBJECTS:propload_rt_core> $<TARGET_OBJECTS:${c_api}>
                                $<TARGET_OBJECTS:propload_rt_hdf5_loader>)
  target_include_directories(${lib} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>)
  target_link_libraries(${lib} PRIVATE ${HDF5_C_LIBRARIES} $<$<BOOL:${PROPLOAD_MPI}>:MPI::MPI_C>)
endforeach()

add_library(propload_rt_nohdf5 STATIC $<TARGET_OBJECTS:propload_rt_core> $<TARGET_OBJECTS:propload_rt_c_api>
                                      $<TARGET_OBJECTS:propload_rt_nohdf5_loader>)
target_include_directories(propload_rt_nohdf5 PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:include>)
add_library(propload::runtime ALIAS propload_rt)

add_executable(pitching_manoeuvre examples/pitching_manoeuvre.c)
target_link_libraries(pitching_manoeuvre PRIVATE propload_rt m)
set_target_properties(pitching_manoeuvre PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON LINKER_LANGUAGE CXX)

# Installation: headers, libraries, a CMake package (find_package(propload) -> propload::runtime)
# and a pkg-config file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(FILES include/propload/runtime.h include/propload/runtime.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/propload)
install(TARGETS propload_rt propload_rt_shared propload_rt_nohdf5 EXPORT propload-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT propload-targets NAMESPACE propload:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/propload)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/propload-config.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/propload-config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/propload)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/propload-config-version.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/propload-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/propload-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/propload)
string(JOIN " " hdf5_libs ${HDF5_C_LIBRARIES})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/propload.pc.in ${CMAKE_CURRENT_BINARY_DIR}/propload.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/propload.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
