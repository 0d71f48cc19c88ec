// The CEA tables: grid points reproduce the CEA rows, interpolation lies between them, and a point
// outside the data is refused.
#include <gtest/gtest.h>

#include "srlv/core/error.hpp"
#include "srlv/propellants/propellant.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

class Propellants : public ::testing::Test {
 protected:
  PropellantCatalog catalog = PropellantCatalog::builtin();
};

TEST_F(Propellants, CatalogHoldsTheFourPropellantsOfTheDesign) {
  for (const char* name : {"LOX_RP1", "LOX_LH2", "LOX_CH4", "HTPB"}) EXPECT_NE(catalog.find(name), nullptr) << name;
  EXPECT_EQ(catalog.get("HTPB").kind, PropellantKind::solid);
  EXPECT_EQ(catalog.get("LOX_LH2").engine_relations, EngineRelations::hydrogen);
  EXPECT_THROW(catalog.get("N2O4_MMH"), InputError);
}

TEST_F(Propellants, GridPointIsTheCeaRow) {
  // NASA CEA2, LOX/RP-1 at 100 bar and O/F 2.4 (data/propellants/lox_rp1.csv): 3663.97 K, 1.1462, 22.836.
  const auto s = catalog.get("LOX_RP1").chamber->at(100e5, 2.4);
  EXPECT_NEAR(s.temperature_K, 3663.97, 0.005);
  EXPECT_NEAR(s.gamma, 1.1462, 5e-5);
  EXPECT_NEAR(s.molar_mass_kg_per_kmol, 22.836, 5e-4);
}

TEST_F(Propellants, MidpointIsTheMeanOfItsFourNeighbours) {
  const auto& table = *catalog.get("LOX_LH2").chamber;
  const auto a = table.at(40e5, 5.0), b = table.at(50e5, 5.0), c = table.at(40e5, 5.1), d = table.at(50e5, 5.1);
  const auto m = table.at(45e5, 5.05);
  EXPECT_NEAR(m.temperature_K, (a.temperature_K + b.temperature_K + c.temperature_K + d.temperature_K) / 4, 1e-9);
  EXPECT_NEAR(m.gamma, (a.gamma + b.gamma + c.gamma + d.gamma) / 4, 1e-12);
}

TEST_F(Propellants, SolidIgnoresTheMixtureRatio) {
  // CEA2, 68 % AP / 18 % Al / 14 % HTPB at 50 bar: 3373.73 K (data/propellants/htpb_ap_al.csv).
  const auto& table = *catalog.get("HTPB").chamber;
  EXPECT_NEAR(table.at(50e5, 0.0).temperature_K, 3373.73, 0.005);
  EXPECT_NEAR(table.at(50e5, 7.0).temperature_K, 3373.73, 0.005);
}

TEST_F(Propellants, OutsideTheDataIsAnError) {
  const auto& table = *catalog.get("LOX_RP1").chamber;
  EXPECT_THROW(table.at(5e5, 2.4), InputError);    // below 10 bar
  EXPECT_THROW(table.at(350e5, 2.4), InputError);  // above 300 bar
  EXPECT_THROW(table.at(100e5, 3.5), InputError);  // O/F above 3.2
}

}  // namespace
}  // namespace srlv
