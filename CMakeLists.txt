cmake_minimum_required(VERSION 3.25)
project(activa LANGUAGES CXX VERSION 0.1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(ACTIVA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ACTIVA_TSAN "Build with ThreadSanitizer (tools/test.sh builds only the manager tests so)" OFF)
option(ACTIVA_BUILD_BENCH "Build build/activa_bench" ON)
option(ACTIVA_FUZZ "Build the libFuzzer targets in fuzz/ (clang; tools/fuzz.sh builds them so)" OFF)

# Warnings are errors for our code only; third-party headers come in as SYSTEM includes.
add_library(activa_warnings INTERFACE)
target_compile_options(activa_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  # GCC 12 reports std::string concatenation as overlapping memcpy at -O2 (GCC bug 105329).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(ACTIVA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Sanitizer instrumentation makes GCC 12 report std::regex internals (through valijson) as
  # maybe-uninitialized; the release build keeps the warning.
  target_compile_options(activa_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ACTIVA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ACTIVA_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every library the targets reach; the targets link the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ACTIVA_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  target_compile_options(activa_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-tsan>)
endif()

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# Debian ships OpenCV's CMake config only with the all-modules libopencv-dev; we install just the
# modules we use, so we find them by hand and define the usual variables and targets.
find_path(OpenCV_INCLUDE_DIRS opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(OpenCV_LIBS "")
foreach(m core imgproc imgcodecs)
  find_library(OpenCV_${m}_LIBRARY opencv_${m} REQUIRED)
  add_library(opencv_${m} SHARED IMPORTED GLOBAL)
  set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION ${OpenCV_${m}_LIBRARY}
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIRS} INTERFACE_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIRS})
  list(APPEND OpenCV_LIBS opencv_${m})
endforeach()
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
# The Manager's HTTP server and client (Debian's libcpp-httplib-dev, a compiled library whose
# pkg-config flags must match how it was built).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
if(ACTIVA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

set(ACTIVA_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Precompiled headers for clang's build (the ASan + UBSan + fuzz build, CI's longest): the heavy
# library headers a target's files share are parsed once per target instead of once per file,
# about a fifth of each file's compile time. Not for GCC 12: there the inlined code of a
# precompiled <string> is no longer treated as a system header's, and its false positives
# (-Wstringop-overflow, -Wstringop-overread, -Warray-bounds, as -Wrestrict's below) become errors.
# -DACTIVA_PCH=OFF checks that every file includes what it uses. Groups: std, eigen (before
# httplib, whose <resolv.h> defines the `_res` Eigen's products use as a name), yaml, json, cli,
# gtest, httplib (always last).
option(ACTIVA_PCH "Precompile the shared library headers of the larger targets (clang)" ON)
set(activa_pch_std <string> <vector> <map> <unordered_map> <memory> <functional> <optional> <filesystem>
  <chrono> <sstream>)
set(activa_pch_eigen <Eigen/Dense> <Eigen/Geometry> <opencv2/core.hpp>)
set(activa_pch_yaml <yaml-cpp/yaml.h>)
set(activa_pch_json <nlohmann/json.hpp>)
set(activa_pch_cli <CLI/CLI.hpp>)
set(activa_pch_gtest <gtest/gtest.h> <gmock/gmock.h>)
set(activa_pch_httplib <httplib.h>)
function(activa_precompile target)
  if(NOT ACTIVA_PCH OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    return()
  endif()
  set(headers ${activa_pch_std})
  foreach(group IN ITEMS eigen yaml json cli gtest httplib)  # this order, whatever the caller's
    if(group IN_LIST ARGN)
      list(APPEND headers ${activa_pch_${group}})
    endif()
  endforeach()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()

add_subdirectory(engine)
add_subdirectory(platform)
add_subdirectory(primitives)
add_subdirectory(examples)

# Everything a program needs. Component libraries register themselves from static
# initialisers, so they are linked whole (otherwise the linker drops the registrations).
add_library(activa_all INTERFACE)
target_link_libraries(activa_all INTERFACE
  activa_language activa_platform activa_vision
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,activa_primitives>"
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,activa_examples>"
  activa_runner activa_check)

add_subdirectory(tools)

enable_testing()
include(GoogleTest)
add_subdirectory(fuzz)
add_subdirectory(tests)
if(ACTIVA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
