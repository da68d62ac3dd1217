file(GLOB OAC_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_sim STATIC ${OAC_SIM_SOURCES})
target_link_libraries(oac_sim PUBLIC oac_core mujoco::mujoco)
