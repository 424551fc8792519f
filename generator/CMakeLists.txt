find_package(EXPAT REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

# The XML parser (expat) and the option parser (Boost.Program_options): static archives in the
# propload executable, which sets PROPLOAD_LINK_ARCHIVES, shared libraries everywhere else. With
# libstdc++ and libgcc linked statically too, a model command loads no shared library beyond libc
# and libm, and starts in about the time of /bin/true (README, "Where the time goes").
find_library(PROPLOAD_EXPAT_ARCHIVE NAMES libexpat.a)
find_library(PROPLOAD_BOOST_PO_ARCHIVE NAMES libboost_program_options.a)
if(NOT PROPLOAD_SANITIZE AND NOT PROPLOAD_FUZZ AND PROPLOAD_EXPAT_ARCHIVE AND PROPLOAD_BOOST_PO_ARCHIVE)
  set(PROPLOAD_STATIC_EXECUTABLE ON)
else()
  set(PROPLOAD_STATIC_EXECUTABLE OFF)
endif()
set(use_archives $<BOOL:$<TARGET_PROPERTY:PROPLOAD_LINK_ARCHIVES>>)
add_library(propload_xml_parser INTERFACE)
target_link_libraries(propload_xml_parser INTERFACE $<IF:${use_archives},${PROPLOAD_EXPAT_ARCHIVE},EXPAT::EXPAT>)
target_include_directories(propload_xml_parser INTERFACE ${EXPAT_INCLUDE_DIRS})
add_library(propload_option_parser INTERFACE)
target_link_libraries(propload_option_parser INTERFACE Boost::headers
                      $<IF:${use_archives},${PROPLOAD_BOOST_PO_ARCHIVE},Boost::program_options>)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(Threads REQUIRED)

add_library(propload_model STATIC
  model/cubic_spline.cpp
  model/polar.cpp
  model/airfoil_set.cpp
  model/clenshaw_curtis.cpp
  model/theodorsen.cpp
  model/section_equations.cpp
  model/tip_loss.cpp
  model/azimuth.cpp
  model/section_solver.cpp
  model/propeller.cpp
  model/best_pitch.cpp
  model/unsteady.cpp
  model/stall.cpp
  polar/polar_extension.cpp)

add_library(propload_xfoil STATIC polar/xfoil_polar.cpp)
target_link_libraries(propload_xfoil PUBLIC propload_io PRIVATE propload_warnings)

# Preloaded into xfoil to keep its floating-point traps off (see the source). Built without the
# sanitizers: it is loaded into a program that is not instrumented.
include(GNUInstallDirs)
add_library(propload_xfoil_no_fpe_traps MODULE polar/xfoil_no_fpe_traps.c)
set_target_properties(propload_xfoil_no_fpe_traps PROPERTIES PREFIX "lib" COMPILE_OPTIONS "" LINK_OPTIONS ""
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(PROPLOAD_XFOIL_SHIM_NAME libpropload_xfoil_no_fpe_traps.so)
target_compile_definitions(propload_xfoil PRIVATE PROPLOAD_XFOIL_SHIM_NAME="${PROPLOAD_XFOIL_SHIM_NAME}")
install(TARGETS propload_xfoil_no_fpe_traps LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/propload)
target_include_directories(propload_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(propload_model PRIVATE propload_warnings)
# The unsteady model never reads errno: without it, each square root of the integrators' error
# control is the one instruction (the library's call on a negative argument, only to set errno,
# and its test go). The same results bit for bit (IEEE square roots are correctly rounded).
set_source_files_properties(model/unsteady.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)

add_library(propload_io STATIC
  io/input_error.cpp
  io/number_table.cpp
  io/text_file.cpp
  io/polar_file.cpp
  io/xml_document.cpp
  io/case_file.cpp
  io/companion_library.cpp)
target_link_libraries(propload_io PUBLIC propload_model propload_xml_parser PRIVATE propload_warnings)
set_source_files_properties(io/companion_library.cpp PROPERTIES COMPILE_DEFINITIONS
                            PROPLOAD_COMPANION_INSTALL_DIR="../${CMAKE_INSTALL_LIBDIR}/propload")
# Position-independent: the Python extension links the model and the case reader.
set_target_properties(propload_model propload_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(propload_table STATIC
  table/grid_spec.cpp
  table/table_writer.cpp
  table/hdf5_write.cpp
  table/cross_flow_tables.cpp
  table/breakpoint_placement.cpp
  table/table_nodes.cpp
  table/progress_log.cpp
  table/workers.cpp
  table/cross_flow_writer.cpp
  table/cross_flow_generator.cpp
  table/table_generator.cpp
  table/table_inspector.cpp
  table/jsbsim_export.cpp)
target_include_directories(propload_table PUBLIC ${PROJECT_SOURCE_DIR}/runtime/src PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(propload_table PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(propload_table PUBLIC propload_io propload_rt ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES} Threads::Threads
                      PRIVATE propload_warnings)
if(PROPLOAD_MPI)
  if(NOT HDF5_IS_PARALLEL)
    message(FATAL_ERROR "PROPLOAD_MPI needs the parallel HDF5 (Debian: libhdf5-openmpi-dev)")
  endif()
  target_sources(propload_table PRIVATE table/mpi_context.cpp)
  # The C API only: no OpenMPI/MPICH C++ bindings.
  target_compile_definitions(propload_table PUBLIC PROPLOAD_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(propload_table PUBLIC MPI::MPI_C)
endif()

set_target_properties(propload_table PROPERTIES POSITION_INDEPENDENT_CODE ON) # in the table module

# The command-line helpers shared by the executable and the table-commands module.
add_library(propload_cli STATIC
  cli/value_range.cpp
  cli/json_writer.cpp
  cli/point_options.cpp
  cli/steady_output.cpp
  cli/provenance.cpp
  cli/guarded_run.cpp)
target_compile_definitions(propload_cli PRIVATE PROPLOAD_VERSION="${PROJECT_VERSION}")
target_link_libraries(propload_cli PUBLIC propload_io propload_option_parser PRIVATE propload_warnings)
set_target_properties(propload_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)

# generate, inspect, export, lookup: loaded by propload only when one of them runs, so that the
# model commands do not pay HDF5's shared libraries at every start.
add_library(propload_table_commands MODULE cli/table_commands.cpp cli/table_module.cpp cli/table_probe.cpp)
set_target_properties(propload_table_commands PROPERTIES PREFIX "lib" INSTALL_RPATH_USE_LINK_PATH TRUE)
target_link_libraries(propload_table_commands PRIVATE propload_table propload_cli propload_warnings)
install(TARGETS propload_table_commands LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/propload)

add_executable(propload
  cli/main.cpp
  cli/steady_commands.cpp
  cli/polar_commands.cpp
  cli/unsteady_command.cpp
  cli/table_module_loader.cpp)
add_dependencies(propload propload_xfoil_no_fpe_traps propload_table_commands)
target_link_libraries(propload PRIVATE propload_cli propload_xfoil propload_io ${CMAKE_DL_LIBS} propload_warnings)

set_target_properties(propload PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE PROPLOAD_LINK_ARCHIVES ${PROPLOAD_STATIC_EXECUTABLE})
if(PROPLOAD_STATIC_EXECUTABLE)
  # The table-commands module links the shared libstdc++: the two meet only at its C entry point.
  target_link_options(propload PRIVATE -static-libstdc++ -static-libgcc)
endif()
install(TARGETS propload RUNTIME DESTINATION bin)
