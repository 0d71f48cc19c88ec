# The libFuzzer target of the config reader, built only when the compiler links -fsanitize=fuzzer
# (clang; g++ ships no libFuzzer). scripts/fuzz-config.sh configures a clang build with the whole
# project instrumented and runs it.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer,address,undefined")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] SRLV_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(SRLV_HAVE_LIBFUZZER)
  add_executable(fuzz_config fuzz_config.cpp)
  target_compile_options(fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_config PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_config PRIVATE srlv_config srlv_vehicle srlv_cost srlv_warnings)
else()
  message(STATUS "fuzz_config: ${CMAKE_CXX_COMPILER_ID} links no libFuzzer: not built (scripts/fuzz-config.sh builds it with clang)")
endif()
