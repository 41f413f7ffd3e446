#include "server/job_runner.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "common/sim/flight3dof.h"
#include "common/sim/flight6dof.h"
#include "common/targeting/nave_problem.h"
#include "common/targeting/trajectory_problem.h"
#include "server/result_builder.h"
#include "server/stoppable_problem.h"

namespace titan::server {

namespace {

std::string StopMessage(StopReason reason, const std::string& server_id) {
  switch (reason) {
    case StopReason::kCancel:
      return "cancelled while running";
    case StopReason::kDisconnect:
      return "cancelled while running: the requesting client went away (cancel_on_disconnect)";
    case StopReason::kShutdown:
      return "server " + server_id + " stopped while the job ran";
    case StopReason::kNone:
      break;
  }
  return "stopped";
}

}  // namespace

titan::Result RunSimulation(const Job& job, const std::string& server_id) {
  try {
    const bool history = job.history_interval_s > 0.0;
    sim::FlightOptions options;
    if (job.spec != nullptr && job.controls.size() > 0) {
      options = targeting::WithControls(*job.spec, *job.mission, job.controls, options);
    }
    const auto flight =
        job.model == "6dof"
            ? sim::Fly6Dof(*job.mission, job.wind.get(), options, history, job.autopilot.get())
            : sim::Fly3Dof(*job.mission, job.wind.get(), options, history);
    return SimulationResult(job, server_id, flight);
  } catch (const std::exception& e) {
    titan::Result result = AnswerResult(job.request_id, job.client_id, server_id, "FAILED",
                                        std::string("the flight threw: ") + e.what());
    result.model(job.model);
    return result;
  }
}

titan::Result RunOptimisation(
    const Job& job, const std::string& server_id, WorkerPool& pool,
    const std::function<void(const targeting::IterationReport&)>& progress) {
  const auto fail = [&](const std::string& message) {
    titan::Result result =
        AnswerResult(job.request_id, job.client_id, server_id, "FAILED", message);
    result.model(job.model);
    return result;
  };
  if (job.spec == nullptr) return fail("the mission defines no targeting problem");
  try {
    const auto model =
        job.model == "6dof" ? targeting::FlightModel::k6Dof : targeting::FlightModel::k3Dof;
    const targeting::TrajectoryProblem problem(*job.mission, *job.spec, job.wind.get(), model, {},
                                               job.autopilot.get());
    targeting::SolverOptions options;
    options.max_iterations = job.max_iterations;
    options.max_time_s = job.max_time_s;
    options.ftol_rel = job.ftol_rel;
    options.gradients.scheme = job.scheme;
    options.gradients.relative_step = kRelativeStep;
    options.gradients.threads = std::max(1, pool.size());
    options.gradients.parallel_for = [&pool](int count, const std::function<void(int)>& task) {
      pool.ParallelFor(count, task);
    };
    // NAVE: the variational passes on the same pool, central differences (job.scheme) at a
    // point they do not cover.
    const bool nave = job.gradient_method == "nave";
    std::optional<targeting::NaveProblem> nave_problem;
    if (nave) nave_problem.emplace(problem, targeting::NaveOptionsFrom(options.gradients));
    if (nave) options = targeting::WithNaveGradients(std::move(options));
    const StoppableProblem stoppable(
        nave ? static_cast<const targeting::Problem&>(*nave_problem) : problem, *job.stop);
    options.progress = progress;
    const JobStop* stop = job.stop.get();
    options.stop_requested = [stop] { return stop->Requested(); };
    const auto start = std::chrono::steady_clock::now();
    options.clock_s = [start] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    const targeting::SolverSummary summary = targeting::Solve(stoppable, job.controls, options);

    std::string status = OptimisationStatus(summary.termination);
    std::string message = summary.termination_message;
    if (job.stop->Requested()) {
      // A stop ends the solve as kStopped, or as kFailure when it lands inside a Jacobian (the
      // wrapper's failed evaluations): either way the job was stopped.
      std::ostringstream m;
      m << StopMessage(job.stop->Get(), server_id) << " (after iteration " << summary.iterations
        << ", " << summary.evaluations << " trajectories); the result is the best point so far, "
        << (summary.feasible ? "feasible" : "infeasible");
      status = "CANCELLED";
      message = m.str();
    }

    titan::Result result;
    Eigen::VectorXd g;
    const auto n = static_cast<Eigen::Index>(job.spec->controls.size());
    bool flown = false;
    if (summary.x.size() == n) {
      try {
        const sim::FlightResult flight = problem.Fly(summary.x);
        result = SimulationResult(job, server_id, flight);
        flown = true;
        g = targeting::ConstraintValues(*job.spec, *job.mission, flight);
      } catch (const std::exception& e) {
        if (!flown) {
          result = AnswerResult(job.request_id, job.client_id, server_id, status, message);
        }
        message += std::string("; the result point's flight: ") + e.what();
      }
    } else {
      result = AnswerResult(job.request_id, job.client_id, server_id, status, message);
    }
    if (g.size() == 0 && summary.at_x.ok &&
        summary.at_x.constraints.size() ==
            static_cast<Eigen::Index>(job.spec->constraints.size())) {
      g = summary.at_x.constraints;
    }
    result.status(status);
    result.message(message);
    result.model(job.model);
    AddSolutionRows(*job.spec, summary.x, g, &result);
    result.objective(summary.at_x.ok ? summary.at_x.objective : result.margin_kg());
    result.iterations(summary.iterations);
    result.evaluations(summary.evaluations);
    return result;
  } catch (const std::exception& e) {
    return fail(std::string("the optimisation threw: ") + e.what());
  }
}

}  // namespace titan::server
