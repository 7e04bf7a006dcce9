# Optional peer benchmarks: built only when the peer library is found.
# crocoddyl: `pip install crocoddyl` puts its C++ headers and CMake config
# under <site-packages>/cmeel.prefix (found through IT_CMEEL_PREFIXES or
# crocoddyl_DIR).
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
    "import os, sys; print(';'.join(os.path.join(p, 'cmeel.prefix') for p in sys.path if os.path.isdir(os.path.join(p, 'cmeel.prefix'))))"
  OUTPUT_VARIABLE IT_PEER_PREFIXES OUTPUT_STRIP_TRAILING_WHITESPACE)
list(APPEND CMAKE_PREFIX_PATH ${IT_PEER_PREFIXES})
find_package(crocoddyl CONFIG QUIET)
if(crocoddyl_FOUND)
  message(STATUS "impedance_transfer: crocoddyl ${crocoddyl_VERSION} found, building the ILQG peer benchmark")
  add_executable(impedance-transfer-bench-ilqg-crocoddyl ${CMAKE_CURRENT_SOURCE_DIR}/../ilqg.cpp)
  target_compile_definitions(impedance-transfer-bench-ilqg-crocoddyl PRIVATE IT_WITH_CROCODDYL)
  target_include_directories(impedance-transfer-bench-ilqg-crocoddyl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(impedance-transfer-bench-ilqg-crocoddyl PRIVATE impedance_transfer_core
                        crocoddyl::crocoddyl Threads::Threads)
else()
  message(STATUS "impedance_transfer: crocoddyl not found, skipping the ILQG peer benchmark")
endif()
