# Two test executables (few link steps on 2 cores), mirroring the stages (tests/<stage>/):
#   sciagraph_exact_tests  core, light, view — linked against the exact stages only (CGAL, GMP),
#                          no VTK, OpenMesh, PNG or Embree (checked: test layering:exact-link);
#   sciagraph_tests        render, io, baselines, check, sun, study, shade, trace, fuzz regressions.
# CTest runs each suite as its own named test, and every data file with an expected answer too.
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

add_library(sciagraph_test_support STATIC support.cpp)
target_link_libraries(sciagraph_test_support PUBLIC sciagraph_invariants Boost::unit_test_framework)
target_include_directories(sciagraph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/lib/src)
target_compile_definitions(sciagraph_test_support PUBLIC
  SCIAGRAPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data" BOOST_TEST_DYN_LINK)

file(GLOB SCIAGRAPH_EXACT_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/light/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
add_executable(sciagraph_exact_tests main.cpp ${SCIAGRAPH_EXACT_TEST_SOURCES})
target_link_libraries(sciagraph_exact_tests PRIVATE sciagraph_view sciagraph_test_support ${SCIAGRAPH_MALLOC_LIB})

file(GLOB SCIAGRAPH_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/check/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sun/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/study/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shade/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/trace/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/show/*.cpp)
# The libFuzzer mains (tests/fuzz/CMakeLists.txt, SCIAGRAPH_FUZZ); their entries are tested here.
list(FILTER SCIAGRAPH_TEST_SOURCES EXCLUDE REGEX "/fuzz/fuzz_(mesh|scene|light_pass)\\.cpp$")
add_executable(sciagraph_tests main.cpp ${SCIAGRAPH_TEST_SOURCES})
target_link_libraries(sciagraph_tests PRIVATE sciagraph::sciagraph sciagraph_test_support
                      nlohmann_json::nlohmann_json VTK::CommonCore VTK::CommonDataModel VTK::IOXML
                      ${SCIAGRAPH_MALLOC_LIB})

# Suites: keep in step with the BOOST_AUTO_TEST_SUITE names in the sources.
set(SCIAGRAPH_EXACT_SUITES kernel scene face_select shadows_receivers shadows_analytic shadows_invariants shadows_oracle
    shadows_degenerate shadows_solids shadows_realistic shadows_big_faces shadows_holes real_orientation shadows_jobs view_pass depth_order_dag view_transparency algebraic_surfaces)
set(SCIAGRAPH_SUITES mesh_io scene_json materials_io cityjson geojson city_outputs writers raster view_writers robustness accuracy
    baselines_float_pipeline baselines_sampled fuzz_regressions sun_spa sun_time
    study_series study_crs_north study_sun_path study_sun_hours study_standards
    shade_render shade_lighting shade_texture
    trace_tracer trace_roots trace_surfaces trace_accel surfaces_io trace_povray)
foreach(suite ${SCIAGRAPH_EXACT_SUITES})
  add_test(NAME ${suite} COMMAND sciagraph_exact_tests --run_test=${suite} --log_level=test_suite)
endforeach()
foreach(suite ${SCIAGRAPH_SUITES})
  add_test(NAME ${suite} COMMAND sciagraph_tests --run_test=${suite} --log_level=test_suite)
endforeach()

# The 3D pictures (show/) need an X display: their suite (show_pictures) runs under xvfb-run (a 24-bit screen:
# colours are compared byte for byte), as do the `sciagraph show` commands below (which start it
# themselves). Label `xvfb`: Mesa and X under the sanitizers (scripts/sanitize.sh excludes it).
# (-n: the search for a free display starts from the shell's pid, as the command does.)
add_test(NAME show_pictures
         COMMAND sh -c "exec xvfb-run -a -n $((100 + $$ % 20000)) -s '-screen 0 1280x1024x24' $<TARGET_FILE:sciagraph_tests> --run_test=show_pictures --log_level=test_suite")
set_tests_properties(show_pictures PROPERTIES LABELS xvfb TIMEOUT 120 RESOURCE_LOCK xvfb)

# The exact stages' tests link no VTK, OpenMesh, PNG or Embree (issue: the house).
add_test(NAME layering:exact-link
         COMMAND sh -c "! ldd $<TARGET_FILE:sciagraph_exact_tests> | grep -Ei 'vtk|openmesh|png|embree'")

# The float pipeline's shared object exports its two entry points and nothing of the exact stages
# it links (an executable would otherwise call the shared object's copies; lib/CMakeLists.txt).
add_test(NAME layering:float-pipeline-exports
         COMMAND sh -c "test \"$(nm -D --defined-only $<TARGET_FILE:sciagraph_float_pipeline> | c++filt | grep -c 'sciagraph::')\" = 2")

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

# The command line end to end: `sciagraph bench --quick --robustness` runs every method (each
# float one in a child process) on the lecture scene, a city and the quick robustness set; it
# exits non-zero if the exact method ever disagrees with the exact oracle.
if(TARGET sciagraph_cli)
  add_test(NAME cli:bench-quick
           COMMAND sciagraph_cli bench --quick --robustness -o ${CMAKE_CURRENT_BINARY_DIR}/cli-bench)
  set_tests_properties(cli:bench-quick PROPERTIES
                       PASS_REGULAR_EXPRESSION "exact method 0 disagreements with the oracle" TIMEOUT 900)

  # --formats: only the outputs named are written, and the summary line lists only them; an
  # unknown name is an error naming it (exit 2, nothing written).
  set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli-formats)
  set(lecture ${PROJECT_SOURCE_DIR}/data/scenes/lecture.json)
  add_test(NAME cli:shadows-formats
           COMMAND sh -c "rm -rf '${cli_out}/s' && out=$($<TARGET_FILE:sciagraph_cli> shadows '${lecture}' --formats json,svg -o '${cli_out}/s') && echo \"$out\" && echo \"$out\" | grep -q 'wrote [^ ]*/shadows.svg, [^ ]*/summary.json$' && test -s '${cli_out}/s/shadows.svg' -a -s '${cli_out}/s/summary.json' -a ! -e '${cli_out}/s/shadows.png' -a ! -e '${cli_out}/s/shadows.vtp'")
  add_test(NAME cli:view-formats
           COMMAND sh -c "rm -rf '${cli_out}/v' && out=$($<TARGET_FILE:sciagraph_cli> view '${lecture}' --formats png,vtp -o '${cli_out}/v') && echo \"$out\" && echo \"$out\" | grep -q 'wrote [^ ]*/view.png, [^ ]*/view.vtp$' && test -s '${cli_out}/v/view.png' -a -s '${cli_out}/v/view.vtp' -a ! -e '${cli_out}/v/view.svg' -a ! -e '${cli_out}/v/depth_order.json'")
  # Outputs are written side by side in forked processes (outputs/parallel.h): the same files as
  # one process writes (summary.json but its timings), and a writer that fails in a child is
  # the command's error (exit 2, the file named) while every other file is still written.
  add_test(NAME cli:outputs-parallel
           COMMAND sh -c "rm -rf '${cli_out}/p1' '${cli_out}/p2' && $<TARGET_FILE:sciagraph_cli> shadows '${lecture}' -q --jobs 1 -o '${cli_out}/p1' && $<TARGET_FILE:sciagraph_cli> shadows '${lecture}' -q --jobs 2 -o '${cli_out}/p2' && for f in shadows.svg shadows.png shadows.vtp; do cmp '${cli_out}/p1/'$f '${cli_out}/p2/'$f || exit 1; done && grep -v seconds '${cli_out}/p1/summary.json' > '${cli_out}/p1.json' && grep -v seconds '${cli_out}/p2/summary.json' | cmp - '${cli_out}/p1.json'")
  add_test(NAME cli:outputs-error-in-child
           COMMAND sh -c "rm -rf '${cli_out}/e' && mkdir -p '${cli_out}/e/shadows.svg' && out=$($<TARGET_FILE:sciagraph_cli> shadows '${lecture}' -q --jobs 2 -o '${cli_out}/e' 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q 'error: [^ ]*/e/shadows.svg: cannot write' && test -s '${cli_out}/e/shadows.png' -a -s '${cli_out}/e/shadows.vtp' -a -s '${cli_out}/e/summary.json'")
  add_test(NAME cli:formats-unknown
           COMMAND sh -c "rm -rf '${cli_out}/u'; out=$($<TARGET_FILE:sciagraph_cli> shadows '${lecture}' --formats svg,gif -o '${cli_out}/u' 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -e '--formats svg,gif: unknown format .gif. (expected svg, png, vtp, json)' && test ! -e '${cli_out}/u'")
  # --sun reads its decimals exactly (0.4 is 2/5), and summary.json says so; the run is on a
  # CityJSON file, which the command reads on its integer grid (io/load.h grid_units).
  set(dh ${PROJECT_SOURCE_DIR}/data/cityjson/DH_01_subs.city.json)
  add_test(NAME cli:sun-exact-decimals
           COMMAND sh -c "rm -rf '${cli_out}/d' && $<TARGET_FILE:sciagraph_cli> shadows '${dh}' -q --sun 0.4,-0.7,0.6 --formats json -o '${cli_out}/d' && grep -A4 direction_exact '${cli_out}/d/summary.json' | tr -d ' \\n' | grep -q '\\[\"2/5\",\"-7/10\",\"3/5\"\\]'")
  # bench reads a CityJSON file on its integer grid too, and writes its areas in real units: the
  # exact method's shadow total in bench.csv (9 significant digits) is summary.json's.
  add_test(NAME cli:bench-city-real-areas
           COMMAND sh -c "rm -rf '${cli_out}/b' && $<TARGET_FILE:sciagraph_cli> bench '${dh}' --sun 0.4,-0.7,0.6 --method exact -o '${cli_out}/b/bench' && $<TARGET_FILE:sciagraph_cli> shadows '${dh}' -q --sun 0.4,-0.7,0.6 --formats json -o '${cli_out}/b/shadows' && python3 -c \"import csv, json, sys; b = float(next(csv.DictReader(open(sys.argv[1])))['shadow_exact']); s = json.load(open(sys.argv[2]))['lights'][0]['totals']['shadow_area']; print(b, s); sys.exit(0 if s > 1 and abs(b - s) <= 1e-8 * s else 1)\" '${cli_out}/b/bench/bench.csv' '${cli_out}/b/shadows/summary.json'")
  # Shading settings: the scene file's "shading" gives It and d0 (a copy of the lecture scene with
  # ambient 0.3 draws the same PNGs as --ambient 0.3), and --ambient changes the pictures.
  add_test(NAME cli:shading-settings
           COMMAND sh -c "rm -rf '${cli_out}/sh' && mkdir -p '${cli_out}/sh' && sed '1s/^{/{\"shading\": {\"ambient\": 0.3, \"d0\": 2},/' '${lecture}' > '${cli_out}/sh/lecture.json' && $<TARGET_FILE:sciagraph_cli> shadows '${cli_out}/sh/lecture.json' -q --formats png,svg -o '${cli_out}/sh/scene' && $<TARGET_FILE:sciagraph_cli> shadows '${lecture}' -q --ambient 0.3 --d0 2 --formats png,svg -o '${cli_out}/sh/cli' && $<TARGET_FILE:sciagraph_cli> shadows '${lecture}' -q --formats png -o '${cli_out}/sh/default' && cmp '${cli_out}/sh/scene/shadows.png' '${cli_out}/sh/cli/shadows.png' && ! cmp -s '${cli_out}/sh/scene/shadows.png' '${cli_out}/sh/default/shadows.png' && cmp '${cli_out}/sh/scene/shadows.svg' '${cli_out}/sh/cli/shadows.svg'")
  # `sciagraph render`: the material sheet (every model, textures, glass) at a small size with each
  # shading method and 16-bit output; the summary names the file; the texture lookups and the
  # composited pixels are counted (textures and glass are really used); a bad option is one line
  # naming it (exit 2), nothing written.
  set(sheet ${PROJECT_SOURCE_DIR}/data/scenes/material_sheet.json)
  foreach(sh flat gouraud phong)
    add_test(NAME cli:render-${sh}
             COMMAND sh -c "rm -rf '${cli_out}/r-${sh}' && out=$($<TARGET_FILE:sciagraph_cli> render '${sheet}' -q --width 240 --height 140 --shading ${sh} -o '${cli_out}/r-${sh}') && echo \"$out\" && echo \"$out\" | grep -q '${sh}, analytic coverage' && echo \"$out\" | grep -qv ' 0 texture lookups' && echo \"$out\" | grep -qv ' 0 composited' && echo \"$out\" | grep -q 'wrote [^ ]*/r-${sh}/render.png$' && test -s '${cli_out}/r-${sh}/render.png'")
  endforeach()
  add_test(NAME cli:render-16bit
           COMMAND sh -c "rm -rf '${cli_out}/r16' && $<TARGET_FILE:sciagraph_cli> render '${lecture}' -q --width 200 --height 150 --bits 16 --antialias ss2 --tone-map reinhard -o '${cli_out}/r16' && test \"$(od -An -tu1 -j24 -N2 '${cli_out}/r16/render.png' | tr -s ' ')\" = ' 16 2'")
  add_test(NAME cli:render-bad-option
           COMMAND sh -c "rm -rf '${cli_out}/rb'; out=$($<TARGET_FILE:sciagraph_cli> render '${lecture}' --shading smooth -o '${cli_out}/rb' 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -e \"--shading: unknown shading 'smooth' (flat, gouraud, phong)\" && test ! -e '${cli_out}/rb'")
  # `sciagraph trace`: the primary hits equal the exact map off the boundary pixels (--check exits
  # 1 otherwise), the summary names the levels and the file; a bad --accel is one line, exit 2.
  add_test(NAME cli:trace-check
           COMMAND sh -c "rm -rf '${cli_out}/tr' && out=$($<TARGET_FILE:sciagraph_cli> trace '${lecture}' -q --width 160 --height 120 --check -o '${cli_out}/tr') && echo \"$out\" && echo \"$out\" | grep -q ' 0 face and 0 shadow disagreements' && echo \"$out\" | grep -q 'wrote [^ ]*/tr/trace.png$' && test -s '${cli_out}/tr/trace.png'")
  add_test(NAME cli:trace-bad-option
           COMMAND sh -c "rm -rf '${cli_out}/tb'; out=$($<TARGET_FILE:sciagraph_cli> trace '${lecture}' --accel octree -o '${cli_out}/tb' 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -e \"--accel: unknown\" && test ! -e '${cli_out}/tb'")
  # Algebraic surfaces as tessellations: the gallery's summary lines say so (one line), its
  # view.vtp carries the cell data `tessellated` and its view.svg the class; the lecture's do not.
  set(gallery ${PROJECT_SOURCE_DIR}/data/scenes/gallery.json)
  add_test(NAME cli:surfaces-tessellated
           COMMAND sh -c "rm -rf '${cli_out}/g' && out=$($<TARGET_FILE:sciagraph_cli> view '${gallery}' -q --formats svg,vtp -o '${cli_out}/g') && echo \"$out\" && echo \"$out\" | grep -q '^view: [0-9]* faces (6 algebraic surfaces as tessellations: [0-9]* faces), ' && test $(echo \"$out\" | wc -l) -eq 1 && grep -q 'Name=.tessellated.' '${cli_out}/g/view.vtp' && grep -q 'class=.face tessellated.' '${cli_out}/g/view.svg' && out=$($<TARGET_FILE:sciagraph_cli> shadows '${gallery}' -q --formats json -o '${cli_out}/gs') && echo \"$out\" | grep -q '^shadows: [0-9]* faces (6 algebraic surfaces as tessellations' && out=$($<TARGET_FILE:sciagraph_cli> render '${gallery}' -q --width 160 --height 120 -o '${cli_out}/gr') && echo \"$out\" | grep -q '^render: [0-9]* faces (6 algebraic surfaces as tessellations' && $<TARGET_FILE:sciagraph_cli> view '${lecture}' -q --formats vtp -o '${cli_out}/gl' | grep -qv 'algebraic' && ! grep -q 'tessellated' '${cli_out}/gl/view.vtp'")
  # `sciagraph sun`: the report's published example end to end (its zenith and azimuth digits),
  # --json, and bad input as one line naming the option (exit 2).
  set(sun_example --lat 39.742476 --lon -105.1786 --time 2003-10-17T12:30:30 --tz -07:00 --elevation 1830.14 --pressure 820 --temperature 11 --delta-t 67 --delta-ut1 0)
  string(REPLACE ";" " " sun_example_args "${sun_example}")
  add_test(NAME cli:sun
           COMMAND sh -c "out=$($<TARGET_FILE:sciagraph_cli> sun ${sun_example_args}) && echo \"$out\" && echo \"$out\" | grep -q '^zenith     50.11162 deg' && echo \"$out\" | grep -q '^azimuth    194.34024 deg' && echo \"$out\" | grep -q '^sunrise    06:12:43' && echo \"$out\" | grep -q '^sunset     17:20:19' && echo \"$out\" | grep -q '^sun: azimuth 194.34 deg'")
  add_test(NAME cli:sun-json
           COMMAND sh -c "out=$($<TARGET_FILE:sciagraph_cli> sun --lat 78.2 --lon 15.6 --time 2026-06-21T12:00 --tz Europe/Oslo --json) && echo \"$out\" && echo \"$out\" | grep -q '\"day\": \"polar day\"' && echo \"$out\" | grep -q '\"sunrise\": null' && echo \"$out\" | grep -q '\"zone\": \"Europe/Oslo (CEST)\"'")
  add_test(NAME cli:sun-bad-zone
           COMMAND sh -c "out=$($<TARGET_FILE:sciagraph_cli> sun --lat 52 --lon 4.36 --time 2026-03-21T12:00 --tz Mars/Olympus 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && test \"$out\" = 'sciagraph: error: --tz Mars/Olympus: unknown time zone (expected an IANA name such as Europe/Amsterdam, Z, or +hh:mm)'")
  add_test(NAME cli:sun-bad-input
           COMMAND sh -c "out=$($<TARGET_FILE:sciagraph_cli> sun --lat 91 --lon 4.36 --time 2026-03-21T12:00 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q -e '--lat 91: outside' && out=$($<TARGET_FILE:sciagraph_cli> sun --lat 52 --lon 4.36 --time 2026-03-29T02:30 --tz Europe/Amsterdam 2>&1); rc=$?; echo \"$out\"; test $rc -eq 2 && echo \"$out\" | grep -q 'spring-forward gap'")
  # Standards (docs/sunstudy.md, "Standards"): the example's verdicts, and a fail that is a finding
  # (exit 0, counted in the summary), not an error.
  add_test(NAME cli:sunstudy-standards
           COMMAND sh -c "out=$($<TARGET_FILE:sciagraph_cli> sunstudy ${PROJECT_SOURCE_DIR}/data/studies/standards_example.study.json -q --formats json,csv -o ${CMAKE_CURRENT_BINARY_DIR}/cli-standards) && echo \"$out\" && echo \"$out\" | grep -q 'standards: 7 pass, 0 fail' && echo \"$out\" | grep -q '^EN 17037 north block ground floor: 7 h 40 min (23/3 h) of sun on 2026-03-21 above 10°: high$' && test -s ${CMAKE_CURRENT_BINARY_DIR}/cli-standards/standards.csv")
  add_test(NAME cli:sunstudy-standards-fail
           COMMAND sh -c "out=$($<TARGET_FILE:sciagraph_cli> sunstudy ${PROJECT_SOURCE_DIR}/data/studies/standards_fail.study.json -q -o ${CMAKE_CURRENT_BINARY_DIR}/cli-standards-fail); rc=$?; echo \"$out\"; test $rc -eq 0 && echo \"$out\" | grep -q 'standards: 0 pass, 1 fail' && echo \"$out\" | grep -q '^BRE 209 id:garden: 0.0 % (0) of 400 m² (1 face) gets at least 11 h of sun on 2026-03-21, below 1/2: fail$'")
  # BR 209's APSH loss rule (3.2.11) with the existing scene: a window that loses its winter sun fails, the others pass
  add_test(NAME cli:sunstudy-apsh-loss
           COMMAND sh -c "out=$($<TARGET_FILE:sciagraph_cli> sunstudy ${PROJECT_SOURCE_DIR}/data/studies/apsh_loss.study.json -q -o ${CMAKE_CURRENT_BINARY_DIR}/cli-apsh-loss) && echo \"$out\" && echo \"$out\" | grep -q 'standards: 2 pass, 1 fail' && echo \"$out\" | grep -q '^APSH north block ground floor (facing 180°): 28.4 % annual, 4.6 % in winter .* (before: 64.1 %, 18.6 %; below the targets, below 4/5 of before, and an annual loss above 1/25 of APSH): fail$' && grep -q '^APSH,north block ground floor,.*annual loss' ${CMAKE_CURRENT_BINARY_DIR}/cli-apsh-loss/standards.csv")
  # Sharded sun studies (docs/sunstudy.md, "Sharded runs") on data/studies/shards.study.json:
  # 3 shards merged, --jobs 2, the dask and Slurm examples each give the whole run's map
  # (sun_hours.json but "stats", the CSVs byte for byte); merge refuses a missing, a duplicated
  # and a foreign shard (another study file, or the same one beside another scene), --shard refuses k outside 1..N; the comparison itself detects a change.
  foreach(case shards-merge jobs dask slurm-local slurm-submit slurm-lint merge-missing merge-duplicate merge-foreign
          merge-foreign-scene shard-range compare-detects)
    add_test(NAME cli:sunstudy-${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/cli_sunstudy.sh ${case} $<TARGET_FILE:sciagraph_cli>
                     ${CMAKE_CURRENT_BINARY_DIR}/cli-sunstudy)
    set_tests_properties(cli:sunstudy-${case} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
  endforeach()
endif()

# `sciagraph show` (tests/show/cli_show.sh): without DISPLAY the command starts Xvfb itself; the
# rendering cases carry the label `xvfb` (see the suite `show` above), the error cases do not.
if(TARGET sciagraph_cli)
  foreach(case scene-size sun-hours-vtp pvd-day turntable bad-color bad-size vtp-no-array missing-file no-xvfb
          interactive-no-display)
    add_test(NAME cli:show-${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/show/cli_show.sh ${case} $<TARGET_FILE:sciagraph_cli>
                     ${CMAKE_CURRENT_BINARY_DIR}/cli-show)
    set_tests_properties(cli:show-${case} PROPERTIES TIMEOUT 120)
  endforeach()
  # One at a time (RESOURCE_LOCK): two `xvfb-run -a` starting together can pick the same display
  # number, and the later Xvfb fails; cli:show-pvd-day failed so twice in full `ctest -j2` runs
  # and never alone.
  set_tests_properties(cli:show-scene-size cli:show-sun-hours-vtp cli:show-pvd-day cli:show-turntable
                       PROPERTIES LABELS xvfb RESOURCE_LOCK xvfb)
endif()

# The Python module's tests (pytest, Debian's python3-pytest): one CTest per tests/python/test_*.py,
# run by the interpreter CMake found, on the package directory build/python (docs/python.md).
if(SCIAGRAPH_BUILD_PYTHON AND TARGET sciagraph_python)
  file(GLOB SCIAGRAPH_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(pytest ${SCIAGRAPH_PYTESTS})
    get_filename_component(name ${pytest} NAME_WE)
    add_test(NAME python:${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${pytest})
    set_tests_properties(python:${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SCIAGRAPH=$<TARGET_FILE:sciagraph_cli>;SCIAGRAPH_DATA=${PROJECT_SOURCE_DIR}/data")
  endforeach()
  # The Python API's examples (docs/python_sun.md), each run as a user would: its own checks
  # assert (the dask one: the merged map == the single run's, exactly).
  foreach(example facade_sun_hours en17037_windows dask_sunstudy_api)
    add_test(NAME example:${example}
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/${example}.py ${CMAKE_CURRENT_BINARY_DIR}/example-${example})
    set_tests_properties(example:${example} PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python" TIMEOUT 300)
  endforeach()
endif()
