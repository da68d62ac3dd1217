file(GLOB OAC_GRASP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_grasp STATIC ${OAC_GRASP_SOURCES})
target_link_libraries(oac_grasp PUBLIC oac_vision oac_robot oac_core Eigen3::Eigen)
