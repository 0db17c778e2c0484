cmake_minimum_required(VERSION 3.25)
project(ramp_h LANGUAGES CXX VERSION 0.1.0)

# Targets only. planner/ depends on Eigen alone; sim/ adds Box2D and yaml-cpp;
# render/ adds OpenCV; bridge/ adds ROS 1, bridge/ros2/ Cyclone DDS; app/ is the `ramp` executable.
option(RAMP_BUILD_TESTS "Build the Catch2 tests" ON)
option(RAMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(RAMP_WITH_ROS "Build the ROS 1 hardware bridge when ROS is found" ON)
option(RAMP_WITH_OMPL "Build the OMPL baseline planner (planner/ompl/) when OMPL is found" ON)
option(RAMP_WITH_ROS2 "Build the bridge's ROS 2 transport when Cyclone DDS and idlc are found" ON)
option(RAMP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism: no fused multiply-add contraction, the same results on every build type.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(RAMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # GCC 12 under ASan reports maybe-uninitialized inside libstdc++'s <regex> (Catch2 uses it):
  # a known false positive of the instrumented code, not of ours.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

# OpenCV: Debian's small -dev packages ship no CMake config, so find the modules directly.
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
set(OpenCV_LIBS "")
foreach(m core imgproc imgcodecs videoio)
  find_library(OpenCV_${m}_LIB opencv_${m} REQUIRED)
  list(APPEND OpenCV_LIBS ${OpenCV_${m}_LIB})
endforeach()

# ---- planner: pure C++ and Eigen; a folder per planner (planner/ompl/ is its own target) ----
# Three targets, no cycle between them:
#   ramp_planner_core  every planner but planner/ompl/, and the pieces they share (Eigen only);
#   ramp_planner_ompl  planner/ompl/ on OMPL (optional: RAMP_WITH_OMPL and OMPL found);
#   ramp_planner       the registry (planner/registry.cpp), the one file that names every
#                      planner: it links the core and, in a build with OMPL, ramp_planner_ompl,
#                      and is compiled with RAMP_HAVE_OMPL then. Without OMPL its `ompl` entry
#                      has no factory and says how to get one. Everything else links ramp_planner.
file(GLOB_RECURSE RAMP_PLANNER_SRC CONFIGURE_DEPENDS planner/*.cpp)
list(FILTER RAMP_PLANNER_SRC EXCLUDE REGEX ".*/planner/ompl/.*")
list(REMOVE_ITEM RAMP_PLANNER_SRC ${PROJECT_SOURCE_DIR}/planner/registry.cpp)
add_library(ramp_planner_core STATIC ${RAMP_PLANNER_SRC})
target_include_directories(ramp_planner_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ramp_planner_core PUBLIC Eigen3::Eigen)

set(RAMP_HAVE_OMPL OFF)
if(RAMP_WITH_OMPL)
  find_package(ompl QUIET)  # Debian's libompl-dev: /usr/share/ompl/cmake/omplConfig.cmake
  if(ompl_FOUND)
    set(RAMP_HAVE_OMPL ON)
  else()
    message(STATUS "OMPL not found: the `ompl` planner is left out (install libompl-dev, e.g. with scripts/setup.sh)")
  endif()
endif()
add_library(ramp_planner STATIC planner/registry.cpp)
target_link_libraries(ramp_planner PUBLIC ramp_planner_core)
if(RAMP_HAVE_OMPL)
  file(GLOB RAMP_PLANNER_OMPL_SRC CONFIGURE_DEPENDS planner/ompl/*.cpp)
  add_library(ramp_planner_ompl STATIC ${RAMP_PLANNER_OMPL_SRC})
  # OMPL's include list also names /usr/include, which as a system directory would break
  # libstdc++'s #include_next; Eigen comes through Eigen3::Eigen.
  set(RAMP_OMPL_INCLUDE_DIRS ${OMPL_INCLUDE_DIRS})
  list(REMOVE_ITEM RAMP_OMPL_INCLUDE_DIRS /usr/include)
  target_include_directories(ramp_planner_ompl SYSTEM PRIVATE ${RAMP_OMPL_INCLUDE_DIRS})
  target_link_libraries(ramp_planner_ompl PUBLIC ramp_planner_core PRIVATE ${OMPL_LIBRARIES})
  target_link_libraries(ramp_planner PUBLIC ramp_planner_ompl)
  target_compile_definitions(ramp_planner PUBLIC RAMP_HAVE_OMPL=1)  # tests of planner/ompl/ too
endif()

# ==== scenario (begin): the scenario format as its own library: yaml-cpp and the planner, no Box2D ====
file(GLOB_RECURSE RAMP_SCENARIO_SRC CONFIGURE_DEPENDS sim/scenario/*.cpp)
add_library(ramp_scenario STATIC ${RAMP_SCENARIO_SRC})
target_link_libraries(ramp_scenario PUBLIC ramp_planner yaml-cpp PRIVATE nlohmann_json::nlohmann_json)
# ==== scenario (end) ====

# ---- sim: Box2D world, executive, metrics ----
file(GLOB RAMP_SIM_SRC CONFIGURE_DEPENDS sim/*.cpp)
add_library(ramp_sim STATIC ${RAMP_SIM_SRC})
target_link_libraries(ramp_sim PUBLIC ramp_scenario box2d::box2d Threads::Threads)
target_compile_definitions(ramp_sim PUBLIC RAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# ---- render: OpenCV drawing, MP4 and PNG, in a plugin (render/plugin.hpp) ----
# `ramp` links only the requests and the plugin's loader (ramp_render_io, no OpenCV); the
# drawing and encoding (ramp_render, with OpenCV and FFmpeg) are in libramp_render.so beside
# it, which `ramp run` loads for a video or a figure. The tests of render/ link ramp_render.
set(RAMP_RENDER_IO_SRC render/request.cpp render/output_file.cpp render/plugin_loader.cpp)
add_library(ramp_render_io STATIC ${RAMP_RENDER_IO_SRC})
set_target_properties(ramp_render_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ramp_render_io PUBLIC ramp_sim ${CMAKE_DL_LIBS})
file(GLOB RAMP_RENDER_SRC CONFIGURE_DEPENDS render/*.cpp)
list(REMOVE_ITEM RAMP_RENDER_SRC ${PROJECT_SOURCE_DIR}/render/plugin.cpp)
foreach(f ${RAMP_RENDER_IO_SRC})
  list(REMOVE_ITEM RAMP_RENDER_SRC ${PROJECT_SOURCE_DIR}/${f})
endforeach()
add_library(ramp_render STATIC ${RAMP_RENDER_SRC})
set_target_properties(ramp_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ramp_render PUBLIC ${OpenCV_INCLUDE_DIR})
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)
target_link_libraries(ramp_render PUBLIC ramp_render_io ${OpenCV_LIBS} PkgConfig::FFMPEG)
add_library(ramp_render_plugin MODULE render/plugin.cpp)
set_target_properties(ramp_render_plugin PROPERTIES OUTPUT_NAME ramp_render PREFIX lib
  CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Only ramp_render_api() is exported; the static libraries' symbols stay inside the plugin,
# and no library it does not use is recorded as needed.
target_link_options(ramp_render_plugin PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed -Wl,--no-undefined)
target_link_libraries(ramp_render_plugin PRIVATE ramp_render)

# ---- bridge: wall-clock executive and the ROS 1 backend ----
set(RAMP_HAVE_ROS OFF)
if(RAMP_WITH_ROS)
  find_package(roscpp QUIET)
  find_path(RAMP_GEOMETRY_MSGS_INCLUDE geometry_msgs/Twist.h)
  find_path(RAMP_NAV_MSGS_INCLUDE nav_msgs/Odometry.h)
  if(roscpp_FOUND AND RAMP_GEOMETRY_MSGS_INCLUDE AND RAMP_NAV_MSGS_INCLUDE)
    set(RAMP_HAVE_ROS ON)
  endif()
endif()
file(GLOB RAMP_BRIDGE_SRC CONFIGURE_DEPENDS bridge/*.cpp)
if(RAMP_BRIDGE_SRC)
  if(NOT RAMP_HAVE_ROS)
    list(FILTER RAMP_BRIDGE_SRC EXCLUDE REGEX ".*/ros_[^/]*\\.cpp$")
  endif()
  add_library(ramp_bridge STATIC ${RAMP_BRIDGE_SRC})
  target_link_libraries(ramp_bridge PUBLIC ramp_sim)
  if(RAMP_HAVE_ROS)
    target_include_directories(ramp_bridge SYSTEM PUBLIC ${roscpp_INCLUDE_DIRS} ${RAMP_GEOMETRY_MSGS_INCLUDE} ${RAMP_NAV_MSGS_INCLUDE})
    target_link_libraries(ramp_bridge PUBLIC ${roscpp_LIBRARIES})
    target_compile_definitions(ramp_bridge PUBLIC RAMP_HAVE_ROS=1)
  endif()
endif()

# ---- bridge/ros2: the ROS 2 transport on Cyclone DDS, messages compiled from bridge/ros2/idl/ ----
set(RAMP_HAVE_ROS2 OFF)
if(RAMP_WITH_ROS2 AND TARGET ramp_bridge)
  find_package(CycloneDDS QUIET)
  find_program(RAMP_IDLC idlc)
  if(CycloneDDS_FOUND AND RAMP_IDLC)
    set(RAMP_HAVE_ROS2 ON)
  endif()
endif()
if(RAMP_HAVE_ROS2)
  enable_language(C)
  set(RAMP_IDL_DIR ${PROJECT_SOURCE_DIR}/bridge/ros2/idl)
  set(RAMP_IDL_OUT ${PROJECT_BINARY_DIR}/generated/ros2_idl)
  file(GLOB RAMP_IDL_FILES CONFIGURE_DEPENDS ${RAMP_IDL_DIR}/*.idl)
  set(RAMP_IDL_SRC "")
  foreach(idl ${RAMP_IDL_FILES})
    get_filename_component(name ${idl} NAME_WE)
    # C generator; final types (ROS 2's: plain XCDR1 on the wire); no XTypes type information,
    # so that endpoints match ROS 2's by type name, as rmw_cyclonedds_cpp's do.
    add_custom_command(
      OUTPUT ${RAMP_IDL_OUT}/${name}.c ${RAMP_IDL_OUT}/${name}.h
      COMMAND ${CMAKE_COMMAND} -E make_directory ${RAMP_IDL_OUT}
      COMMAND ${RAMP_IDLC} -l c -x final -t -I ${RAMP_IDL_DIR} -o ${RAMP_IDL_OUT} ${idl}
      DEPENDS ${RAMP_IDL_FILES}
      COMMENT "idlc ${name}.idl"
      VERBATIM)
    list(APPEND RAMP_IDL_SRC ${RAMP_IDL_OUT}/${name}.c)
  endforeach()
  file(GLOB RAMP_BRIDGE_ROS2_SRC CONFIGURE_DEPENDS bridge/ros2/*.cpp)
  add_library(ramp_bridge_ros2 STATIC ${RAMP_BRIDGE_ROS2_SRC} ${RAMP_IDL_SRC})
  target_include_directories(ramp_bridge_ros2 PUBLIC ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(ramp_bridge_ros2 PUBLIC ramp_bridge CycloneDDS::ddsc)
  target_compile_definitions(ramp_bridge_ros2 PUBLIC RAMP_HAVE_ROS2=1)
endif()

# ---- app: the `ramp` command line ----
file(GLOB RAMP_APP_SRC CONFIGURE_DEPENDS app/*.cpp)
list(FILTER RAMP_APP_SRC EXCLUDE REGEX ".*/main\\.cpp$")
add_library(ramp_app STATIC ${RAMP_APP_SRC})
target_link_libraries(ramp_app PUBLIC ramp_render_io CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET ramp_bridge)
  target_link_libraries(ramp_app PUBLIC ramp_bridge)
endif()
if(TARGET ramp_bridge_ros2)
  target_link_libraries(ramp_app PUBLIC ramp_bridge_ros2)
endif()
add_executable(ramp app/main.cpp)
target_link_libraries(ramp PRIVATE ramp_app)
add_dependencies(ramp ramp_render_plugin)  # building `ramp` builds its renderer

# ---- bench: Google Benchmark, off by default ----
if(RAMP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB RAMP_BENCH_SRC CONFIGURE_DEPENDS bench/*.cpp)
  add_executable(ramp_bench ${RAMP_BENCH_SRC})
  target_link_libraries(ramp_bench PRIVATE ramp_app ramp_render benchmark::benchmark benchmark::benchmark_main)
endif()

# ---- tests: Catch2 v2, one executable per folder, registered with ctest ----
if(RAMP_BUILD_TESTS)
  # A test name that matches nothing (CMake cuts a name at ';') would run no test and pass: it fails instead.
  set(RAMP_CATCH_ARGS --warn NoTests)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  foreach(area planner sim render app bridge)
    file(GLOB RAMP_TEST_SRC CONFIGURE_DEPENDS tests/${area}/*.cpp)
    if(RAMP_TEST_SRC)
      add_executable(ramp_${area}_tests tests/main.cpp ${RAMP_TEST_SRC})
      target_link_libraries(ramp_${area}_tests PRIVATE ramp_app Catch2::Catch2)
      if(area STREQUAL "render")
        target_link_libraries(ramp_${area}_tests PRIVATE ramp_render)
      endif()
      target_compile_definitions(ramp_${area}_tests PRIVATE
        RAMP_BINARY="$<TARGET_FILE:ramp>")
      add_dependencies(ramp_${area}_tests ramp)
      if(area STREQUAL "bridge")
        # A library that starts threads blocking no signal when it loads (LD_PRELOAD in tests).
        add_library(ramp_test_stray_threads MODULE tests/bridge/preload/stray_threads.cpp)
        target_link_libraries(ramp_test_stray_threads PRIVATE Threads::Threads)
        target_compile_definitions(ramp_bridge_tests PRIVATE
          RAMP_STRAY_THREADS_LIB="$<TARGET_FILE:ramp_test_stray_threads>")
        add_dependencies(ramp_bridge_tests ramp_test_stray_threads)
        # Tests tagged [pair] run sim-ros and the bridge in real time, the bridge's planning
        # thread busy back to back: each runs alone (RUN_SERIAL), so that no other test takes
        # the cores its odometry and commands need (under AddressSanitizer, beside another
        # test, the odometry once arrived 0.2 s late and the bridge stopped the robot).
        catch_discover_tests(ramp_${area}_tests TEST_SPEC "~[pair]" EXTRA_ARGS ${RAMP_CATCH_ARGS}
          WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
          PROPERTIES ENVIRONMENT "RAMP_BINARY=$<TARGET_FILE:ramp>")
        catch_discover_tests(ramp_${area}_tests TEST_SPEC "[pair]" EXTRA_ARGS ${RAMP_CATCH_ARGS}
          WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
          PROPERTIES ENVIRONMENT "RAMP_BINARY=$<TARGET_FILE:ramp>" RUN_SERIAL TRUE)
      else()
        catch_discover_tests(ramp_${area}_tests EXTRA_ARGS ${RAMP_CATCH_ARGS}
          WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
          PROPERTIES ENVIRONMENT "RAMP_BINARY=$<TARGET_FILE:ramp>")
      endif()
    endif()
  endforeach()
endif()

# ==== scenario tests and fuzzers (begin) ====
# tests/scenario/ builds against the format library alone: it needs no Box2D, OpenCV or ROS.
if(RAMP_BUILD_TESTS)
  file(GLOB RAMP_SCENARIO_TEST_SRC CONFIGURE_DEPENDS tests/scenario/*.cpp)
  add_executable(ramp_scenario_tests tests/main.cpp ${RAMP_SCENARIO_TEST_SRC})
  target_link_libraries(ramp_scenario_tests PRIVATE ramp_scenario nlohmann_json::nlohmann_json Catch2::Catch2)
  target_compile_definitions(ramp_scenario_tests PRIVATE RAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(ramp_scenario_tests EXTRA_ARGS ${RAMP_CATCH_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
# libFuzzer targets on the loader, the --set parser and the generators, clang only: scripts/fuzz.sh builds them
# in build-fuzz/ (ASan + UBSan) and runs them; RAMP_FUZZ_COVERAGE builds them for llvm-cov instead.
option(RAMP_BUILD_FUZZERS "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)
option(RAMP_FUZZ_COVERAGE "Fuzz targets with source-based coverage instead of sanitizers" OFF)
if(RAMP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RAMP_BUILD_FUZZERS needs clang's libFuzzer: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(RAMP_FUZZ_COVERAGE)
    set(RAMP_FUZZ_FLAGS -fprofile-instr-generate -fcoverage-mapping)
  else()
    set(RAMP_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  endif()
  target_compile_options(ramp_scenario PRIVATE -fsanitize=fuzzer-no-link ${RAMP_FUZZ_FLAGS})
  foreach(t loader overrides generate)
    add_executable(ramp_fuzz_${t} tests/fuzz/fuzz_${t}.cpp)
    target_compile_options(ramp_fuzz_${t} PRIVATE -fsanitize=fuzzer ${RAMP_FUZZ_FLAGS})
    target_link_options(ramp_fuzz_${t} PRIVATE -fsanitize=fuzzer ${RAMP_FUZZ_FLAGS})
    target_link_libraries(ramp_fuzz_${t} PRIVATE ramp_scenario)
  endforeach()
endif()
# ==== scenario tests and fuzzers (end) ====
