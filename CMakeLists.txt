cmake_minimum_required(VERSION 3.16)
project(ompl_hnt VERSION 0.1.0 DESCRIPTION "H-NTFields: hierarchical neural time fields for OMPL" LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(OMPL_HNT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_HNT_BUILD_DEMOS "Build the demo programs" ON)
option(OMPL_HNT_BUILD_BENCHMARKS "Build the benchmark programs" ON)
# Checking builds (scripts/sanitize, scripts/fuzz): every target instrumented, e.g. "address,undefined" or
# "thread"; OMPL_HNT_LIBFUZZER links the fuzz targets with libFuzzer (clang) and instruments for coverage.
set(OMPL_HNT_SANITIZE "" CACHE STRING "Sanitizers to build everything with (e.g. address,undefined or thread)")
option(OMPL_HNT_LIBFUZZER "Link the fuzz targets with libFuzzer (clang only)" OFF)
if(OMPL_HNT_SANITIZE)
  add_compile_options(-fsanitize=${OMPL_HNT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${OMPL_HNT_SANITIZE})
endif()
if(OMPL_HNT_LIBFUZZER)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- dependencies (all from Debian's archive) ---------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ompl REQUIRED)          # lower case: Debian's omplConfig.cmake
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(sdformat12 REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# OMPL >= 1.7 exports ompl::ompl; 1.5.2 (Debian 12) only sets variables. One interface target hides it.
add_library(ompl_hnt_ompl INTERFACE)
if(TARGET ompl::ompl)
  target_link_libraries(ompl_hnt_ompl INTERFACE ompl::ompl)
else()
  target_include_directories(ompl_hnt_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl_hnt_ompl INTERFACE ${OMPL_LIBRARIES})
endif()

set(OMPL_HNT_WARNINGS -Wall -Wextra)

# The network's float GEMMs gain most from the machine's widest vectors (AVX2/AVX-512 here), but Eigen's
# allocator and alignment follow the instruction set a file is compiled for: an Eigen object made by code built
# with -march=native and freed by code built without it (a user's program, OMPL, MoveIt) corrupts the heap. So
# only the product kernel (src/nn/NativeProducts.cpp, its own private copy of Eigen, plain pointers at its
# interface) is compiled for the build machine; everything else keeps the compiler's default Eigen ABI.
option(OMPL_HNT_NATIVE "Compile the network's product kernel for the build machine's CPU (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native OMPL_HNT_HAS_MARCH_NATIVE)

# ---- the library ------------------------------------------------------------------------------
# One object library per layer (docs/ARCHITECTURE.md), in layer order. Each compiles against an include root
# that holds only its own headers and those of the layers below it, so including a higher layer fails to build.
set(OMPL_HNT_PRIVATE_DEPENDENCIES fcl assimp::assimp nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
    PkgConfig::CAIRO PkgConfig::URDFDOM yaml-cpp sdformat12::sdformat12)
set(OMPL_HNT_LAYER_OBJECTS "")
function(ompl_hnt_layer layer)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "BELOW;SOURCES")
  set(root ${CMAKE_CURRENT_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root}/ompl_hnt)
  foreach(visible Error.h ${layer} ${ARG_BELOW})
    if(NOT IS_SYMLINK ${root}/ompl_hnt/${visible})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/ompl_hnt/${visible} ${root}/ompl_hnt/${visible} SYMBOLIC)
    endif()
  endforeach()
  add_library(ompl_hnt_layer_${layer} OBJECT ${ARG_SOURCES})
  target_include_directories(ompl_hnt_layer_${layer} PRIVATE ${root} ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(ompl_hnt_layer_${layer} PRIVATE ${OMPL_HNT_WARNINGS})
  target_link_libraries(ompl_hnt_layer_${layer} PRIVATE Eigen3::Eigen ompl_hnt_ompl ${OMPL_HNT_PRIVATE_DEPENDENCIES})
  # Eigen and the standard headers every layer includes, compiled once (util's) for all of them: system
  # headers only, so the layers' include roots still decide what a layer sees of ompl_hnt.
  if(layer STREQUAL "util")
    target_precompile_headers(ompl_hnt_layer_util PRIVATE <Eigen/Core> <Eigen/Geometry> <algorithm> <cmath>
                              <functional> <memory> <string> <vector>)
  else()
    target_precompile_headers(ompl_hnt_layer_${layer} REUSE_FROM ompl_hnt_layer_util)
  endif()
  set(OMPL_HNT_LAYER_OBJECTS ${OMPL_HNT_LAYER_OBJECTS} $<TARGET_OBJECTS:ompl_hnt_layer_${layer}> PARENT_SCOPE)
endfunction()

ompl_hnt_layer(util SOURCES
  src/util/AtomicFile.cpp src/util/BinaryFile.cpp src/util/Parse.cpp src/util/Progress.cpp src/util/Statistics.cpp
  src/util/UnionFind.cpp src/util/Utf8.cpp)
ompl_hnt_layer(geometry BELOW util SOURCES
  src/geometry/Bounds.cpp src/geometry/Obstacle.cpp src/geometry/CollisionWorld.cpp src/geometry/FclGeometry.cpp
  src/geometry/MeshLoader.cpp src/geometry/OccupancyGrid.cpp src/geometry/RegularGrid.cpp
  src/geometry/Components.cpp src/geometry/PrimitiveDistance.cpp src/geometry/TriangleBvh.cpp
  src/geometry/BoxHierarchy.cpp)
ompl_hnt_layer(robot BELOW util geometry SOURCES
  src/robot/Robot.cpp src/robot/PointRobot.cpp src/robot/UrdfLinks.cpp src/robot/UrdfKinematics.cpp
  src/robot/UrdfSelfCollision.cpp src/robot/UrdfMotionBound.cpp src/robot/UrdfSphereModel.cpp
  src/robot/UrdfSphereRake.cpp src/robot/SphereRake.cpp src/robot/UrdfPlanarBase.cpp src/robot/SrdfFile.cpp
  src/robot/UrdfRobot.cpp)
ompl_hnt_layer(scene BELOW util geometry robot SOURCES
  src/scene/Scene.cpp src/scene/SceneSegments.cpp src/scene/SceneLoader.cpp src/scene/MovingAIMap.cpp src/scene/SceneFile.cpp
  src/scene/SceneFileWriter.cpp
  src/scene/PlanningSceneFile.cpp src/scene/Generators.cpp src/scene/SceneStatistics.cpp
  src/scene/FreeSpaceComponents.cpp
  src/scene/FreeStateSampler.cpp src/scene/MotionCheck.cpp src/scene/SdfWorld.cpp)
ompl_hnt_layer(field BELOW util geometry robot scene SOURCES
  src/field/SpeedField.cpp src/field/FastMarching.cpp)
ompl_hnt_layer(roadmap BELOW util geometry robot scene field SOURCES
  src/roadmap/SphereIndex.cpp src/roadmap/SphereRoadmapBuilder.cpp src/roadmap/SphereRoadmap.cpp
  src/roadmap/SphereRoadmapFile.cpp src/roadmap/PairDataset.cpp
  src/roadmap/PairGenerator.cpp src/roadmap/SphereRoadmapJoin.cpp src/roadmap/SphereRoadmapRepair.cpp
  src/roadmap/SpherePacking.cpp)
ompl_hnt_layer(nn BELOW util geometry robot scene SOURCES
  src/nn/NativeProducts.cpp src/nn/TimeNetwork.cpp src/nn/TimeFieldModel.cpp src/nn/TimeField.cpp)
ompl_hnt_layer(model BELOW util geometry robot scene field roadmap nn SOURCES
  src/model/ModelLoader.cpp)
ompl_hnt_layer(train BELOW util geometry robot scene field roadmap nn model SOURCES
  src/train/Loss.cpp src/train/Trainer.cpp src/train/Pipeline.cpp src/train/ModelFiles.cpp
  src/train/Evaluation.cpp)
ompl_hnt_layer(inference BELOW util geometry robot scene field roadmap nn SOURCES
  src/inference/InferenceOptions.cpp src/inference/Mppi.cpp src/inference/QueryRun.cpp
  src/inference/FieldInference.cpp src/inference/PathRelaxation.cpp src/inference/PathShortcut.cpp)
ompl_hnt_layer(ompl BELOW util geometry robot scene field roadmap nn model train inference SOURCES
  src/ompl/SceneValidityChecker.cpp src/ompl/ClearanceMotionValidator.cpp src/ompl/SceneSpace.cpp
  src/ompl/FMMPlanner.cpp src/ompl/AnytimeImprovement.cpp src/ompl/SamplingFallback.cpp src/ompl/MotionMemo.cpp src/ompl/HNTFields.cpp
  src/ompl/HNTFieldsSetup.cpp src/ompl/HNTFieldsProblem.cpp src/ompl/HNTFieldsPlannerData.cpp src/ompl/TimeFieldObjective.cpp src/ompl/TravelTimeObjective.cpp
  src/ompl/RoadmapSphereSampler.cpp src/ompl/SpaceInformationRobot.cpp src/ompl/SpaceInformationScene.cpp)
ompl_hnt_layer(render BELOW util geometry robot scene field roadmap nn SOURCES
  src/render/Picture.cpp src/render/FieldPictures.cpp src/render/Charts.cpp src/render/ArmPictures.cpp)

add_library(ompl_hnt SHARED ${OMPL_HNT_LAYER_OBJECTS})
add_library(ompl_hnt::ompl_hnt ALIAS ompl_hnt)
# Eigen's and std's templates are instantiated both here and in libompl; exported, the dynamic linker could let
# our copies serve libompl's calls. The library exports only its own symbols.
target_link_options(ompl_hnt PRIVATE "-Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/ompl_hnt.map")
set_target_properties(ompl_hnt PROPERTIES LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/ompl_hnt.map)
if(OMPL_HNT_NATIVE AND OMPL_HNT_HAS_MARCH_NATIVE)
  # GCC 12 reports false "maybe uninitialized" values inside its own AVX-512 intrinsics as Eigen uses them.
  set_source_files_properties(src/nn/NativeProducts.cpp src/robot/SphereRake.cpp PROPERTIES
    COMPILE_OPTIONS "-march=native;-Wno-maybe-uninitialized;-Wno-uninitialized")
endif()
# NativeProducts.cpp includes Eigen under another name, SphereRake.cpp none: the layers' shared header is not
# theirs.
set_source_files_properties(src/nn/NativeProducts.cpp src/robot/SphereRake.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
set_target_properties(ompl_hnt PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                          EXPORT_NAME ompl_hnt)
target_include_directories(ompl_hnt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_hnt
  PUBLIC Eigen3::Eigen $<BUILD_INTERFACE:ompl_hnt_ompl> $<INSTALL_INTERFACE:ompl_hnt::ompl>
  PRIVATE ${OMPL_HNT_PRIVATE_DEPENDENCIES})

# ---- the ompl-hnt program ---------------------------------------------------------------------
find_package(CLI11 REQUIRED)
# What the program shares with the Python module: scenes, training options and planners from options.
add_library(ompl_hnt_frontend STATIC
  cli/CommonOptions.cpp cli/TrainingOptions.cpp cli/HNTFieldsFromOptions.cpp cli/NumberChecks.cpp
  cli/Suggestions.cpp cli/Measures.cpp)
set_target_properties(ompl_hnt_frontend PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(ompl_hnt_frontend PUBLIC ${PROJECT_SOURCE_DIR}/cli)
target_compile_options(ompl_hnt_frontend PRIVATE ${OMPL_HNT_WARNINGS})
target_link_libraries(ompl_hnt_frontend PUBLIC ompl_hnt CLI11::CLI11)
add_executable(ompl-hnt
  cli/main.cpp cli/JsonOutput.cpp cli/OutputFiles.cpp
  cli/InfoCommand.cpp cli/FmmCommand.cpp cli/RoadmapCommand.cpp cli/TrainCommand.cpp cli/EvalCommand.cpp
  cli/RenderCommand.cpp cli/DemoCommand.cpp cli/PlanCommand.cpp
  cli/bench/BenchCommand.cpp cli/bench/BenchQueries.cpp cli/bench/BenchRun.cpp cli/bench/BenchReport.cpp
  cli/bench/PlannerFactory.cpp cli/bench/RunSummary.cpp cli/bench/FirstSolutionClock.cpp
  cli/bench/QueryDetour.cpp cli/bench/PathRecheck.cpp cli/bench/UntrainedModel.cpp)
target_include_directories(ompl-hnt PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_compile_options(ompl-hnt PRIVATE ${OMPL_HNT_WARNINGS})
# CLI11 is header-only and most of each command's compile time: parsed once for all of them.
target_precompile_headers(ompl-hnt PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>
                          <ompl/geometric/SimpleSetup.h>)
target_link_libraries(ompl-hnt PRIVATE ompl_hnt_frontend nlohmann_json::nlohmann_json)
# The installed program finds the installed library beside it (bin/../lib), wherever the prefix is.
file(RELATIVE_PATH OMPL_HNT_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(ompl-hnt PROPERTIES INSTALL_RPATH "$ORIGIN/${OMPL_HNT_BIN_TO_LIB}")

# ---- install and package config ---------------------------------------------------------------
install(TARGETS ompl_hnt EXPORT ompl_hntTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ompl-hnt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ompl_hnt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(OMPL_HNT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_hnt)
install(EXPORT ompl_hntTargets NAMESPACE ompl_hnt:: DESTINATION ${OMPL_HNT_CMAKE_DIR})
configure_package_config_file(cmake/ompl_hntConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ompl_hntConfig.cmake
  INSTALL_DESTINATION ${OMPL_HNT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ompl_hntConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ompl_hntConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ompl_hntConfigVersion.cmake
  DESTINATION ${OMPL_HNT_CMAKE_DIR})

# ---- tests, demos, benchmarks -----------------------------------------------------------------
if(OMPL_HNT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
# ---- the Python module ------------------------------------------------------------------------
option(OMPL_HNT_BUILD_PYTHON "Build the Python module ompl_hnt (pybind11, numpy)" ON)
if(OMPL_HNT_BUILD_PYTHON)
  # Debian's python3 (its numpy and pybind11) unless the caller names another interpreter.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

if(OMPL_HNT_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(OMPL_HNT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
