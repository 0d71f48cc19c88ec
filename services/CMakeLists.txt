# The executables: `srlv` (the front end), and the distributed service's `srlv-coordinator`,
# `srlv-evaluator` and `srlv-monitor`, over Cyclone DDS (services/wire). Each folder depends only on
# those listed before it: wire and report on common/, the services on wire and report, cli on all.
add_subdirectory(wire)
add_subdirectory(report)
add_subdirectory(coordinator)
add_subdirectory(evaluator)
add_subdirectory(monitor)
add_subdirectory(cli)
