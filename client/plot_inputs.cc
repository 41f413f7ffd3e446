#include "client/plot_inputs.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "client/report_units.h"
#include "common/mission/csv_table.h"
#include "common/util/json.h"

namespace titan::client {

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool LooksLikeJson(const std::string& text) {
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
    return c == '{' || c == '[';
  }
  return false;
}

RunTable FromCsv(const std::string& text, const std::string& label, const std::string& file) {
  const mission::CsvTable csv = mission::CsvTable::Parse(text, file);
  RunTable t{label, file, {}};
  for (const auto& name : csv.names()) t.columns[name] = csv.Column(name);
  return t;
}

// The rows of a JSON array of flat objects, as columns (numbers only; a row that lacks a
// column the first row has is an error naming the row).
RunTable FromJsonRows(const util::Json& rows, const std::string& label, const std::string& file,
                      const std::string& what) {
  RunTable t{label, file, {}};
  if (!rows.is_array() || rows.size() == 0) {
    throw std::invalid_argument(file + ": " + what + " is not a non-empty array");
  }
  const util::Json& first = rows.at(std::size_t{0});
  for (std::size_t k = 0; k < first.size(); ++k) {
    if (first.value(k).is_number()) t.columns[first.key(k)] = {};
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const util::Json& row = rows.at(i);
    for (auto& [name, values] : t.columns) {
      const util::Json* v = row.is_object() ? row.Find(name) : nullptr;
      if (v == nullptr || !v->is_number()) {
        throw std::invalid_argument(file + ": " + what + "[" + std::to_string(i) +
                                    "] has no number '" + name + "'");
      }
      values.push_back(v->AsNumber());
    }
  }
  return t;
}

}  // namespace

const std::vector<double>& RunTable::Column(std::initializer_list<std::string_view> names,
                                            std::string_view what) const {
  for (std::string_view name : names) {
    const auto it = columns.find(name);
    if (it != columns.end()) return it->second;
  }
  std::string wanted;
  for (std::string_view name : names) wanted += (wanted.empty() ? "" : " or ") + std::string(name);
  std::string present;
  for (const auto& [name, values] : columns) present += (present.empty() ? "" : ", ") + name;
  throw std::invalid_argument(source + ": no column " + wanted + " (" + std::string(what) +
                              "); columns present: " + (present.empty() ? "none" : present));
}

std::pair<std::string, std::string> SplitLabel(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq != std::string::npos && eq > 0 && eq + 1 < argument.size()) {
    return {argument.substr(0, eq), argument.substr(eq + 1)};
  }
  return {std::filesystem::path(argument).stem().string(), argument};
}

RunTable ReadTimeHistory(const std::string& argument) {
  const auto [label, file] = SplitLabel(argument);
  const std::string text = ReadText(file);
  if (!LooksLikeJson(text)) return FromCsv(text, label, file);
  const util::Json j = util::Json::Parse(text, file);
  const util::Json* history = j.is_object() ? j.Find("history") : nullptr;
  if (history == nullptr) {
    throw std::invalid_argument(file +
                                ": the result JSON has no \"history\" (ask for one with "
                                "--history-interval)");
  }
  return FromJsonRows(*history, label, file, "history");
}

RunTable ReadIterationHistory(const std::string& argument) {
  const auto [label, file] = SplitLabel(argument);
  const std::string text = ReadText(file);
  if (!LooksLikeJson(text)) return FromCsv(text, label, file);
  // titan-client optimize's progress: one JSON object per line; iteration reports are the
  // RUNNING lines with evaluations > 0.
  RunTable t{label, file, {}};
  auto& iteration = t.columns["iteration"];
  auto& margin = t.columns["margin_lb"];
  auto& violation = t.columns["max_violation"];
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (!LooksLikeJson(line)) continue;
    const util::Json p = util::Json::Parse(line, file + ": line " + std::to_string(number));
    const util::Json* state = p.is_object() ? p.Find("state") : nullptr;
    const util::Json* evaluations = p.is_object() ? p.Find("evaluations") : nullptr;
    if (state == nullptr || !state->is_string() || state->AsString() != "RUNNING" ||
        evaluations == nullptr || !evaluations->is_number() || evaluations->AsNumber() <= 0) {
      continue;
    }
    for (const char* key : {"iteration", "objective", "max_constraint_violation"}) {
      const util::Json* v = p.Find(key);
      if (v == nullptr || !v->is_number()) {
        throw std::invalid_argument(file + ": line " + std::to_string(number) +
                                    ": a progress report without a number '" + key + "'");
      }
    }
    iteration.push_back(p.at("iteration").AsNumber());
    margin.push_back(p.at("objective").AsNumber() / kLb);
    violation.push_back(p.at("max_constraint_violation").AsNumber());
  }
  if (iteration.empty()) {
    throw std::invalid_argument(file +
                                ": no iteration reports (progress lines with state "
                                "RUNNING and evaluations > 0)");
  }
  return t;
}

RunTable HistoryTable(const std::vector<sim::FlightSample>& history, std::string label) {
  RunTable t{std::move(label), "flight", {}};
  auto& time = t.columns["time_s"];
  auto& altitude = t.columns["altitude_m"];
  auto& mach = t.columns["mach"];
  auto& q = t.columns["q_Pa"];
  auto& alpha = t.columns["alpha_deg"];
  auto& beta = t.columns["beta_deg"];
  auto& rate = t.columns["q_dps"];
  for (const auto& s : history) {
    time.push_back(s.t);
    altitude.push_back(s.altitude);
    mach.push_back(s.mach);
    q.push_back(s.dynamic_pressure);
    alpha.push_back(s.alpha * kDegPerRad);
    beta.push_back(s.beta * kDegPerRad);
    rate.push_back(s.w_B.y() * kDegPerRad);
  }
  return t;
}

RunTable IterationTable(const std::vector<targeting::IterationReport>& history, std::string label) {
  RunTable t{std::move(label), "optimisation", {}};
  auto& iteration = t.columns["iteration"];
  auto& margin = t.columns["margin_lb"];
  auto& violation = t.columns["max_violation"];
  auto& evaluations = t.columns["evaluations"];
  auto& elapsed = t.columns["elapsed_s"];
  for (const auto& r : history) {
    iteration.push_back(r.iteration);
    margin.push_back(r.objective / kLb);
    violation.push_back(r.max_violation);
    evaluations.push_back(r.evaluations);
    elapsed.push_back(r.elapsed_s);
  }
  return t;
}

void WriteIterationCsv(const RunTable& table, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write the iteration history '" + path + "'");
  const auto& iteration = table.Column({"iteration"}, "iteration number");
  const auto& margin = table.Column({"margin_lb"}, "stage II propellant margin, lb");
  const auto& violation = table.Column({"max_violation"}, "largest constraint violation");
  const auto evaluations = table.columns.find("evaluations");
  const auto elapsed = table.columns.find("elapsed_s");
  std::fprintf(f, "# %s\niteration,margin_lb,max_violation,evaluations,elapsed_s\n",
               table.label.c_str());
  for (std::size_t k = 0; k < iteration.size(); ++k) {
    std::fprintf(f, "%.0f,%.6f,%.9g,%.0f,%.3f\n", iteration[k], margin[k], violation[k],
                 evaluations == table.columns.end() ? 0.0 : evaluations->second[k],
                 elapsed == table.columns.end() ? 0.0 : elapsed->second[k]);
  }
  const bool ok = std::fflush(f) == 0 && !std::ferror(f);
  if (std::fclose(f) != 0 || !ok) {
    throw std::runtime_error("cannot write the iteration history '" + path + "'");
  }
}

}  // namespace titan::client
