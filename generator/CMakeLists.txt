find_package(LibXml2 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(HDF5 REQUIRED COMPONENTS C HL)
find_package(Threads REQUIRED)

add_library(propload_model STATIC
  model/cubic_spline.cpp
  model/polar.cpp
  model/airfoil_set.cpp
  model/theodorsen.cpp
  model/section_equations.cpp
  model/section_solver.cpp
  model/propeller.cpp
  model/best_pitch.cpp
  model/unsteady.cpp
  model/stall.cpp
  polar/polar_extension.cpp)

add_library(propload_xfoil STATIC polar/xfoil_polar.cpp)
target_link_libraries(propload_xfoil PUBLIC propload_io PRIVATE propload_warnings)
target_include_directories(propload_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(propload_model PRIVATE propload_warnings)

add_library(propload_io STATIC
  io/input_error.cpp
  io/number_table.cpp
  io/text_file.cpp
  io/polar_file.cpp
  io/xml_document.cpp
  io/case_file.cpp)
target_link_libraries(propload_io PUBLIC propload_model LibXml2::LibXml2 PRIVATE propload_warnings)

add_library(propload_table STATIC
  table/grid_spec.cpp
  table/table_writer.cpp
  table/table_generator.cpp
  table/table_inspector.cpp)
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

add_executable(propload
  cli/main.cpp
  cli/value_range.cpp
  cli/json_writer.cpp
  cli/point_options.cpp
  cli/steady_output.cpp
  cli/steady_commands.cpp
  cli/polar_commands.cpp
  cli/unsteady_command.cpp
  cli/table_commands.cpp
  cli/provenance.cpp)
target_compile_definitions(propload PRIVATE PROPLOAD_VERSION="${PROJECT_VERSION}")
target_link_libraries(propload PRIVATE propload_table propload_xfoil propload_io Boost::program_options propload_warnings)

set_target_properties(propload PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS propload RUNTIME DESTINATION bin)
