# The DDS edge shared by the coordinator and the evaluators (the only code that includes dds.h), and
# the identity of a campaign's problem and the exit status of every executable.
find_package(OpenSSL REQUIRED)  # libcrypto: the SHA-256 of a campaign's config (config_identity.hpp)
add_library(srlv_wire STATIC bus.cpp convert.cpp qos.cpp security.cpp config_identity.cpp exit_status.cpp)
target_include_directories(srlv_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(srlv_wire PUBLIC srlv_wire_types srlv_core CycloneDDS::ddsc PRIVATE OpenSSL::Crypto srlv_warnings)
