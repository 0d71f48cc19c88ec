# The DDS edge shared by the coordinator and the evaluators (the only code that includes dds.h), and
# the exit status of every executable.
add_library(srlv_wire STATIC bus.cpp exit_status.cpp)
target_include_directories(srlv_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlv_wire PUBLIC srlv_wire_types srlv_core CycloneDDS::ddsc PRIVATE srlv_warnings)
