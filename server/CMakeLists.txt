# titan_server_lib: the server's logic (validation, job queue, results, the DDS server), linked
# by titan-server and by the unit tests (tests/unit/server/).
add_library(titan_server_lib STATIC job_queue.cc job_runner.cc mission_catalog.cc
                                    request_validation.cc result_builder.cc server.cc server_log.cc
                                    stoppable_problem.cc worker_pool.cc)
target_include_directories(titan_server_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(titan_server_lib PUBLIC titan::core titan::service Threads::Threads
                                       PRIVATE titan_warnings)

add_executable(titan-server titan_server_main.cc)
target_link_libraries(titan-server PRIVATE titan_server_lib titan_warnings)
target_compile_definitions(titan-server PRIVATE TITAN_VERSION="${PROJECT_VERSION}"
                                                TITAN_DATA_DIR="${TITAN_DATA_DIR}")
