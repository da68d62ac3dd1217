file(GLOB OAC_ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_robot STATIC ${OAC_ROBOT_SOURCES})
target_link_libraries(oac_robot PUBLIC oac_sim Eigen3::Eigen)
