# Optional peer benchmarks: built only when the peer library is found.
#
# crocoddyl: `pip install crocoddyl` puts its C++ headers and library under
# <site-packages>/cmeel.prefix. Its CMake config (find_package(crocoddyl))
# pulls pinocchio's config, which fails in the wheel layout on a missing
# urdfdom_headers package, and a failing find_dependency aborts the whole
# configure even with QUIET. The core solvers we use (ShootingProblem,
# BoxFDDP, BoxDDP, a custom action model) need only crocoddyl's headers, its
# library, Eigen and Boost headers, so we locate those directly.
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
    "import os, sys; print(';'.join(os.path.join(p, 'cmeel.prefix') for p in sys.path if os.path.isdir(os.path.join(p, 'cmeel.prefix'))))"
  OUTPUT_VARIABLE IT_PEER_PREFIXES OUTPUT_STRIP_TRAILING_WHITESPACE)
find_path(IT_CROCODDYL_INCLUDE crocoddyl/core/solvers/box-fddp.hpp
          HINTS ${IT_PEER_PREFIXES} PATH_SUFFIXES include)
find_library(IT_CROCODDYL_LIBRARY crocoddyl HINTS ${IT_PEER_PREFIXES} PATH_SUFFIXES lib)
find_path(IT_BOOST_INCLUDE boost/version.hpp HINTS ${IT_PEER_PREFIXES} PATH_SUFFIXES include)
if(IT_CROCODDYL_INCLUDE AND IT_CROCODDYL_LIBRARY AND IT_BOOST_INCLUDE)
  message(STATUS "impedance_transfer: crocoddyl at ${IT_CROCODDYL_LIBRARY}, building the crocoddyl peer benchmarks")
  get_filename_component(IT_CROCODDYL_LIBDIR ${IT_CROCODDYL_LIBRARY} DIRECTORY)
  # impedance-transfer-bench-<topic>-crocoddyl from bench/<topic>.cpp with IT_WITH_CROCODDYL.
  function(it_crocoddyl_peer topic)
    set(target impedance-transfer-bench-${topic}-crocoddyl)
    add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/../${topic}.cpp)
    target_compile_definitions(${target} PRIVATE IT_WITH_CROCODDYL)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${IT_CROCODDYL_INCLUDE}
                               ${IT_BOOST_INCLUDE})
    target_link_libraries(${target} PRIVATE impedance_transfer_core ${IT_CROCODDYL_LIBRARY}
                          Threads::Threads)
    # RPATH (not RUNPATH) so that libcrocoddyl finds its own dependencies in the same prefix.
    set_target_properties(${target} PROPERTIES BUILD_RPATH ${IT_CROCODDYL_LIBDIR})
    if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
      target_link_options(${target} PRIVATE -Wl,--disable-new-dtags)
    endif()
  endfunction()
  it_crocoddyl_peer(ilqg)  # VSA pendulum (crocoddyl_pendulum.hpp)
  it_crocoddyl_peer(arm)   # six-muscle arm reach (crocoddyl_arm.hpp)
else()
  message(STATUS "impedance_transfer: crocoddyl not found, skipping the crocoddyl peer benchmarks")
endif()
