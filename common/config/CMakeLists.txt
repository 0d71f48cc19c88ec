srlv_library(srlv_config SOURCES src/document.cpp src/read_vehicle.cpp src/read_cost.cpp src/read_flight.cpp src/ranges.cpp
  DEPENDS srlv_cost srlv_trajectory srlv_config_proto)
