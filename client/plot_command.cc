// titan-top plot / titan-client plot: one figure per call, PNG and SVG through gnuplot.

#include "client/plot_command.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/flight_report.h"
#include "client/gnuplot_writer.h"
#include "client/plot_engine.h"
#include "client/plot_figures.h"
#include "client/plot_inputs.h"
#include "client/report_units.h"
#include "common/mission/csv_table.h"
#include "common/mission/wind_file.h"
#include "common/util/command_line.h"
#include "common/util/data_paths.h"

namespace titan::client {

namespace {

constexpr const char* kKinds =
    "Kinds (figure file stem written by default, in the current directory):\n"
    "  thrust-fit    SRM thrust table, its least-squares cubic spline fit and the knots\n"
    "                (paper Fig. 2): fig2-srm-thrust-fit. Input: a thrust CSV table.\n"
    "  wind          wind speed and direction against altitude (paper Fig. 4):\n"
    "                fig4-wind-profile. Input: a wind file (CSV or TEXT:LIST sounding).\n"
    "  alpha         angle of attack against time, every run on one plot (paper Fig. 5):\n"
    "                fig5-angle-of-attack. Inputs: time histories.\n"
    "  pitch-rate    body pitch rate against time (paper Fig. 6): fig6-body-pitch-rate.\n"
    "                Inputs: time histories with q_dps (titan-top simulate --history).\n"
    "  loads         q-alpha and q-beta against time with their limits:\n"
    "                loads-qalpha-qbeta. Input: one time history.\n"
    "  convergence   stage II propellant margin and largest constraint violation per\n"
    "                iteration, every history on one plot: convergence-history. Inputs:\n"
    "                iteration CSVs (iteration, margin_lb, max_violation) or the progress\n"
    "                of titan-client optimize (its JSON lines on stderr).\n"
    "\n"
    "Inputs are [LABEL=]FILE (the label names the run in the legend; default: the file\n"
    "name). Time histories: CSV of titan-top simulate --history (time_s, alpha_deg, q_Pa,\n"
    "q_dps, ...) or titan-client --history-csv (t_s, alpha_deg, q_pa, ...), or the result\n"
    "JSON of titan-client --out with a history.\n";

constexpr const char* kEngineDefaults =
    "\nWithout inputs titan-top makes the data itself: thrust-fit from the mission's\n"
    "srm_thrust.csv (44 knots), wind from --wind (default: the severe profile), alpha and\n"
    "pitch-rate from the 6-DOF flight at --step (RKL3, 0.5 s) and at --reference (default:\n"
    "CVODES) with --wind (default: calm), loads from the 6-DOF flight with --wind (default:\n"
    "severe) and the mission's q-alpha and q-beta limits over load relief, convergence from\n"
    "the same 6-DOF optimisation with central finite differences and with NAVE partials\n"
    "(--max-iterations, default 20; --wind, default calm; --history-out writes the\n"
    "finite-difference run's CSV).\n";

bool Known(const std::string& kind) {
  for (const char* k : {"thrust-fit", "wind", "alpha", "pitch-rate", "loads", "convergence"}) {
    if (kind == k) return true;
  }
  return false;
}

const char* DefaultStem(const std::string& kind) {
  if (kind == "thrust-fit") return kThrustFitFigure;
  if (kind == "wind") return kWindFigure;
  if (kind == "alpha") return kAlphaFigure;
  if (kind == "pitch-rate") return kPitchRateFigure;
  if (kind == "loads") return kLoadsFigure;
  return kConvergenceFigure;
}

double ReadPositive(const util::CommandLine& cl, const char* name, double fallback) {
  const double v = cl.GetDouble(name, fallback);
  if (!(v > 0.0)) {
    throw std::invalid_argument(std::string("option --") + name + ": must be > 0");
  }
  return v;
}

// "A,B" seconds.
void ReadWindow(const std::string& text, LoadLimits* limits) {
  const std::size_t comma = text.find(',');
  std::size_t a = 0, b = 0;
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    limits->start_s = std::stod(text.substr(0, comma), &a);
    limits->end_s = std::stod(text.substr(comma + 1), &b);
  } catch (const std::exception&) {
    a = 0;
  }
  if (a != comma || b != text.size() - comma - 1 || !(limits->end_s > limits->start_s)) {
    throw std::invalid_argument("option --load-relief: '" + text +
                                "' is not START,END in seconds with END > START");
  }
}

}  // namespace

int RunPlot(int argc, const char* const* argv, bool engine) {
  std::vector<util::OptionSpec> specs = {
      {"out", true, "figure file stem: writes STEM.png and STEM.svg (default: the kind's name)",
       "STEM"},
      {"format", true, "png, svg or png,svg (default: png,svg)", "LIST"},
      {"keep-script", false, "keep the gnuplot data and script beside as STEM.dat, STEM.gp", ""},
      {"t-start", true,
       "alpha, pitch-rate, loads: first time plotted [s] (default: 1; on the pad alpha is "
       "undefined)",
       "S"},
      {"t-end", true, "alpha, pitch-rate, loads: last time plotted [s] (default: 131, stage 0)",
       "S"},
      {"knots", true, "thrust-fit: spline knots (default: 44, as in the paper)", "N"},
      {"x", true, "thrust-fit: abscissa column (default: time_s)", "NAME"},
      {"y", true, "thrust-fit: thrust column [N] (default: thrust_vac_N)", "NAME"},
      {"qalpha-limit", true, "loads: |q alpha| limit [psf deg] (titan-top: the mission's)", "X"},
      {"qbeta-limit", true, "loads: |q beta| limit [psf deg] (titan-top: the mission's)", "X"},
      {"load-relief", true, "loads: where the limits apply, START,END [s] (default: all)", "A,B"},
      {"help", false, "show this help", ""}};
  if (engine) {
    const auto inputs = FlightInputOptions("winds/<the kind's default>");
    specs.insert(specs.end(), inputs.begin(), inputs.end());
    const auto limits = SolverLimitOptions(20);
    specs.insert(specs.end(), limits.begin(), limits.end());
    specs.push_back({"step", true, "alpha, pitch-rate, loads: RKL3 step [s] (default: 0.5)", "S"});
    specs.push_back({"reference", true,
                     "alpha, pitch-rate: reference flight, cvodes or an RKL3 step [s] "
                     "(default: cvodes)",
                     "NAME|S"});
    specs.push_back(
        {"history-out", true, "convergence: write the iteration history CSV here", "FILE"});
  }
  const util::CommandLine cl(argc, argv, 2, specs);
  const char* program = engine ? "titan-top" : "titan-client";
  if (cl.Has("help")) {
    std::cout << "Usage: " << program << " plot KIND [OPTIONS] [[LABEL=]FILE ...]\n\n"
              << "Draws one figure with gnuplot (titles, axes with units) into PNG and SVG.\n\n"
              << kKinds << (engine ? kEngineDefaults : "") << "\nOptions:\n"
              << cl.OptionsHelp();
    return 0;
  }
  if (cl.positional().empty()) {
    throw std::invalid_argument(std::string("no plot kind (thrust-fit, wind, alpha, pitch-rate, "
                                            "loads or convergence; see '") +
                                program + " plot --help')");
  }
  const std::string kind = cl.positional().front();
  if (!Known(kind)) {
    throw std::invalid_argument("unknown plot kind '" + kind +
                                "' (thrust-fit, wind, alpha, pitch-rate, loads or convergence)");
  }
  const std::vector<std::string> files(cl.positional().begin() + 1, cl.positional().end());
  const bool from_files = !files.empty();
  if (!engine && !from_files) {
    throw std::invalid_argument("plot " + kind +
                                ": no input file (titan-client plots files it already has; "
                                "see 'titan-client plot --help')");
  }
  const std::string stem = cl.GetString("out", DefaultStem(kind));
  const PlotFormats formats = ParsePlotFormats(cl.GetString("format", "png,svg"));
  const double t_start = cl.GetDouble("t-start", 1.0);
  const double t_end = ReadPositive(cl, "t-end", 131.0);
  CheckTimeWindow(t_start, t_end);
  const bool single = kind == "thrust-fit" || kind == "wind" || kind == "loads";
  if (single && files.size() > 1) {
    throw std::invalid_argument("plot " + kind + ": one input file, not " +
                                std::to_string(files.size()));
  }

  PlotSpec spec;
  if (kind == "thrust-fit") {
    std::string table = from_files ? files.front() : "";
    if (table.empty()) {
      table = cl.Has("mission") ? cl.GetString("mission", "") + "/srm_thrust.csv"
                                : util::ResolveDataDir(cl.GetString("data", ""), TITAN_DATA_DIR) +
                                      "/missions/titan4/srm_thrust.csv";
    }
    spec = ThrustFitFigure(mission::CsvTable::Read(table), cl.GetString("x", "time_s"),
                           cl.GetString("y", "thrust_vac_N"),
                           static_cast<int>(cl.GetInt("knots", 44)));
  } else if (kind == "wind") {
    std::string file = from_files ? files.front() : "";
    if (file.empty()) {
      file = cl.Has("wind") ? cl.GetString("wind", "")
                            : util::ResolveDataDir(cl.GetString("data", ""), TITAN_DATA_DIR) +
                                  "/winds/severe.csv";
    }
    spec = WindFigure(mission::ReadWindFile(file), file);
  } else if (kind == "alpha" || kind == "pitch-rate") {
    std::vector<RunTable> runs;
    if (from_files) {
      for (const auto& f : files) runs.push_back(ReadTimeHistory(f));
    } else {
      const double step = ReadPositive(cl, "step", 0.5);
      const ReferenceIntegrator reference = ParseReference(cl.GetString("reference", "cvodes"));
      const FlightInputs in = LoadFlightInputs(cl, TITAN_DATA_DIR, "winds/calm.csv");
      runs.push_back(Fly6DofHistory(in.mission, &in.wind, step));
      runs.push_back(Fly6DofReferenceHistory(in.mission, &in.wind, reference));
      for (auto& r : runs)
        r.label += ", " + std::filesystem::path(in.wind_file).filename().string();
    }
    spec =
        kind == "alpha" ? AlphaFigure(runs, t_start, t_end) : PitchRateFigure(runs, t_start, t_end);
  } else if (kind == "loads") {
    LoadLimits limits;
    std::optional<RunTable> run;
    if (from_files) {
      run = ReadTimeHistory(files.front());
    } else {
      const FlightInputs in = LoadFlightInputs(cl, TITAN_DATA_DIR, "winds/severe.csv");
      limits = MissionLoadLimits(in.mission);
      run = Fly6DofHistory(in.mission, &in.wind, ReadPositive(cl, "step", 0.5));
      run->label += ", " + std::filesystem::path(in.wind_file).filename().string();
    }
    if (cl.Has("qalpha-limit")) limits.q_alpha_psf_deg = ReadPositive(cl, "qalpha-limit", 1.0);
    if (cl.Has("qbeta-limit")) limits.q_beta_psf_deg = ReadPositive(cl, "qbeta-limit", 1.0);
    if (cl.Has("load-relief")) ReadWindow(cl.GetString("load-relief", ""), &limits);
    spec = LoadsFigure(*run, limits, t_start, t_end);
  } else {  // convergence
    std::vector<RunTable> runs;
    if (from_files) {
      for (const auto& f : files) runs.push_back(ReadIterationHistory(f));
    } else {
      targeting::SolverOptions options;
      options.gradients.scheme = targeting::FiniteDifferenceOptions::kCentral;
      ReadSolverLimits(cl, 20, &options);
      options.progress = [](const targeting::IterationReport& r) {
        std::fprintf(stderr, "iteration %3d  margin %9.2f lb  max violation %10.4g  %7.1f s\n",
                     r.iteration, r.objective / kLb, r.max_violation, r.elapsed_s);
      };
      const FlightInputs in = LoadFlightInputs(cl, TITAN_DATA_DIR, "winds/calm.csv");
      runs.push_back(OptimiseHistory(in.mission, &in.wind, options,
                                     "6-DOF TOP, finite differencing partials"));
      if (cl.Has("history-out")) WriteIterationCsv(runs.back(), cl.GetString("history-out", ""));
      runs.push_back(OptimiseHistory(in.mission, &in.wind, options, "6-DOF TOP, NAVE partials",
                                     nullptr, true));
    }
    spec = ConvergenceFigure(runs);
  }
  for (const auto& path : RenderPlot(spec, stem, formats, cl.Has("keep-script"))) {
    std::cout << path << "\n";
  }
  return 0;
}

}  // namespace titan::client
