#include "common/targeting/trajectory_problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/math/orbital_elements.h"
#include "common/sim/flight6dof.h"

namespace titan::targeting {

namespace {

// Kreisselmeier-Steinhauser bound of the samples s: max + ln(sum exp(rho (s - max))) / rho.
double KsAggregate(const std::vector<double>& s, double rho) {
  const double m = *std::max_element(s.begin(), s.end());
  double sum = 0.0;
  for (double v : s) sum += std::exp(rho * (v - m));
  return m + std::log(sum) / rho;
}

}  // namespace

const char* FlightModelName(FlightModel model) {
  return model == FlightModel::k6Dof ? "6dof" : "3dof";
}

Eigen::VectorXd ConstraintValues(const TargetingSpec& spec, const mission::Mission& mission,
                                 const sim::FlightResult& flight) {
  Eigen::VectorXd g(static_cast<Eigen::Index>(spec.constraints.size()));
  const double relief_start = mission.event(mission::EventId::kLoadReliefStart).time;
  const double relief_end = mission.event(mission::EventId::kLoadReliefEnd).time;
  const auto el = math::OrbitalElementsFromState(flight.poi.p_I, flight.poi.v_I);
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const ConstraintDefinition& d = spec.constraints[k];
    double v = 0.0;
    switch (d.quantity) {
      case ConstraintQuantity::kMaxDynamicPressure:
        v = flight.max_dynamic_pressure;
        break;
      case ConstraintQuantity::kQAlpha:
      case ConstraintQuantity::kQBeta: {
        // s_i = (q alpha_i / limit)^2 at the step ends in load relief: smooth in the controls
        // (no |.|), aggregated; the value limit sqrt(KS) has the unit of q alpha and is <= limit
        // exactly when KS <= 1.
        const double limit = d.upper;
        if (!std::isfinite(limit) || !(limit > 0.0)) {
          throw std::invalid_argument("constraint '" + d.name +
                                      "': a q-alpha or q-beta aggregate needs a finite positive "
                                      "upper bound");
        }
        std::vector<double> s;
        for (const auto& sample : flight.history) {
          if (sample.t < relief_start || sample.t > relief_end) continue;
          const double angle =
              d.quantity == ConstraintQuantity::kQAlpha ? sample.alpha : sample.beta;
          const double r = sample.dynamic_pressure * angle / limit;
          s.push_back(r * r);
        }
        if (s.empty()) {
          throw std::invalid_argument("constraint '" + d.name +
                                      "': the flight has no samples in load relief (no history)");
        }
        v = limit * std::sqrt(KsAggregate(s, spec.ks_rho));
        break;
      }
      case ConstraintQuantity::kAlphaAtSeparation: {
        double t_sep = std::numeric_limits<double>::quiet_NaN();
        for (const auto& e : flight.events) {
          if (e.name == "srm_separation") t_sep = e.t;
        }
        bool found = false;
        for (const auto& sample : flight.history) {
          if (sample.t == t_sep) {
            v = sample.alpha;
            found = true;
            break;
          }
        }
        if (!found) {
          throw std::invalid_argument("constraint '" + d.name +
                                      "': the flight has no sample at srm_separation");
        }
        break;
      }
      case ConstraintQuantity::kSemiMajorAxis:
        v = el.semi_major_axis;
        break;
      case ConstraintQuantity::kECosArgPerigee:
        v = el.e_cos_argument_of_perigee;
        break;
      case ConstraintQuantity::kESinArgPerigee:
        v = el.e_sin_argument_of_perigee;
        break;
      case ConstraintQuantity::kInclination:
        v = el.inclination;
        break;
      case ConstraintQuantity::kNode:
        v = el.longitude_of_ascending_node;
        break;
    }
    g[static_cast<Eigen::Index>(k)] = v;
  }
  return g;
}

TrajectoryProblem::TrajectoryProblem(const mission::Mission& mission, const TargetingSpec& spec,
                                     const environment::WindProfile* wind, FlightModel model,
                                     const sim::FlightOptions& options,
                                     const gnc::AutopilotSchedule* autopilot)
    : mission_(mission),
      spec_(spec),
      wind_(wind),
      model_(model),
      options_(options),
      autopilot_(autopilot) {
  if (model_ == FlightModel::k6Dof && autopilot_ == nullptr) {
    designed_ = sim::DesignAutopilot(mission_, options_);
    autopilot_ = &designed_;
  }
  for (const auto& c : spec_.controls) controls_.push_back({c.name, c.lower, c.upper, c.scale});
  for (const auto& c : spec_.constraints) {
    constraints_.push_back({c.name, c.lower, c.upper, c.tolerance});
  }
}

Eigen::VectorXd TrajectoryProblem::Seed() const {
  const auto x = MissionControlValues(mission_, spec_);
  return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
}

sim::FlightOptions WithControls(const TargetingSpec& spec, const mission::Mission& mission,
                                const Eigen::VectorXd& x, sim::FlightOptions options) {
  mission::Stage0Steering steering = mission.stage0_steering();
  mission::BurnoutAim aim = mission.stage1_burnout_aim();
  double cutoff = mission.park_orbit().cutoff_true_anomaly;
  ApplyControls(spec, std::vector<double>(x.data(), x.data() + x.size()), &steering, &aim, &cutoff);
  options.steering = steering;
  options.stage1_aim = aim;
  options.stage2_cutoff_true_anomaly = cutoff;
  return options;
}

sim::FlightResult TrajectoryProblem::Fly(const Eigen::VectorXd& x) const {
  sim::FlightOptions options = WithControls(spec_, mission_, x, options_);
  // The classical form flies alpha = beta = 0 over load relief in 3-DOF (targeting_spec.h).
  options.ideal_load_relief =
      spec_.form == TargetingForm::kClassical && model_ == FlightModel::k3Dof;
  return model_ == FlightModel::k6Dof ? sim::Fly6Dof(mission_, wind_, options, true, autopilot_)
                                      : sim::Fly3Dof(mission_, wind_, options, true);
}

Evaluation TrajectoryProblem::Evaluate(const Eigen::VectorXd& x) const {
  Evaluation out;
  try {
    const sim::FlightResult flight = Fly(x);
    // A flight that reached stage II but not its cutoff (short of propellant, guidance without
    // a solution) still has an end state: its constraints (the orbit missed) and margin (at
    // most minus the reserve) tell the optimiser where it went, so a line search can step
    // back. A flight that ended earlier cannot be measured.
    bool staged = false;
    for (const auto& e : flight.events) staged = staged || e.name == "stage2_guidance_start";
    if (!flight.completed && !staged) {
      out.ok = false;
      out.message = flight.message;
      return out;
    }
    out.message = flight.message;
    out.objective = flight.margin;
    out.constraints = ConstraintValues(spec_, mission_, flight);
  } catch (const std::exception& e) {
    out.ok = false;
    out.message = e.what();
  }
  return out;
}

}  // namespace titan::targeting
