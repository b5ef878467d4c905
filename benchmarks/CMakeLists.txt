add_executable(ompl_hnt_stage_costs StageCosts.cpp)
target_compile_options(ompl_hnt_stage_costs PRIVATE ${OMPL_HNT_WARNINGS})
target_link_libraries(ompl_hnt_stage_costs PRIVATE ompl_hnt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
