# libFuzzer targets for what reaches the node from outside: scans, odometry, initial poses and plan
# requests (through the same checks and BeliefTracker the node runs) and the file loaders. Built on
# its own with clang-14 (-fsanitize=fuzzer,address,undefined), apart from the catkin workspace:
#   cmake -S fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build/fuzz
# `make fuzz` builds and runs every target; scripts/dev/run_fuzz.sh has the details.
cmake_minimum_required(VERSION 3.16)
project(da_bsp_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)

get_filename_component(ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
# -DFUZZ_SANITIZE=OFF (and -DCMAKE_BUILD_TYPE=Release) builds the targets without ASan and UBSan, to
# time a slow input as the node would run it: build/fuzz-release/fuzz_scan INPUT.
option(FUZZ_SANITIZE "build the targets with ASan and UBSan" ON)
if(FUZZ_SANITIZE)
  set(SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
else()
  set(SANITIZERS "")
endif()

# The core, instrumented for coverage and the sanitizers (the same sources as da_bsp_core).
file(GLOB_RECURSE CORE_SOURCES "${ROOT}/src/core/*.cpp")
add_library(core_fuzz STATIC ${CORE_SOURCES})
target_include_directories(core_fuzz PUBLIC "${ROOT}/include")
target_include_directories(core_fuzz SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_options(core_fuzz PUBLIC ${SANITIZERS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_libraries(core_fuzz PUBLIC Eigen3::Eigen Ceres::ceres ${OCTOMAP_LIBRARIES} yaml-cpp ZLIB::ZLIB)

foreach(target scan odometry stamps initialpose plan_request world_file map_file primitives_file belief_file)
  add_executable(fuzz_${target} targets/fuzz_${target}.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE DA_BSP_SOURCE_DIR="${ROOT}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE core_fuzz -fsanitize=fuzzer ${SANITIZERS})
endforeach()

# The parameter target reads parameters through the node's own loaders (src/ros/params.cpp,
# node_options.cpp), so it links roscpp's XmlRpc and logging (Debian's build, not instrumented).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROSCPP REQUIRED IMPORTED_TARGET roscpp)
add_executable(fuzz_parameters targets/fuzz_parameters.cpp "${ROOT}/src/ros/params.cpp" "${ROOT}/src/ros/node_options.cpp")
target_compile_definitions(fuzz_parameters PRIVATE DA_BSP_SOURCE_DIR="${ROOT}")
target_compile_options(fuzz_parameters PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_parameters PRIVATE core_fuzz PkgConfig::ROSCPP -fsanitize=fuzzer ${SANITIZERS})
