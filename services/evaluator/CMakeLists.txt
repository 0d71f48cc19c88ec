add_executable(srlv-evaluator main.cpp)
find_package(spdlog REQUIRED)
target_link_libraries(srlv-evaluator PRIVATE srlv_wire srlv_problem srlv_uncertainty CLI11::CLI11 spdlog::spdlog srlv_warnings)
