srlv_library(srlv_vehicle SOURCES src/build_vehicle.cpp src/design_rules.cpp DEPENDS srlv_structures)
