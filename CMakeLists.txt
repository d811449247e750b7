cmake_minimum_required(VERSION 3.25)
project(sarnwalk VERSION 0.1.0 LANGUAGES CXX)

# Release by default; compile_commands.json for tools.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# the libraries are linked into the Python module (a shared object) too: position-independent
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings are errors in CI (CI=true in the environment) or on request.
if(DEFINED ENV{CI})
  set(_werror_default ON)
else()
  set(_werror_default OFF)
endif()
option(SARNWALK_WERROR "treat warnings as errors" ${_werror_default})
set(SARNWALK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Woverloaded-virtual
    -Wno-missing-field-initializers  # designated initializers of Spec leave defaults on purpose
    -Wno-restrict)                   # GCC 12 false positive on std::string concatenation (GCC PR 105329)
if(SARNWALK_WERROR)
  list(APPEND SARNWALK_WARNINGS -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
if(SKBUILD)  # pip install --no-build-isolation . in the venv that has MuJoCo (pyproject.toml)
  cmake_path(GET Python_EXECUTABLE PARENT_PATH _py_bin)
  cmake_path(GET _py_bin PARENT_PATH SARNWALK_VENV)
  set(SARNWALK_VENV "${SARNWALK_VENV}" CACHE PATH "the venv of the Python that builds the wheel")
endif()
include(cmake/mujoco.cmake)  # MuJoCo's official package in .venv/
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_library(LODEPNG_LIBRARY lodepng REQUIRED)

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/sarnwalk/version.h @ONLY)

# One static library per module under src/sarnwalk/<module>/ (sources found by glob; a module
# with no .cc yet is header-only). Dependencies point one way (docs/architecture.md).
function(sarnwalk_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/sarnwalk/${name}/*.cc)
  if(_src)
    add_library(sarnwalk_${name} STATIC ${_src})
    target_include_directories(sarnwalk_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
    target_compile_options(sarnwalk_${name} PRIVATE ${SARNWALK_WARNINGS})
    target_link_libraries(sarnwalk_${name} PUBLIC ${M_DEPS})
  else()
    add_library(sarnwalk_${name} INTERFACE)
    target_include_directories(sarnwalk_${name} INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(sarnwalk_${name} INTERFACE ${M_DEPS})
  endif()
endfunction()

sarnwalk_module(common DEPS nlohmann_json::nlohmann_json)
# the commit being built, written at every build (cmake/commit.cmake), compiled into common
set(_commit_cc ${CMAKE_BINARY_DIR}/generated/sarnwalk/commit.cc)
add_custom_target(sarnwalk_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${_commit_cc}
          -P ${CMAKE_SOURCE_DIR}/cmake/commit.cmake
  BYPRODUCTS ${_commit_cc}
  COMMENT "commit of the source tree")
target_sources(sarnwalk_common PRIVATE ${_commit_cc})
add_dependencies(sarnwalk_common sarnwalk_commit)
sarnwalk_module(neural DEPS sarnwalk_common)
sarnwalk_module(reservoir DEPS sarnwalk_common Eigen3::Eigen)
sarnwalk_module(sim DEPS sarnwalk_common sarnwalk_io mujoco::mujoco ${OSMESA_LIBRARY} ${LODEPNG_LIBRARY})
sarnwalk_module(io DEPS sarnwalk_common tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
sarnwalk_module(forward_model DEPS sarnwalk_reservoir sarnwalk_neural)
sarnwalk_module(control DEPS sarnwalk_neural sarnwalk_forward_model)
sarnwalk_module(experiment DEPS sarnwalk_control sarnwalk_sim sarnwalk_io Threads::Threads)
sarnwalk_module(reproduce DEPS sarnwalk_experiment)

# the Python package (cmake/python.cmake, python/, docs/python.md)
option(SARNWALK_PYTHON "build the Python package's compiled core (nanobind)" ON)
if(SARNWALK_PYTHON)
  include(cmake/python.cmake)
endif()

file(GLOB _cli_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/sarnwalk/cli/*.cc)
add_executable(sarnwalk ${_cli_src})
target_compile_options(sarnwalk PRIVATE ${SARNWALK_WARNINGS})
target_link_libraries(sarnwalk PRIVATE sarnwalk_reproduce sarnwalk_experiment sarnwalk_io CLI11::CLI11)

# cmake --install build --prefix P: P/bin/sarnwalk (its RPATH keeps the venv's libmujoco) and its
# files in P/share/sarnwalk (io/files.h looks there), so it runs from any folder
set_target_properties(sarnwalk PROPERTIES INSTALL_RPATH "${SARNWALK_MUJOCO_LIBDIR}")
install(TARGETS sarnwalk RUNTIME DESTINATION bin)
install(DIRECTORY models configs DESTINATION share/sarnwalk)
install(PROGRAMS tools/plot_experiment.py tools/plot_training.py tools/model_file.py
        tools/load_series.py
        DESTINATION share/sarnwalk/tools)
install(PROGRAMS tools/report/plots.py tools/report/page.py tools/report/check_page.py
        DESTINATION share/sarnwalk/tools/report)

# Tests: tests/<module>/*_test.cc -> one executable per module, discovered by CTest.
enable_testing()
include(GoogleTest)
set(SARNWALK_SOURCE_DIR ${CMAKE_SOURCE_DIR})
set(_deps_common sarnwalk_common)
set(_deps_neural sarnwalk_neural)
set(_deps_reservoir sarnwalk_reservoir sarnwalk_io)
set(_deps_sim sarnwalk_sim sarnwalk_io)
set(_deps_io sarnwalk_io sarnwalk_neural)
set(_deps_forward_model sarnwalk_forward_model sarnwalk_io)
set(_deps_control sarnwalk_control sarnwalk_io)
set(_deps_experiment sarnwalk_experiment)
set(_deps_cli sarnwalk_experiment)
set(_deps_reproduce sarnwalk_reproduce)
foreach(mod common neural reservoir forward_model control sim io experiment reproduce cli)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${mod}/*_test.cc)
  if(_tests)
    add_executable(${mod}_tests ${_tests})
    target_compile_options(${mod}_tests PRIVATE ${SARNWALK_WARNINGS})
    target_include_directories(${mod}_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_compile_definitions(${mod}_tests PRIVATE SARNWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                               SARNWALK_BINARY="${CMAKE_BINARY_DIR}/sarnwalk"
                               SARNWALK_PYTHON="${SARNWALK_VENV}/bin/python")
    target_link_libraries(${mod}_tests PRIVATE ${_deps_${mod}} GTest::gtest_main GTest::gmock)
    # the headers every test file includes, compiled once per test executable (a clean build of
    # the tests takes about a quarter less)
    target_precompile_headers(${mod}_tests PRIVATE <gtest/gtest.h> <gmock/gmock.h>
                              <nlohmann/json.hpp> <string> <vector>)
    if(mod STREQUAL "cli")
      add_dependencies(${mod}_tests sarnwalk)  # the CLI tests run the real executable
      # a stand-in for another libmujoco, preloaded by mujoco_cli_test.cc
      add_library(fake_mujoco_version SHARED ${CMAKE_SOURCE_DIR}/tests/cli/fake_mujoco_version.cc)
      add_dependencies(${mod}_tests fake_mujoco_version)
      target_compile_definitions(${mod}_tests PRIVATE
                                 SARNWALK_FAKE_MUJOCO_VERSION="$<TARGET_FILE:fake_mujoco_version>")
    endif()
    # the tests' cached default models live in the build folder, not in the user's cache
    gtest_discover_tests(${mod}_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${mod}
                         ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache")
  endif()
endforeach()

# the installed sarnwalk works from any folder (tests/install/install_test.sh)
add_test(NAME Install.RunsFromAnyFolder
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Install.RunsFromAnyFolder PROPERTIES LABELS install)

# the Python package's tests (tests/python/, pytest with the venv's Python) on the build tree's
# package; they compare with the CLI binary of this build
if(SARNWALK_PYTHON)
  add_test(NAME Python.Pytest
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
                   SARNWALK_BINARY=$<TARGET_FILE:sarnwalk> XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache
                   MUJOCO_GL=osmesa PYOPENGL_PLATFORM=osmesa
                   ${SARNWALK_VENV}/bin/python -m pytest -q -p no:cacheprovider
                   ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(Python.Pytest PROPERTIES LABELS python TIMEOUT 900)
endif()

# the report page (tools/report/) on a fixture made at test time (tests/report/report_page_test.sh);
# system Python and Debian's chromium, both from scripts/install-deps.sh
foreach(_pair PagePassesCheck:passes CheckFailsOnMissingImage:missing-image
              CheckFailsOnBlankImage:blank-image PageRefusesBadVerdict:bad-verdict)
  string(REPLACE ":" ";" _pair ${_pair})
  list(GET _pair 0 _name)
  list(GET _pair 1 _case)
  add_test(NAME Report.${_name}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report/report_page_test.sh ${_case})
  set_tests_properties(Report.${_name} PROPERTIES LABELS report TIMEOUT 120)
endforeach()
# `sarnwalk reproduce` end to end on a few figures (tests/report/reproduce_test.sh)
foreach(_pair ReproducedPageLoads:page SameReportForAnyJobs:jobs RefusesBadInput:bad-input)
  string(REPLACE ":" ";" _pair ${_pair})
  list(GET _pair 0 _name)
  list(GET _pair 1 _case)
  add_test(NAME Report.${_name}
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report/reproduce_test.sh
                   ${CMAKE_BINARY_DIR}/sarnwalk ${_case})
  set_tests_properties(Report.${_name} PROPERTIES LABELS report TIMEOUT 300)
endforeach()

# Benchmarks: bench/*_bench.cc -> one Google Benchmark executable each, built by the target
# `benchmarks` (`make bench`), not by a plain build: the tests do not need them.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*_bench.cc)
add_custom_target(benchmarks)
foreach(b ${_benches})
  get_filename_component(_name ${b} NAME_WE)
  add_executable(${_name} EXCLUDE_FROM_ALL ${b})
  add_dependencies(benchmarks ${_name})
  target_compile_options(${_name} PRIVATE ${SARNWALK_WARNINGS})
  target_compile_definitions(${_name} PRIVATE SARNWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # bench/<module>_bench.cc links that module (and io); others link everything.
  string(REGEX REPLACE "_bench$" "" _bmod ${_name})
  if(TARGET sarnwalk_${_bmod})
    target_link_libraries(${_name} PRIVATE sarnwalk_${_bmod} sarnwalk_io benchmark::benchmark)
  else()
    target_link_libraries(${_name} PRIVATE sarnwalk_experiment benchmark::benchmark)
  endif()
endforeach()

# Peer comparison with ReservoirPy: bench/peers/run.sh (bench/peers/README.md).
add_executable(sarnwalk_rls_loop EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/bench/peers/sarnwalk_rls_loop.cc)
target_link_libraries(sarnwalk_rls_loop PRIVATE sarnwalk_reservoir)

# libFuzzer targets: fuzz/CMakeLists.txt, scripts/fuzz.sh (clang only, off by default).
option(SARNWALK_FUZZ "build the libFuzzer targets of fuzz/ (clang)" OFF)
if(SARNWALK_FUZZ)
  add_subdirectory(fuzz)
endif()
