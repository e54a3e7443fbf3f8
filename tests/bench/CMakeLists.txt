find_package(benchmark REQUIRED)
add_executable(quern_bench quern_bench.cpp)
target_link_libraries(quern_bench PRIVATE quern_engine quern_generators benchmark::benchmark yaml-cpp quern_warnings)
set_target_properties(quern_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
