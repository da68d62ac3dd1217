file(GLOB OAC_VISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_vision STATIC ${OAC_VISION_SOURCES})
target_link_libraries(oac_vision PUBLIC oac_render oac_core Eigen3::Eigen ${OpenCV_LIBS})
