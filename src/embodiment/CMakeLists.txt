# Temporary embodiment ([G] §4.1): the body image learned from the robot's own
# motion and the 3D primitives of the vision pipeline.
file(GLOB OAC_EMBODIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_embodiment STATIC ${OAC_EMBODIMENT_SOURCES})
target_link_libraries(oac_embodiment PUBLIC Eigen3::Eigen)
