# titan_service: the thin DDS layer shared by titan-server and titan-client: RAII participant,
# the topic names and the QoS of each topic (docs/protocol.md). No computation here.
add_library(titan_service participant.cc qos.cc client_filter.cc)
add_library(titan::service ALIAS titan_service)
target_include_directories(titan_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(titan_service PUBLIC titan::idl fastrtps fastcdr PRIVATE titan_warnings)
