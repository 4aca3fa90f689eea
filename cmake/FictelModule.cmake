# Helpers shared by every module, test and benchmark.

add_library(fictel_headers INTERFACE)
target_include_directories(fictel_headers INTERFACE ${CMAKE_SOURCE_DIR}/include)
# Baked-in source path so the CLI and tests find models/ and configs/ from any working directory.
target_compile_definitions(fictel_headers INTERFACE "FICTEL_SOURCE_DIR=\"${CMAKE_SOURCE_DIR}\"")

add_library(fictel_warnings INTERFACE)
# C++ only: the one C source is idlc's generated DDS type (src/net), compiled as it comes.
set(_fictel_warning_flags -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
    -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wimplicit-fallthrough)
target_compile_options(fictel_warnings INTERFACE
                       "$<$<COMPILE_LANGUAGE:CXX>:${_fictel_warning_flags}>")
# GCC 12 reports false -Wrestrict positives inside libstdc++ for `"literal" + std::string` at -O3
# (GCC bug 105329); the warning is unusable until GCC 13.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(fictel_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
if(FICTEL_WERROR)
  target_compile_options(fictel_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()

# fictel_add_module(<name> SOURCES ... [DEPS ...])
# Declares the OBJECT library fictel_<name>. DEPS are other targets (Eigen3::Eigen, mujoco::mujoco,
# fictel_math, ...). Keep math/qp/replica/master/link free of MuJoCo.
function(fictel_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(fictel_${name} OBJECT ${ARG_SOURCES})
  target_link_libraries(fictel_${name} PUBLIC fictel_headers ${ARG_DEPS} PRIVATE fictel_warnings)
  set_target_properties(fictel_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# fictel_add_test(<name> SOURCES ... [CORE] [LIBS ...] [LABELS ...] [TIMEOUT s])
# One GoogleTest executable; each TEST() becomes a CTest test. It links libfictel, or with CORE
# only libfictel_core (no MuJoCo, YAML or JSON): a test of the core proves that it links alone.
function(fictel_add_test name)
  cmake_parse_arguments(ARG "CORE" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  # A build that runs only some labels (scripts/debug_check.sh) leaves the other executables out of
  # `all`: under the sanitizers with debug info each is ~300 MB, and CI's disk is finite.
  set(selected FALSE)
  foreach(label IN LISTS ARG_LABELS)
    if(label MATCHES "^(${FICTEL_TEST_LABELS})$")
      set(selected TRUE)
    endif()
  endforeach()
  add_executable(${name} ${ARG_SOURCES})
  if(NOT selected)
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
  if(ARG_CORE)
    set(lib fictel_core)
  else()
    set(lib fictel)
  endif()
  target_link_libraries(${name} PRIVATE ${lib} ${ARG_LIBS} GTest::gtest GTest::gtest_main
                        fictel_warnings)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(NOT selected)
    return()
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()
