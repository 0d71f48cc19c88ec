srlv_library(srlv_core SOURCES src/statistics.cpp src/csv.cpp src/build_info.cpp DEPENDS fmt::fmt)
# version_text(): the project version and the git commit of the configured tree.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE SRLV_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SRLV_GIT_COMMIT)
  set(SRLV_GIT_COMMIT unknown)
endif()
set_source_files_properties(src/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
                            "SRLV_VERSION=\"${PROJECT_VERSION}\";SRLV_GIT_COMMIT=\"${SRLV_GIT_COMMIT}\"")
