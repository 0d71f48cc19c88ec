srlv_library(srlv_propulsion SOURCES src/ideal_rocket.cpp src/nozzle_separation.cpp DEPENDS srlv_propellants)
