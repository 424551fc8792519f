# `import propload`: a pybind11 extension (propload._propload) and the package around it, built
# when Debian's python3-dev and pybind11-dev are present (skipped with a message otherwise).
# In the build tree the package is ${PROJECT_BINARY_DIR}/python/propload (PYTHONPATH=build/python);
# `cmake --install` puts it in PROPLOAD_PYTHON_INSTALL_DIR under the prefix.
if(PROPLOAD_SANITIZE) # an instrumented extension does not load into an uninstrumented python3
  message(STATUS "propload Python module: skipped in the sanitizer build")
  set(PROPLOAD_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3) # Debian's, with numpy; not a pyenv one first on PATH
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "propload Python module: skipped (needs python3-dev and pybind11-dev)")
  set(PROPLOAD_PYTHON_MODULE OFF PARENT_SCOPE)
  return()
endif()
set(PROPLOAD_PYTHON_MODULE ON PARENT_SCOPE)

set(package_dir ${PROJECT_BINARY_DIR}/python/propload)
pybind11_add_module(propload_python MODULE src/module.cpp src/table_binding.cpp src/model_binding.cpp)
set_target_properties(propload_python PROPERTIES OUTPUT_NAME _propload LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(propload_python PRIVATE propload_rt propload_io propload_warnings)
configure_file(propload/__init__.py ${package_dir}/__init__.py COPYONLY)

# Debian's python3 reads lib/python3.X/dist-packages under both /usr and /usr/local.
set(PROPLOAD_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "where `cmake --install` puts the propload package, relative to the prefix")
install(TARGETS propload_python LIBRARY DESTINATION ${PROPLOAD_PYTHON_INSTALL_DIR}/propload)
install(FILES propload/__init__.py DESTINATION ${PROPLOAD_PYTHON_INSTALL_DIR}/propload)
