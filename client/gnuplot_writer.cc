#include "client/gnuplot_writer.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace titan::client {

namespace {

// A gnuplot double-quoted string (backslash escapes are interpreted inside: "\n" is a newline).
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '\\' || c == '"') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A word for /bin/sh.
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

// A fresh temporary directory (removed by the destructor).
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern =
        std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/titan-plot-XXXXXX";
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (mkdtemp(buffer.data()) == nullptr) {
      throw std::runtime_error("cannot create a temporary directory from '" + pattern + "'");
    }
    path_ = buffer.data();
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteData(const PlotSpec& spec, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write the plot data file '" + path + "'");
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& s = spec.series[i];
    if (i > 0) out << "\n\n";  // two blank lines: the next gnuplot index
    out << "# " << s.title << "\n";
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        out << "\n";  // one blank line: a gap in the curve
        continue;
      }
      char line[64];
      std::snprintf(line, sizeof line, "%.10g %.10g\n", s.x[k], s.y[k]);
      out << line;
    }
  }
  if (!out) throw std::runtime_error("cannot write the plot data file '" + path + "'");
}

std::string Script(const PlotSpec& spec, const std::string& data, const std::string& stem,
                   const PlotFormats& formats) {
  std::ostringstream g;
  const std::string title = spec.note.empty() ? spec.title : spec.title + "\n" + spec.note;
  g << "set encoding utf8\n"
    << "set title " << Quoted(title) << " noenhanced\n"
    << "set xlabel " << Quoted(spec.x_label) << " noenhanced\n"
    << "set ylabel " << Quoted(spec.y_label) << " noenhanced\n"
    << "set grid\n"
    << "set key " << spec.key << " box opaque noenhanced\n";
  if (spec.x_tic_step > 0.0) g << "set xtics " << spec.x_tic_step << "\n";
  if (!spec.y2_label.empty()) {
    g << "set y2label " << Quoted(spec.y2_label) << " noenhanced\nset ytics nomirror\n"
      << "set y2tics\n";
    if (spec.log_y2) g << "set logscale y2\nset format y2 \"%.0e\"\n";
  }
  if (!spec.x2_label.empty()) {
    g << "set x2label " << Quoted(spec.x2_label) << " noenhanced\nset xtics nomirror\n"
      << "set x2tics\n";
  }
  g << "plot ";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& s = spec.series[i];
    if (i > 0) g << ", \\\n     ";
    g << Quoted(data) << " index " << i << " using 1:2 with " << s.style;
    if (s.style == "points" || s.style == "linespoints") g << " pt 7 ps 0.6";
    if (s.style != "points") g << " lw " << s.width << " dt " << s.dash;
    if (!s.color.empty()) g << " lc rgb " << Quoted(s.color);
    g << " axes " << s.axes << " title " << Quoted(s.title) << " noenhanced";
  }
  g << "\n";
  // Render with each terminal in turn.
  if (formats.png) {
    g << "set terminal pngcairo size 1100,700 font \"Sans,11\" noenhanced\n"
      << "set output " << Quoted(stem + ".png") << "\nreplot\nset output\n";
  }
  if (formats.svg) {
    g << "set terminal svg size 1100,700 dynamic font \"Sans,11\" noenhanced\n"
      << "set output " << Quoted(stem + ".svg") << "\nreplot\nset output\n";
  }
  return g.str();
}

}  // namespace

PlotFormats ParsePlotFormats(const std::string& text) {
  if (text == "png") return {true, false};
  if (text == "svg") return {false, true};
  if (text == "png,svg" || text == "svg,png") return {true, true};
  throw std::invalid_argument("option --format: '" + text + "' is not png, svg or png,svg");
}

std::vector<std::string> RenderPlot(const PlotSpec& spec, const std::string& stem,
                                    const PlotFormats& formats, bool keep_script) {
  if (spec.series.empty()) {
    throw std::invalid_argument("figure '" + spec.title + "': no series to plot");
  }
  for (const PlotSeries& s : spec.series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument("figure '" + spec.title + "', series '" + s.title +
                                  "': " + std::to_string(s.x.size()) + " x values but " +
                                  std::to_string(s.y.size()) + " y values");
    }
    if (s.x.empty()) {
      throw std::invalid_argument("figure '" + spec.title + "', series '" + s.title +
                                  "': no points");
    }
  }
  TempDir temp;
  const std::string data = keep_script ? stem + ".dat" : temp.path() + "/figure.dat";
  const std::string script = keep_script ? stem + ".gp" : temp.path() + "/figure.gp";
  const std::string errors = temp.path() + "/gnuplot.err";
  WriteData(spec, data);
  {
    std::ofstream out(script);
    out << Script(spec, data, stem, formats);
    if (!out) throw std::runtime_error("cannot write the gnuplot script '" + script + "'");
  }
  const char* program_env = std::getenv("TITAN_GNUPLOT");
  const std::string program =
      program_env != nullptr && *program_env != '\0' ? program_env : "gnuplot";
  const std::string command =
      ShellQuoted(program) + " " + ShellQuoted(script) + " 2>" + ShellQuoted(errors);
  const int status = std::system(command.c_str());
  const int code = status == -1 ? -1 : (WIFEXITED(status) ? WEXITSTATUS(status) : 128);
  if (code == 127 || code == 126 || code == -1) {
    throw std::runtime_error("cannot run gnuplot ('" + program +
                             "'): not found or not executable; install gnuplot (Debian: "
                             "gnuplot-nox) or set TITAN_GNUPLOT to its path");
  }
  if (code != 0) {
    throw std::runtime_error("gnuplot ('" + program + "') failed with exit code " +
                             std::to_string(code) + " on '" + spec.title + "': " + ReadAll(errors));
  }
  std::vector<std::string> written;
  for (const char* ext : {".png", ".svg"}) {
    if ((ext[1] == 'p' && !formats.png) || (ext[1] == 's' && !formats.svg)) continue;
    const std::string path = stem + ext;
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == 0 || ec) {
      throw std::runtime_error("gnuplot ('" + program + "') wrote no '" + path +
                               "': " + ReadAll(errors));
    }
    written.push_back(path);
  }
  return written;
}

}  // namespace titan::client
