# The physics and cost library, one folder per discipline, in the order of the data flow:
# core -> propellants -> propulsion -> structures -> vehicle, and config (the file edge).
# No DDS, no files, no threads of its own.
add_subdirectory(core)
add_subdirectory(propellants)
add_subdirectory(propulsion)
add_subdirectory(structures)
add_subdirectory(vehicle)
add_subdirectory(cost)
add_subdirectory(environment)
add_subdirectory(aerodynamics)
add_subdirectory(trajectory)
add_subdirectory(optimization)
add_subdirectory(problem)
add_subdirectory(config)
add_subdirectory(validation)
add_subdirectory(study)
add_subdirectory(uncertainty)
