// libFuzzer target of the config reader (issue 14, section 4): any bytes through Document::parse and
// the readers, and an accepted fixed design through build_vehicle and price_vehicle. Bad input must
// be a ConfigError or InputError (exit 2 in the commands), never a crash, a sanitizer report or
// another exception; a design that is built and priced must have a finite GTOW and price (no
// output is ever NaN or inf). Built with -fsanitize=fuzzer,address,undefined when the compiler has
// libFuzzer (clang); scripts/fuzz-config.sh builds and runs it, seeded with the examples.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string_view>

#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_flight.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/core/error.hpp"
#include "srlv/cost/cost_model.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace {

void read_build_and_price(std::string_view text) {
  using namespace srlv;
  const auto doc = config::Document::parse(text, "fuzz.pbtxt");
  const auto constants = config::read_model_constants(*doc);
  const auto propellants = config::with_config_prices(*doc, PropellantCatalog::builtin());
  const auto parameters = config::read_cost_parameters(*doc);
  const auto design = config::read_vehicle_design(*doc, propellants);
  const auto vehicle = build_vehicle(design, propellants, constants);
  if (!vehicle.feasible()) return;  // an infeasible design is a result, with its reason
  static const auto cers = CerTable::builtin();
  const auto cost = price_vehicle(vehicle.value(), parameters, cers, propellants);
  if (!std::isfinite(vehicle.value().gtow_kg) || !std::isfinite(cost.price_per_flight)) {
    std::fprintf(stderr, "accepted config with non-finite output: GTOW %g kg, price %g\n", vehicle.value().gtow_kg,
                 cost.price_per_flight);
    std::abort();
  }
  config::check_flight_inputs(*doc);  // the flight's inputs: read, or refused
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    read_build_and_price(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const srlv::config::ConfigError&) {
  } catch (const srlv::InputError&) {
  }
  return 0;
}
