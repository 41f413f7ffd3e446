#pragma once
// The data of a plot as named numeric columns, one table per run (a flight's time history or an
// optimisation's iteration history), read from the files titan-top and titan-client write or
// taken from titan::core results.

#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/sim/flight3dof.h"
#include "common/targeting/solver.h"

namespace titan::client {

//! One run: its legend label, where it came from, and its columns (each column's unit in its
//! name: time_s, alpha_deg, q_Pa, margin_lb, ...).
struct RunTable {
  std::string label;
  std::string source;  //!< file name or a description, for messages
  std::map<std::string, std::vector<double>, std::less<>> columns;

  //! The first of `names` present (aliases of one quantity, e.g. time_s and t_s). Throws
  //! std::invalid_argument "<source>: no column <names...> (<what>); columns present: ...".
  const std::vector<double>& Column(std::initializer_list<std::string_view> names,
                                    std::string_view what) const;
};

//! "LABEL=FILE" into (label, file); a bare FILE gets its name without directory and
//! extension as the label.
std::pair<std::string, std::string> SplitLabel(const std::string& argument);

//! A flight's time history from "[LABEL=]FILE": a CSV file (`titan-top simulate --history`:
//! time_s, alpha_deg, q_Pa, q_dps, ...; `titan-client --history-csv`: t_s, alpha_deg, q_pa, ...)
//! or a result JSON file (`titan-client --out` with a "history" array). Throws
//! std::invalid_argument naming the file when it cannot be read or parsed.
RunTable ReadTimeHistory(const std::string& argument);

//! An optimisation's iteration history from "[LABEL=]FILE": a CSV file with the columns
//! iteration, margin_lb and max_violation (`titan-top plot convergence --history-out`, the
//! dossier), or the progress of `titan-client optimize` (one JSON object per line, as it
//! writes to a non-terminal stderr: iteration, objective [kg], max_constraint_violation).
RunTable ReadIterationHistory(const std::string& argument);

//! A flight's history in the columns of `titan-top simulate --history` (time_s, altitude_m,
//! mach, q_Pa, alpha_deg, beta_deg, q_dps; the body rate is 0 in 3-DOF).
RunTable HistoryTable(const std::vector<sim::FlightSample>& history, std::string label);

//! An optimisation's iteration reports as iteration, margin_lb (the objective, kg, in lb),
//! max_violation, evaluations, elapsed_s.
RunTable IterationTable(const std::vector<targeting::IterationReport>& history, std::string label);

//! Writes the iteration, margin_lb, max_violation, evaluations and elapsed_s columns of an
//! IterationTable as CSV; throws std::runtime_error naming the file if it cannot be written.
void WriteIterationCsv(const RunTable& table, const std::string& path);

}  // namespace titan::client
