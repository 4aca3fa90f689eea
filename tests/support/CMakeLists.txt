# Shared by every test that proves a real-time path allocates nothing.
add_library(fictel_test_alloc_counter OBJECT alloc_counter.cpp)
target_include_directories(fictel_test_alloc_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fictel_test_alloc_counter PRIVATE fictel_warnings)
fictel_add_test(test_alloc_counter SOURCES alloc_counter_test.cpp LIBS fictel_test_alloc_counter
                LABELS unit)
# Headers only (child_process.h): tests that run the built binary.
add_library(fictel_test_support_headers INTERFACE)
target_include_directories(fictel_test_support_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
