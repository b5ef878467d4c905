# The ompl-hnt program: smoke tests of every subcommand, bad input (exit 2 naming the problem), arms.

# ---- command-line smoke tests --------------------------------------------------------------------
set(CLI $<TARGET_FILE:ompl-hnt>)
set(DATA ${PROJECT_SOURCE_DIR}/tests/data)
set(SHARED ${PROJECT_SOURCE_DIR}/../shared/data/movingai_hog2)

# Runs a command and passes only when it exits with the given code. Exit 2 (bad input) carries the label
# bad_input: scripts/bad-input-table lists those tests in docs/BAD_INPUT.md.
function(add_exit_test name code)
  add_test(NAME ${name} COMMAND sh -c "\"$0\" \"$@\" >/dev/null 2>&1; test $? -eq ${code}" ${ARGN})
  if(code EQUAL 2)
    set_tests_properties(${name} PROPERTIES LABELS bad_input)
  endif()
endfunction()
# Passes when the command exits 2 and its output matches the pattern.
function(add_refusal_test name pattern)
  add_test(NAME ${name} COMMAND sh -c "out=$(\"$0\" \"$@\" 2>&1); test $? -eq 2 && printf '%s' \"$out\" | grep -q -- \"${pattern}\"" ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS bad_input)
endfunction()

add_test(NAME cli_help COMMAND ${CLI} --help)
foreach(cmd info fmm demo plan bench)
  add_test(NAME cli_help_${cmd} COMMAND ${CLI} ${cmd} --help)
endforeach()
add_test(NAME cli_info_generated COMMAND ${CLI} info "gen:rooms2d?rows=2&cols=2&seed=1" --json)
set_tests_properties(cli_info_generated PROPERTIES PASS_REGULAR_EXPRESSION "\"components\": 1")
# A generated scene written as a JSON scene file reads back as the same scene.
add_test(NAME cli_info_out_writes_a_json_scene COMMAND ${CLI} info "gen:rooms2d?rows=2&cols=2&seed=1"
         --out ${CMAKE_CURRENT_BINARY_DIR}/rooms2x2.json)
set_tests_properties(cli_info_out_writes_a_json_scene PROPERTIES FIXTURES_SETUP rooms_json
                     PASS_REGULAR_EXPRESSION "written .*rooms2x2.json")
add_test(NAME cli_info_of_the_written_scene COMMAND ${CLI} info ${CMAKE_CURRENT_BINARY_DIR}/rooms2x2.json --json)
set_tests_properties(cli_info_of_the_written_scene PROPERTIES FIXTURES_REQUIRED rooms_json
                     PASS_REGULAR_EXPRESSION "\"components\": 1,.*\"obstacles\": 1[0-9],")
add_test(NAME cli_fmm_empty COMMAND ${CLI} fmm ${DATA}/empty10.json --goal 1,1 --query 9,8 --json)
set_tests_properties(cli_fmm_empty PROPERTIES PASS_REGULAR_EXPRESSION "\"T\": 10\\.6[0-5]")
add_test(NAME cli_fmm_png COMMAND ${CLI} fmm "gen:rooms2d?rows=2&cols=2&seed=1" --goal 2,2 --png ${CMAKE_CURRENT_BINARY_DIR}/fmm.png)
add_test(NAME cli_fmm_png_query_path COMMAND ${CLI} fmm "gen:rooms2d?rows=2&cols=2&seed=1" --goal 2,2 --query 17,17
         --png ${CMAKE_CURRENT_BINARY_DIR}/fmm_query.png)
add_exit_test(cli_bad_map 2 ${CLI} info ${DATA}/bad_width.map)
add_exit_test(cli_missing_scene 2 ${CLI} info ${DATA}/does_not_exist.map)
add_exit_test(cli_unknown_generator_parameter 2 ${CLI} info "gen:rooms2d?rooms=3")
add_refusal_test(cli_generator_room_too_small_for_its_walls "room=3.5 is too small for wall=2 and door=0.5"
                 ${CLI} info "gen:building3d?wall=2&door=0.5&room=3.5")
add_exit_test(cli_goal_in_collision 2 ${CLI} fmm "gen:rooms2d?rows=2&cols=2&seed=1" --goal 0.1,0.1)
add_exit_test(cli_goal_out_of_bounds 2 ${CLI} fmm ${DATA}/empty10.json --goal 11,5)
add_exit_test(cli_goal_wrong_dimension 2 ${CLI} fmm ${DATA}/empty10.json --goal 1,1,1)
add_exit_test(cli_goal_malformed 2 ${CLI} fmm ${DATA}/empty10.json --goal 1,x)
add_exit_test(cli_unknown_option 2 ${CLI} info ${DATA}/empty10.json --colour)
add_exit_test(cli_bad_png_folder 2 ${CLI} fmm ${DATA}/empty10.json --goal 1,1 --png /nonexistent/dir/x.png)
add_test(NAME cli_demo_smoke COMMAND ${CLI} demo --queries 3 --epochs 1 --pairs 2000 --json --out ${CMAKE_CURRENT_BINARY_DIR}/demo-smoke)
set_tests_properties(cli_demo_smoke PROPERTIES PASS_REGULAR_EXPRESSION "field.png.*paths.png.*\"HNTFields\".*\"RRTConnect\"")
if(EXISTS ${SHARED}/mapf/room-64-64-16.map)
  add_test(NAME cli_info_room64 COMMAND ${CLI} info ${SHARED}/mapf/room-64-64-16.map --json)
  set_tests_properties(cli_info_room64 PROPERTIES PASS_REGULAR_EXPRESSION "\"free_fraction\": 0\\.89013671875")
endif()
set(HOUSE ${PROJECT_SOURCE_DIR}/../shared/data/turtlebot3_house/turtlebot3_house/model.sdf)
if(EXISTS ${HOUSE})
  add_test(NAME cli_info_sdf_house COMMAND ${CLI} info ${HOUSE} --json)
  set_tests_properties(cli_info_sdf_house PROPERTIES
    PASS_REGULAR_EXPRESSION "\"components\": 1.*\"dimension\": 3.*\"obstacles\": 108")
endif()
add_refusal_test(cli_info_sdf_unsupported_geometry "collision 'pill': unsupported geometry" ${CLI} info
                 ${DATA}/capsule.sdf)
# A ball robot: in a world too low for it, and beside a generator, which sizes its own robot.
add_refusal_test(cli_info_sdf_robot_too_tall "a robot of radius 5 does not fit between its floor and its top"
                 ${CLI} info ${DATA}/slab.sdf --robot-radius 5)
add_refusal_test(cli_info_robot_radius_generator "a generator takes its robot radius as radius=" ${CLI} info
                 "gen:rooms2d?rows=2&cols=2&seed=1" --robot-radius 0.1)
# A short message, not the largest double's 309 digits.
add_refusal_test(cli_info_robot_radius_negative "--robot-radius: '-1' is not a number >= 0$" ${CLI} info
                 "gen:rooms2d?rows=2&cols=2&seed=1" --robot-radius -1)
# fmm, eval and render take the ball's radius too: a point 0.3 from the wall is free for a point, not for a ball of 1.
add_test(NAME cli_fmm_point_beside_the_wall COMMAND ${CLI} fmm ${DATA}/split.map --goal 7.7,5 --json)
add_refusal_test(cli_fmm_ball_beside_the_wall "goal" ${CLI} fmm ${DATA}/split.map --robot-radius 1 --goal 7.7,5)
add_test(NAME cli_train_ball_in_a_map COMMAND ${CLI} train ${DATA}/split.map --robot-radius 0.5 --nodes 200 --pairs 2000
         --epochs 1 --batch 500 --width 8 --no-checkpoints --out ${CMAKE_CURRENT_BINARY_DIR}/ball.hnt)
set_tests_properties(cli_train_ball_in_a_map PROPERTIES FIXTURES_SETUP ball_model)
add_test(NAME cli_eval_ball_in_a_map COMMAND ${CLI} eval ${DATA}/split.map --robot-radius 0.5
         --model ${CMAKE_CURRENT_BINARY_DIR}/ball.hnt --pairs 20 --goals 2 --json)
add_refusal_test(cli_eval_ball_model_for_a_point "trained on scene" ${CLI} eval ${DATA}/split.map
                 --model ${CMAKE_CURRENT_BINARY_DIR}/ball.hnt --pairs 20 --goals 2)
set_tests_properties(cli_eval_ball_in_a_map cli_eval_ball_model_for_a_point PROPERTIES FIXTURES_REQUIRED ball_model)

add_exit_test(cli_malformed_json 2 ${CLI} info ${DATA}/malformed.json)
# A box near 1e155 crashed FCL's box tree (its squared distances overflow).
add_refusal_test(cli_info_obstacle_beyond_the_largest_coordinate
                 "far_box.json: obstacles\\[2\\]: reaches beyond +-1e6" ${CLI} info ${DATA}/far_box.json)
# Vertices beyond the largest coordinate overflow FCL's fit of the mesh's boxes (its Jacobi warning on stderr).
add_refusal_test(cli_info_mesh_scaled_beyond_the_largest_coordinate
                 "mesh_scaled_too_far.json: obstacles\\[0\\].path: .*plate.stl: mesh vertex .* with scale (1e+200,.*reaches beyond +-1e6"
                 ${CLI} info ${DATA}/mesh_scaled_too_far.json)
# One free pocket of 4e-5 of the bounds: the roadmap says it stopped at its sample budget (it had drawn for 40 s
# to estimate its coverage).
add_test(NAME cli_roadmap_tiny_pocket_states_its_budget COMMAND ${CLI} roadmap ${DATA}/pocket.json)
set_tests_properties(cli_roadmap_tiny_pocket_states_its_budget PROPERTIES TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "stopped at the sample budget")
add_test(NAME cli_roadmap_json COMMAND ${CLI} roadmap "gen:rooms2d?rows=2&cols=2&seed=1" --json
         --out ${CMAKE_CURRENT_BINARY_DIR}/rooms.hntr --png ${CMAKE_CURRENT_BINARY_DIR}/roadmap.png)
set_tests_properties(cli_roadmap_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"build_time_s\".*\"components\": 1,.*\"coverage\": 0\\.9[7-9].*\"edges\".*\"nodes\"")
add_test(NAME cli_help_roadmap COMMAND ${CLI} roadmap --help)
add_exit_test(cli_roadmap_zero_nodes 2 ${CLI} roadmap ${DATA}/empty10.json --nodes 0)
add_exit_test(cli_roadmap_no_free_space 2 ${CLI} roadmap ${DATA}/solid.json)
add_exit_test(cli_roadmap_bad_bridge_detour 2 ${CLI} roadmap ${DATA}/empty10.json --bridge-detour 0.5)
set(TRAIN_ARGS "gen:rooms2d?rows=2&cols=2&seed=1" --pairs 2000 --nodes 2000 --epochs 2 --batch 500 --width 8 --blocks 1)
# A roadmap split at its budget is said (the field learns nothing between its components); growing past the
# budget joins it; components no connection joins are said to be separate.
add_test(NAME cli_train_warns_of_a_split_roadmap COMMAND ${CLI} train "gen:rooms2d?rows=3&cols=3&seed=1" --nodes 20
  --grow-seconds 0 --pairs 200 --epochs 1 --batch 100 --width 8 --blocks 1 --out ${CMAKE_CURRENT_BINARY_DIR}/few_nodes.hnt
  --json)
set_tests_properties(cli_train_warns_of_a_split_roadmap PROPERTIES
  PASS_REGULAR_EXPRESSION "[2-9] roadmap components .*perhaps merely unjoined.*\"roadmap_components\": [2-9]")
add_test(NAME cli_roadmap_grows_until_its_components_join COMMAND ${CLI} roadmap "gen:rooms2d?rows=3&cols=3&seed=1"
  --nodes 20 --json)
set_tests_properties(cli_roadmap_grows_until_its_components_join PROPERTIES
  PASS_REGULAR_EXPRESSION "\"components\": 1,.*\"growth_rounds\": [1-9]")
# A query across the wall of a split map: refused as infeasible at once, not searched until the limit.
add_test(NAME cli_plan_across_a_split_map_is_infeasible COMMAND sh -c
  "\"$0\" train \"$1\" --pairs 2000 --epochs 1 --out \"$2\" >/dev/null 2>&1 && \"$0\" plan \"$1\" --model \"$2\" --start 2,8 --goal 14,8"
  ${CLI} ${DATA}/split.map ${CMAKE_CURRENT_BINARY_DIR}/split.hnt)
set_tests_properties(cli_plan_across_a_split_map_is_infeasible PROPERTIES
  PASS_REGULAR_EXPRESSION "Infeasible in 0\\.0")
add_test(NAME cli_roadmap_says_components_are_separate COMMAND ${CLI} roadmap ${DATA}/split.map)
set_tests_properties(cli_roadmap_says_components_are_separate PROPERTIES
  PASS_REGULAR_EXPRESSION "2 roadmap components, believed truly separate")
add_test(NAME cli_train_json COMMAND ${CLI} train ${TRAIN_ARGS} --out ${CMAKE_CURRENT_BINARY_DIR}/small.hnt --json)
set_tests_properties(cli_train_json PROPERTIES FIXTURES_SETUP small_model
  PASS_REGULAR_EXPRESSION "\"epochs\": 2,.*\"final_loss\".*\"mode\": \"full\".*\"pairs\": 2000.*\"step_ms\".*\"train_time_s\"")
add_test(NAME cli_eval_json COMMAND ${CLI} eval "gen:rooms2d?rows=2&cols=2&seed=1" --model ${CMAKE_CURRENT_BINARY_DIR}/small.hnt
         --pairs 40 --goals 4 --json)
set_tests_properties(cli_eval_json PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"direction_agreement\".*\"median_rel_error\".*\"p90_rel_error\".*\"pairs\": 40")
add_exit_test(cli_eval_other_scene 2 ${CLI} eval "gen:rooms2d?rows=3&cols=3&seed=1" --model ${CMAKE_CURRENT_BINARY_DIR}/small.hnt)
set_tests_properties(cli_eval_other_scene PROPERTIES FIXTURES_REQUIRED small_model)
add_exit_test(cli_eval_not_a_model 2 ${CLI} eval ${DATA}/empty10.json --model ${DATA}/empty10.json)
add_exit_test(cli_train_bad_mode 2 ${CLI} train ${TRAIN_ARGS} --mode physics --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_prior_sigma 2 ${CLI} train ${TRAIN_ARGS} --prior-epochs 1 --prior-sigma -1 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_lr 2 ${CLI} train ${TRAIN_ARGS} --lr 0 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_lambda 2 ${CLI} train ${TRAIN_ARGS} --lambda-td -1 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_nan_lambda 2 ${CLI} train ${TRAIN_ARGS} --lambda-causality nan --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_lower_stretch 2 ${CLI} train ${TRAIN_ARGS} --lower-stretch 0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_eikonal 2 ${CLI} train ${TRAIN_ARGS} --eikonal squared --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_weighting 2 ${CLI} train ${TRAIN_ARGS} --weighting area --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_output 2 ${CLI} train ${TRAIN_ARGS} --output linear --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_bad_free_share 2 ${CLI} train ${TRAIN_ARGS} --free-share 1.5 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_exit_test(cli_train_nan_free_share 2 ${CLI} train ${TRAIN_ARGS} --free-share nan --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
foreach(cmd train eval)
  add_test(NAME cli_help_${cmd} COMMAND ${CLI} ${cmd} --help)
endforeach()
add_test(NAME cli_render_png COMMAND ${CLI} render "gen:rooms2d?rows=2&cols=2&seed=1" --model ${CMAKE_CURRENT_BINARY_DIR}/small.hnt
         --goal 3,3 --png ${CMAKE_CURRENT_BINARY_DIR}/render.png --resolution 64)
set_tests_properties(cli_render_png PROPERTIES FIXTURES_REQUIRED small_model)
add_exit_test(cli_render_goal_in_wall 2 ${CLI} render "gen:rooms2d?rows=2&cols=2&seed=1" --model ${CMAKE_CURRENT_BINARY_DIR}/small.hnt
              --goal 0.1,0.1 --png ${CMAKE_CURRENT_BINARY_DIR}/bad.png)
set_tests_properties(cli_render_goal_in_wall PROPERTIES FIXTURES_REQUIRED small_model)
add_test(NAME cli_help_render COMMAND ${CLI} render --help)

set(SMALL_SCENE "gen:rooms2d?rows=2&cols=2&seed=1")
set(SMALL_MODEL ${CMAKE_CURRENT_BINARY_DIR}/small.hnt)
add_test(NAME cli_plan_json COMMAND ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL} --start 2,2 --goal 18,18 --json
         --png ${CMAKE_CURRENT_BINARY_DIR}/plan.png)
set_tests_properties(cli_plan_json PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"exact\": true.*\"length\".*\"path\".*\"solved\": true.*\"time_s\"")
add_exit_test(cli_plan_start_in_collision 2 ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL} --start 0.05,0.05 --goal 18,18)
add_exit_test(cli_plan_other_scene 2 ${CLI} plan "gen:rooms2d?rows=3&cols=3&seed=1" --model ${SMALL_MODEL} --start 2,2 --goal 18,18)
add_exit_test(cli_plan_missing_roadmap 2 ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL} --roadmap /nonexistent.hntr --start 2,2 --goal 18,18)
add_exit_test(cli_plan_bad_parameter 2 ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL} --start 2,2 --goal 18,18 --set samples=0)
add_exit_test(cli_plan_zero_time 2 ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL} --start 2,2 --goal 18,18 --time-limit 0)
add_test(NAME cli_bench_json COMMAND ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --queries 5 --time-limit 2
         --planners HNTFields,HNTFields-mpc,RRTConnect,FMM --log ${CMAKE_CURRENT_BINARY_DIR}/bench.log --json)
set_tests_properties(cli_bench_json PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"planners\".*\"HNTFields\".*\"batched_time_per_query_s\".*\"length_ratio_fmm_mean\".*\"success_rate\": 1\\.0.*\"time_median_s\".*\"queries\": 5")
# --min-detour keeps random queries whose way round is long: across rooms (FMM finds most of them hard:
# the shortcut route it measures is a little longer than the geodesic).
add_test(NAME cli_bench_min_detour COMMAND ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --queries 4
         --min-detour 1.5 --planners RRTConnect,FMM --batched none --json)
set_tests_properties(cli_bench_min_detour PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"hard_queries\": [34].*\"min_detour\": 1\\.5.*\"redrawn_direct_queries\": [1-9]")
# Benchmark's own log carries bench's properties of each run, which the summary is read from.
add_test(NAME cli_bench_log_records_each_run
  COMMAND sh -c "for p in 'query INTEGER' 'cost REAL' 'collides BOOLEAN'; do grep -qx \"$p\" \"$0\" || exit 1; done"
          ${CMAKE_CURRENT_BINARY_DIR}/bench.log)
set_tests_properties(cli_bench_log_records_each_run PROPERTIES DEPENDS cli_bench_json FIXTURES_REQUIRED small_model)
add_refusal_test(cli_bench_batched_unknown_planner "--batched 'HNTFields-mpc' is not one of --planners" ${CLI} bench
                 ${SMALL_SCENE} --model ${SMALL_MODEL} --planners HNTFields --batched HNTFields-mpc)
set_tests_properties(cli_bench_batched_unknown_planner PROPERTIES FIXTURES_REQUIRED small_model)
add_exit_test(cli_bench_unknown_planner 2 ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --planners RRTConnect,Teleport)
foreach(t cli_plan_start_in_collision cli_plan_other_scene cli_plan_missing_roadmap cli_plan_bad_parameter
          cli_bench_unknown_planner)
  set_tests_properties(${t} PROPERTIES FIXTURES_REQUIRED small_model)
endforeach()
add_test(NAME cli_train_validation COMMAND ${CLI} train ${TRAIN_ARGS} --validate-every 1 --out ${CMAKE_CURRENT_BINARY_DIR}/validated.hnt --json)
set_tests_properties(cli_train_validation PROPERTIES
  PASS_REGULAR_EXPRESSION "\"validation\": \\[.*\"direction_agreement\".*\"epoch\": 1,.*\"median_rel_error\".*\"epoch\": 2,")
# The linear TD speed trains from the CLI (its slope comes from the scene; it was refused before that was set).
add_test(NAME cli_train_td_speed_linear COMMAND ${CLI} train ${TRAIN_ARGS} --td-speed linear --out ${CMAKE_CURRENT_BINARY_DIR}/linear.hnt --json)
set_tests_properties(cli_train_td_speed_linear PROPERTIES PASS_REGULAR_EXPRESSION "\"final_loss\"")
# A residual on the roadmap prior: trained, then planned with (the model file carries the prior).
add_test(NAME cli_train_prior COMMAND ${CLI} train ${TRAIN_ARGS} --prior-epochs 1 --out ${CMAKE_CURRENT_BINARY_DIR}/residual.hnt --json)
set_tests_properties(cli_train_prior PROPERTIES FIXTURES_SETUP residual_model
  PASS_REGULAR_EXPRESSION "\"mode\": \"full\".*\"prior_epochs\": 1,.*\"prior_train_time_s\"")
add_test(NAME cli_plan_prior COMMAND ${CLI} plan "gen:rooms2d?rows=2&cols=2&seed=1" --model ${CMAKE_CURRENT_BINARY_DIR}/residual.hnt
         --start 2,2 --goal 17,17 --json)
set_tests_properties(cli_plan_prior PROPERTIES FIXTURES_REQUIRED residual_model PASS_REGULAR_EXPRESSION "\"exact\": true")
# PRM* optimises until the limit and ends just past it: a solution then is a success (time 0.59 s for 0.5 s).
add_test(NAME cli_bench_anytime_planner_succeeds_at_the_limit COMMAND ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL}
         --queries 1 --time-limit 0.5 --planners PRMstar --json)
set_tests_properties(cli_bench_anytime_planner_succeeds_at_the_limit PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"PRMstar\": {[^}]*\"success_rate\": 1.0")
add_test(NAME cli_bench_extra_model COMMAND ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --extra-model again=${SMALL_MODEL}
         --queries 2 --time-limit 2 --planners HNTFields,HNTFields-mpc@again --json)
set_tests_properties(cli_bench_extra_model PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"HNTFields-mpc@again\"")
# Without --objective time the bench sets no objective, so LazyPRM stops at its first solution (with one it
# optimised until the limit and failed every query).
add_test(NAME cli_bench_lazyprm_stops_at_its_first_solution COMMAND ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL}
         --queries 2 --time-limit 5 --planners LazyPRM --json)
set_tests_properties(cli_bench_lazyprm_stops_at_its_first_solution PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"LazyPRM\": {[^}]*\"success_rate\": 1\.0")
# BIT* and AIT* minimising travel time, with and without the field in their heuristics.
add_test(NAME cli_bench_informed_time COMMAND ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --objective time
         --queries 2 --time-limit 1 --planners BITstar,BITstar-learned,AITstar,AITstar-learned,FMM --json)
set_tests_properties(cli_bench_informed_time PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"objective\": \"time\".*\"AITstar\": {[^{]*\"cost_ratio_fmm_mean\": [0-9][^,]*,[^,]*\"first_solution_median_s\": [0-9].*\"AITstar-learned\".*\"BITstar-learned\"")
add_exit_test(cli_bench_learned_needs_time 2 ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --planners BITstar-learned)
set_tests_properties(cli_bench_learned_needs_time PROPERTIES FIXTURES_REQUIRED small_model)
add_exit_test(cli_bench_unknown_model_label 2 ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --planners HNTFields-mpc@nothing)
set_tests_properties(cli_bench_unknown_model_label PROPERTIES FIXTURES_REQUIRED small_model)

# ---- arms (URDF robots in joint space) -----------------------------------------------------------
set(ROBOTS ${PROJECT_SOURCE_DIR}/data/robots)
set(ARM ${ROBOTS}/planar3_scene.yaml --robot ${ROBOTS}/planar3.urdf)
set(ARM_MODEL ${CMAKE_CURRENT_BINARY_DIR}/arm.hnt)
# A 32^3 grid of the joint space: the default 96^3 costs 900,000 collision checks (30 s under AddressSanitizer).
add_test(NAME cli_arm_info COMMAND ${CLI} info ${ARM} --resolution 32 --json)
set_tests_properties(cli_arm_info PROPERTIES PASS_REGULAR_EXPRESSION "\"dimension\": 3.*\"robot\": \"URDF robot 'planar3'")
add_test(NAME cli_arm_train COMMAND ${CLI} train ${ARM} --nodes 300 --pairs 4000 --epochs 5 --width 32 --blocks 2
                                    --out ${ARM_MODEL} --json)
set_tests_properties(cli_arm_train PROPERTIES FIXTURES_SETUP arm_model PASS_REGULAR_EXPRESSION "\"roadmap_nodes\"")
add_test(NAME cli_arm_plan_request COMMAND ${CLI} plan ${ARM} --model ${ARM_MODEL} --request ${ROBOTS}/planar3_request.yaml --json)
set_tests_properties(cli_arm_plan_request PROPERTIES FIXTURES_REQUIRED arm_model
  PASS_REGULAR_EXPRESSION "\"exact\": true.*\"solved\": true")
add_test(NAME cli_arm_bench_request COMMAND ${CLI} bench ${ARM} --model ${ARM_MODEL} --request ${ROBOTS}/planar3_request.yaml
                                            --planners HNTFields,RRTConnect --json)
set_tests_properties(cli_arm_bench_request PROPERTIES FIXTURES_REQUIRED arm_model
  PASS_REGULAR_EXPRESSION "\"HNTFields\": {.*\"success_rate\": 1.0")
# A workcell's requests, those whose ends are free here, topped up with random queries; or refused, naming the file.
add_test(NAME cli_arm_bench_requests_topped_up COMMAND ${CLI} bench ${ARM} --model ${ARM_MODEL}
         --request ${ROBOTS}/planar3_request.yaml --request ${DATA}/planar3_request_in_collision.yaml
         --skip-invalid-requests --queries 3 --planners HNTFields --json)
set_tests_properties(cli_arm_bench_requests_topped_up PROPERTIES FIXTURES_REQUIRED arm_model
  PASS_REGULAR_EXPRESSION "\"invalid_requests\": 1.*\"queries\": 3.*\"requests\": 1")
add_refusal_test(cli_arm_bench_request_in_collision "planar3_request_in_collision.yaml: start .* is in collision"
                 ${CLI} bench ${ARM} --model ${ARM_MODEL} --request ${DATA}/planar3_request_in_collision.yaml
                 --planners HNTFields)
add_refusal_test(cli_arm_bench_no_valid_request "none of the 1 --request files" ${CLI} bench ${ARM}
                 --model ${ARM_MODEL} --request ${DATA}/planar3_request_in_collision.yaml --skip-invalid-requests
                 --planners HNTFields)
set_tests_properties(cli_arm_bench_request_in_collision cli_arm_bench_no_valid_request PROPERTIES
                     FIXTURES_REQUIRED arm_model)
add_exit_test(cli_arm_plan_in_collision 2 ${CLI} plan ${ARM} --model ${ARM_MODEL} --start 1.57,0,0 --goal 0.6,0.4,0.4)
# Three joints: the picture is a slice of the C-space at the goal's third joint.
add_exit_test(cli_arm_plan_png 0 ${CLI} plan ${ARM} --model ${ARM_MODEL} --request ${ROBOTS}/planar3_request.yaml
              --png ${CMAKE_CURRENT_BINARY_DIR}/arm.png)
set_tests_properties(cli_arm_plan_png PROPERTIES FIXTURES_REQUIRED arm_model)
add_test(NAME cli_arm_plan_arm_png COMMAND ${CLI} plan ${ARM} --model ${ARM_MODEL} --request ${ROBOTS}/planar3_request.yaml
         --arm-png ${CMAKE_CURRENT_BINARY_DIR}/arm_poses.png)
set_tests_properties(cli_arm_plan_arm_png PROPERTIES FIXTURES_REQUIRED arm_model PASS_REGULAR_EXPRESSION "picture: .*arm_poses.png")
add_refusal_test(cli_plan_arm_png_without_robot "arm-png" ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL}
                 --start 2,2 --goal 18,18 --arm-png ${CMAKE_CURRENT_BINARY_DIR}/nothing.png)
set_tests_properties(cli_plan_arm_png_without_robot PROPERTIES FIXTURES_REQUIRED small_model)
add_exit_test(cli_arm_missing_urdf 2 ${CLI} info ${ROBOTS}/planar3_scene.yaml --robot /nonexistent.urdf)
add_exit_test(cli_arm_request_without_robot 2 ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL} --request ${ROBOTS}/planar3_request.yaml)
add_exit_test(cli_arm_bad_scene 2 ${CLI} info ${ROBOTS}/planar3.urdf --robot ${ROBOTS}/planar3.urdf)

# ---- a model beside a roadmap that is not its own (an interrupted save, a file copied over) --------------
# A roadmap of the same scene built with another seed stands beside a copy of each model: the files a kill
# between training's two renames leaves (the roadmap is written first). Every command refuses the pair; a
# roadmap named explicitly is the user's choice.
set(SWAPPED ${CMAKE_CURRENT_BINARY_DIR}/swapped.hnt)
set(ARM_SWAPPED ${CMAKE_CURRENT_BINARY_DIR}/arm_swapped.hnt)
add_test(NAME cli_swapped_roadmap_files COMMAND sh -c "cp \"$1\" \"$2\" && cp \"$3\" \"$4\" && \"$0\" roadmap \"$7\" --seed 9 --out \"$2\"r && \"$0\" roadmap \"$5\" --robot \"$6\" --nodes 300 --seed 9 --out \"$4\"r"
         ${CLI} ${SMALL_MODEL} ${SWAPPED} ${ARM_MODEL} ${ARM_SWAPPED} ${ROBOTS}/planar3_scene.yaml ${ROBOTS}/planar3.urdf
         ${SMALL_SCENE})
set_tests_properties(cli_swapped_roadmap_files PROPERTIES FIXTURES_REQUIRED "small_model;arm_model"
                     FIXTURES_SETUP swapped_roadmap)
set(NOT_ITS_ROADMAP "swapped.hntr: is not the roadmap saved with model")
add_refusal_test(cli_plan_refuses_another_models_roadmap "${NOT_ITS_ROADMAP}" ${CLI} plan ${SMALL_SCENE}
                 --model ${SWAPPED} --start 2,2 --goal 18,18)
add_refusal_test(cli_plan_mpc_refuses_another_models_roadmap "${NOT_ITS_ROADMAP}" ${CLI} plan ${SMALL_SCENE}
                 --model ${SWAPPED} --start 2,2 --goal 18,18 --inference mpc)
add_refusal_test(cli_bench_requests_refuse_another_models_roadmap "arm_${NOT_ITS_ROADMAP}" ${CLI} bench ${ARM}
                 --model ${ARM_SWAPPED} --request ${ROBOTS}/planar3_request.yaml --planners HNTFields,RRTConnect)
add_refusal_test(cli_eval_refuses_another_models_roadmap "${NOT_ITS_ROADMAP}" ${CLI} eval ${SMALL_SCENE}
                 --model ${SWAPPED} --pairs 20 --goals 2)
add_refusal_test(cli_render_refuses_another_models_roadmap "${NOT_ITS_ROADMAP}" ${CLI} render ${SMALL_SCENE}
                 --model ${SWAPPED} --goal 3,3 --png ${CMAKE_CURRENT_BINARY_DIR}/swapped.png --resolution 32)
add_test(NAME cli_plan_named_roadmap_is_the_users_choice COMMAND ${CLI} plan ${SMALL_SCENE} --model ${SWAPPED}
         --roadmap ${SWAPPED}r --start 2,2 --goal 18,18 --json)
set_tests_properties(cli_plan_named_roadmap_is_the_users_choice PROPERTIES PASS_REGULAR_EXPRESSION "\"solved\": true")
# A roadmap of another scene with the same bounds (other doors) is refused, even named explicitly.
add_test(NAME cli_roadmap_of_another_scene COMMAND ${CLI} roadmap "gen:rooms2d?rows=2&cols=2&seed=2"
         --out ${CMAKE_CURRENT_BINARY_DIR}/other_scene.hntr)
set_tests_properties(cli_roadmap_of_another_scene PROPERTIES FIXTURES_SETUP other_scene_roadmap)
add_refusal_test(cli_plan_refuses_a_roadmap_of_another_scene "other_scene.hntr: roadmap file: built for scene" ${CLI} plan
                 ${SMALL_SCENE} --model ${SMALL_MODEL} --roadmap ${CMAKE_CURRENT_BINARY_DIR}/other_scene.hntr
                 --start 2,2 --goal 18,18)
add_refusal_test(cli_bench_refuses_a_roadmap_of_another_scene "other_scene.hntr: roadmap file: built for scene" ${CLI} bench
                 ${SMALL_SCENE} --model ${SMALL_MODEL} --roadmap ${CMAKE_CURRENT_BINARY_DIR}/other_scene.hntr
                 --queries 2 --planners HNTFields)
set_tests_properties(cli_plan_refuses_a_roadmap_of_another_scene cli_bench_refuses_a_roadmap_of_another_scene
                     PROPERTIES FIXTURES_REQUIRED "small_model;other_scene_roadmap")
set_tests_properties(cli_plan_refuses_another_models_roadmap cli_plan_mpc_refuses_another_models_roadmap
                     cli_bench_requests_refuse_another_models_roadmap cli_eval_refuses_another_models_roadmap
                     cli_render_refuses_another_models_roadmap cli_plan_named_roadmap_is_the_users_choice
                     PROPERTIES FIXTURES_REQUIRED swapped_roadmap)

# ---- numbers on the command line: unsigned options do not wrap, reals are finite, messages are the program's ----
add_refusal_test(cli_eval_seed_minus_one "ompl-hnt: error: --seed: '-1' is not a whole number in .0, 2^64 - 1."
                 ${CLI} eval ${SMALL_SCENE} --model ${SMALL_MODEL} --seed -1)
add_refusal_test(cli_roadmap_neighbours_minus_one "--neighbours: '-1' is not a whole number" ${CLI} roadmap
                 ${SMALL_SCENE} --neighbours -1)
add_refusal_test(cli_train_seed_past_2_64 "--seed: '18446744073709551616' is not a whole number" ${CLI} train
                 ${SMALL_SCENE} --seed 18446744073709551616 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_test(NAME cli_roadmap_seed_2_64_minus_1 COMMAND ${CLI} roadmap ${DATA}/empty10.json --nodes 20
         --seed 18446744073709551615 --json)
add_refusal_test(cli_train_lr_infinite "--lr: '1e400' is not a finite number" ${CLI} train ${SMALL_SCENE} --lr 1e400
                 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
set_tests_properties(cli_eval_seed_minus_one PROPERTIES FIXTURES_REQUIRED small_model)
# ---- URDF links outside the tree are refused by name (urdfdom leaves them out with their geometry) --------
add_refusal_test(cli_urdf_detached_link "link 'ghost' is not attached to the root link 'base_link'" ${CLI} info
                 none --robot ${DATA}/detached_link.urdf)

# ---- a usable model early: train writes it after 100 steps, then keeps training and replaces it ----------
add_test(NAME cli_train_checkpoints COMMAND ${CLI} train ${SMALL_SCENE} --pairs 2000 --nodes 500 --epochs 2 --batch 20
         --width 8 --blocks 1 --out ${CMAKE_CURRENT_BINARY_DIR}/checkpointed.hnt)
set_tests_properties(cli_train_checkpoints PROPERTIES
  PASS_REGULAR_EXPRESSION "checkpointed.hnt: a usable model after 100 steps.*training goes on")

# ---- what people read: suggestions for typos, progress in logs, scene fingerprints -----------------
add_refusal_test(cli_mistyped_subcommand "did you mean 'plan'" ${CLI} plna)
add_refusal_test(cli_mistyped_option "did you mean '--json'" ${CLI} info ${DATA}/empty10.json --jsn)
add_refusal_test(cli_mistyped_set_name "did you mean 'samples'" ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL}
                 --start 2,2 --goal 18,18 --set sampels=4)
# Same bounds, other doors: the model's fingerprint names another scene.
add_refusal_test(cli_plan_model_of_another_scene "trained on scene" ${CLI} plan "gen:rooms2d?rows=2&cols=2&seed=2"
                 --model ${SMALL_MODEL} --start 2,2 --goal 17,17)
add_refusal_test(cli_eval_model_of_another_scene "trained on scene" ${CLI} eval "gen:rooms2d?rows=2&cols=2&seed=2"
                 --model ${SMALL_MODEL})
set_tests_properties(cli_mistyped_set_name cli_plan_model_of_another_scene cli_eval_model_of_another_scene
                     PROPERTIES FIXTURES_REQUIRED small_model)
# stderr is not a terminal under ctest: progress comes as plain lines, the last at 100 %.
add_test(NAME cli_train_progress_lines COMMAND ${CLI} train ${TRAIN_ARGS} --out ${CMAKE_CURRENT_BINARY_DIR}/progress.hnt)
set_tests_properties(cli_train_progress_lines PROPERTIES PASS_REGULAR_EXPRESSION "train \\(full\\): 100% ")
# Two rooms with no door: bench draws every query inside one of them (the others would fail every planner).
add_test(NAME cli_train_split COMMAND ${CLI} train ${DATA}/split.map --pairs 2000 --nodes 500 --epochs 1 --batch 500
         --width 8 --blocks 1 --out ${CMAKE_CURRENT_BINARY_DIR}/split.hnt)
set_tests_properties(cli_train_split PROPERTIES FIXTURES_SETUP split_model)
add_test(NAME cli_bench_draws_queries_within_one_component COMMAND ${CLI} bench ${DATA}/split.map
         --model ${CMAKE_CURRENT_BINARY_DIR}/split.hnt --queries 10 --planners FMM --json)
set_tests_properties(cli_bench_draws_queries_within_one_component PROPERTIES FIXTURES_REQUIRED split_model
  PASS_REGULAR_EXPRESSION "\"success_rate\": 1\\.0.*\"redrawn_across_components\": [1-9]")
# A roadmap of 4 nodes in 2 components of a connected building: bench draws its queries by the free space, so
# some cross the roadmap's split; HNTFields solves them (its sampling fallback) and bench counts them.
add_test(NAME cli_train_split_roadmap COMMAND ${CLI} train "gen:rooms2d?rows=2&cols=2&seed=1" --nodes 4 --grow-seconds 0 --pairs 2000
         --epochs 1 --batch 500 --width 8 --blocks 1 --out ${CMAKE_CURRENT_BINARY_DIR}/split4.hnt)
set_tests_properties(cli_train_split_roadmap PROPERTIES FIXTURES_SETUP split_roadmap
                     PASS_REGULAR_EXPRESSION "2 roadmap components .*perhaps merely unjoined")
add_test(NAME cli_bench_draws_queries_by_the_free_space COMMAND ${CLI} bench "gen:rooms2d?rows=2&cols=2&seed=1"
         --model ${CMAKE_CURRENT_BINARY_DIR}/split4.hnt --queries 10 --planners HNTFields --batched none --json)
set_tests_properties(cli_bench_draws_queries_by_the_free_space PROPERTIES FIXTURES_REQUIRED split_roadmap
  PASS_REGULAR_EXPRESSION "\"success_rate\": 1\\.0.*\"redrawn_across_components\": 0,.*\"roadmap_split_queries\": [1-9]")
# An output never overwrites an input: the scene, the model, or the roadmap beside it.
configure_file(${DATA}/empty10.json ${CMAKE_CURRENT_BINARY_DIR}/victim.json COPYONLY)
add_refusal_test(cli_png_would_overwrite_the_scene "would overwrite the input scene" ${CLI} fmm
                 ${CMAKE_CURRENT_BINARY_DIR}/victim.json --goal 1,1 --png ${CMAKE_CURRENT_BINARY_DIR}/victim.json)
add_refusal_test(cli_info_out_would_overwrite_the_scene "would overwrite the input scene" ${CLI} info
                 ${CMAKE_CURRENT_BINARY_DIR}/victim.json --out ${CMAKE_CURRENT_BINARY_DIR}/victim.json)
add_refusal_test(cli_info_out_of_an_arm_scene "only a point robot" ${CLI} info
                 ${PROJECT_SOURCE_DIR}/data/robots/planar3_scene.yaml --robot ${PROJECT_SOURCE_DIR}/data/robots/planar3.urdf
                 --out ${CMAKE_CURRENT_BINARY_DIR}/arm.json)
add_refusal_test(cli_png_would_overwrite_the_roadmap "would overwrite the input --model" ${CLI} plan ${SMALL_SCENE}
                 --model ${SMALL_MODEL} --start 2,2 --goal 18,18 --png ${CMAKE_CURRENT_BINARY_DIR}/small.hntr)
add_refusal_test(cli_log_would_overwrite_the_model "would overwrite the input --model" ${CLI} bench ${SMALL_SCENE}
                 --model ${SMALL_MODEL} --queries 1 --planners FMM --log ${SMALL_MODEL})
set_tests_properties(cli_png_would_overwrite_the_roadmap cli_log_would_overwrite_the_model PROPERTIES
                     FIXTURES_REQUIRED small_model)
add_refusal_test(cli_model_is_a_directory "is not a regular file" ${CLI} eval ${SMALL_SCENE} --model ${CMAKE_CURRENT_BINARY_DIR})
add_refusal_test(cli_time_limit_nan "not a number of seconds" ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL}
                 --start 2,2 --goal 18,18 --time-limit nan)
add_refusal_test(cli_time_limit_huge "not a number of seconds" ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL}
                 --planners FMM --time-limit 1e308)
add_refusal_test(cli_demo_out_is_a_file "is a file, not a folder" ${CLI} demo --out ${CMAKE_CURRENT_BINARY_DIR}/victim.json)
set_tests_properties(cli_time_limit_nan cli_time_limit_huge PROPERTIES FIXTURES_REQUIRED small_model)
add_refusal_test(cli_set_nan "value out of range or malformed" ${CLI} plan ${SMALL_SCENE} --model ${SMALL_MODEL}
                 --start 2,2 --goal 18,18 --set step=nan)
set_tests_properties(cli_set_nan PROPERTIES FIXTURES_REQUIRED small_model)
add_refusal_test(cli_train_width_too_big "exceed the limit" ${CLI} train ${SMALL_SCENE} --width 2048 --blocks 32
                 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_refusal_test(cli_train_negative_threads "--threads: Value -1 not in range" ${CLI} train ${TRAIN_ARGS} --threads -1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_refusal_test(cli_train_repair_focus_beyond_one "--repair-focus: Value 1.5 not in range" ${CLI} train ${TRAIN_ARGS}
                 --repair-focus 1.5 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_refusal_test(cli_train_repair_share_zero "--repair-share: Value 0 not in range" ${CLI} train ${TRAIN_ARGS}
                 --repair-share 0 --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_refusal_test(cli_roadmap_negative_join_search "--join-search: Value -1 not in range" ${CLI} roadmap ${SMALL_SCENE}
                 --join-search -1)
# A model repaired for an edit of its scene (other rooms of the same bounds), and what a repair refuses.
add_test(NAME cli_train_from_an_edit COMMAND ${CLI} train "gen:rooms2d?rows=2&cols=2&seed=2" --from ${SMALL_MODEL}
         --pairs 2000 --epochs 2 --batch 500 --out ${CMAKE_CURRENT_BINARY_DIR}/repaired.hnt)
set_tests_properties(cli_train_from_an_edit PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "repaired .*small.hnt.*nodes kept.*fine-tuned for 1 epochs")
add_test(NAME cli_train_from_an_edit_for_a_share_of_its_own COMMAND ${CLI} train "gen:rooms2d?rows=2&cols=2&seed=2"
         --from ${SMALL_MODEL} --pairs 2000 --epochs 4 --batch 500 --repair-share 0.5 --repair-focus 0
         --out ${CMAKE_CURRENT_BINARY_DIR}/repaired_half.hnt)
set_tests_properties(cli_train_from_an_edit_for_a_share_of_its_own PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "fine-tuned for 2 epochs")
add_test(NAME cli_train_from_unchanged COMMAND ${CLI} train ${SMALL_SCENE} --from ${SMALL_MODEL}
         --out ${CMAKE_CURRENT_BINARY_DIR}/unchanged.hnt)
set_tests_properties(cli_train_from_unchanged PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "small.hnt was trained in this scene: nothing changed, nothing retrained")
add_refusal_test(cli_train_from_other_bounds "small.hntr: roadmap file: built for .* whose bounds differ" ${CLI} train
                 "gen:rooms2d?rows=3&cols=3&seed=1" --from ${SMALL_MODEL} --out ${CMAKE_CURRENT_BINARY_DIR}/x.hnt)
add_refusal_test(cli_train_from_would_overwrite_it "would overwrite the input --from" ${CLI} train ${SMALL_SCENE}
                 --from ${SMALL_MODEL} --out ${SMALL_MODEL})
set_tests_properties(cli_train_from_other_bounds cli_train_from_would_overwrite_it PROPERTIES
                     FIXTURES_REQUIRED small_model)
add_refusal_test(cli_extra_model_without_label "expected LABEL=PATH" ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL}
                 --planners FMM --extra-model nolabel)
set_tests_properties(cli_extra_model_without_label PROPERTIES FIXTURES_REQUIRED small_model)
# A path that is not UTF-8 is printed with a replacement character, not refused as an internal error.
add_test(NAME cli_json_non_utf8_path COMMAND sh -c "d=\"$1/bad$(printf '\\377')\"; mkdir -p \"$d\" && \"$0\" train \"$2\" --pairs 2000 --nodes 300 --epochs 1 --batch 500 --width 8 --out \"$d/m.hnt\" --json"
         ${CLI} ${CMAKE_CURRENT_BINARY_DIR} ${SMALL_SCENE})
set_tests_properties(cli_json_non_utf8_path PROPERTIES PASS_REGULAR_EXPRESSION "\"out\": \"[^\"]*bad")
set_tests_properties(cli_arm_train PROPERTIES LABELS slow)

# ---- --motion-check: the exact check by default, OMPL's discrete one on request ----------------------
add_test(NAME cli_bench_discrete_motion_check COMMAND ${CLI} bench ${SMALL_SCENE} --model ${SMALL_MODEL} --queries 3
         --time-limit 2 --planners HNTFields,RRTConnect --motion-check discrete:0.005 --json)
set_tests_properties(cli_bench_discrete_motion_check PROPERTIES FIXTURES_REQUIRED small_model
  PASS_REGULAR_EXPRESSION "\"motion_check\": \"discrete:0.005\".*\"collisions\": [0-9]")
add_test(NAME cli_arm_bench_rechecks_paths_with_fcl COMMAND ${CLI} bench ${ARM} --model ${ARM_MODEL}
         --request ${ROBOTS}/planar3_request.yaml --planners HNTFields,RRTConnect --json)
set_tests_properties(cli_arm_bench_rechecks_paths_with_fcl PROPERTIES FIXTURES_REQUIRED arm_model
  PASS_REGULAR_EXPRESSION "\"motion_check\": \"exact\".*\"HNTFields\": {.*\"collisions\": 0")
add_test(NAME cli_roadmap_discrete_motion_check COMMAND ${CLI} roadmap ${DATA}/empty10.json --nodes 50
         --motion-check discrete --json)
set_tests_properties(cli_roadmap_discrete_motion_check PROPERTIES PASS_REGULAR_EXPRESSION "\"motion_check\": \"discrete:0.01\"")
foreach(bad 0 nan -1 2 "")
  add_refusal_test(cli_plan_motion_check_resolution_${bad} "--motion-check" ${CLI} plan ${DATA}/empty10.json
                   --model /nonexistent.hnt --start 1,1 --goal 2,2 --motion-check discrete:${bad})
endforeach()
add_refusal_test(cli_train_motion_check_unknown "--motion-check: expected exact, discrete" ${CLI} train
                 ${DATA}/empty10.json --out ${CMAKE_CURRENT_BINARY_DIR}/never.hnt --motion-check fast)
