#pragma once
// One accepted targeting request, validated and ready to run.

#include <Eigen/Dense>
#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "common/environment/wind_profile.h"
#include "common/gnc/autopilot.h"
#include "common/mission/mission.h"
#include "common/targeting/finite_differences.h"
#include "common/targeting/targeting_spec.h"

namespace titan::server {

//! Why a running job is asked to stop (JobStop::reason).
enum class StopReason : int {
  kNone = 0,
  kCancel = 1,      //!< a Cancel for the request
  kDisconnect = 2,  //!< the requesting client went away (cancel_on_disconnect)
  kShutdown = 3,    //!< the server is stopping
};

//! Shared between the server (which asks) and the worker running the job (which polls): the
//! first reason set wins.
struct JobStop {
  std::atomic<int> reason{0};
  //! Sets the reason unless one is set already; true if this call set it.
  bool Request(StopReason why) {
    int expected = 0;
    return reason.compare_exchange_strong(expected, static_cast<int>(why));
  }
  StopReason Get() const { return static_cast<StopReason>(reason.load()); }
  bool Requested() const { return reason.load() != 0; }
};

//! Defaults of the optimiser options a request leaves at 0 (docs/protocol.md).
inline constexpr int kDefaultMaxIterations = 50;
inline constexpr double kDefaultTolerance = 1e-8;  //!< SolverOptions::ftol_rel
inline constexpr double kRelativeStep = 1e-6;      //!< finite-difference step / control scale

struct Job {
  std::string request_id{};
  std::string client_id{};
  std::string mission_name{};
  std::shared_ptr<const mission::Mission> mission{};
  std::shared_ptr<const environment::WindProfile> wind{};
  std::string model{};                                        //!< "6dof" or "3dof"
  std::shared_ptr<const gnc::AutopilotSchedule> autopilot{};  //!< the mission's (6-DOF)
  bool simulate_only = true;                                  //!< false: optimise
  double history_interval_s = 0.0;                            //!< [s] 0: no time history
  std::chrono::steady_clock::time_point accepted{};           //!< when the server accepted it
  //! The mission's targeting problem (null for a mission without one: simulations only).
  std::shared_ptr<const targeting::TargetingSpec> spec{};
  //! The controls to fly (simulation) or to start from (optimisation) [SI, spec order]: the
  //! mission's with the request's seeds applied; empty when the request has no seeds and is a
  //! simulation (the mission's own steering is flown).
  Eigen::VectorXd controls{};
  //! Optimiser options, resolved (0 in the request: the defaults above).
  targeting::FiniteDifferenceOptions::Scheme scheme = targeting::FiniteDifferenceOptions::kCentral;
  std::string gradient_method = "central";  //!< as reported: "central", "forward" or "nave"
  int max_iterations = kDefaultMaxIterations;
  double max_time_s = 0.0;  //!< [s] 0: no limit
  double ftol_rel = kDefaultTolerance;
  bool cancel_on_disconnect = false;
  //! Set by the server to stop the job while it runs (created when the job is accepted).
  std::shared_ptr<JobStop> stop = std::make_shared<JobStop>();
};

}  // namespace titan::server
