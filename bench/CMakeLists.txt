add_executable(bench_light_pass bench_light_pass.cpp)
target_link_libraries(bench_light_pass PRIVATE sciagraph::sciagraph)

target_link_libraries(bench_light_pass PRIVATE ${SCIAGRAPH_MALLOC_LIB})

add_executable(bench_view bench_view.cpp)
target_link_libraries(bench_view PRIVATE sciagraph::sciagraph ${SCIAGRAPH_MALLOC_LIB})

# A generated city as a scene file, for the command line (`sciagraph shadows city.json --jobs N`).
add_executable(city_scene city_scene.cpp)
target_link_libraries(city_scene PRIVATE sciagraph_core)

# Root finding per ray (trace/roots.h) for the degrees the tracer meets: 2 (sphere), 4 (torus), 8.
add_executable(bench_trace_roots trace_roots.cpp)
target_link_libraries(bench_trace_roots PRIVATE sciagraph_trace)
