// titan-top autopilot: designs the autopilot's gain schedule for a mission along its calm 3-DOF
// flight and prints every design point: the phase, the flight condition, each channel's
// linearised plant, gains, largest closed-loop pole and stability margins, with and without
// load relief.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "client/top_commands.h"
#include "common/mission/mission.h"
#include "common/sim/autopilot_schedule_design.h"
#include "common/util/command_line.h"
#include "common/util/data_paths.h"

namespace titan::client {

namespace {

const char* const kChannel[] = {"roll", "pitch", "yaw"};

void PrintDesign(const gnc::AxisPlant& plant, const gnc::AxisDesign& d, const char* label) {
  std::printf(
      "    %-5s %-7s mu_a %8.4f mu_d %8.4f | K_a %8.4f K_r %8.4f K_w %7.4f K_n %8.5f | "
      "|lambda| %5.3f GM- %6.1f GM+ %6.1f PM %5.1f %s\n",
      label, d.gains.k_lateral != 0.0 ? "relief" : "", plant.mu_alpha, plant.mu_delta,
      d.gains.k_attitude, d.gains.k_rate, d.gains.k_acceleration, d.gains.k_lateral,
      d.max_pole_magnitude, d.lower_gain_margin_db, d.upper_gain_margin_db, d.phase_margin_deg,
      d.meets_spec ? "ok" : "MISSED");
}

}  // namespace

int RunAutopilot(int argc, const char* const* argv) {
  const util::CommandLine cl(
      argc, argv, 2,
      {{"mission", true, "mission directory (default: <data>/missions/titan4)", "DIR"},
       {"data", true, "data directory (default: $TITAN_DATA_DIR or the bundled data)", "DIR"},
       {"help", false, "show this help", ""}});
  if (cl.Has("help")) {
    std::cout << "Usage: titan-top autopilot [OPTIONS]\n\n" << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  const std::string mission_dir =
      cl.Has("mission")
          ? cl.GetString("mission", "")
          : util::ResolveDataDir(cl.GetString("data", ""), TITAN_DATA_DIR) + "/missions/titan4";
  const auto mission = mission::LoadMission(mission_dir);
  const sim::AutopilotDesignOptions options;
  const auto design = sim::DesignAutopilotSchedule(mission, {}, options);
  std::printf(
      "Autopilot design for %s: poles within |lambda| h <= %.2f at h = %.2f s (%.2f rad/s), "
      "margins >= %.1f dB and %.1f deg, load relief removing %.0f %% of the wind's alpha.\n"
      "GM-/GM+: lower/upper gain margin [dB], PM: phase margin [deg] (inf: none).\n\n",
      mission.name().c_str(), options.spec.pole_step_product, options.spec.step,
      options.spec.PoleLimit(), options.spec.min_gain_margin_db, options.spec.min_phase_margin_deg,
      100.0 * options.spec.load_relief_fraction);
  for (const auto& p : design.points) {
    std::printf("%-14s t %7.2f s  q %8.1f Pa  Mach %5.2f\n", gnc::AutopilotPhaseName(p.phase), p.t,
                p.dynamic_pressure, p.mach);
    for (int c = 0; c < 3; ++c) {
      const auto k = static_cast<std::size_t>(c);
      if (!(p.plant[k].mu_delta > 0.0)) {
        std::printf("    %-5s         no control authority: open\n", kChannel[c]);
        continue;
      }
      PrintDesign(p.plant[k], p.design[k], kChannel[c]);
      if (p.relief[k].gains.k_lateral != 0.0) PrintDesign(p.plant[k], p.relief[k], kChannel[c]);
    }
  }
  std::printf("\n%zu design points, %zu channel designs missed the spec\n", design.points.size(),
              design.misses.size());
  for (const auto& m : design.misses) std::printf("  %s\n", m.c_str());
  return design.misses.empty() ? 0 : 1;
}

}  // namespace titan::client
