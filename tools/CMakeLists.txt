# The command line: `sciagraph` (every command; tools/*.cpp) and `sciagraph-show`, which
# `sciagraph show` runs in its place (tools/show_cmd.cpp): only it links VTK's rendering modules
# (OpenGL, X, and MPI through InteractionStyle), whose loading cost every command at start.
set(SCIAGRAPH_CLI_STAGES
  sciagraph_core sciagraph_light sciagraph_view sciagraph_render sciagraph_io sciagraph_baselines
  sciagraph_float_pipeline sciagraph_invariants sciagraph_check sciagraph_sun sciagraph_study sciagraph_shade
  sciagraph_trace sciagraph_outputs)
file(GLOB SCIAGRAPH_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sciagraph_cli ${SCIAGRAPH_TOOL_SOURCES})
set_target_properties(sciagraph_cli PROPERTIES OUTPUT_NAME sciagraph)
target_link_libraries(sciagraph_cli PRIVATE ${SCIAGRAPH_CLI_STAGES} nlohmann_json::nlohmann_json)

add_executable(sciagraph_show_cli show/main.cpp show_cmd.cpp common.cpp huge_heap.cpp)
set_target_properties(sciagraph_show_cli PROPERTIES OUTPUT_NAME sciagraph-show)
target_compile_definitions(sciagraph_show_cli PRIVATE SCIAGRAPH_SHOW_HERE)
target_link_libraries(sciagraph_show_cli PRIVATE sciagraph::sciagraph nlohmann_json::nlohmann_json)
add_dependencies(sciagraph_cli sciagraph_show_cli)  # building sciagraph builds what its show runs

foreach(t sciagraph_cli sciagraph_show_cli)
  if(TARGET CLI11::CLI11)
    target_link_libraries(${t} PRIVATE CLI11::CLI11)
  endif()
  target_link_libraries(${t} PRIVATE ${SCIAGRAPH_MALLOC_LIB})
  if(SCIAGRAPH_MALLOC_LIB)
    target_compile_definitions(${t} PRIVATE SCIAGRAPH_HUGE_HEAP)
  endif()
endforeach()
install(TARGETS sciagraph_cli sciagraph_show_cli RUNTIME DESTINATION bin)
