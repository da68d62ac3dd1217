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
