#include "client/plot_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/report_units.h"
#include "common/math/cubic_spline.h"
#include "common/math/spline_fit.h"

namespace titan::client {

namespace {

constexpr double kFt = 0.3048;            // [m]
constexpr double kLbf = 4.4482216152605;  // [N]
constexpr const char* kColors[] = {"#0060ad", "#dd181f", "#00a000",
                                   "#9400d3", "#ff8c00", "#00bfbf"};

PlotSeries Series(std::string title, std::vector<double> x, std::vector<double> y,
                  std::string style, std::string axes = "x1y1") {
  PlotSeries s;
  s.title = std::move(title);
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = std::move(style);
  s.axes = std::move(axes);
  return s;
}

const char* Color(std::size_t i) { return kColors[i % (sizeof kColors / sizeof kColors[0])]; }

// Linear interpolation of (t, v) at time x (t increasing; held outside).
double Interpolate(const std::vector<double>& t, const std::vector<double>& v, double x) {
  if (x <= t.front()) return v.front();
  if (x >= t.back()) return v.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin());
  const std::size_t lo = hi - 1;
  if (t[hi] == t[lo]) return v[hi];
  const double u = (x - t[lo]) / (t[hi] - t[lo]);
  return v[lo] + u * (v[hi] - v[lo]);
}

}  // namespace

void CheckTimeWindow(double t_start, double t_end) {
  if (!(t_end > t_start)) {
    char message[128];
    std::snprintf(message, sizeof message, "option --t-end: %g s is not after --t-start %g s",
                  t_end, t_start);
    throw std::invalid_argument(message);
  }
}

namespace {

// One quantity of every run against time over [t_start, t_end].
PlotSpec TimeFigure(const std::vector<RunTable>& runs, double t_start, double t_end,
                    const char* column, const char* what, const std::string& title,
                    const std::string& y_label) {
  if (runs.empty()) throw std::invalid_argument(title + ": no runs to plot");
  CheckTimeWindow(t_start, t_end);
  PlotSpec spec;
  spec.title = title;
  spec.x_label = "time from SRM ignition, s";
  spec.y_label = y_label;
  const auto& t0 = runs.front().Column({"time_s", "t_s"}, "time, s");
  const auto& v0 = runs.front().Column({column}, what);
  std::string note;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& t = runs[i].Column({"time_s", "t_s"}, "time, s");
    const auto& v = runs[i].Column({column}, what);
    PlotSeries s;
    s.title = runs[i].label;
    s.color = Color(i);
    s.dash = i == 0 ? 1 : 2;
    s.width = i == 0 ? 2.0 : 1.5;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < t_start || t[k] > t_end) continue;
      s.x.push_back(t[k]);
      s.y.push_back(v[k]);
    }
    if (s.x.empty()) {
      throw std::invalid_argument(runs[i].source + ": no rows between " + std::to_string(t_start) +
                                  " and " + std::to_string(t_end) + " s");
    }
    spec.series.push_back(std::move(s));
    if (i == 0) continue;
    double peak = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < t0.size(); ++k) {
      if (t0[k] >= t_start && t0[k] <= t_end) peak = std::max(peak, std::abs(v0[k]));
    }
    // At the first run's times, this run interpolated (as docs/validation.md compares 0.5 s
    // against a finer history).
    for (std::size_t k = 0; k < t0.size(); ++k) {
      if (t0[k] < t_start || t0[k] > t_end) continue;
      worst = std::max(worst, std::abs(v0[k] - Interpolate(t, v, t0[k])));
    }
    if (peak > 0.0) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "%s%s: largest difference from the first curve %.3g %% of its peak over "
                    "%g-%g s",
                    note.empty() ? "" : "\n", runs[i].label.c_str(), 100.0 * worst / peak, t_start,
                    t_end);
      note += line;
    }
  }
  spec.note = note;
  return spec;
}

}  // namespace

PlotSpec ThrustFitFigure(const mission::CsvTable& table, const std::string& x_name,
                         const std::string& y_name, int knot_count, math::FitReport* report) {
  if (knot_count < 4) {
    throw std::invalid_argument("option --knots: " + std::to_string(knot_count) +
                                " is too few (a cubic spline fit needs at least 4)");
  }
  const auto& x = table.Column(x_name);
  const auto& y = table.Column(y_name);
  const auto knots = math::ChooseKnots(x, y, static_cast<std::size_t>(knot_count));
  const auto spline = math::FitLeastSquaresSpline(x, y, knots);
  const auto fit = [&spline](double t) { return spline.Evaluate(t).value; };
  const math::FitReport metrics = math::CompareFit(x, y, fit, knots.size());
  if (report != nullptr) *report = metrics;
  PlotSpec spec;
  spec.title = "SRM thrust against time: table and cubic spline fit (paper Fig. 2)";
  char note[200];
  std::snprintf(note, sizeof note,
                "%zu table points, %zu knots; sum of squared errors %.3E, max deviation %.3E %%, "
                "area difference %.3E %%",
                x.size(), knots.size(), metrics.sum_squared_errors, metrics.max_deviation_percent,
                metrics.area_difference_percent);
  spec.note = note;
  spec.x_label = "time from ignition, s";
  spec.y_label = "vacuum thrust, 1000 lbf";
  PlotSeries points = Series("table (" + table.source() + ")", {}, {}, "points");
  points.color = "#707070";
  for (std::size_t k = 0; k < x.size(); ++k) {
    points.x.push_back(x[k]);
    points.y.push_back(y[k] / kLbf / 1000.0);
  }
  PlotSeries curve = Series("least-squares cubic spline", {}, {}, "lines");
  curve.color = "#0060ad";
  curve.width = 2.0;
  const double span = x.back() - x.front();
  const int samples = 2000;
  for (int i = 0; i <= samples; ++i) {
    const double t = x.front() + span * i / samples;
    curve.x.push_back(t);
    curve.y.push_back(fit(t) / kLbf / 1000.0);
  }
  PlotSeries knot_points = Series("knots", {}, {}, "points");
  knot_points.color = "#dd181f";
  for (double k : knots) {
    knot_points.x.push_back(k);
    knot_points.y.push_back(fit(k) / kLbf / 1000.0);
  }
  spec.series = {std::move(points), std::move(curve), std::move(knot_points)};
  return spec;
}

PlotSpec WindFigure(const environment::WindProfile& wind, const std::string& source) {
  PlotSpec spec;
  spec.title = "Wind speed and direction against altitude (paper Fig. 4)";
  spec.note = source;
  spec.x_label = "wind speed, ft/s (bottom axis)";
  spec.x2_label = "direction the wind blows from, deg clockwise from north (top axis)";
  spec.y_label = "altitude, 1000 ft";
  const auto& rows = wind.rows();
  PlotSeries speed = Series("speed (interpolated)", {}, {}, "lines");
  speed.color = "#0060ad";
  speed.width = 2.0;
  PlotSeries direction = Series("direction (interpolated)", {}, {}, "lines", "x2y1");
  direction.color = "#dd181f";
  direction.width = 2.0;
  const double top = rows.back().altitude;
  const double bottom = rows.front().altitude;
  const int samples = 1000;
  double previous = std::nan("");
  for (int i = 0; i <= samples; ++i) {
    const double h = bottom + (top - bottom) * i / samples;
    const Eigen::Vector3d w = wind.Evaluate(h).wind_L;
    const double v = std::hypot(w.x(), w.y());
    double d = std::atan2(-w.y(), -w.x()) * kDegPerRad;
    if (d < 0.0) d += 360.0;
    speed.x.push_back(v / kFt);
    speed.y.push_back(h / kFt / 1000.0);
    // A direction through north wraps: a gap rather than a line across the plot.
    if (std::isfinite(previous) && std::abs(d - previous) > 180.0) {
      direction.x.push_back(std::nan(""));
      direction.y.push_back(std::nan(""));
    }
    previous = v > 0.0 ? d : std::nan("");
    direction.x.push_back(v > 0.0 ? d : std::nan(""));
    direction.y.push_back(h / kFt / 1000.0);
  }
  PlotSeries speed_rows = Series("speed (file rows)", {}, {}, "points");
  speed_rows.color = "#0060ad";
  PlotSeries direction_rows = Series("direction (file rows)", {}, {}, "points", "x2y1");
  direction_rows.color = "#dd181f";
  for (const auto& r : rows) {
    speed_rows.x.push_back(r.speed / kFt);
    speed_rows.y.push_back(r.altitude / kFt / 1000.0);
    direction_rows.x.push_back(r.speed > 0.0 ? r.direction_deg : std::nan(""));
    direction_rows.y.push_back(r.altitude / kFt / 1000.0);
  }
  spec.series = {std::move(speed), std::move(speed_rows), std::move(direction),
                 std::move(direction_rows)};
  return spec;
}

PlotSpec AlphaFigure(const std::vector<RunTable>& runs, double t_start, double t_end) {
  return TimeFigure(runs, t_start, t_end, "alpha_deg", "angle of attack, deg",
                    "Angle of attack against time (paper Fig. 5)", "angle of attack, deg");
}

PlotSpec PitchRateFigure(const std::vector<RunTable>& runs, double t_start, double t_end) {
  return TimeFigure(runs, t_start, t_end, "q_dps", "body pitch rate, deg/s",
                    "Body pitch rate against time (paper Fig. 6)", "body pitch rate, deg/s");
}

PlotSpec LoadsFigure(const RunTable& run, const LoadLimits& limits, double t_start, double t_end) {
  CheckTimeWindow(t_start, t_end);
  const auto& t = run.Column({"time_s", "t_s"}, "time, s");
  const auto& q = run.Column({"q_Pa", "q_pa"}, "dynamic pressure, Pa");
  const auto& alpha = run.Column({"alpha_deg"}, "angle of attack, deg");
  const auto& beta = run.Column({"beta_deg"}, "angle of sideslip, deg");
  PlotSpec spec;
  spec.title = "q-alpha and q-beta against time, with their limits";
  spec.note = run.label;
  spec.key = "bottom right";
  spec.x_label = "time from SRM ignition, s";
  spec.y_label = "q alpha, q beta, psf deg";
  PlotSeries qa = Series("q alpha", {}, {}, "lines");
  qa.color = "#0060ad";
  qa.width = 2.0;
  PlotSeries qb = Series("q beta", {}, {}, "lines");
  qb.color = "#dd181f";
  qb.width = 2.0;
  double t_max = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t_start || t[k] > t_end) continue;
    qa.x.push_back(t[k]);
    qa.y.push_back(q[k] / kPsf * alpha[k]);
    qb.x.push_back(t[k]);
    qb.y.push_back(q[k] / kPsf * beta[k]);
    t_max = t[k];
  }
  if (qa.x.empty()) {
    throw std::invalid_argument(run.source + ": no rows between " + std::to_string(t_start) +
                                " and " + std::to_string(t_end) + " s");
  }
  spec.series = {std::move(qa), std::move(qb)};
  const double a = limits.end_s > limits.start_s ? limits.start_s : t_start;
  const double b = limits.end_s > limits.start_s ? limits.end_s : t_max;
  auto limit = [&](double value, const char* name, const char* color) {
    for (double sign : {1.0, -1.0}) {
      char title[96];
      std::snprintf(title, sizeof title, "%s limit +-%.0f psf deg (%.0f-%.0f s)", name, value, a,
                    b);
      PlotSeries s = Series(sign > 0 ? title : "", {a, b}, {sign * value, sign * value}, "lines");
      s.color = color;
      s.dash = 2;
      spec.series.push_back(std::move(s));
    }
  };
  if (limits.q_alpha_psf_deg) limit(*limits.q_alpha_psf_deg, "q alpha", "#0060ad");
  if (limits.q_beta_psf_deg) limit(*limits.q_beta_psf_deg, "q beta", "#dd181f");
  return spec;
}

PlotSpec ConvergenceFigure(const std::vector<RunTable>& runs) {
  if (runs.empty()) throw std::invalid_argument("convergence: no iteration histories to plot");
  PlotSpec spec;
  spec.title = "Convergence: margin and largest constraint violation per iteration";
  spec.x_label = "iteration";
  spec.y_label = "stage II propellant margin, lb (solid)";
  spec.y2_label = "largest constraint violation, constraint units (dashed, log; 0 not shown)";
  spec.log_y2 = true;
  spec.key = "outside top center horizontal";
  double last = 0.0;
  for (const auto& run : runs) {
    for (double i : run.Column({"iteration"}, "iteration number")) last = std::max(last, i);
  }
  spec.x_tic_step = std::max(1.0, std::ceil(last / 10.0));
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const auto& it = runs[i].Column({"iteration"}, "iteration number");
    const auto& margin = runs[i].Column({"margin_lb"}, "stage II propellant margin, lb");
    const auto& violation = runs[i].Column({"max_violation"}, "largest constraint violation");
    PlotSeries m = Series(runs[i].label + ": margin", it, margin, "linespoints");
    m.color = Color(i);
    PlotSeries v = Series(runs[i].label + ": violation", {}, {}, "linespoints", "x1y2");
    v.color = Color(i);
    v.dash = 2;
    for (std::size_t k = 0; k < it.size(); ++k) {
      if (violation[k] > 0.0) {
        v.x.push_back(it[k]);
        v.y.push_back(violation[k]);
      }
    }
    spec.series.push_back(std::move(m));
    if (!v.x.empty()) spec.series.push_back(std::move(v));
  }
  return spec;
}

}  // namespace titan::client
