# Every primitive is one file that registers itself; the library is linked whole (see top level).
file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(activa_primitives STATIC ${srcs})
target_include_directories(activa_primitives PUBLIC ${ACTIVA_SOURCE_DIR})
target_link_libraries(activa_primitives PUBLIC activa_engine activa_platform Eigen3::Eigen yaml-cpp ${OpenCV_LIBS}
  PRIVATE activa_warnings)
target_compile_definitions(activa_primitives PRIVATE
  ACTIVA_PERCEPTION_CALIBRATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/perception/calibration")
