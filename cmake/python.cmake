# The Python package sarnwalk (python/, docs/python.md): its compiled core sarnwalk._core, made with
# nanobind from the same library targets as the CLI, with the venv's Python (SARNWALK_VENV).
#
# Two ways to the same package:
#   * the build tree (make, ctest): ${CMAKE_BINARY_DIR}/python/sarnwalk holds _core and links to
#     the sources of python/sarnwalk, and the Makefile puts that folder on the venv's path (a .pth
#     file), so `import sarnwalk` in the venv uses the module just built;
#   * a wheel (pip install . with scikit-build-core, pyproject.toml): _core and the robot model
#     installed into the package.
if(SKBUILD)
  set(_py_exe "${Python_EXECUTABLE}")
else()
  set(_py_exe "${SARNWALK_VENV}/bin/python")
endif()
set(Python_EXECUTABLE "${_py_exe}")
find_package(Python 3.11 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_VARIABLE _nb_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _nb_rc)
if(NOT _nb_rc EQUAL 0)
  message(FATAL_ERROR "nanobind is not installed for ${Python_EXECUTABLE}: run scripts/install-deps.sh")
endif()
find_package(nanobind CONFIG REQUIRED PATHS "${_nb_dir}" NO_DEFAULT_PATH)

file(GLOB _py_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/src/*.cc)
nanobind_add_module(sarnwalk_python NB_STATIC ${_py_src})
set_target_properties(sarnwalk_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/sarnwalk
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(sarnwalk_python PRIVATE ${CMAKE_SOURCE_DIR}/python/src)
target_link_libraries(sarnwalk_python PRIVATE sarnwalk_experiment sarnwalk_io)

# the build tree's package: links to the Python sources, the folder of the repository
file(GLOB _py_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/sarnwalk/*.py)
set(_py_pkg ${CMAKE_BINARY_DIR}/python/sarnwalk)
set(_py_links)
foreach(f ${_py_files})
  get_filename_component(_n ${f} NAME)
  list(APPEND _py_links COMMAND ${CMAKE_COMMAND} -E create_symlink ${f} ${_py_pkg}/${_n})
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/python/sarnwalk/_paths.py.in
     "# written by cmake/python.cmake: where this build's repository is\nroot = \"@CMAKE_SOURCE_DIR@\"\n")
configure_file(${CMAKE_BINARY_DIR}/python/sarnwalk/_paths.py.in ${_py_pkg}/_paths.py @ONLY)
add_custom_target(sarnwalk_python_files ALL ${_py_links}
                  COMMENT "the Python package in ${_py_pkg}")
add_dependencies(sarnwalk_python sarnwalk_python_files)

if(SKBUILD)
  set_target_properties(sarnwalk_python PROPERTIES INSTALL_RPATH "$ORIGIN/../mujoco")
  install(TARGETS sarnwalk_python LIBRARY DESTINATION sarnwalk COMPONENT python)
  install(FILES models/amos2.xml DESTINATION sarnwalk/models COMPONENT python)
endif()
