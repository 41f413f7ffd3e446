#pragma once
// The figures of the validation: the paper's Figs. 2, 4, 5 and 6, the q-alpha and q-beta loads
// against their limits, and the optimiser's convergence history, built as gnuplot figures
// (titles, axes with units, legends) from tables and titan::core models. Units at this edge:
// klbf, ft, ft/s, deg, psf, lb.

#include <optional>
#include <string>
#include <vector>

#include "client/gnuplot_writer.h"
#include "client/plot_inputs.h"
#include "common/environment/wind_profile.h"
#include "common/math/fit_report.h"
#include "common/mission/csv_table.h"

namespace titan::client {

//! The figure file stems (without .png / .svg), one per plot kind.
inline constexpr const char* kThrustFitFigure = "fig2-srm-thrust-fit";
inline constexpr const char* kWindFigure = "fig4-wind-profile";
inline constexpr const char* kAlphaFigure = "fig5-angle-of-attack";
inline constexpr const char* kPitchRateFigure = "fig6-body-pitch-rate";
inline constexpr const char* kLoadsFigure = "loads-qalpha-qbeta";
inline constexpr const char* kConvergenceFigure = "convergence-history";

//! Fig. 2: the table's thrust (column y against column x, N against s) as points, its
//! least-squares cubic spline with `knots` knots (math::ChooseKnots) and the knots on the fit.
//! *report (if not null) receives the fit's Table 2 metrics.
PlotSpec ThrustFitFigure(const mission::CsvTable& table, const std::string& x, const std::string& y,
                         int knots, math::FitReport* report = nullptr);

//! Fig. 4: wind speed (bottom axis, ft/s) and direction it blows from (top axis, deg) against
//! altitude (kft): the rows as points and the profile's interpolant as lines.
PlotSpec WindFigure(const environment::WindProfile& wind, const std::string& source);

//! Throws std::invalid_argument naming --t-end and --t-start unless t_end > t_start.
void CheckTimeWindow(double t_start, double t_end);

//! Fig. 5 (alpha_deg) and Fig. 6 (q_dps) against time over [t_start, t_end] s, one curve per
//! run; the largest difference of each later run from the first (the later run interpolated
//! linearly at the first run's times) as a percentage of the first run's peak in the note.
PlotSpec AlphaFigure(const std::vector<RunTable>& runs, double t_start, double t_end);
PlotSpec PitchRateFigure(const std::vector<RunTable>& runs, double t_start, double t_end);

//! The limits drawn on the loads figure: +-limit over [start, end] s.
struct LoadLimits {
  std::optional<double> q_alpha_psf_deg;  //!< |q alpha| limit [psf deg]
  std::optional<double> q_beta_psf_deg;   //!< |q beta| limit [psf deg]
  double start_s = 0.0;                   //!< [s] where the limits apply (load relief)
  double end_s = 0.0;                     //!< [s]; end <= start: over the whole plot
};

//! q alpha and q beta (psf deg, from q_Pa or q_pa and alpha_deg, beta_deg) of one run against
//! time over [t_start, t_end] s, with their limits.
PlotSpec LoadsFigure(const RunTable& run, const LoadLimits& limits, double t_start, double t_end);

//! The stage II propellant margin (left axis, lb) and the largest constraint violation (right
//! axis, logarithmic; values <= 0 left out) against the iteration, one pair of curves per run.
PlotSpec ConvergenceFigure(const std::vector<RunTable>& runs);

}  // namespace titan::client
