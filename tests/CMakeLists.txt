include(GoogleTest)
# Unit tests mirror common/: tests/unit/<layer>/<name>_test.cc, one binary for all of them.
# tests/unit/server/ tests the server's logic without DDS traffic and needs titan_server_lib.
file(GLOB_RECURSE TITAN_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cc)
if(NOT TITAN_BUILD_SERVICE)
  list(FILTER TITAN_UNIT_TESTS EXCLUDE REGEX "/unit/server/")
endif()
add_executable(titan_unit_tests ${TITAN_UNIT_TESTS})
target_link_libraries(titan_unit_tests PRIVATE titan::core GTest::gtest GTest::gmock GTest::gtest_main titan_warnings)
if(TITAN_BUILD_SERVICE)
  target_link_libraries(titan_unit_tests PRIVATE titan_server_lib)
endif()
target_compile_definitions(titan_unit_tests PRIVATE TITAN_DATA_DIR="${TITAN_DATA_DIR}")
gtest_discover_tests(titan_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Command-line tools answer --help and do their first real job.
add_test(NAME titan_top_help COMMAND titan-top --help)
set_tests_properties(titan_top_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: titan-top")
add_test(NAME titan_top_fit_report COMMAND titan-top fit-report)
set_tests_properties(titan_top_fit_report PROPERTIES PASS_REGULAR_EXPRESSION "Sum of squared errors")
# The aerodynamic tables' cubic Hermite cells stay within 1e-4 of sequential PCHIP (stage 0 normal
# force: 9.4e-5 measured).
add_test(NAME titan_top_fit_report_aero COMMAND titan-top fit-report)
set_tests_properties(titan_top_fit_report_aero PROPERTIES PASS_REGULAR_EXPRESSION
  "stage0 +c_normal +31104 points: largest \\|difference\\| [0-9.]+e-(0[5-9]|[1-9][0-9])")
add_test(NAME titan_top_rejects_unknown_command COMMAND titan-top no-such-command)
set_tests_properties(titan_top_rejects_unknown_command PROPERTIES WILL_FAIL TRUE)
if(TITAN_BUILD_SERVICE)
  add_test(NAME titan_server_help COMMAND titan-server --help)
  set_tests_properties(titan_server_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: titan-server")
  add_test(NAME titan_client_help COMMAND titan-client --help)
  set_tests_properties(titan_client_help PROPERTIES PASS_REGULAR_EXPRESSION "Usage: titan-client")
endif()

# Integration: real server and client processes over loopback DDS.
if(TITAN_BUILD_SERVICE)
  add_test(NAME integration_status
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/status_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(integration_status PROPERTIES LABELS integration TIMEOUT 120
    ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml")
  foreach(name simulate reject queue)
    add_test(NAME integration_${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/${name}_test.sh ${PROJECT_BINARY_DIR})
    set_tests_properties(integration_${name} PROPERTIES LABELS integration TIMEOUT 180
      ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml")
  endforeach()
  # Many users, failures, several servers, a Discovery Server (each under a minute).
  foreach(name fairness many_clients killed_client server_restart two_servers discovery_server)
    add_test(NAME integration_${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/${name}_test.sh ${PROJECT_BINARY_DIR})
    set_tests_properties(integration_${name} PROPERTIES LABELS integration TIMEOUT 180
      ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml")
  endforeach()
  add_test(NAME integration_optimize
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/integration/optimize_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(integration_optimize PROPERTIES LABELS integration TIMEOUT 400
    ENVIRONMENT "FASTRTPS_DEFAULT_PROFILES_FILE=${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml")
  add_test(NAME titan_server_rejects_bad_mission
           COMMAND titan-server --missions ${PROJECT_SOURCE_DIR}/data/winds --domain 5)
  set_tests_properties(titan_server_rejects_bad_mission PROPERTIES
    PASS_REGULAR_EXPRESSION "cannot load the missions: .*holds no mission directory")
  add_test(NAME titan_server_rejects_bad_domain COMMAND titan-server --domain 999)
  set_tests_properties(titan_server_rejects_bad_domain PROPERTIES
    PASS_REGULAR_EXPRESSION "domain 999 is outside 0..232")
endif()


# The engine's main job: a whole flight of the bundled mission, as JSON.
add_test(NAME titan_top_simulate_json COMMAND titan-top simulate --json)
set_tests_properties(titan_top_simulate_json PROPERTIES PASS_REGULAR_EXPRESSION "\"status\": \"SIMULATED\"")
add_test(NAME titan_top_simulate_defaults_to_6dof COMMAND titan-top simulate --json)
set_tests_properties(titan_top_simulate_defaults_to_6dof PROPERTIES
  PASS_REGULAR_EXPRESSION "\"model\": \"6dof\"")
add_test(NAME titan_top_simulate_3dof_json COMMAND titan-top simulate --model 3dof --json)
set_tests_properties(titan_top_simulate_3dof_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"model\": \"3dof\"")
add_test(NAME titan_top_simulate_rejects_unknown_model COMMAND titan-top simulate --model 4dof)
set_tests_properties(titan_top_simulate_rejects_unknown_model PROPERTIES
  PASS_REGULAR_EXPRESSION "option --model: '4dof' is not 6dof or 3dof")
add_test(NAME titan_top_optimize_json COMMAND titan-top optimize --max-iterations 1 --json)
set_tests_properties(titan_top_optimize_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"termination\": \"(CONVERGED|MAX_ITERATIONS|INFEASIBLE)\"")
add_test(NAME titan_top_optimize_rejects_unknown_seed COMMAND titan-top optimize --seeds
         ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_seed.json)
set_tests_properties(titan_top_optimize_rejects_unknown_seed PROPERTIES
  PASS_REGULAR_EXPRESSION "controls\\[0\\] \\(pitch\\): unknown control .pitch.")
# The objective scale reaches the solver (the JSON echoes it) and a bad one is refused by name.
add_test(NAME titan_top_optimize_objective_scale
         COMMAND titan-top optimize --max-iterations 1 --objective-scale 20 --json)
set_tests_properties(titan_top_optimize_objective_scale PROPERTIES
  PASS_REGULAR_EXPRESSION "\"objective_scale\": 20[,}]")
add_test(NAME titan_top_optimize_rejects_bad_objective_scale
         COMMAND titan-top optimize --objective-scale 0)
set_tests_properties(titan_top_optimize_rejects_bad_objective_scale PROPERTIES
  PASS_REGULAR_EXPRESSION "option --objective-scale: must be finite and > 0")
add_test(NAME titan_top_optimize_rejects_unknown_form COMMAND titan-top optimize --form loose)
set_tests_properties(titan_top_optimize_rejects_unknown_form PROPERTIES
  PASS_REGULAR_EXPRESSION "option --form: 'loose' is not loads or classical")
# Table 6 in a short run (two iterations per optimisation): every method in both columns,
# the 6-DOF simulation of the fitted classical controls reaching orbit.
add_test(NAME titan_top_table6_short COMMAND titan-top table6 --max-iterations 2)
set_tests_properties(titan_top_table6_short PROPERTIES
  PASS_REGULAR_EXPRESSION "Six-DOF simulation \\(three-DOF controls\\) +-?[0-9]+\\.[0-9] +2090\\.2 +-?[0-9]+\\.[0-9] +2088\\.7.*Six-DOF TOP, finite differencing partials +-?[0-9]+\\.[0-9] +2138\\.5.*the 3-DOF attitude turned into open-loop rates over 3 segments")
# The stage 0 NAVE partials against central differences: every entry agrees (exit 0).
add_test(NAME titan_top_partials_3dof COMMAND titan-top partials --model 3dof --json)
set_tests_properties(titan_top_partials_3dof PROPERTIES
  PASS_REGULAR_EXPRESSION "\"disagree\": 0,")
add_test(NAME titan_top_partials_rejects_bad_steps COMMAND titan-top partials --steps 0.5)
set_tests_properties(titan_top_partials_rejects_bad_steps PROPERTIES
  PASS_REGULAR_EXPRESSION "option --steps: '0.5' is not a relative step in \\(0, 0.1\\]")
add_test(NAME titan_top_autopilot COMMAND titan-top autopilot)
set_tests_properties(titan_top_autopilot PROPERTIES
  PASS_REGULAR_EXPRESSION "design points, 0 channel designs missed the spec")
add_test(NAME titan_top_simulate_rejects_missing_wind COMMAND titan-top simulate --wind /nonexistent.csv)
set_tests_properties(titan_top_simulate_rejects_missing_wind PROPERTIES
  PASS_REGULAR_EXPRESSION "/nonexistent.csv: cannot open")

# Plots (gnuplot) and the validation dossier. The plot commands answer bad input with exit 2 and
# a message naming what is wrong; a missing gnuplot is a failure (exit 1) that names gnuplot.
set(TITAN_EXPECT_EXIT ${CMAKE_CURRENT_SOURCE_DIR}/validation/expect_exit.sh)
set(TITAN_PLOT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/validation/data)
add_test(NAME titan_top_plot_help COMMAND titan-top plot --help)
set_tests_properties(titan_top_plot_help PROPERTIES
  PASS_REGULAR_EXPRESSION "fig2-srm-thrust-fit.*fig4-wind-profile.*fig5-angle-of-attack.*fig6-body-pitch-rate.*loads-qalpha-qbeta.*convergence-history")
add_test(NAME titan_top_plot_rejects_unknown_kind
         COMMAND ${TITAN_EXPECT_EXIT} 2 "unknown plot kind 'histogram'" $<TARGET_FILE:titan-top> plot histogram)
add_test(NAME titan_top_plot_rejects_missing_file
         COMMAND ${TITAN_EXPECT_EXIT} 2 "/nonexistent/history.csv: cannot open"
                 $<TARGET_FILE:titan-top> plot alpha /nonexistent/history.csv)
add_test(NAME titan_top_plot_rejects_csv_without_column
         COMMAND ${TITAN_EXPECT_EXIT} 2 "client_history.csv: no column q_dps \\(body pitch rate, deg/s\\)"
                 $<TARGET_FILE:titan-top> plot pitch-rate ${TITAN_PLOT_DATA}/client_history.csv)
add_test(NAME titan_top_plot_rejects_bad_reference
         COMMAND ${TITAN_EXPECT_EXIT} 2 "option --reference: 'fast' is not cvodes or an RKL3 step"
                 $<TARGET_FILE:titan-top> plot alpha --reference fast)
add_test(NAME titan_top_plot_thrust_fit_without_gnuplot
         COMMAND ${CMAKE_COMMAND} -E env TITAN_GNUPLOT=/nonexistent/gnuplot
                 ${TITAN_EXPECT_EXIT} 1 "cannot run gnuplot \\('/nonexistent/gnuplot'\\)"
                 $<TARGET_FILE:titan-top> plot thrust-fit --out ${CMAKE_CURRENT_BINARY_DIR}/no-gnuplot)
# titan-top jacobian: the 3-DOF NAVE Jacobian as JSON (the keys, a numeric entry, the stage II
# cutoff column not covered and so listed), and its usage errors (exit 2, naming the thing).
add_test(NAME titan_top_jacobian_nave_3dof_json
         COMMAND titan-top jacobian --method nave --model 3dof --json)
set_tests_properties(titan_top_jacobian_nave_3dof_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"method\": \"nave\".*\"controls\": {.*\"constraints\": {.*\"objective\": [0-9].*\"jacobian\": {[^}]*\"max_q\": {[^}]*\"pitch_rate_2\": -?[0-9][0-9.e+-]*,.*\"gradient\": {[^}]*\"stage2_cutoff_true_anomaly\": -?[0-9][0-9.e+-]*[^}]*}.*\"not_covered\": {[^}]*\"rows\": \\[\\],[^}]*\"columns\": \\[\\][^}]*}.*\"trajectories\": [1-9].*\"wall_s\": [0-9]")
add_test(NAME titan_top_jacobian_rejects_bad_method
         COMMAND ${TITAN_EXPECT_EXIT} 2 "option --method: 'newton' is not nave, central or forward"
                 $<TARGET_FILE:titan-top> jacobian --method newton --model 3dof)
add_test(NAME titan_top_jacobian_rejects_unknown_control
         COMMAND ${TITAN_EXPECT_EXIT} 2 "unknown_seed.json: controls\\[0\\] \\(pitch\\): unknown control 'pitch'"
                 $<TARGET_FILE:titan-top> jacobian --method nave --model 3dof
                 --controls ${CMAKE_CURRENT_SOURCE_DIR}/data/unknown_seed.json)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/roll_rate_out_of_bounds.json "{\"controls\": {\"roll_rate\": 7.5}}\n")
add_test(NAME titan_top_jacobian_rejects_out_of_bounds_control
         COMMAND ${TITAN_EXPECT_EXIT} 2 "\\(roll_rate\\): 7.5 deg/s is outside the bounds \\[3, 6\\] deg/s"
                 $<TARGET_FILE:titan-top> jacobian --method central --model 3dof
                 --controls ${CMAKE_CURRENT_BINARY_DIR}/roll_rate_out_of_bounds.json)
add_test(NAME titan_top_jacobian_rejects_missing_controls_file
         COMMAND ${TITAN_EXPECT_EXIT} 2 "cannot open JSON file '/nonexistent/controls.json'"
                 $<TARGET_FILE:titan-top> jacobian --method nave --model 3dof
                 --controls /nonexistent/controls.json)
add_test(NAME dossier_quick
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/dossier_test.py $<TARGET_FILE:titan-top>)
set_tests_properties(dossier_quick PROPERTIES LABELS validation TIMEOUT 600)
if(TITAN_BUILD_SERVICE)
  add_test(NAME titan_client_plot_help COMMAND titan-client plot --help)
  set_tests_properties(titan_client_plot_help PROPERTIES
    PASS_REGULAR_EXPRESSION "Usage: titan-client plot KIND")
  add_test(NAME titan_client_plot_rejects_unknown_kind
           COMMAND ${TITAN_EXPECT_EXIT} 2 "unknown plot kind 'histogram'"
                   $<TARGET_FILE:titan-client> plot histogram x.csv)
  add_test(NAME titan_client_plot_needs_an_input
           COMMAND ${TITAN_EXPECT_EXIT} 2 "plot alpha: no input file" $<TARGET_FILE:titan-client> plot alpha)
  add_test(NAME titan_client_plot_rejects_missing_file
           COMMAND ${TITAN_EXPECT_EXIT} 2 "/nonexistent/progress.jsonl: cannot open"
                   $<TARGET_FILE:titan-client> plot convergence /nonexistent/progress.jsonl)
  add_test(NAME titan_client_plot_rejects_csv_without_column
           COMMAND ${TITAN_EXPECT_EXIT} 2 "client_history.csv: no column q_dps \\(body pitch rate, deg/s\\)"
                   $<TARGET_FILE:titan-client> plot pitch-rate ${TITAN_PLOT_DATA}/client_history.csv)
  add_test(NAME titan_client_plot_rejects_progress_without_iterations
           COMMAND ${TITAN_EXPECT_EXIT} 2 "client_history.csv: no column iteration \\(iteration number\\)"
                   $<TARGET_FILE:titan-client> plot convergence ${TITAN_PLOT_DATA}/client_history.csv)
  add_test(NAME plot_from_files
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/plot_files_test.py $<TARGET_FILE:titan-top>
                   $<TARGET_FILE:titan-client>)
else()
  add_test(NAME plot_from_files
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/plot_files_test.py $<TARGET_FILE:titan-top>
                   $<TARGET_FILE:titan-top>)
endif()
set_tests_properties(plot_from_files PROPERTIES LABELS validation TIMEOUT 300)
