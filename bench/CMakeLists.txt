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

# Rays per second of the ray tracer's acceleration structures (trace/accel.h), each kind, 1 and
# 2 threads; the private header for the Embree batch modes (rtcIntersect1, packets, streams).
add_executable(trace_rays trace_rays.cpp)
target_include_directories(trace_rays PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_definitions(trace_rays PRIVATE SCIAGRAPH_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(trace_rays PRIVATE sciagraph::sciagraph Threads::Threads ${SCIAGRAPH_MALLOC_LIB})


# What a page first written costs (fresh, huge pages, copy-on-write after a fork): the price of
# the light pass's forked workers on a given machine (docs/pipeline.md 8a).
add_executable(page_cost page_cost.cpp)
