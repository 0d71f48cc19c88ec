# The config schema (Protobuf). DDS topic types join it here when the distributed service arrives.
add_library(srlv_config_proto STATIC)
protobuf_generate(TARGET srlv_config_proto LANGUAGE cpp
                  PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/srlv/config.proto ${CMAKE_CURRENT_SOURCE_DIR}/srlv/checkpoint.proto
                         ${CMAKE_CURRENT_SOURCE_DIR}/srlv/study.proto
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_sources(srlv_config_proto PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/srlv/config.proto ${CMAKE_CURRENT_SOURCE_DIR}/srlv/checkpoint.proto
                                         ${CMAKE_CURRENT_SOURCE_DIR}/srlv/study.proto)
target_include_directories(srlv_config_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(srlv_config_proto PUBLIC protobuf::libprotobuf)

# The DDS topic types: C code from idlc (Debian ships Cyclone DDS's C API only), compiled as C.

idlc_generate(TARGET srlv_wire_types FILES ${CMAKE_CURRENT_SOURCE_DIR}/srlv/evaluation.idl WARNINGS no-implicit-extensibility)
