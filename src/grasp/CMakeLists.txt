file(GLOB OAC_GRASP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_grasp STATIC ${OAC_GRASP_SOURCES})
# Mesh inputs (point_cloud.cpp): assimp (Debian libassimp-dev ships
# assimpConfig.cmake with the assimp::assimp target) and zlib for reading the
# CGAL sample meshes straight out of their data.tar.gz.
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED)
target_link_libraries(oac_grasp PUBLIC oac_vision oac_sim oac_core Eigen3::Eigen PRIVATE assimp::assimp ZLIB::ZLIB)
# Grasp quality ε and V (grasp_quality.cpp): reentrant qhull, Debian
# libqhull-dev (C API libqhull_r/qhull_ra.h, libqhull_r.so).
find_path(QHULL_R_INCLUDE_DIR libqhull_r/qhull_ra.h REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)
target_include_directories(oac_grasp PRIVATE ${QHULL_R_INCLUDE_DIR})
target_link_libraries(oac_grasp PRIVATE ${QHULL_R_LIBRARY})
