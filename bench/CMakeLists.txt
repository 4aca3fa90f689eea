# Every bench/*_bench.cpp registers Google Benchmark entries. They are compiled once into an object
# library used by both the standalone `fictel_bench` binary and the `fictel bench` subcommand.
file(GLOB FICTEL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_library(fictel_benchmarks OBJECT latency_stats.cpp bench_runner.cpp ${FICTEL_BENCH_SOURCES})
target_include_directories(fictel_benchmarks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fictel_benchmarks PUBLIC fictel benchmark::benchmark nlohmann_json::nlohmann_json
                      PRIVATE fictel_warnings)
if(TARGET fictel_alglib)
  target_link_libraries(fictel_benchmarks PUBLIC fictel_alglib)
  target_compile_definitions(fictel_benchmarks PUBLIC FICTEL_HAVE_ALGLIB=1)
endif()

add_executable(fictel_bench bench_main.cpp)
target_link_libraries(fictel_bench PRIVATE fictel_benchmarks fictel_warnings)
