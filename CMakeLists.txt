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
add_library(ompl_hnt SHARED
  src/geometry/Bounds.cpp
  src/geometry/Obstacle.cpp
  src/geometry/CollisionWorld.cpp
  src/geometry/PointRobot.cpp
  src/geometry/Components.cpp
  src/geometry/OccupancyGrid.cpp
  src/geometry/RegularGrid.cpp
  src/geometry/Scene.cpp
  src/geometry/SceneLoader.cpp
  src/geometry/MovingAIMap.cpp
  src/geometry/SceneFile.cpp
  src/geometry/MeshLoader.cpp
  src/geometry/FclGeometry.cpp
  src/geometry/UrdfRobot.cpp
  src/geometry/PlanningSceneFile.cpp
  src/render/Charts.cpp
  src/geometry/Generators.cpp
  src/geometry/SceneStatistics.cpp
  src/geometry/FreeStateSampler.cpp
  src/field/SpeedField.cpp
  src/field/FastMarching.cpp
  src/roadmap/SphereIndex.cpp
  src/roadmap/SphereRoadmap.cpp
  src/roadmap/PairDataset.cpp
  src/roadmap/PairGenerator.cpp
  src/nn/NativeProducts.cpp
  src/nn/TimeNetwork.cpp
  src/nn/TimeFieldModel.cpp
  src/nn/TimeField.cpp
  src/train/Loss.cpp
  src/train/Trainer.cpp
  src/train/Pipeline.cpp
  src/train/ModelFiles.cpp
  src/train/Evaluation.cpp
  src/ompl/SceneValidityChecker.cpp
  src/ompl/ClearanceMotionValidator.cpp
  src/ompl/SceneSpace.cpp
  src/ompl/FMMPlanner.cpp
  src/ompl/HNTFields.cpp
  src/ompl/TimeFieldObjective.cpp
  src/ompl/TravelTimeObjective.cpp
  src/planner/FieldInference.cpp
  src/ompl/RoadmapSphereSampler.cpp
  src/render/Picture.cpp
  src/render/FieldPictures.cpp
  src/util/AtomicFile.cpp
  src/util/Progress.cpp
  src/util/Parse.cpp
  src/util/BinaryFile.cpp
)
add_library(ompl_hnt::ompl_hnt ALIAS ompl_hnt)
# Eigen's and std's templates are instantiated both here and in libompl; exported, the dynamic linker could let
# our copies serve libompl's calls. The library exports only its own symbols.
target_link_options(ompl_hnt PRIVATE "-Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/ompl_hnt.map")
set_target_properties(ompl_hnt PROPERTIES LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/ompl_hnt.map)
if(OMPL_HNT_NATIVE AND OMPL_HNT_HAS_MARCH_NATIVE)
  # GCC 12 reports false "maybe uninitialized" values inside its own AVX-512 intrinsics as Eigen uses them.
  set_source_files_properties(src/nn/NativeProducts.cpp PROPERTIES
    COMPILE_OPTIONS "-march=native;-Wno-maybe-uninitialized;-Wno-uninitialized")
endif()
set_target_properties(ompl_hnt PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                                          EXPORT_NAME ompl_hnt)
target_include_directories(ompl_hnt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(ompl_hnt PRIVATE ${OMPL_HNT_WARNINGS})
target_link_libraries(ompl_hnt
  PUBLIC Eigen3::Eigen $<BUILD_INTERFACE:ompl_hnt_ompl> $<INSTALL_INTERFACE:ompl_hnt::ompl>
  PRIVATE fcl assimp::assimp nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX PkgConfig::CAIRO PkgConfig::URDFDOM
          yaml-cpp)

# ---- the ompl-hnt program ---------------------------------------------------------------------
find_package(CLI11 REQUIRED)
add_executable(ompl-hnt
  ompl_hnt/main.cpp
  ompl_hnt/Cli.cpp
  ompl_hnt/Suggestions.cpp
  ompl_hnt/UntrainedModel.cpp
  ompl_hnt/InfoCommand.cpp
  ompl_hnt/FmmCommand.cpp
  ompl_hnt/RoadmapCommand.cpp
  ompl_hnt/TrainCommand.cpp
  ompl_hnt/EvalCommand.cpp
  ompl_hnt/RenderCommand.cpp
  ompl_hnt/DemoCommand.cpp
  ompl_hnt/PlanCommand.cpp
  ompl_hnt/BenchCommand.cpp)
target_compile_options(ompl-hnt PRIVATE ${OMPL_HNT_WARNINGS})
target_link_libraries(ompl-hnt PRIVATE ompl_hnt CLI11::CLI11 nlohmann_json::nlohmann_json)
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
endif()
if(OMPL_HNT_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(OMPL_HNT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
