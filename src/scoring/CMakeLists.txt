file(GLOB OAC_SCORING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_scoring STATIC ${OAC_SCORING_SOURCES})
target_link_libraries(oac_scoring PUBLIC oac_render oac_sim Eigen3::Eigen)
