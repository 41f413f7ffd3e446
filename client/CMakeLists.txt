# The plots (gnuplot) and the flight reports, shared by titan-top and titan-client.
add_library(titan_client_plot STATIC gnuplot_writer.cc plot_inputs.cc plot_figures.cc
                                     plot_engine.cc plot_command.cc flight_report.cc)
target_include_directories(titan_client_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(titan_client_plot PUBLIC titan::core PRIVATE titan_warnings)
target_compile_definitions(titan_client_plot PRIVATE TITAN_DATA_DIR="${TITAN_DATA_DIR}")

# titan-top: the engine command line, titan::core directly (no DDS).
add_executable(titan-top titan_top_main.cc fit_report_command.cc atmosphere_command.cc
                         simulate_command.cc autopilot_command.cc optimize_command.cc
                         table6_command.cc dossier_command.cc partials_command.cc
                         jacobian_command.cc)
target_include_directories(titan-top PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(titan-top PRIVATE titan_client_plot titan::core titan_warnings)
target_compile_definitions(titan-top PRIVATE TITAN_DATA_DIR="${TITAN_DATA_DIR}"
                                             TITAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TITAN_VERSION="${PROJECT_VERSION}")

# titan-client: the thin DDS client.
if(TITAN_BUILD_SERVICE)
  add_executable(titan-client titan_client_main.cc status_command.cc submit_command.cc
                              cancel_command.cc latency_command.cc server_directory.cc
                              result_report.cc request_builder.cc request_session.cc)
  target_include_directories(titan-client PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(titan-client PRIVATE titan_client_plot titan::core titan::service titan_warnings
                                             Threads::Threads)
  target_compile_definitions(titan-client PRIVATE TITAN_VERSION="${PROJECT_VERSION}")
endif()
