// titan-client latency: measures the service's overhead over the current transport. Sends
// --count simulate requests one after the other from one participant and prints, per request,
// the round trip (request written to result received), the server's computation (the result's
// run_s), their difference (what the service adds: transport both ways, validation, queueing,
// serialisation) and the time to the first progress message; then the median, mean, 90th
// percentile, minimum and maximum of each. With --optimize the requests are optimisations
// (--max-iterations, default 1; --model, --gradients), and the time to the first iteration's
// progress message (iteration 0, after the seed's flight and Jacobian) is reported too.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "client/client_commands.h"
#include "client/request_builder.h"
#include "client/request_session.h"
#include "client/server_directory.h"
#include "service/participant.h"

namespace titan::client {

namespace {

using Clock = std::chrono::steady_clock;

struct Summary {
  double median, mean, p90, min, max;
};

Summary Summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(n);
  const std::size_t i90 = std::min(n - 1, static_cast<std::size_t>(0.9 * static_cast<double>(n)));
  return {median, mean, v[i90], v.front(), v.back()};
}

}  // namespace

int RunLatency(const util::CommandLine& cl) {
  if (cl.positional().size() != 1) {
    throw std::invalid_argument("latency: unexpected argument '" + cl.positional()[1] + "'");
  }
  const int domain = service::ResolveDomain(cl.GetInt("domain", -1));
  const double timeout_s = cl.GetDouble("timeout", 10.0);
  if (!(timeout_s > 0.0)) throw std::invalid_argument("option --timeout: must be > 0");
  const bool optimize = cl.Has("optimize");
  const long count = cl.GetInt("count", optimize ? 3 : 20);
  if (count < 1 || count > 10000) throw std::invalid_argument("option --count: outside 1..10000");
  const std::string mission = cl.GetString("mission", "titan4");
  const std::string wanted_server = cl.GetString("server", "");

  titan::TargetingRequest request;
  const std::string client_id = NewClientId();
  request.client_id(client_id);
  request.mission(mission);
  request.wind(WindRowsFromFile(cl.GetString("wind", "")));
  titan::RequestOptions options;
  options.model(cl.GetString("model", "6dof"));
  options.simulate_only(!optimize);
  if (optimize) {
    options.gradient_method(cl.GetString("gradients", "central"));
    const long iterations = cl.GetInt("max-iterations", 1);
    if (iterations < 0 || iterations > 1000000) {
      throw std::invalid_argument("option --max-iterations: outside 0..1000000");
    }
    options.max_iterations(static_cast<int32_t>(iterations));
    options.cancel_on_disconnect(true);
  }
  options.history_interval_s(cl.GetDouble("history-interval", 0.0));
  request.options(options);

  const auto start = Clock::now();
  service::Participant participant(domain, "titan-client latency " + client_id);
  ServerDirectory directory(participant);
  if (!directory.WaitForServers(wanted_server, timeout_s, 0.5)) {
    std::cerr << "titan-client: no server answered on domain " << domain << " within " << timeout_s
              << " s\n";
    return 3;
  }
  const auto server = directory.Pick(wanted_server, mission);
  if (!server) return 3;
  request.target_server_id(server->server_id());
  RequestSession session(participant, client_id);
  if (!session.WaitMatched(timeout_s, start)) {
    std::cerr << "titan-client: server " << server->server_id() << " did not connect\n";
    return 3;
  }
  // Let discovery finish on both sides before timing.
  std::this_thread::sleep_for(std::chrono::seconds(1));

  const long warm_up = optimize ? 1 : 3;
  std::vector<double> round_trip, compute, overhead, first_progress, first_iteration;
  long no_progress = 0;  // results that arrived before any progress message
  std::printf("%-8s %12s %12s %12s %12s%s\n", "request", "round_ms", "compute_ms", "overhead_ms",
              "progress_ms", optimize ? "   iteration_ms" : "");
  for (long k = 0; k < warm_up + count; ++k) {
    request.request_id(client_id + "-" + std::to_string(k + 1));
    if (!session.Send(request)) {
      std::cerr << "titan-client: the request could not be written\n";
      return 1;
    }
    std::optional<titan::Result> result;
    const auto sent = Clock::now();
    double iteration_s = -1.0;  // first iteration report (a RUNNING message with evaluations)
    const double limit_s = optimize ? 3600.0 : 60.0;
    while (!result) {
      session.Wait(std::chrono::milliseconds(100));
      result = session.Poll([&iteration_s](const titan::Progress& p, double received) {
        if (iteration_s < 0.0 && p.state() == "RUNNING" && p.evaluations() > 0) {
          iteration_s = received;
        }
      });
      if (!result && std::chrono::duration<double>(Clock::now() - sent).count() > limit_s) {
        std::cerr << "titan-client: no result within " << limit_s << " s\n";
        return 3;
      }
    }
    const bool ok = optimize
                        ? result->status() == "CONVERGED" || result->status() == "NOT_CONVERGED" ||
                              result->status() == "INFEASIBLE"
                        : result->status() == "SIMULATED";
    if (!ok) {
      std::cerr << "titan-client: " << result->status() << ": " << result->message() << "\n";
      return 1;
    }
    if (k < warm_up) continue;
    const auto& t = session.timings();
    round_trip.push_back(1e3 * t.round_trip_s);
    compute.push_back(1e3 * result->run_s());
    overhead.push_back(1e3 * (t.round_trip_s - result->run_s()));
    if (t.first_progress_s >= 0.0) {
      first_progress.push_back(1e3 * t.first_progress_s);
    } else {
      ++no_progress;
    }
    if (iteration_s >= 0.0) first_iteration.push_back(1e3 * iteration_s);
    std::printf("%-8ld %12.3f %12.3f %12.3f %12.3f", k - warm_up + 1, round_trip.back(),
                compute.back(), overhead.back(),
                t.first_progress_s >= 0.0 ? 1e3 * t.first_progress_s : -1.0);
    if (optimize) {
      std::printf(" %14.3f  (%s, %d iterations, %d trajectories)", 1e3 * iteration_s,
                  result->status().c_str(), result->iterations(), result->evaluations());
    }
    std::printf("\n");
  }
  std::printf("\n%-22s %9s %9s %9s %9s %9s\n", "[ms]", "median", "mean", "p90", "min", "max");
  auto row = [](const char* name, const std::vector<double>& v) {
    const Summary s = Summarise(v);
    std::printf("%-22s %9.3f %9.3f %9.3f %9.3f %9.3f\n", name, s.median, s.mean, s.p90, s.min,
                s.max);
  };
  row("round trip", round_trip);
  row("server computation", compute);
  row("service overhead", overhead);
  if (!first_progress.empty()) row("first progress", first_progress);
  if (!first_iteration.empty()) row("first iteration", first_iteration);
  if (no_progress > 0)
    std::printf("%ld result(s) arrived before any progress message\n", no_progress);
  std::printf("\n%ld %s requests (after %ld warm-up) to %s, %s, %zu wind rows\n", count,
              optimize ? "optimize" : "simulate", warm_up, server->server_id().c_str(),
              options.model().c_str(), request.wind().size());
  return 0;
}

}  // namespace titan::client
