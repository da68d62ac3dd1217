file(GLOB OAC_SKILLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_skills STATIC ${OAC_SKILLS_SOURCES})
target_link_libraries(oac_skills PUBLIC oac_strategies oac_harness oac_robot oac_grasp oac_render oac_sim oac_core
                                 PRIVATE oac_scoring oac_tactile oac_vision)
