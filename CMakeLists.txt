cmake_minimum_required(VERSION 3.18)
project(impedance_transfer LANGUAGES CXX)  # the version lives in pyproject.toml only

# The wheel builds the Python extension only; the C++ unit tests and the
# benchmarks are options for CI and developer builds.
option(IT_BUILD_PYTHON "Build the pybind11 extension module" ON)
option(IT_BUILD_TESTS "Build the C++ unit tests (ctest)" OFF)
option(IT_BUILD_BENCH "Build the benchmark binaries" OFF)
option(IT_DEV_INPLACE "Write the extension into python/impedance_transfer (development)" OFF)
option(IT_PREFER_SYSTEM_EIGEN "Use a system Eigen 3.4 before the cmeel-eigen wheel" OFF)
option(IT_OBJECT_CACHE "Reuse the extension's object files across pip's isolated builds (tools/objcache.py)" ON)
# pip (scikit-build-core sets SKBUILD) compiles the binding files that share most of their
# instantiations as one translation unit, so that a cold build does less work. A developer
# build compiles them one by one, so that a change recompiles one file.
if(DEFINED SKBUILD)
  set(IT_GROUPED_BINDINGS_DEFAULT ON)
else()
  set(IT_GROUPED_BINDINGS_DEFAULT OFF)
endif()
option(IT_GROUPED_BINDINGS "Compile the plant binding files as one unity group"
       ${IT_GROUPED_BINDINGS_DEFAULT})

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(IT_BUILD_PYTHON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
else()  # a C++-only build: the interpreter, if any, only locates the cmeel-eigen wheel
  find_package(Python 3.9 COMPONENTS Interpreter QUIET)
endif()

# Header-only dependencies (Eigen, pybind11) are staged into the build folder,
# one copy per version. pip builds in a fresh isolated environment each time;
# compiling against the staged copies keeps every compile command, and so the
# object files of a persistent build folder, valid from one build to the next.
set(IT_STAGE ${CMAKE_BINARY_DIR}/staged)
function(it_stage_headers name version source out_var)
  set(dest ${IT_STAGE}/${name}-${version})
  if(NOT EXISTS ${dest}/.complete)
    file(REMOVE_RECURSE ${dest})
    file(COPY ${source}/ DESTINATION ${dest})
    file(WRITE ${dest}/.complete "${source}\n")
  endif()
  set(${out_var} ${dest} PARENT_SCOPE)
endfunction()

# Eigen 3.4: a system copy if asked for, else the cmeel-eigen wheel (a build
# requirement: <site-packages>/cmeel.prefix/include/eigen3), else any Eigen CMake package.
set(IT_EIGEN_INCLUDE "")
if(IT_PREFER_SYSTEM_EIGEN)
  find_package(Eigen3 3.4 CONFIG QUIET)
  if(Eigen3_FOUND)
    get_target_property(IT_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  endif()
endif()
if(NOT IT_EIGEN_INCLUDE)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
      "import os, sys; print(next(d for d in (os.path.join(p, 'cmeel.prefix', 'include', 'eigen3') for p in sys.path) if os.path.isfile(os.path.join(d, 'Eigen', 'Core'))))"
    OUTPUT_VARIABLE IT_EIGEN_INCLUDE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT IT_EIGEN_INCLUDE)
  find_package(Eigen3 3.4 CONFIG REQUIRED)
  get_target_property(IT_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
endif()
file(STRINGS ${IT_EIGEN_INCLUDE}/Eigen/src/Core/util/Macros.h IT_EIGEN_VERSION_LINES
     REGEX "#define EIGEN_(WORLD|MAJOR|MINOR)_VERSION")
string(REGEX REPLACE ".*WORLD_VERSION ([0-9]+).*MAJOR_VERSION ([0-9]+).*MINOR_VERSION ([0-9]+).*"
       "\\1.\\2.\\3" IT_EIGEN_VERSION "${IT_EIGEN_VERSION_LINES}")
if(IT_EIGEN_VERSION VERSION_LESS 3.4)
  message(FATAL_ERROR "impedance_transfer needs Eigen >= 3.4, found ${IT_EIGEN_VERSION} in ${IT_EIGEN_INCLUDE}")
endif()
it_stage_headers(eigen ${IT_EIGEN_VERSION} ${IT_EIGEN_INCLUDE} IT_EIGEN_STAGED)
message(STATUS "impedance_transfer: Eigen ${IT_EIGEN_VERSION} from ${IT_EIGEN_INCLUDE}")

add_library(impedance_transfer_core INTERFACE)
target_include_directories(impedance_transfer_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
target_include_directories(impedance_transfer_core SYSTEM INTERFACE ${IT_EIGEN_STAGED})
target_compile_features(impedance_transfer_core INTERFACE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(impedance_transfer_core INTERFACE -Wall -Wextra -Wno-unused-parameter)
endif()

find_package(Threads REQUIRED)

# The installed C++ package (headers, impedance_transfer::core, its CMake configuration).
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/ImpedanceTransferPackage.cmake)

if(IT_BUILD_PYTHON)
  # pybind11 from the build environment's pybind11 package, staged like Eigen.
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c "import pybind11; print(pybind11.get_include()); print(pybind11.__version__)"
    OUTPUT_VARIABLE IT_PYBIND11_INFO OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE IT_PYBIND11_RC)
  if(NOT IT_PYBIND11_RC EQUAL 0)
    message(FATAL_ERROR "impedance_transfer: the pybind11 Python package is needed to build the extension")
  endif()
  string(REPLACE "\n" ";" IT_PYBIND11_INFO "${IT_PYBIND11_INFO}")
  list(GET IT_PYBIND11_INFO 0 IT_PYBIND11_INCLUDE)
  list(GET IT_PYBIND11_INFO 1 IT_PYBIND11_VERSION)
  it_stage_headers(pybind11 ${IT_PYBIND11_VERSION} ${IT_PYBIND11_INCLUDE} IT_PYBIND11_STAGED)

  # Longest compiles first, so that two cores stay busy to the end of a cold build; the
  # tracker first also in the link (IT_GROUPED_BINDINGS below).
  set(IT_BINDING_SOURCES tracker.cpp plants.cpp ilqg_arms.cpp dynamics.cpp ilqg.cpp ilqg_servo.cpp
                         open_loop.cpp module.cpp)
  list(TRANSFORM IT_BINDING_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/)
  file(GLOB IT_BINDING_FOUND ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/*.cpp)
  foreach(src ${IT_BINDING_FOUND})
    if(NOT src IN_LIST IT_BINDING_SOURCES)
      message(FATAL_ERROR "impedance_transfer: ${src} is not listed in IT_BINDING_SOURCES")
    endif()
  endforeach()
  Python_add_library(_core MODULE WITH_SOABI ${IT_BINDING_SOURCES})
  if(IT_GROUPED_BINDINGS)
    # One group shares most of its instantiations, the plants' physics and AD: plants,
    # dynamics and the module. The tracker and the ILQG files stay on their own: in a
    # larger unit their hot loops ran slower from Python (the tracker's batch by 4-11 %,
    # the wrist's hitting solve by 5-9 %). The tracker is a group of one
    # so that it comes first in the link (unity objects are linked before the others,
    # in the order of the sources), and the tracker's copies of the functions it shares
    # with the plants are the ones kept. Measured in bench/README.md.
    set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
    set(IT_PLANT_GROUP plants.cpp dynamics.cpp module.cpp)
    list(TRANSFORM IT_PLANT_GROUP PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/)
    set_source_files_properties(${IT_PLANT_GROUP} PROPERTIES UNITY_GROUP plants)
    set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/tracker.cpp
                                PROPERTIES UNITY_GROUP tracker)
  endif()
  target_include_directories(_core SYSTEM PRIVATE ${IT_PYBIND11_STAGED})
  target_link_libraries(_core PRIVATE impedance_transfer_core Threads::Threads)
  set_target_properties(_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(IT_OBJECT_CACHE)  # objects keyed by the preprocessed source, kept in the build folder
    set_target_properties(_core PROPERTIES CXX_COMPILER_LAUNCHER
      "${Python_EXECUTABLE};${CMAKE_CURRENT_SOURCE_DIR}/tools/objcache.py;${CMAKE_BINARY_DIR}/objcache")
  endif()
  install(TARGETS _core LIBRARY DESTINATION impedance_transfer)
  if(IT_DEV_INPLACE)  # developer build: put _core next to the Python sources
    set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                          ${CMAKE_CURRENT_SOURCE_DIR}/python/impedance_transfer)
  endif()
endif()

# Benchmarks: every bench/<topic>.cpp becomes `impedance-transfer-bench-<topic>`
# in the build folder. Optional peer targets (bench/peers/) are added only when
# the peer library is found.
if(IT_BUILD_BENCH)
  file(GLOB IT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${IT_BENCH_SOURCES})
    get_filename_component(topic ${src} NAME_WE)
    set(target impedance-transfer-bench-${topic})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE impedance_transfer_core Threads::Threads)
  endforeach()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/peers/CMakeLists.txt)
    add_subdirectory(bench/peers)
  endif()
endif()

# C++ unit tests: cpp/tests/<name>.cpp becomes `impedance-transfer-cpp-<name>`
# (ctest runs them; tests/test_cpp.py finds them through conftest.cpp_binary).
if(IT_BUILD_TESTS)
  enable_testing()
  file(GLOB IT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/tests/*.cpp)
  foreach(src ${IT_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(cpp_${name} ${src})
    target_link_libraries(cpp_${name} PRIVATE impedance_transfer_core Threads::Threads)
    set_target_properties(cpp_${name} PROPERTIES OUTPUT_NAME impedance-transfer-cpp-${name})
    add_test(NAME ${name} COMMAND cpp_${name})
  endforeach()
endif()
