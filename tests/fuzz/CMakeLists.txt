# libFuzzer targets (SCIAGRAPH_FUZZ, Clang): each is one LLVMFuzzerTestOneInput over the entry
# functions of fuzz_entries.cpp, which the test suite `fuzz_regressions` runs too.
# Keep the list in step with the filter in tests/CMakeLists.txt.
add_library(sciagraph_fuzz_entries OBJECT fuzz_entries.cpp)
target_link_libraries(sciagraph_fuzz_entries PUBLIC sciagraph::sciagraph)
foreach(target fuzz_mesh fuzz_scene fuzz_light_pass)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sciagraph_fuzz_entries)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
