# activa_platform: the Robot interface, kinematics, movement files, and the embedded simulator.
file(GLOB platform_srcs CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(activa_platform STATIC ${platform_srcs})
target_include_directories(activa_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(activa_platform SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(activa_platform
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE activa_warnings)
# Where the default robot/field/sim configs live, so programs find them from any working directory.
target_compile_definitions(activa_platform PRIVATE
  ACTIVA_PLATFORM_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ACTIVA_MOTIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../motions")
