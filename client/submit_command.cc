// titan-client simulate / optimize: sends one targeting request to the least loaded server (or
// --server), shows its progress (for an optimisation: iteration, margin, violation, time after
// every iteration) and reports its result.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "client/client_commands.h"
#include "client/report_units.h"
#include "client/request_builder.h"
#include "client/request_session.h"
#include "client/result_report.h"
#include "client/server_directory.h"
#include "common/util/json.h"
#include "service/participant.h"

namespace titan::client {

namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_interrupts = 0;  // set by the signal handler only

void OnInterrupt(int /*signal*/) { g_interrupts = g_interrupts + 1; }

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

util::Json ProgressJson(const titan::Progress& p, double received_s) {
  util::Json j = util::Json::Object();
  j["request_id"] = p.request_id();
  j["server_id"] = p.server_id();
  j["state"] = p.state();
  j["queue_position"] = p.queue_position();
  j["iteration"] = p.iteration();
  j["objective"] = p.objective();
  j["max_constraint_violation"] = p.max_constraint_violation();
  j["step_norm"] = p.step_norm();
  j["evaluations"] = p.evaluations();
  j["elapsed_s"] = p.elapsed_s();
  j["received_s"] = received_s;
  return j;
}

std::string ProgressLine(const titan::Progress& p, bool optimize) {
  char line[256];
  if (p.state() == "QUEUED") {
    std::snprintf(line, sizeof(line), "%s on %s: QUEUED, position %d, %.1f s",
                  p.request_id().c_str(), p.server_id().c_str(), p.queue_position(), p.elapsed_s());
  } else if (optimize && p.state() == "RUNNING" && p.evaluations() > 0) {
    // An iteration report: the objective is the stage II propellant margin [kg].
    std::snprintf(line, sizeof(line),
                  "%s on %s: iteration %d, margin %.1f lb, max violation %.3g, step %.3g, %d "
                  "evaluations, %.1f s",
                  p.request_id().c_str(), p.server_id().c_str(), p.iteration(), p.objective() / kLb,
                  p.max_constraint_violation(), p.step_norm(), p.evaluations(), p.elapsed_s());
  } else {
    std::snprintf(line, sizeof(line), "%s on %s: %s, %d evaluation(s), %.1f s",
                  p.request_id().c_str(), p.server_id().c_str(), p.state().c_str(), p.evaluations(),
                  p.elapsed_s());
  }
  return line;
}

}  // namespace

int RunSubmit(const util::CommandLine& cl, bool optimize) {
  const char* command = optimize ? "optimize" : "simulate";
  if (cl.positional().size() != 1) {
    throw std::invalid_argument(std::string(command) + ": unexpected argument '" +
                                cl.positional()[1] + "'");
  }
  const int domain = service::ResolveDomain(cl.GetInt("domain", -1));
  const double timeout_s = cl.GetDouble("timeout", 10.0);
  if (!(timeout_s > 0.0)) throw std::invalid_argument("option --timeout: must be > 0");
  const double wait_s = cl.GetDouble("wait", 0.0);
  if (!(wait_s >= 0.0)) throw std::invalid_argument("option --wait: must be >= 0");
  const std::string mission = cl.GetString("mission", "titan4");
  const std::string wanted_server = cl.GetString("server", "");
  const std::string out_file = cl.GetString("out", "");
  const std::string history_csv = cl.GetString("history-csv", "");
  if (!history_csv.empty() && !(cl.GetDouble("history-interval", 0.0) > 0.0)) {
    throw std::invalid_argument("option --history-csv needs --history-interval S (S > 0)");
  }
  const bool json = cl.Has("json");

  titan::TargetingRequest request;
  const std::string client_id = cl.GetString("client-id", NewClientId());
  if (client_id.empty()) throw std::invalid_argument("option --client-id: must not be empty");
  request.client_id(client_id);
  request.request_id(cl.GetString("request-id", client_id + "-1"));
  if (request.request_id().empty()) {
    throw std::invalid_argument("option --request-id: must not be empty");
  }
  request.mission(mission);
  request.wind(WindRowsFromFile(cl.GetString("wind", "")));
  request.seeds(SeedsFromArgument(cl.GetString("seeds", "")));
  titan::RequestOptions options;
  options.model(cl.GetString("model", "6dof"));
  // Empty: the server's default (nave where the problem has a variational pass).
  options.gradient_method(optimize ? cl.GetString("gradients", "") : "");
  options.simulate_only(!optimize);
  const long max_iterations = cl.GetInt("max-iterations", 0);
  if (max_iterations < 0 || max_iterations > 1000000) {
    throw std::invalid_argument("option --max-iterations: outside 0..1000000");
  }
  options.max_iterations(static_cast<int32_t>(max_iterations));
  options.max_time_s(cl.GetDouble("max-time", 0.0));
  options.tolerance(cl.GetDouble("tolerance", 0.0));
  options.history_interval_s(cl.GetDouble("history-interval", 0.0));
  if (!(options.history_interval_s() >= 0.0)) {
    throw std::invalid_argument("option --history-interval: must be >= 0");
  }
  // An optimisation runs for minutes: when this client goes away (killed, or a second
  // interrupt) the server stops it. A simulation takes milliseconds and just finishes.
  options.cancel_on_disconnect(optimize);
  request.options(options);

  const auto start = Clock::now();
  service::Participant participant(domain, "titan-client " + client_id);
  ServerDirectory directory(participant);
  if (!directory.WaitForServers(wanted_server, timeout_s, 0.5)) {
    std::cerr << "titan-client: " << (wanted_server.empty() ? "no server" : wanted_server)
              << " answered on domain " << domain << " within " << timeout_s << " s\n";
    return 3;
  }
  const auto server = directory.Pick(wanted_server, mission);
  if (!server) {
    std::cerr << "titan-client: no server to send to\n";
    return 3;
  }
  const std::string server_id = server->server_id();
  request.target_server_id(server_id);

  RequestSession session(participant, client_id);
  if (!session.WaitMatched(timeout_s, start)) {
    std::cerr << "titan-client: server " << server_id << " did not connect within " << timeout_s
              << " s\n";
    return 3;
  }

  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (!session.Send(request)) {
    std::cerr << "titan-client: the request could not be written\n";
    return 1;
  }
  if (tty) std::fprintf(stderr, "%s sent to %s", request.request_id().c_str(), server_id.c_str());
  const auto sent = Clock::now();
  std::string last_line;  // the terminal line, redrawn with the time waited
  auto show = [tty, optimize, &last_line](const titan::Progress& progress, double received) {
    if (tty) {
      last_line = ProgressLine(progress, optimize);
      std::fprintf(stderr, "\r\033[K%s", last_line.c_str());
    } else {
      std::fprintf(stderr, "%s\n", ProgressJson(progress, received).Dump(0).c_str());
    }
    std::fflush(stderr);
  };

  bool cancel_sent = false;
  std::optional<titan::Result> result;
  for (;;) {
    session.Wait(std::chrono::milliseconds(100));
    result = session.Poll(show);
    if (result) break;
    if (tty && !last_line.empty()) {
      std::fprintf(stderr, "\r\033[K%s (waited %.1f s)", last_line.c_str(), Since(sent));
      std::fflush(stderr);
    }
    directory.Update();
    if (!directory.IsLive(server_id)) {
      if (tty) std::fprintf(stderr, "\n");
      std::cerr << "titan-client: server " << server_id << " went away before answering\n";
      return 3;
    }
    if (g_interrupts > 0 && !cancel_sent) {
      session.Cancel();
      cancel_sent = true;
      std::fprintf(stderr, "%scancel of %s sent (%s; interrupt again to stop waiting)\n",
                   tty ? "\n" : "", request.request_id().c_str(),
                   optimize ? "a running optimisation stops at its next trajectory"
                            : "a running simulation finishes");
    }
    if (g_interrupts > 1) return 4;
    if (wait_s > 0.0 && Since(sent) >= wait_s) {
      if (tty) std::fprintf(stderr, "\n");
      std::cerr << "titan-client: no result from " << server_id << " within " << wait_s << " s\n";
      return 3;
    }
  }
  if (tty) std::fprintf(stderr, "\n");

  const util::Json j = ResultJson(*result, session.timings());
  if (!out_file.empty()) j.WriteFile(out_file);
  if (!history_csv.empty()) WriteHistoryCsv(*result, history_csv);
  if (json) {
    std::cout << j.Dump() << "\n";
  } else {
    PrintReport(*result, stdout);
    std::fflush(stdout);
  }
  const int code = ExitCodeOf(result->status());
  if (result->status() == "REJECTED") {
    std::cerr << "titan-client: rejected by " << server_id << ": " << result->message() << "\n";
  } else if (code != 0) {
    std::cerr << "titan-client: " << result->status() << ": " << result->message() << "\n";
  }
  return code;
}

}  // namespace titan::client
