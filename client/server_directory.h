#pragma once
// The live servers, as they announce themselves on titan/server/status, and the choice of the
// server that is to run a request.

#include <chrono>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <map>
#include <optional>
#include <string>

#include "service/participant.h"
#include "titan.h"

namespace titan::client {

class ServerDirectory {
 public:
  explicit ServerDirectory(service::Participant& participant);

  //! Reads the announcements that arrived; a disposed or lost server is dropped.
  void Update();
  //! Waits until `server_id` (or, if empty, any server) has announced itself, then (for any
  //! server) `settle_s` more so that every live server is seen. False on timeout.
  bool WaitForServers(const std::string& server_id, double timeout_s, double settle_s);

  //! The server to send a request to: `server_id` if given (and live), else the least loaded
  //! live server ((queue length + running jobs) / workers, then the name), preferring those
  //! that list `mission`. nullopt if none.
  std::optional<titan::ServerStatus> Pick(const std::string& server_id,
                                          const std::string& mission) const;
  //! True while `server_id` is announced (not disposed, not lost).
  bool IsLive(const std::string& server_id) const { return servers_.count(server_id) != 0; }
  const std::map<std::string, titan::ServerStatus>& servers() const { return servers_; }

 private:
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::map<std::string, titan::ServerStatus> servers_;
};

}  // namespace titan::client
