# activa_platform: the Robot interface, kinematics, configs, movement files, one folder per
# backend: sim/ (the embedded simulator) and replay/ (logged frames), and gamecontroller/ (the
# SPL GameController's messages and both ends of its UDP link).
file(GLOB platform_srcs CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/replay/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gamecontroller/*.cpp)
add_library(activa_platform STATIC ${platform_srcs})
target_include_directories(activa_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)

# OpenCV: Debian's per-module -dev packages (libopencv-{core,imgproc,imgcodecs}-dev) ship no
# OpenCVConfig.cmake, so the top level sets OpenCV_LIBS itself; when built on its own (a scratch
# build of this directory) find the plain libraries and headers here.
if(OpenCV_LIBS)
  set(activa_opencv_libs ${OpenCV_LIBS})
  set(activa_opencv_include ${OpenCV_INCLUDE_DIRS})
else()
  find_path(activa_opencv_include opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  set(activa_opencv_libs)
  foreach(m core imgproc imgcodecs)
    find_library(activa_opencv_${m} opencv_${m} REQUIRED)
    list(APPEND activa_opencv_libs ${activa_opencv_${m}})
  endforeach()
endif()
target_include_directories(activa_platform SYSTEM PUBLIC ${activa_opencv_include})

target_link_libraries(activa_platform
  PUBLIC activa_files Eigen3::Eigen ${activa_opencv_libs}
  PRIVATE activa_warnings)
# Where the default robot/field/sim configs and the movement files live, so programs find
# them from any working directory.
target_compile_definitions(activa_platform PRIVATE
  ACTIVA_PLATFORM_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ACTIVA_MOTIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../motions")
activa_precompile(activa_platform eigen yaml)
