#include "common/mission/vehicle_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/mission/aerodynamics_loader.h"
#include "common/mission/mass_properties_loader.h"
#include "common/mission/mission.h"
#include "common/util/json.h"
#include "tests/unit/mission/temp_mission.h"

namespace titan::mission {
namespace {

namespace fs = std::filesystem;
using testing::AllOf;
using testing::HasSubstr;

using testing_support::BundledDir;

// The bundled mission copied to a temporary directory; LoadError loads its vehicle file.
class TempMission : public testing_support::TempMissionDir {
 public:
  // The message of the std::invalid_argument LoadVehicle throws ("no exception" if none).
  std::string LoadError() const {
    try {
      LoadVehicle(path("vehicle.json"));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  }
};

util::Json Quantity(double value, const char* unit) {
  util::Json q = util::Json::Object();
  q["value"] = value;
  q["unit"] = unit;
  return q;
}

util::Json Without(const util::Json& object, const std::string& key) {
  util::Json out = util::Json::Object();
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (object.key(i) != key) out[object.key(i)] = object.value(i);
  }
  return out;
}

TEST(LoadVehicle, TheBundledFileLoadsOnItsOwn) {
  const vehicle::Vehicle v = LoadVehicle(BundledDir() + "/vehicle.json");
  EXPECT_EQ(v.stage(0).name, "stage1");
  EXPECT_EQ(v.stage(1).shutdown, vehicle::ShutdownMode::kGuidanceCutoff);
  EXPECT_EQ(v.srm().tvc().type, vehicle::TvcType::kLiquidInjection);
}

TEST(LoadVehicle, VehicleConstructorRulesNameTheRule) {
  const vehicle::Vehicle v = LoadVehicle(BundledDir() + "/vehicle.json");
  std::vector<vehicle::ConfigurationModel> models;
  for (int c = 0; c < vehicle::kConfigurationCount; ++c) {
    models.push_back(v.model(static_cast<vehicle::Configuration>(c)));
  }
  const auto error = [&](double fairing, std::vector<vehicle::Stage> stages,
                         std::vector<vehicle::ConfigurationModel> configs) -> std::string {
    try {
      vehicle::Vehicle("test", v.srm(), std::move(stages), fairing, v.payload(), std::move(configs),
                       {});
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_THAT(error(-1.0, {v.stage(0), v.stage(1)}, models),
              HasSubstr("vehicle 'test': fairing mass must be non-negative, got -1"));
  EXPECT_THAT(error(5000.0, {v.stage(0)}, models),
              HasSubstr("vehicle 'test': needs 2 core stages, got 1"));
  EXPECT_THAT(error(5000.0, {v.stage(0), v.stage(1)}, {models[0]}),
              HasSubstr("vehicle 'test': needs 4 configurations, got 1"));
  try {
    v.fit_report("stage0 x_cp");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("no fit report 'stage0 x_cp' (known: stage0 srm thrust, "
                                    "stage0 srm flow, stage0 x_cg"));
  }
}

// ---- vehicle.json ---------------------------------------------------------------------------

TEST(VehicleValidation, NegativeMassesNameFieldAndValue) {
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["stages"].at(0)["dry_mass"] = Quantity(-5.0, "kg"); });
    EXPECT_THAT(t.LoadError(), AllOf(HasSubstr(t.path("vehicle.json")),
                                     HasSubstr("stages[0].dry_mass: must be positive, got -5")));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["payload"]["mass"] = Quantity(-100.0, "lb"); });
    EXPECT_THAT(t.LoadError(), HasSubstr("vehicle.json: payload.mass: must not be negative, got "
                                         "-45.359237"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["srm"]["inert_mass"] = Quantity(-1.0, "kg"); });
    EXPECT_THAT(t.LoadError(), HasSubstr("vehicle.json: srm.inert_mass: must not be negative"));
  }
}

TEST(VehicleValidation, MissingAndUnknownFields) {
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["srm"] = Without(j.at("srm"), "isp_vac"); });
    EXPECT_THAT(t.LoadError(), HasSubstr("vehicle.json: srm: missing field 'isp_vac'"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["stages"].at(1)["engines"].at(0)["thurst_vac"] = 1.0; });
    EXPECT_THAT(t.LoadError(), HasSubstr("vehicle.json: stages[1].engines[0]: unknown field "
                                         "'thurst_vac'"));
  }
}

TEST(VehicleValidation, UnitOfTheWrongKind) {
  TempMission t;
  t.EditVehicle([](util::Json& j) {
    j["stages"].at(1)["engines"].at(0)["thrust_vac"] = Quantity(4e5, "kg");
  });
  EXPECT_THAT(t.LoadError(), HasSubstr("vehicle.json: stages[1].engines[0].thrust_vac: unit 'kg' "
                                       "is a mass, expected a force"));
}

TEST(VehicleValidation, StageRules) {
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["stages"].at(1)["reserve"] = Quantity(40000.0, "kg"); });
    EXPECT_THAT(t.LoadError(), HasSubstr("stages[1].propellant_load: 35000 kg must exceed "
                                         "residual + reserve (40250 kg)"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["stages"].at(0)["shutdown"] = "burnout"; });
    EXPECT_THAT(t.LoadError(), HasSubstr("stages[0].shutdown: unknown shutdown 'burnout'"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["stages"].at(0)["name"] = "first"; });
    EXPECT_THAT(t.LoadError(), HasSubstr("stages[0].name: expected 'stage1' (stages in flight "
                                         "order), got 'first'"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) {
      j["stages"].at(0)["engines"].at(1)["nozzle_exit_area"] = Quantity(20.0, "m^2");
    });
    EXPECT_THAT(t.LoadError(), HasSubstr("vehicle.json: stages[0].engines[1]: engine "
                                         "'lr87_chamber_2': nozzle_exit_area: 20 m^2 gives a "
                                         "sea-level thrust"));
  }
  {
    TempMission t;
    t.EditVehicle(
        [](util::Json& j) { j["stages"].at(0)["engines"].at(0)["tvc"]["type"] = "vanes"; });
    EXPECT_THAT(t.LoadError(), HasSubstr("stages[0].engines[0].tvc.type: unknown TVC type "
                                         "'vanes' (known: liquid_injection, gimbal)"));
  }
}

TEST(VehicleValidation, ConfigurationsInOrderWithKnownAxes) {
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["configurations"].at(1)["name"] = "stage1"; });
    EXPECT_THAT(t.LoadError(), HasSubstr("configurations[1].name: expected 'stage1_fairing'"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) {
      util::Json axes = util::Json::Array({"mach", "gamma"});
      j["configurations"].at(0)["aerodynamics"]["depends_on"]["c_axial"] = axes;
    });
    EXPECT_THAT(t.LoadError(),
                HasSubstr("configurations[0].aerodynamics.depends_on.c_axial: unknown axis "
                          "'gamma' (known: mach, alpha, beta)"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) {
      j["configurations"].at(2)["mass_properties"]["polynomial_degree"] = 13;
    });
    EXPECT_THAT(t.LoadError(), HasSubstr("configurations[2].mass_properties.polynomial_degree: "
                                         "must be in [0, 12], got 13"));
  }
}

TEST(VehicleValidation, MassTableMustCoverTheConfigurationAfterThePayloadCorrection) {
  TempMission t;
  // Tables built for a 40 t payload but flying 15.7 t: stage II would be queried above its
  // table.
  t.EditVehicle([](util::Json& j) {
    j["payload"]["mass_properties_reference_mass"] = Quantity(40000.0, "kg");
  });
  EXPECT_THAT(t.LoadError(),
              HasSubstr("vehicle.json: configurations[0].mass_properties.table: covers [319000, "
                        "859000] kg but the configuration flies from 861700 kg down to 331700 kg "
                        "(queried at mass minus the payload correction of -24300 kg)"));
}

// ---- SRM table and fit ------------------------------------------------------------------------

TEST(VehicleValidation, SrmTableTimeMustIncrease) {
  TempMission t;
  t.EditCell("srm_thrust.csv", 11, 0, "0.2");  // 0.250 s -> 0.2 s, after 0.225 s
  EXPECT_THAT(t.LoadError(),
              AllOf(HasSubstr("vehicle.json: srm.thrust_table: "),
                    HasSubstr("srm_thrust.csv: column time_s, data row 11: time must be strictly "
                              "increasing, 0.2 follows 0.225")));
}

TEST(VehicleValidation, SrmTableMustMatchPropellantAndIsp) {
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["srm"]["propellant_mass"] = Quantity(250000.0, "kg"); });
    EXPECT_THAT(t.LoadError(),
                HasSubstr("srm.propellant_mass: 250000 kg differs from the integrated flow"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["srm"]["isp_vac"] = Quantity(260.0, "s"); });
    EXPECT_THAT(t.LoadError(), HasSubstr("srm.isp_vac: 260 s differs from impulse / (propellant "
                                         "g0)"));
  }
  {
    TempMission t;
    t.EditCell("srm_thrust.csv", 100, 2, "-1");
    EXPECT_THAT(t.LoadError(), HasSubstr("column flow_kg_s, data row 100: must not be negative"));
  }
}

TEST(VehicleValidation, SrmKnotsMustMatchTheirCountAndIncrease) {
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["srm"]["thrust_fit"]["knots"] = 40; });
    EXPECT_THAT(t.LoadError(), HasSubstr("srm.thrust_fit.knot_times_s: has 44 knots but 'knots' "
                                         "is 40"));
  }
  {
    TempMission t;
    t.EditVehicle([](util::Json& j) { j["srm"]["thrust_fit"]["knot_times_s"].at(5) = 0.1; });
    EXPECT_THAT(t.LoadError(), HasSubstr("srm.thrust_fit.knot_times_s: must be strictly "
                                         "increasing; knot 5 (0.1 s) follows 0.275 s"));
  }
  {
    // Without stored knots they are chosen at load: the same 44 as stored.
    TempMission t;
    t.EditVehicle([](util::Json& j) {
      j["srm"]["thrust_fit"] = Without(j.at("srm").at("thrust_fit"), "knot_times_s");
    });
    const vehicle::Vehicle chosen = LoadVehicle(t.path("vehicle.json"));
    const vehicle::Vehicle stored = LoadVehicle(BundledDir() + "/vehicle.json");
    EXPECT_EQ(chosen.srm().thrust_fit().knots(), stored.srm().thrust_fit().knots());
  }
}

TEST(VehicleValidation, SrmCountMustMatchTheMotors) {
  TempMission t;
  t.EditVehicle([](util::Json& j) { j["srm"]["count"] = 3; });
  EXPECT_THAT(t.LoadError(), HasSubstr("srm.count: 3 does not match the 2 entries of 'motors'"));
}

// ---- Mass-properties tables -----------------------------------------------------------------

TEST(VehicleValidation, MassPropertiesMassMustIncreaseAndBePositive) {
  {
    TempMission t;
    t.EditCell("mass_properties_stage2.csv", 5, 0, "10000");
    EXPECT_THAT(t.LoadError(),
                AllOf(HasSubstr("vehicle.json: configurations[3].mass_properties.table: "),
                      HasSubstr("mass_properties_stage2.csv: column mass_kg, data row 5: mass "
                                "must be strictly increasing, 10000 follows 18756.25")));
  }
  {
    TempMission t;
    t.EditCell("mass_properties_stage2.csv", 1, 0, "-16150");
    EXPECT_THAT(t.LoadError(), HasSubstr("mass_properties_stage2.csv: column mass_kg, data row 1: "
                                         "mass must be positive, got -16150"));
  }
}

TEST(VehicleValidation, MassPropertiesInertiaMustBePhysical) {
  {
    TempMission t;
    t.EditCell("mass_properties_stage1.csv", 3, 4, "-1");
    EXPECT_THAT(t.LoadError(), HasSubstr("mass_properties_stage1.csv: data row 3: inertia tensor "
                                         "is not positive definite"));
  }
  {
    TempMission t;
    t.EditCell("mass_properties_stage1.csv", 3, 4, "9e7");  // ixx > iyy + izz
    EXPECT_THAT(t.LoadError(), HasSubstr("data row 3: inertia tensor is not physically "
                                         "realisable"));
  }
}

TEST(VehicleValidation, MassPropertiesColumnsAndUnits) {
  {
    // mass_lb is accepted (and converted): the same model as mass_kg with the values in lb.
    const std::string src = BundledDir() + "/mass_properties_stage2.csv";
    const vehicle::MassPropertiesModel kg = LoadMassProperties(src, "stage2", 4);
    TempMission t;
    std::ifstream in(src);
    std::stringstream text;
    text << in.rdbuf();
    std::string csv = text.str();
    csv.replace(csv.find("mass_kg"), 7, "mass_lb");
    // Rescale the mass column: 1 lb = 0.45359237 kg.
    std::stringstream out;
    std::stringstream lines(csv);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty() && line[0] != '#' && line.rfind("mass_", 0) != 0) {
        const std::size_t comma = line.find(',');
        const double m = std::stod(line.substr(0, comma));
        out << util::Json::FormatNumber(m / 0.45359237) << line.substr(comma) << '\n';
      } else {
        out << line << '\n';
      }
    }
    std::ofstream(t.path("mp_lb.csv")) << out.str();
    const vehicle::MassPropertiesModel lb = LoadMassProperties(t.path("mp_lb.csv"), "stage2", 4);
    EXPECT_NEAR(lb.mass_min(), kg.mass_min(), 1e-9);
    EXPECT_NEAR(lb.Evaluate(30000.0).cg_B.x(), kg.Evaluate(30000.0).cg_B.x(), 1e-9);
  }
  {
    TempMission t;
    std::ifstream in(t.path("mass_properties_stage2.csv"));
    std::stringstream text;
    text << in.rdbuf();
    std::string csv = text.str();
    csv.replace(csv.find("x_cg_m"), 6, "x_cg_s");
    std::ofstream(t.path("mass_properties_stage2.csv")) << csv;
    EXPECT_THAT(t.LoadError(), HasSubstr("mass_properties_stage2.csv: column 'x_cg_s': unit 's' is "
                                         "a time, expected a length"));
  }
  {
    TempMission t;
    std::ifstream in(t.path("mass_properties_stage2.csv"));
    std::stringstream text;
    text << in.rdbuf();
    std::string csv = text.str();
    csv.replace(csv.find("iyz_kg_m2"), 9, "jyz_kg_m2");
    std::ofstream(t.path("mass_properties_stage2.csv")) << csv;
    EXPECT_THAT(t.LoadError(), HasSubstr("mass_properties_stage2.csv: unknown column 'jyz_kg_m2'"));
  }
}

// ---- Aerodynamics tables --------------------------------------------------------------------

TEST(VehicleValidation, AeroTableMustBeTheFullGrid) {
  {
    TempMission t;
    t.DropLastRow("aero_stage1.csv");
    EXPECT_THAT(t.LoadError(),
                AllOf(HasSubstr("vehicle.json: configurations[2].aerodynamics.table: "),
                      HasSubstr("aero_stage1.csv: 1538 data rows do not form the full grid of 19 "
                                "x 9 x 9 (mach x alpha x beta) points")));
  }
  {
    TempMission t;
    t.EditCell("aero_stage1.csv", 84, 1, "3");  // mach block 2, alpha index 0 -> 3 deg
    EXPECT_THAT(t.LoadError(), HasSubstr("aero_stage1.csv: column alpha_deg, data row 84: expected "
                                         "-0.174532925"));
  }
  {
    TempMission t;
    t.EditCell("aero_stage1.csv", 2, 2, "-12");  // beta -6 -> -12: not increasing
    EXPECT_THAT(t.LoadError(), HasSubstr("aero_stage1.csv: column beta_deg: grid values must be "
                                         "strictly increasing"));
  }
}

TEST(VehicleValidation, AeroCoefficientMustNotVaryAlongUndeclaredAxes) {
  TempMission t;
  t.EditCell("aero_stage0.csv", 2, 3, "0.374");  // c_axial declared Mach-only
  EXPECT_THAT(t.LoadError(), HasSubstr("aero_stage0.csv: column c_axial, data row 2: declared to "
                                       "depend on (mach) but changes along beta: 0.374 against "
                                       "0.373 at data row 1"));
}

TEST(VehicleValidation, AeroCpMustAgreeWithTheMoments) {
  TempMission t;
  t.EditCell("aero_stage0.csv", 700, 9, "25.0");
  EXPECT_THAT(t.LoadError(), HasSubstr("aero_stage0.csv: column x_cp_normal_m, data row 700: 25 m "
                                       "disagrees with x_MRP + L c_pitch / c_normal"));
}

TEST(VehicleValidation, AeroAngleColumnsNeedAngleUnits) {
  TempMission t;
  std::ifstream in(t.path("aero_stage2.csv"));
  std::stringstream text;
  text << in.rdbuf();
  std::string csv = text.str();
  csv.replace(csv.find("alpha_deg"), 9, "alpha_ft");
  std::ofstream(t.path("aero_stage2.csv")) << csv;
  EXPECT_THAT(t.LoadError(),
              HasSubstr("aero_stage2.csv: column 'alpha_ft': unit 'ft' is a length, expected an "
                        "angle"));
}

TEST(VehicleValidation, AeroDegreesAndRadiansGiveTheSameModel) {
  // alpha/beta in rad in the file: identical coefficients (and gradients per rad).
  const std::string src = BundledDir() + "/aero_stage2.csv";
  TempMission t;
  std::ifstream in(src);
  std::stringstream out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("mach,", 0) == 0) {
      line.replace(line.find("alpha_deg"), 9, "alpha_rad");
      line.replace(line.find("beta_deg"), 8, "beta_rad");
    } else if (!line.empty() && line[0] != '#') {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      for (int k : {1, 2}) {
        cells[k] = util::Json::FormatNumber(std::stod(cells[k]) * 0.017453292519943295769);
      }
      line.clear();
      for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? "," : "") + cells[k];
    }
    out << line << '\n';
  }
  std::ofstream(t.path("aero_rad.csv")) << out.str();
  vehicle::AeroReference ref{7.306, 3.05, Eigen::Vector3d::Zero()};
  std::array<std::vector<int>, vehicle::kAeroCoefficientCount> dep;
  for (auto& d : dep) d = {vehicle::kMach, vehicle::kAlpha, vehicle::kBeta};
  dep[vehicle::kAxialForce] = {vehicle::kMach};
  dep[vehicle::kRollMoment] = {};
  const vehicle::AerodynamicsModel deg = LoadAerodynamics(src, "deg", ref, dep);
  const vehicle::AerodynamicsModel rad = LoadAerodynamics(t.path("aero_rad.csv"), "rad", ref, dep);
  const vehicle::AeroCoefficients a = deg.Evaluate(1.3, 0.04, -0.02);
  const vehicle::AeroCoefficients b = rad.Evaluate(1.3, 0.04, -0.02);
  EXPECT_NEAR(a.normal.value, b.normal.value, 1e-12);
  EXPECT_NEAR(a.normal.d_alpha, b.normal.d_alpha, 1e-9);
}

}  // namespace
}  // namespace titan::mission
