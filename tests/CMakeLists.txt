# One test executable (few link steps on 2 cores); CTest runs it once per suite so that every
# suite, and every data scene with an expected answer, is its own named test.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
file(GLOB SCIAGRAPH_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
# The libFuzzer mains (tests/fuzz/CMakeLists.txt, SCIAGRAPH_FUZZ); their entries are tested here.
list(FILTER SCIAGRAPH_TEST_SOURCES EXCLUDE REGEX "/fuzz/fuzz_(mesh|scene|light_pass)\\.cpp$")
add_executable(sciagraph_tests ${SCIAGRAPH_TEST_SOURCES})
target_link_libraries(sciagraph_tests PRIVATE sciagraph::sciagraph Boost::unit_test_framework
                      nlohmann_json::nlohmann_json VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_include_directories(sciagraph_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_definitions(sciagraph_tests PRIVATE
  SCIAGRAPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data" BOOST_TEST_DYN_LINK)

# Suites: keep in step with the BOOST_AUTO_TEST_SUITE names in the sources.
set(SCIAGRAPH_SUITES kernel scene mesh_io scene_json writers raster shadows_analytic
    shadows_invariants shadows_oracle shadows_degenerate view_pass depth_order_dag view_writers robustness accuracy
    baselines_float_pipeline baselines_sampled
    fuzz_regressions cityjson geojson)
foreach(suite ${SCIAGRAPH_SUITES})
  add_test(NAME ${suite} COMMAND sciagraph_tests --run_test=${suite} --log_level=test_suite)
endforeach()

# Every data scene with an expected answer is its own test.
file(GLOB SCIAGRAPH_EXPECTED CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/scenes/*.expected.json)
foreach(expected ${SCIAGRAPH_EXPECTED})
  get_filename_component(name ${expected} NAME)
  string(REPLACE ".expected.json" "" name ${name})
  add_test(NAME scene:${name} COMMAND sciagraph_tests --run_test=data_scenes -- ${expected})
endforeach()

# Bad input: every file under data/bad/ must fail with its expected message (see data/bad/README.md).
file(GLOB SCIAGRAPH_BAD CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/bad/*)
list(FILTER SCIAGRAPH_BAD EXCLUDE REGEX "(README.md|\\.expected)$")
foreach(bad ${SCIAGRAPH_BAD})
  get_filename_component(name ${bad} NAME)
  add_test(NAME bad:${name} COMMAND sciagraph_tests --run_test=bad_input -- ${bad})
endforeach()

target_link_libraries(sciagraph_tests PRIVATE ${SCIAGRAPH_MALLOC_LIB})

# The command line end to end: `sciagraph bench --quick --robustness` runs every method (each
# float one in a child process) on the lecture scene, a city and the quick robustness set; it
# exits non-zero if the exact method ever disagrees with the exact oracle.
if(TARGET sciagraph_cli)
  add_test(NAME cli:bench-quick
           COMMAND sciagraph_cli bench --quick --robustness -o ${CMAKE_CURRENT_BINARY_DIR}/cli-bench)
  set_tests_properties(cli:bench-quick PROPERTIES
                       PASS_REGULAR_EXPRESSION "exact method 0 disagreements with the oracle" TIMEOUT 900)
endif()
