cmake_minimum_required(VERSION 3.18)
project(impedance_transfer VERSION 0.1.0 LANGUAGES CXX)

# One build: the Python extension, the C++ unit tests and the benchmark binaries.
option(IT_BUILD_PYTHON "Build the pybind11 extension module" ON)
option(IT_BUILD_TESTS "Build the C++ unit tests (ctest)" OFF)
option(IT_BUILD_BENCH "Build the benchmark binaries" ON)
option(IT_DEV_INPLACE "Write the extension into python/impedance_transfer (development)" OFF)
option(IT_PREFER_SYSTEM_EIGEN "Use a system Eigen 3.4 before the cmeel-eigen wheel" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)

# Eigen 3.4: the cmeel-eigen wheel (a build requirement) puts a CMake package
# under <site-packages>/cmeel.prefix; a system Eigen may override it.
if(IT_PREFER_SYSTEM_EIGEN)
  find_package(Eigen3 3.4 CONFIG QUIET)
endif()
if(NOT Eigen3_FOUND)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
      "import os, sys; print(';'.join(os.path.join(p, 'cmeel.prefix') for p in sys.path if os.path.isdir(os.path.join(p, 'cmeel.prefix'))))"
    OUTPUT_VARIABLE IT_CMEEL_PREFIXES OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_package(Eigen3 3.4 CONFIG PATHS ${IT_CMEEL_PREFIXES} PATH_SUFFIXES share/eigen3/cmake)
endif()
if(NOT Eigen3_FOUND)
  find_package(Eigen3 3.4 CONFIG REQUIRED)
endif()
message(STATUS "impedance_transfer: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")

add_library(impedance_transfer_core INTERFACE)
target_include_directories(impedance_transfer_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
target_link_libraries(impedance_transfer_core INTERFACE Eigen3::Eigen)
target_compile_features(impedance_transfer_core INTERFACE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(impedance_transfer_core INTERFACE -Wall -Wextra -Wno-unused-parameter)
endif()

find_package(Threads REQUIRED)

if(IT_BUILD_PYTHON)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB IT_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/*.cpp)
  pybind11_add_module(_core ${IT_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE impedance_transfer_core Threads::Threads)
  install(TARGETS _core LIBRARY DESTINATION impedance_transfer)
  if(IT_DEV_INPLACE)  # developer build: put _core next to the Python sources
    set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                          ${CMAKE_CURRENT_SOURCE_DIR}/python/impedance_transfer)
  endif()
endif()

# Benchmarks: every bench/<topic>.cpp becomes `impedance-transfer-bench-<topic>`
# (installed on PATH by `pip install .`). Optional peer targets (bench/peers/)
# are added only when the peer library is found.
if(IT_BUILD_BENCH)
  file(GLOB IT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${IT_BENCH_SOURCES})
    get_filename_component(topic ${src} NAME_WE)
    set(target impedance-transfer-bench-${topic})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE impedance_transfer_core Threads::Threads)
    if(DEFINED SKBUILD_SCRIPTS_DIR)
      install(TARGETS ${target} RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
    else()
      install(TARGETS ${target} RUNTIME DESTINATION bin)
    endif()
  endforeach()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/peers/CMakeLists.txt)
    add_subdirectory(bench/peers)
  endif()
endif()

if(IT_BUILD_TESTS)
  enable_testing()
  file(GLOB IT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/tests/*.cpp)
  foreach(src ${IT_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(cpp_${name} ${src})
    target_link_libraries(cpp_${name} PRIVATE impedance_transfer_core Threads::Threads)
    add_test(NAME ${name} COMMAND cpp_${name})
    # Installed too (impedance-transfer-cpp-<name>), so tests/test_cpp.py runs them after pip install.
    set_target_properties(cpp_${name} PROPERTIES OUTPUT_NAME impedance-transfer-cpp-${name})
    if(DEFINED SKBUILD_SCRIPTS_DIR)
      install(TARGETS cpp_${name} RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
    endif()
  endforeach()
endif()
