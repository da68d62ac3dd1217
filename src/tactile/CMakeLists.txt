file(GLOB OAC_TACTILE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_tactile STATIC ${OAC_TACTILE_SOURCES})
target_link_libraries(oac_tactile PUBLIC oac_core mujoco::mujoco Eigen3::Eigen)
