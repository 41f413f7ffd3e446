// titan-server: the long-running targeting server. Loads every mission under --missions at
// start-up, announces itself on the status topic once a second, accepts targeting requests,
// runs them on --jobs worker threads and answers each requesting client with progress and one
// result (docs/protocol.md). Stops cleanly on SIGINT or SIGTERM.
// Exit codes: 0 stopped cleanly, 2 bad options or a mission that does not load, 1 other errors.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "common/util/command_line.h"
#include "common/util/data_paths.h"
#include "server/mission_catalog.h"
#include "server/server.h"
#include "server/server_log.h"
#include "service/participant.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;  // set by the signal handler only

void OnSignal(int /*signal*/) { g_stop = 1; }

constexpr const char* kUsage =
    "Usage: titan-server [OPTIONS]\n"
    "\n"
    "Long-running trajectory targeting server over DDS: loads the missions once, accepts\n"
    "targeting requests (mission, wind profile, control seeds, options) on\n"
    "titan/targeting/request, runs them on worker threads (--jobs at a time, round robin\n"
    "over the clients) and sends each requesting client its progress and one result: simulations "
    "(6dof\n"
    "or 3dof) and optimisations of the stage II propellant margin over the mission's\n"
    "targeting controls (SQP, finite differences on one pool of --threads threads shared by\n"
    "all running jobs, progress after every iteration; a Cancel stops a running\n"
    "optimisation).\n"
    "DDS settings come from FASTRTPS_DEFAULT_PROFILES_FILE (deploy/dds/loopback.xml keeps all\n"
    "traffic on this machine). On SIGINT or SIGTERM it stops taking requests, answers the\n"
    "queued ones CANCELLED, stops the running optimisations (CANCELLED with their best\n"
    "point), lets the running simulations finish and exits 0.\n"
    "Exit codes: 0 stopped cleanly, 1 runtime error, 2 bad options or a mission that does\n"
    "not load.\n"
    "\n"
    "Options:\n";

std::string DefaultServerId() {
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return std::string(host[0] != '\0' ? host : "titan") + "-" + std::to_string(getpid());
}

long InRange(long value, long lo, long hi, const char* option) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string("option --") + option + ": " + std::to_string(value) +
                                " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  titan::server::ServerOptions options;
  std::string missions_dir;
  titan::server::LogLevel level = titan::server::LogLevel::kInfo;
  double run_for_s = 0.0;
  try {
    const titan::util::CommandLine cl(
        argc, argv, 1,
        {{"missions", true, "directory whose sub-directories are missions (default: bundled)",
          "DIR"},
         {"domain", true, "DDS domain id, 0..232 (default: $TITAN_DDS_DOMAIN or 0)", "ID"},
         {"jobs", true, "jobs run at the same time, one worker thread each (default: 1)", "N"},
         {"threads", true, "threads for trajectory evaluations, shared by all jobs (default: 1)",
          "N"},
         {"server-id", true, "name announced on the status topic (default: host-pid)", "NAME"},
         {"result-lifetime", true, "seconds a result stays available (default: 600)", "S"},
         {"log-level", true, "error, warn, info or debug (default: info)", "LEVEL"},
         {"min-job-time", true, "hold each job at least S seconds (a testing aid; default: 0)",
          "S"},
         {"run-for", true, "stop after this many seconds (default: run until signalled)", "S"},
         {"help", false, "show this help", ""},
         {"version", false, "print the version", ""}});
    if (cl.Has("help")) {
      std::cout << kUsage << cl.OptionsHelp();
      return 0;
    }
    if (cl.Has("version")) {
      std::cout << "titan-server " << TITAN_VERSION << "\n";
      return 0;
    }
    if (!cl.positional().empty()) {
      throw std::invalid_argument("unexpected argument '" + cl.positional().front() + "'");
    }
    options.domain = titan::service::ResolveDomain(cl.GetInt("domain", -1));
    options.jobs = static_cast<int>(InRange(cl.GetInt("jobs", 1), 1, 256, "jobs"));
    options.threads = static_cast<int>(InRange(cl.GetInt("threads", 1), 1, 256, "threads"));
    options.result_lifetime_s = cl.GetDouble("result-lifetime", 600.0);
    if (!(options.result_lifetime_s > 0.0)) {
      throw std::invalid_argument("option --result-lifetime: must be > 0");
    }
    options.min_job_s = cl.GetDouble("min-job-time", 0.0);
    if (!(options.min_job_s >= 0.0)) {
      throw std::invalid_argument("option --min-job-time: must be >= 0");
    }
    run_for_s = cl.GetDouble("run-for", 0.0);
    if (!(run_for_s >= 0.0)) throw std::invalid_argument("option --run-for: must be >= 0");
    level = titan::server::ParseLogLevel(cl.GetString("log-level", "info"));
    options.server_id = cl.GetString("server-id", DefaultServerId());
    if (options.server_id.empty()) {
      throw std::invalid_argument("option --server-id: must not be empty");
    }
    options.version = TITAN_VERSION;
    missions_dir = cl.Has("missions")
                       ? cl.GetString("missions", "")
                       : titan::util::ResolveDataDir("", TITAN_DATA_DIR) + "/missions";
  } catch (const std::exception& e) {
    std::cerr << "titan-server: error: " << e.what() << "\n";
    return 2;
  }

  titan::server::Log log(level, std::cerr);
  titan::server::MissionCatalog missions;
  try {
    missions = titan::server::MissionCatalog::Load(missions_dir);
  } catch (const std::exception& e) {
    log.Error(std::string("titan-server: cannot load the missions: ") + e.what());
    return 2;
  }

  try {
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    titan::server::Server server(options, std::move(missions), log);
    server.Start();
    const auto start = std::chrono::steady_clock::now();
    while (g_stop == 0) {
      if (run_for_s > 0.0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
              run_for_s) {
        break;
      }
      server.Tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    server.Stop();
    return 0;
  } catch (const std::exception& e) {
    log.Error(std::string("titan-server: ") + e.what());
    return 1;
  }
}
