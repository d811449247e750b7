# MuJoCo from its official Python package in the project's virtual environment (.venv/, made by
# scripts/install-deps.sh from scripts/requirements.txt): the package ships libmujoco.so.<version>
# and the C headers, so the C++ core and the Python front end run on one and the same MuJoCo.
#
# Defines the imported target mujoco::mujoco (the shared library, its include directory),
# SARNWALK_MUJOCO_VERSION and SARNWALK_MUJOCO_LIBDIR. Executables that link it get the library's
# directory in their build RPATH; the installed sarnwalk gets it as its INSTALL_RPATH.
set(SARNWALK_VENV "${CMAKE_SOURCE_DIR}/.venv" CACHE PATH
    "the Python virtual environment that holds MuJoCo's official package")

set(_mj_python "${SARNWALK_VENV}/bin/python")
if(NOT EXISTS "${_mj_python}")
  message(FATAL_ERROR "no Python virtual environment at ${SARNWALK_VENV}: run scripts/install-deps.sh "
                      "(make does), or set -DSARNWALK_VENV=<dir of a venv with MuJoCo's package>")
endif()

# Locate the package without importing it (find_spec runs no package code).
execute_process(
  COMMAND "${_mj_python}" -c
          "import importlib.util as u; s = u.find_spec('mujoco'); print(s.submodule_search_locations[0])"
  OUTPUT_VARIABLE _mj_dir OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE _mj_rc ERROR_QUIET)
if(NOT _mj_rc EQUAL 0 OR NOT IS_DIRECTORY "${_mj_dir}")
  message(FATAL_ERROR "MuJoCo's Python package is not installed in ${SARNWALK_VENV}: "
                      "run scripts/install-deps.sh")
endif()

file(GLOB _mj_lib "${_mj_dir}/libmujoco.so.*")
set(_mj_include "${_mj_dir}/include")
list(LENGTH _mj_lib _mj_nlib)
if(NOT _mj_nlib EQUAL 1 OR NOT EXISTS "${_mj_include}/mujoco/mujoco.h")
  message(FATAL_ERROR "MuJoCo's package at ${_mj_dir} has no single libmujoco.so.<version> "
                      "(found: '${_mj_lib}') or no include/mujoco/mujoco.h")
endif()

file(STRINGS "${_mj_include}/mujoco/mujoco.h" _mj_define REGEX "#define mjVERSION_HEADER [0-9]+")
string(REGEX REPLACE ".*mjVERSION_HEADER ([0-9]+).*" "\\1" _mj_header "${_mj_define}")
math(EXPR _mj_major "${_mj_header} / 1000000")
math(EXPR _mj_minor "(${_mj_header} / 1000) % 1000")
math(EXPR _mj_patch "${_mj_header} % 1000")
set(SARNWALK_MUJOCO_VERSION "${_mj_major}.${_mj_minor}.${_mj_patch}")
get_filename_component(SARNWALK_MUJOCO_LIBDIR "${_mj_lib}" DIRECTORY)

add_library(mujoco::mujoco SHARED IMPORTED)
set_target_properties(mujoco::mujoco PROPERTIES
  IMPORTED_LOCATION "${_mj_lib}"
  INTERFACE_INCLUDE_DIRECTORIES "${_mj_include}")
message(STATUS "MuJoCo ${SARNWALK_MUJOCO_VERSION}: ${_mj_lib}")
