# activa_vision: the vision library (colour table, segmentation, horizon, blob rules, ground
# geometry, calibration); plain C++ over camera frames, no engine dependency.
file(GLOB vision_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vision/*.cpp)
add_library(activa_vision STATIC ${vision_srcs})
target_link_libraries(activa_vision PUBLIC activa_platform PRIVATE activa_warnings)
activa_precompile(activa_vision eigen yaml)

# Every primitive is one file that registers itself; the library is linked whole (see top level).
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(activa_primitives STATIC ${srcs})
target_link_libraries(activa_primitives PUBLIC activa_core activa_platform activa_vision PRIVATE activa_warnings)
target_compile_definitions(activa_primitives PRIVATE
  ACTIVA_PERCEPTION_CALIBRATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/vision/calibration")
activa_precompile(activa_primitives eigen yaml)
