# The executables: `srlv` (the front end), and the distributed service's `srlv-coordinator`,
# `srlv-evaluator` and `srlv-monitor`, over Cyclone DDS (services/wire).
add_subdirectory(wire)
add_subdirectory(evaluator)
add_subdirectory(coordinator)
add_subdirectory(monitor)
add_subdirectory(report)
add_subdirectory(cli)
