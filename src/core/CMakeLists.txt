add_library(oac_core STATIC rng.cpp paths.cpp)
target_include_directories(oac_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(oac_core PUBLIC Eigen3::Eigen)
