srlv_library(srlv_problem SOURCES src/design_space.cpp src/evaluate.cpp src/launcher_problem.cpp src/reuse_problem.cpp DEPENDS srlv_config srlv_optimization)
