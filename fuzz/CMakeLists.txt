# Fuzz targets (issue 10): one file per kind of user file or request, each a libFuzzer entry point.
#   every build: fuzz_<target>_replay runs the entry point over fuzz/regressions/<target>/ (the
#     crash inputs fuzzing found) and the seed folders, as a ctest test.
#   -DACTIVA_FUZZ=ON (clang) also: fuzz_<target>, with -fsanitize=fuzzer,address,undefined;
#     tools/fuzz.sh builds them (target activa_fuzzers) and runs each with its seed folders.
set(fuzz_targets behavior_check behavior_run movement calibration scenario gamecontroller manager camera_settings)
set(behavior_seeds behaviors tests/data examples)
set(fuzz_seeds_behavior_check ${behavior_seeds})
set(fuzz_seeds_behavior_run ${behavior_seeds})
set(fuzz_seeds_movement motions)
set(fuzz_seeds_calibration primitives/vision/calibration fuzz/seeds/calibration)
set(fuzz_seeds_scenario platform/scenarios tests/data/scenarios examples)
set(fuzz_seeds_gamecontroller fuzz/seeds/gamecontroller)
set(fuzz_seeds_camera_settings platform/config tests/data/bad/camera)
set(fuzz_seeds_manager fuzz/seeds/manager)
set(fuzz_extra_libs_manager activa_runner activa_manager)

set(fuzz_libs activa_language activa_platform activa_vision
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,activa_primitives>" "$<LINK_LIBRARY:WHOLE_ARCHIVE,activa_examples>")

if(ACTIVA_FUZZ)
  add_custom_target(activa_fuzzers)
  # For tools/fuzz.sh: the targets, and each one's seed folders.
  list(JOIN fuzz_targets " " names)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${names}\n")
endif()
foreach(t IN LISTS fuzz_targets)
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  foreach(s IN LISTS fuzz_seeds_${t})
    list(APPEND dirs ${ACTIVA_SOURCE_DIR}/${s})
  endforeach()
  add_executable(fuzz_${t}_replay ${t}.cpp replay_main.cpp)
  add_test(NAME fuzz_replay_${t} COMMAND fuzz_${t}_replay ${dirs})
  set(exes fuzz_${t}_replay)
  if(ACTIVA_FUZZ)
    list(JOIN dirs " " seeds)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds_${t}.txt "${seeds}\n")
    add_executable(fuzz_${t} ${t}.cpp)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(activa_fuzzers fuzz_${t})
    list(APPEND exes fuzz_${t})
  endif()
  foreach(exe IN LISTS exes)
    target_include_directories(${exe} PRIVATE ${ACTIVA_SOURCE_DIR})
    target_compile_definitions(${exe} PRIVATE ACTIVA_SOURCE_DIR="${ACTIVA_SOURCE_DIR}")
    target_link_libraries(${exe} PRIVATE ${fuzz_libs} ${fuzz_extra_libs_${t}} activa_warnings)
  endforeach()
endforeach()
