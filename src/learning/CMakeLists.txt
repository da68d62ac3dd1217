# Learning to poke ([E] Omrcen and Ude): the poking world, forward models,
# exploration, the quasi-static reference and the inverse by optimisation.
file(GLOB OAC_LEARNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(oac_learning STATIC ${OAC_LEARNING_SOURCES})
# NLopt: Debian's libnlopt-cxx-dev (the C++ API, nlopt.hpp).
find_package(NLopt REQUIRED)
target_link_libraries(oac_learning PUBLIC oac_render oac_sim oac_core Eigen3::Eigen ${OpenCV_LIBS} PRIVATE NLopt::nlopt)
