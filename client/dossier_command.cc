// titan-top dossier: reruns the validation and writes its report with the figures.
//
// The tables come from tests/validation/make_validation_md.py, run with this program as its
// titan-top (--top): the script stays the single source of the tables (Tables 2, 4, 5 and 6 and
// the checks around them), so docs/validation.md and a dossier cannot disagree in form. The
// figures are made here from titan::core (the same code as `titan-top plot`), and a Figures
// section naming them is appended to the report.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/flight_report.h"
#include "client/gnuplot_writer.h"
#include "client/plot_engine.h"
#include "client/plot_figures.h"
#include "client/plot_inputs.h"
#include "client/report_units.h"
#include "client/top_commands.h"
#include "common/mission/csv_table.h"
#include "common/mission/wind_file.h"
#include "common/util/command_line.h"
#include "common/util/data_paths.h"

namespace titan::client {

namespace {

namespace fs = std::filesystem;

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string ShellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

struct Figure {
  const char* stem;
  std::string caption;
  std::string command;  // the titan-top plot command that draws it alone
};

}  // namespace

int RunDossier(int argc, const char* const* argv) {
  std::vector<util::OptionSpec> specs = {
      {"out", true, "directory to write the report and figures to (created if missing)", "DIR"},
      {"quick", false,
       "short optimisations (Table 6 and the convergence figure at --max-iterations, default "
       "2 and 3), for tests",
       ""},
      {"max-iterations", true, "iteration limit of every optimisation (default: 200; quick: 2)",
       "N"},
      {"threads", true, "trajectory evaluations in parallel (default: 2)", "N"},
      {"reference", true,
       "reference flight of Figs. 5 and 6: cvodes or an RKL3 step [s] (default: cvodes)", "NAME|S"},
      {"format", true, "figure files: png, svg or png,svg (default: png,svg)", "LIST"},
      {"script", true,
       "the table script (default: <source>/tests/validation/make_validation_md.py)", "FILE"},
      {"python", true, "Python 3 interpreter (default: python3)", "PROGRAM"},
      {"data", true, "data directory (default: $TITAN_DATA_DIR or the bundled data)", "DIR"},
      {"bench", true,
       "the titan-bench program whose flight, Jacobian and optimisation benchmarks the full "
       "report runs (default: bench/titan-bench beside this program's directory; 'none': no "
       "benchmarks)",
       "FILE"},
      {"help", false, "show this help", ""}};
  const util::CommandLine cl(argc, argv, 2, specs);
  if (cl.Has("help")) {
    std::cout
        << "Usage: titan-top dossier --out DIR [OPTIONS]\n\n"
           "Reruns the validation against the paper and writes DIR/validation.md (Table 2\n"
           "fit accuracy, Table 4 events at 0.5 s and the 0.04 s reference beside the paper's,\n"
           "Table 5 POI, Table 6 margins calm and windy beside the paper's, and the checks\n"
           "around them; written by tests/validation/make_validation_md.py, the single source\n"
           "of the tables) and its figures in DIR/figures:\n"
           "  fig2-srm-thrust-fit    SRM thrust table, spline fit and knots (paper Fig. 2)\n"
           "  fig4-wind-profile      severe wind speed and direction (paper Fig. 4)\n"
           "  fig5-angle-of-attack   alpha, 6-DOF RKL3 0.5 s and the reference (paper Fig. 5)\n"
           "  fig6-body-pitch-rate   body pitch rate, the same flights (paper Fig. 6)\n"
           "  loads-qalpha-qbeta     q-alpha and q-beta in the severe wind, with the limits\n"
           "  convergence-history    margin and violation per iteration of the 6-DOF\n"
           "                         optimisation with finite differences and with NAVE\n"
           "                         partials (their CSVs beside)\n"
           "each as .png and .svg, and (not with --quick) the benchmark figures with the\n"
           "machine named. Minutes on 2 cores; --quick in about a minute, without\n"
           "benchmarks.\n\nOptions:\n"
        << cl.OptionsHelp();
    return 0;
  }
  if (!cl.positional().empty()) {
    throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
  }
  if (!cl.Has("out")) throw std::invalid_argument("option --out: required (the directory)");
  const bool quick = cl.Has("quick");
  const long iterations = cl.GetInt("max-iterations", quick ? 2 : 200);
  if (iterations < 0) throw std::invalid_argument("option --max-iterations: must be >= 0");
  const long threads = cl.GetInt("threads", 2);
  if (threads < 1 || threads > 64) throw std::invalid_argument("option --threads: in 1..64");
  const ReferenceIntegrator reference = ParseReference(cl.GetString("reference", "cvodes"));
  const PlotFormats formats = ParsePlotFormats(cl.GetString("format", "png,svg"));
  const std::string script = cl.GetString(
      "script", std::string(TITAN_SOURCE_DIR) + "/tests/validation/make_validation_md.py");
  if (!fs::is_regular_file(script)) {
    throw std::invalid_argument("option --script: '" + script + "' is not a file");
  }
  const std::string python = cl.GetString("python", "python3");
  const std::string data = util::ResolveDataDir(cl.GetString("data", ""), TITAN_DATA_DIR);

  const fs::path out = cl.GetString("out", "");
  const fs::path figures = out / "figures";
  std::error_code ec;
  fs::create_directories(figures, ec);
  if (ec || !fs::is_directory(figures)) {
    throw std::invalid_argument("option --out: cannot create '" + figures.string() +
                                "': " + ec.message());
  }
  const auto start = std::chrono::steady_clock::now();

  // The tables: the script, with this program as its titan-top.
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path: " + ec.message());
  const fs::path report = out / "validation.md";
  std::string command = ShellQuoted(python) + " " + ShellQuoted(script) + " --top " +
                        ShellQuoted(self.string()) + " --max-iterations " +
                        std::to_string(iterations) + (quick ? " --quick " : " ");
  if (!quick) {
    std::string bench = cl.GetString("bench", "");
    if (bench.empty())
      bench = (self.parent_path().parent_path() / "bench" / "titan-bench").string();
    if (bench != "none") {
      if (!fs::is_regular_file(bench)) {
        throw std::invalid_argument("option --bench: '" + bench +
                                    "' is not a file (give --bench none for no benchmarks)");
      }
      command += "--bench " + ShellQuoted(bench) + " ";
    }
  }
  command += ShellQuoted(report.string());
  std::fprintf(stderr, "dossier: tables (%s)\n", command.c_str());
  const int status = std::system(command.c_str());
  if (status != 0) {
    throw std::runtime_error("the table script failed (exit status " + std::to_string(status) +
                             "): " + command);
  }
  const double tables_s = Seconds(start);

  // The figures.
  const auto figures_start = std::chrono::steady_clock::now();
  const mission::Mission mission = mission::LoadMission(data + "/missions/titan4");
  const std::string calm_file = data + "/winds/calm.csv";
  const std::string severe_file = data + "/winds/severe.csv";
  const environment::WindProfile calm = mission::ReadWindFile(calm_file);
  const environment::WindProfile severe = mission::ReadWindFile(severe_file);
  std::vector<Figure> made;
  auto draw = [&](const PlotSpec& spec, const char* stem, std::string caption, std::string how) {
    std::fprintf(stderr, "dossier: %s\n", stem);
    RenderPlot(spec, (figures / stem).string(), formats);
    made.push_back({stem, std::move(caption), std::move(how)});
  };
  draw(ThrustFitFigure(mission::CsvTable::Read(data + "/missions/titan4/srm_thrust.csv"), "time_s",
                       "thrust_vac_N", 44),
       kThrustFitFigure,
       "SRM vacuum thrust: the bundled table, its least-squares cubic spline with 44 knots, "
       "and the knots (paper Fig. 2)",
       "titan-top plot thrust-fit");
  draw(WindFigure(severe, severe_file), kWindFigure,
       "The bundled severe wind: speed and direction against altitude (paper Fig. 4)",
       "titan-top plot wind");
  std::vector<RunTable> runs = {Fly6DofHistory(mission, &calm, 0.5),
                                Fly6DofReferenceHistory(mission, &calm, reference)};
  const std::string reference_option =
      reference.cvodes ? "" : " --reference " + cl.GetString("reference", "");
  for (auto& r : runs) r.label += ", calm";
  draw(AlphaFigure(runs, 1.0, 131.0), kAlphaFigure,
       "Angle of attack over stage 0, calm: 6-DOF RKL3 0.5 s and " + reference.label +
           " (paper Fig. 5)",
       "titan-top plot alpha" + reference_option);
  draw(PitchRateFigure(runs, 1.0, 131.0), kPitchRateFigure,
       "Body pitch rate over stage 0, calm: the same flights (paper Fig. 6)",
       "titan-top plot pitch-rate" + reference_option);
  RunTable windy = Fly6DofHistory(mission, &severe, 0.5);
  windy.label += ", severe wind";
  draw(LoadsFigure(windy, MissionLoadLimits(mission), 1.0, 131.0), kLoadsFigure,
       "q-alpha and q-beta in the severe wind (6-DOF, the mission's controls) against the "
       "mission's limits over load relief",
       "titan-top plot loads");
  targeting::SolverOptions options;
  options.gradients.scheme = targeting::FiniteDifferenceOptions::kCentral;
  options.gradients.threads = static_cast<int>(threads);
  const long convergence_iterations = cl.Has("max-iterations") ? iterations : (quick ? 3 : 200);
  options.max_iterations = static_cast<int>(convergence_iterations);
  options.progress = [](const targeting::IterationReport& r) {
    std::fprintf(stderr, "dossier: convergence, iteration %3d  margin %9.2f lb  violation %.4g\n",
                 r.iteration, r.objective / kLb, r.max_violation);
  };
  targeting::SolverSummary summary;
  const RunTable fd = OptimiseHistory(mission, &calm, options,
                                      "6-DOF TOP, finite differencing partials (calm)", &summary);
  const std::string fd_csv = (figures / "convergence-finite-differences.csv").string();
  WriteIterationCsv(fd, fd_csv);
  targeting::SolverSummary nave_summary;
  const RunTable nave = OptimiseHistory(mission, &calm, options, "6-DOF TOP, NAVE partials (calm)",
                                        &nave_summary, true);
  const std::string nave_csv = (figures / "convergence-nave.csv").string();
  WriteIterationCsv(nave, nave_csv);
  draw(ConvergenceFigure({fd, nave}), kConvergenceFigure,
       "Convergence of the calm 6-DOF optimisation with central finite differences and with NAVE "
       "partials: margin and largest constraint violation per iteration",
       "titan-top plot convergence figures/convergence-finite-differences.csv "
       "figures/convergence-nave.csv");
  const double figures_s = Seconds(figures_start);

  // The Figures section.
  std::ofstream md(report, std::ios::app);
  md << "\n## Figures\n\n"
     << "Drawn by `titan-top dossier` with gnuplot (each also by the `titan-top plot` command "
        "beside it; PNG and SVG in `figures/`).\n\n";
  for (const auto& f : made) {
    md << "- **" << f.stem << "**: " << f.caption << ". `" << f.command << "`\n\n"
       << "  ![" << f.stem << "](figures/" << f.stem << (formats.svg ? ".svg" : ".png") << ")\n\n";
  }
  char line[512];
  std::snprintf(line, sizeof line,
                "The convergence runs: with central differences %s after %d iterations, %d "
                "trajectories, %.1f lb in %.1f s (history in "
                "`figures/convergence-finite-differences.csv`); with NAVE partials %s after %d "
                "iterations, %d evaluations, %.1f lb in %.1f s (`figures/convergence-nave.csv`).\n",
                targeting::TerminationName(summary.termination), summary.iterations,
                summary.evaluations, summary.at_x.objective / kLb, summary.wall_s,
                targeting::TerminationName(nave_summary.termination), nave_summary.iterations,
                nave_summary.evaluations, nave_summary.at_x.objective / kLb, nave_summary.wall_s);
  md << line;
  md.close();
  if (!md) throw std::runtime_error("cannot append the figures to '" + report.string() + "'");

  std::printf("%s\n", report.string().c_str());
  for (const auto& f : made) {
    if (formats.png) std::printf("%s.png\n", (figures / f.stem).string().c_str());
    if (formats.svg) std::printf("%s.svg\n", (figures / f.stem).string().c_str());
  }
  std::printf("%s\n", fd_csv.c_str());
  std::fprintf(stderr, "dossier: tables %.1f s, figures %.1f s, %.1f s in all%s\n", tables_s,
               figures_s, Seconds(start), quick ? " (quick)" : "");
  return 0;
}

}  // namespace titan::client
