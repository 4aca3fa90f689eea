cmake_minimum_required(VERSION 3.22)
project(fictel VERSION 0.1.0 DESCRIPTION "Fractal Impedance Control teleoperation stack" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FICTEL_WERROR "Treat compiler warnings as errors" ON)
option(FICTEL_BUILD_TESTS "Build the GoogleTest suite" ON)
set(FICTEL_TEST_LABELS ".*" CACHE STRING
    "Regular expression: build and register only the test executables with a matching label")
option(FICTEL_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(FICTEL_FUZZ "Build the libFuzzer targets in fuzz/ (Clang; instruments every module)" OFF)
# The long campaigns of the config targets also run on an `undefined`-only build: ASan's allocator
# is most of their cost (yaml-cpp allocates for every node); their corpora are then replayed on
# the default build (docs/fuzzing.md).
set(FICTEL_FUZZ_SANITIZERS "address,undefined" CACHE STRING
    "Sanitizers of the FICTEL_FUZZ build (-fsanitize list, with the fuzzer's coverage)")

include(cmake/FictelModule.cmake)

if(FICTEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FICTEL_FUZZ needs Clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for the fuzzer and both sanitizers in everything the targets link; a UBSan report
  # aborts like an ASan one, so the fuzzer records it as a crash.
  if(NOT FICTEL_FUZZ_SANITIZERS MATCHES "^(address,undefined|undefined,address|undefined)$")
    message(FATAL_ERROR "FICTEL_FUZZ_SANITIZERS must be address,undefined or undefined "
                        "(is '${FICTEL_FUZZ_SANITIZERS}')")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,${FICTEL_FUZZ_SANITIZERS}
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FICTEL_FUZZ_SANITIZERS})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
# Debian bookworm's mujocoTargets.cmake lists /usr/include/libqhull_r/ (a libqhull-dev path that
# MuJoCo's public headers never include), and CMake refuses imported targets whose include
# directories are missing: keep only the directories that exist.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing_includes "")
foreach(dir IN LISTS _mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND _mujoco_existing_includes "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                                                "${_mujoco_existing_includes}")
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)  # the headless snapshots (sim/offscreen_renderer.h)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(benchmark REQUIRED)
find_package(CycloneDDS REQUIRED)  # the link between two hosts (src/net)
# ALGLIB is only a test and benchmark oracle for the QP solver, never a dependency of libfictel.
find_package(ALGLIB QUIET)
if(ALGLIB_FOUND)
  add_library(fictel_alglib INTERFACE)
  target_include_directories(fictel_alglib SYSTEM INTERFACE ${ALGLIB_INCLUDE_DIRS})
  target_link_libraries(fictel_alglib INTERFACE ${ALGLIB_LIB})
endif()

# Every block of the paper's Fig. 1 is one module (one folder), an OBJECT library. Two libraries
# bundle them: fictel_core — math, qp, the FIC law, link, replica, master and robot's interface
# (header-only): Eigen only, what an application on real hardware (libfranka, a haptic SDK)
# links — and fictel, the core plus the MuJoCo robot model, config (YAML), the simulated plant
# and devices and the scenarios. The allowed includes between modules are checked by
# tests/layers (CTest label `layers`).
set(FICTEL_CORE_MODULES math qp fic link replica master)
set(FICTEL_MODULES ${FICTEL_CORE_MODULES} robot config sim net scenarios console)
foreach(mod IN LISTS FICTEL_MODULES)
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/${mod}/CMakeLists.txt)
    add_subdirectory(src/${mod})
  endif()
endforeach()

add_library(fictel_core STATIC)
set_target_properties(fictel_core PROPERTIES OUTPUT_NAME fictel_core LINKER_LANGUAGE CXX)
foreach(mod IN LISTS FICTEL_CORE_MODULES)
  target_link_libraries(fictel_core PUBLIC fictel_${mod})
endforeach()
target_link_libraries(fictel_core PUBLIC fictel_headers Eigen3::Eigen)

add_library(fictel STATIC)
set_target_properties(fictel PROPERTIES OUTPUT_NAME fictel LINKER_LANGUAGE CXX)
foreach(mod IN LISTS FICTEL_MODULES)
  if(TARGET fictel_${mod} AND NOT mod IN_LIST FICTEL_CORE_MODULES)
    target_link_libraries(fictel PUBLIC fictel_${mod})
  endif()
endforeach()
target_link_libraries(fictel PUBLIC fictel_core fictel_headers)

if(FICTEL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(apps/fictel)
if(FICTEL_FUZZ)
  add_subdirectory(fuzz)
endif()
include(cmake/Install.cmake)

if(FICTEL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests/support)
  foreach(mod IN LISTS FICTEL_MODULES ITEMS apps integration layers install)
    if(EXISTS ${CMAKE_SOURCE_DIR}/tests/${mod}/CMakeLists.txt)
      add_subdirectory(tests/${mod})
    endif()
  endforeach()
endif()
