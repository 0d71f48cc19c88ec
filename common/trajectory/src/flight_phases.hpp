#pragma once
// The ascent and the return, given the atmosphere (built once per flight by simulate_flight).

#include "srlv/environment/atmosphere.hpp"
#include "srlv/trajectory/simulate.hpp"

namespace srlv {

AscentResult simulate_ascent_in(const Vehicle& vehicle, const Mission& mission, const FlightSettings& settings,
                                const Us76Atmosphere& atmosphere);

DescentResult simulate_return_in(const Vehicle& vehicle, const Mission& mission, const AscentResult& ascent,
                                 const ReturnPlan& plan, const FlightSettings& settings,
                                 const LandingRequirements& requirements, const Us76Atmosphere& atmosphere);

}  // namespace srlv
