add_executable(bench_light_pass bench_light_pass.cpp)
target_link_libraries(bench_light_pass PRIVATE sciagraph::sciagraph)

target_link_libraries(bench_light_pass PRIVATE ${SCIAGRAPH_MALLOC_LIB})
