# Tests per library, and end-to-end tests apart:
# - tests/unit/LIB/test_*.cpp link oac_LIB alone (its own dependencies come
#   with it), so they build once that library has, and a test that includes a
#   library oac_LIB may not include (docs/architecture.md) does not link:
#   a grasp test cannot call into harness/.
# - tests/e2e/test_*.cpp run the oacbench binary (tests/cli_run.hpp's run_cli;
#   only they are given OACBENCH_BINARY) and read what it wrote.
# One executable per file; every gtest case is its own ctest test, so the
# cases are independent and `ctest -j` runs them side by side.
include(GoogleTest)
# Under the sanitizer build, Mesa's own never-freed state is not our leak.
set(OAC_TEST_ENVIRONMENT "")
if(OACBENCH_SANITIZE)
  set(OAC_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tools/lsan.supp:print_suppressions=0")
endif()

# oac_add_test(SOURCE LIBRARIES lib...): the test executable of one file,
# linked against the given libraries and GTest, its cases discovered.
function(oac_add_test source)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LIBRARIES")
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # cli_run.hpp
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE ${OACBENCH_SOURCE_DIR_DEFINITION}
                                             OACBENCH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             OACBENCH_MUJOCO_VERSION="${OACBENCH_MUJOCO_VERSION}"
                                             OACBENCH_PYTHON="${OACBENCH_PYTHON}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900 ENVIRONMENT "${OAC_TEST_ENVIRONMENT}")
endfunction()

# A unit test that also uses a library its own does not depend on names it
# here: the tactile elements on the hand's fingers, the tactile model and the
# vision pipeline on sim models, the body image's test motions drawn with
# core's Rng, the strategies compare (results) runs as experiments, and the GL
# loader's test loads libEGL itself.
set(OAC_TEST_EXTRA_LIBRARIES_test_hand_grasp oac_tactile)
set(OAC_TEST_EXTRA_LIBRARIES_test_tactile oac_sim)
set(OAC_TEST_EXTRA_LIBRARIES_test_camera_cloud oac_sim)
set(OAC_TEST_EXTRA_LIBRARIES_test_circles oac_sim)
set(OAC_TEST_EXTRA_LIBRARIES_test_stereo oac_sim)
set(OAC_TEST_EXTRA_LIBRARIES_test_embodiment oac_core)
set(OAC_TEST_EXTRA_LIBRARIES_test_compare_strategies oac_results)
# dlopen of libEGL, loaded the way another library of the process would.
set(OAC_TEST_EXTRA_LIBRARIES_test_gl_loader ${CMAKE_DL_LIBS})

set(OAC_LIBRARIES core sim render robot vision grasp tactile learning embodiment harness strategies scoring skills results experiments app)

# A test file anywhere else would never be built: say so at configure time.
file(GLOB OAC_UNPLACED_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB_RECURSE OAC_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
foreach(src ${OAC_UNIT_TESTS})
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR}/unit ${src})
  string(REGEX MATCH "^[a-z]+/test_[^/]*\\.cpp$" placed ${relative})
  string(REGEX REPLACE "/.*" "" folder ${relative})
  if(NOT placed OR NOT folder IN_LIST OAC_LIBRARIES)
    list(APPEND OAC_UNPLACED_TESTS ${src})
  endif()
endforeach()
if(OAC_UNPLACED_TESTS)
  message(FATAL_ERROR "tests outside tests/unit/LIBRARY/test_*.cpp and tests/e2e/test_*.cpp are not built; "
                      "move each under the highest library it needs, or to e2e/ when it runs the binary "
                      "(docs/architecture.md, \"Tests by layer\"): ${OAC_UNPLACED_TESTS}")
endif()

foreach(library ${OAC_LIBRARIES})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${library}/test_*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    oac_add_test(${src} LIBRARIES oac_${library} ${OAC_TEST_EXTRA_LIBRARIES_${name}})
  endforeach()
endforeach()

# The end-to-end tests stand above every library: they read what a run wrote
# and compare it with what the libraries say (oac_app exposes only what its
# own headers include, so the stack is named). The binary is built first.
file(GLOB OAC_E2E_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/test_*.cpp)
foreach(src ${OAC_E2E_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  oac_add_test(${src} LIBRARIES oac_app oac_experiments oac_results)
  target_compile_definitions(${name} PRIVATE OACBENCH_BINARY="$<TARGET_FILE:oacbench>")
  add_dependencies(${name} oacbench)
endforeach()

# A run's model is loaded by the environment's Python too (python -m mujoco.viewer opens it so).
if(TARGET test_mujoco_tools)
  target_compile_definitions(test_mujoco_tools PRIVATE OACBENCH_PYTHON="${OACBENCH_PYTHON}")
endif()

# CGAL's optimal oriented bounding box is the reference of test_mvbb only
# (CGAL 5.5 is header-only; its CGAL::CGAL target brings GMP/MPFR, and the
# OBB needs Eigen).
find_package(CGAL QUIET)
if(TARGET test_mvbb AND CGAL_FOUND)
  target_link_libraries(test_mvbb PRIVATE CGAL::CGAL)
  target_compile_definitions(test_mvbb PRIVATE CGAL_EIGEN3_ENABLED OACBENCH_HAVE_CGAL)
endif()

# Every shipped scenario passes the schema, and the quick suite meets every
# shipped expectation (the suite exits 1 when one fails).
file(GLOB_RECURSE OAC_SHIPPED_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.yaml)
add_test(NAME shipped_scenarios_validate COMMAND oacbench validate ${OAC_SHIPPED_SCENARIOS})
# Two one-trial scenarios at a time keep both cores of the CI machine busy.
add_test(NAME suite_quick COMMAND oacbench suite --quick --scenarios-at-once 2 --jobs 1 --out ${CMAKE_BINARY_DIR}/suite-quick)
set_tests_properties(suite_quick PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE ENVIRONMENT "${OAC_TEST_ENVIRONMENT}")
set_tests_properties(shipped_scenarios_validate PROPERTIES ENVIRONMENT "${OAC_TEST_ENVIRONMENT}")

# The experiment tables of docs/scenarios.md are generated from the parameter
# and metric declarations; this fails (naming tools/update_docs.sh, which
# regenerates them) when a declaration changed and the page did not.
add_test(NAME docs_scenarios_in_sync COMMAND oacbench docs --check ${CMAKE_SOURCE_DIR}/docs/scenarios.md)
set_tests_properties(docs_scenarios_in_sync PROPERTIES ENVIRONMENT "${OAC_TEST_ENVIRONMENT}")

# The layers: every include of src/ and every oac_* link against the "may
# include" column of docs/architecture.md; and that check itself, on copies of
# the checkout with an upward include, a stale row or a wrong link planted.
add_test(NAME layers_declared COMMAND ${OACBENCH_PYTHON} ${CMAKE_SOURCE_DIR}/tools/check_layers.py ${CMAKE_SOURCE_DIR})
add_test(NAME layers_check_catches_faults
         COMMAND ${OACBENCH_PYTHON} ${CMAKE_SOURCE_DIR}/tools/check_layers_test.py ${CMAKE_SOURCE_DIR})

# The quick suite's metrics against their committed baseline (docs/results-db.md,
# "Baselines"; regenerate with tools/update_baseline.sh). Runs after
# suite_quick, on its output folder.
set_tests_properties(suite_quick PROPERTIES FIXTURES_SETUP quick_suite_results)
add_test(NAME baseline_check_quick
         COMMAND oacbench check ${CMAKE_BINARY_DIR}/suite-quick --against ${CMAKE_SOURCE_DIR}/tests/baselines/quick.json)
set_tests_properties(baseline_check_quick PROPERTIES FIXTURES_REQUIRED quick_suite_results
                                                     ENVIRONMENT "${OAC_TEST_ENVIRONMENT}")

# The pandas example of docs/results-db.md on the quick suite's database:
# trials loaded, a metric plotted over git revisions (Debian's python3, which
# has python3-pandas and python3-matplotlib).
add_test(NAME results_pandas_example
         COMMAND ${OACBENCH_PYTHON} ${CMAKE_SOURCE_DIR}/tools/results_pandas.py ${CMAKE_BINARY_DIR}/suite-quick/results.sqlite
                 --scenario tactile-calibration --metric slope --out ${CMAKE_BINARY_DIR}/results_pandas_example.png)
set_tests_properties(results_pandas_example PROPERTIES FIXTURES_REQUIRED quick_suite_results)

# The Python example strategies (examples/strategies/) against a fake harness
# that plays the protocol's harness side (tests/python/fake_harness.py): what
# they answer on a ray-cast stereo pair with a known box, that each line
# keeps to the protocol, and that their randomness comes from the trial's
# seed. Debian's python3, with python3-numpy and python3-opencv.
foreach(example_case RandomGrasps TopDownStereo SharedModule)
  add_test(NAME example_strategies_python.${example_case}
           COMMAND ${OACBENCH_PYTHON} -m unittest -v test_example_strategies.${example_case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
endforeach()

# A missing or wrong MuJoCo in the environment stops the configure step (and
# so tools/setup.sh) with the version needed and how to get it.
add_test(NAME setup_refuses_a_wrong_mujoco
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup/mujoco_refused.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/setup-refusal ${OACBENCH_MUJOCO_VERSION})
