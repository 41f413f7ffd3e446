#pragma once
// The live servers, as they announce themselves on titan/server/status, and the choice of the
// server that is to run a request.

#include <chrono>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "service/participant.h"
#include "titan.h"

namespace titan::client {

class ServerDirectory {
 public:
  explicit ServerDirectory(service::Participant& participant);
  ~ServerDirectory();
  ServerDirectory(const ServerDirectory&) = delete;
  ServerDirectory& operator=(const ServerDirectory&) = delete;

  //! Reads the announcements that arrived; a disposed or lost server is dropped. Lost: its
  //! status instance is no longer alive, or its status writer no longer matches this reader
  //! (its participant's lease expired, e.g. the server was killed). The second is watched
  //! because Fast DDS 2.9 does not deliver a NOT_ALIVE sample when a writer's participant is
  //! dropped, so a killed server would otherwise stay listed for ever.
  void Update();
  //! Waits until `server_id` (or, if empty, any server) has announced itself; for any server,
  //! until the servers seen and the matched status writers have not changed for `settle_s` and
  //! every matched writer's server has announced itself, so that every live server is seen.
  //! False if none (or not `server_id`) is seen within `timeout_s`.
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
  //! Collects the status writers that stopped matching (called on a DDS thread).
  class Unmatched : public eprosima::fastdds::dds::DataReaderListener {
   public:
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader* reader,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
    std::vector<eprosima::fastdds::dds::InstanceHandle_t> Take();

   private:
    std::mutex mutex_;
    std::vector<eprosima::fastdds::dds::InstanceHandle_t> gone_;
  };

  std::unique_ptr<Unmatched> unmatched_ = std::make_unique<Unmatched>();  // outlives reader_
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::map<std::string, titan::ServerStatus> servers_;
  //! The status writer of each listed server.
  std::map<std::string, eprosima::fastdds::dds::InstanceHandle_t> writers_;
};

}  // namespace titan::client
