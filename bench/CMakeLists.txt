add_executable(bench_light_pass bench_light_pass.cpp)
target_link_libraries(bench_light_pass PRIVATE sciagraph::sciagraph)

target_link_libraries(bench_light_pass PRIVATE ${SCIAGRAPH_MALLOC_LIB})

add_executable(bench_view bench_view.cpp)
target_link_libraries(bench_view PRIVATE sciagraph::sciagraph ${SCIAGRAPH_MALLOC_LIB})

# A generated city as a scene file, for the command line (`sciagraph shadows city.json --jobs N`).
add_executable(city_scene city_scene.cpp)
target_link_libraries(city_scene PRIVATE sciagraph_core)

# The POV-Ray export of any input, for bench/trace.sh until `sciagraph trace --povray` lands.
add_executable(pov_export pov_export.cpp)
target_link_libraries(pov_export PRIVATE sciagraph::sciagraph)
