find_package(benchmark REQUIRED)
file(GLOB ARENA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${ARENA_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_include_directories(${name} SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS})
  target_link_libraries(${name} PRIVATE arena benchmark::benchmark Pagmo::pagmo)
  target_compile_definitions(${name} PRIVATE ARENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ARENA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
endforeach()

# bench_environment compares the distance field with DynamicEDT3D, which only this benchmark links.
if(TARGET bench_environment)
  find_package(dynamicEDT3D REQUIRED)
  target_link_libraries(bench_environment PRIVATE ${DYNAMICEDT3D_LIBRARIES} ${OCTOMAP_LIBRARIES})
endif()

# Not a benchmark: random queries on the examples, re-checked from their result JSON by an independent checker.
add_executable(soak_random_queries soak_random_queries.cpp)
target_compile_options(soak_random_queries PRIVATE -Wall -Wextra)
target_link_libraries(soak_random_queries PRIVATE arena)
target_compile_definitions(soak_random_queries PRIVATE ARENA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# One random query per example in the Release suite, so that every change is re-checked independently.
add_test(NAME soak_random_queries COMMAND soak_random_queries --queries 1 --samples 5000)
set_tests_properties(soak_random_queries PROPERTIES LABELS soak TIMEOUT 600)
