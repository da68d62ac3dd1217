file(GLOB OAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${OAC_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE oac_app oac_experiments oac_results benchmark::benchmark)
endforeach()

# CGAL's optimal oriented bounding box is the reference of bench_mvbb only.
find_package(CGAL QUIET)
if(TARGET bench_mvbb AND CGAL_FOUND)
  target_link_libraries(bench_mvbb PRIVATE CGAL::CGAL)
  target_compile_definitions(bench_mvbb PRIVATE CGAL_EIGEN3_ENABLED OACBENCH_HAVE_CGAL)
endif()

# bench_grasp_attempt on a reflex scenario: the whole trial runs (the reflex
# perceives from the worker's renderer) and every attempt is reported. It once
# died with "no renderer here", because it built its trial context by hand.
add_test(NAME bench_grasp_attempt_reflex
         COMMAND bench_grasp_attempt ${CMAKE_SOURCE_DIR}/tests/data/reflex/reset_scene.yaml)
set_tests_properties(bench_grasp_attempt_reflex PROPERTIES
                     PASS_REGULAR_EXPRESSION "reset_scene +MEDIAN of [1-9][0-9]* attempts"
                     FAIL_REGULAR_EXPRESSION "terminate called|what\\(\\)|no grasp attempt"
                     TIMEOUT 900)
if(OACBENCH_SANITIZE)
  # As for the tests (tests/CMakeLists.txt): Mesa's never-freed state is not our leak.
  set_tests_properties(bench_grasp_attempt_reflex PROPERTIES ENVIRONMENT
                       "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tools/lsan.supp:print_suppressions=0")
endif()
