// titan-client status: lists the servers that announce themselves on the status topic.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "client/client_commands.h"
#include "client/server_directory.h"
#include "service/participant.h"

namespace titan::client {

int RunStatus(const util::CommandLine& cl) {
  const int domain = service::ResolveDomain(cl.GetInt("domain", -1));
  const double timeout_s = cl.GetDouble("timeout", 5.0);
  if (!(timeout_s > 0.0)) throw std::invalid_argument("option --timeout: must be > 0");
  // After the first server answers, keep listening briefly so that every live server is seen.
  const double settle_s = std::min(1.5, timeout_s);

  service::Participant participant(domain, "titan-client status");
  ServerDirectory directory(participant);
  if (!directory.WaitForServers("", timeout_s, settle_s)) {
    std::cerr << "titan-client: no server answered on domain " << domain << " within " << timeout_s
              << " s\n";
    return 3;
  }
  std::printf("%-28s %-8s %7s %6s %7s %9s  %s\n", "server", "version", "workers", "queue",
              "running", "uptime_s", "missions");
  for (const auto& [id, s] : directory.servers()) {
    std::string missions;
    for (const auto& m : s.missions()) missions += (missions.empty() ? "" : ",") + m;
    std::printf("%-28s %-8s %7d %6d %7d %9.1f  %s\n", id.c_str(), s.version().c_str(), s.workers(),
                s.queue_length(), s.running_jobs(), s.uptime_s(), missions.c_str());
  }
  return 0;
}

}  // namespace titan::client
