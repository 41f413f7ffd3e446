#include "client/server_directory.h"

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <thread>
#include <tuple>
#include <vector>

#include "service/qos.h"
#include "service/topics.h"
#include "titanPubSubTypes.h"

namespace titan::client {

namespace dds = eprosima::fastdds::dds;

ServerDirectory::ServerDirectory(service::Participant& participant) {
  auto* topic = participant.Topic(service::kStatusTopic,
                                  dds::TypeSupport(new titan::ServerStatusPubSubType()));
  reader_ = participant.Reader(topic, service::StatusReaderQos(), unmatched_.get());
}

ServerDirectory::~ServerDirectory() {
  // The participant (and the reader) may outlive this directory: no more callbacks here.
  reader_->set_listener(nullptr);
}

void ServerDirectory::Update() {
  titan::ServerStatus sample;
  dds::SampleInfo info;
  while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data && info.instance_state == dds::ALIVE_INSTANCE_STATE) {
      servers_[sample.server_id()] = sample;
      writers_[sample.server_id()] = info.publication_handle;
      continue;
    }
    if (info.instance_state != dds::ALIVE_INSTANCE_STATE) {
      // The key of a disposed or lost instance.
      titan::ServerStatus key;
      if (reader_->get_key_value(&key, info.instance_handle) == ReturnCode_t::RETCODE_OK) {
        servers_.erase(key.server_id());
        writers_.erase(key.server_id());
      }
    }
  }
  // A server whose status writer stopped matching is gone (no sample says so).
  for (const auto& handle : unmatched_->Take()) {
    for (auto it = writers_.begin(); it != writers_.end();) {
      if (it->second == handle) {
        servers_.erase(it->first);
        it = writers_.erase(it);
      } else {
        ++it;
      }
    }
  }
}

void ServerDirectory::Unmatched::on_subscription_matched(
    dds::DataReader* /*reader*/, const dds::SubscriptionMatchedStatus& info) {
  if (info.current_count_change >= 0) return;
  const std::lock_guard lock(mutex_);
  gone_.push_back(info.last_publication_handle);
}

std::vector<dds::InstanceHandle_t> ServerDirectory::Unmatched::Take() {
  const std::lock_guard lock(mutex_);
  std::vector<dds::InstanceHandle_t> gone;
  gone.swap(gone_);
  return gone;
}

bool ServerDirectory::WaitForServers(const std::string& server_id, double timeout_s,
                                     double settle_s) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  // For any server: settled once the set of servers and the number of matched status writers
  // have not changed for settle_s, and every matched writer's server has announced itself (a
  // server discovered a moment later than another is still seen).
  auto last_change = start;
  std::size_t seen = 0;
  int matched = 0;
  for (;;) {
    Update();
    const auto now = Clock::now();
    dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    if (servers_.size() != seen || status.current_count != matched) {
      seen = servers_.size();
      matched = status.current_count;
      last_change = now;
    }
    if (!server_id.empty()) {
      if (IsLive(server_id)) return true;
    } else if (!servers_.empty() && static_cast<std::size_t>(matched) <= servers_.size() &&
               std::chrono::duration<double>(now - last_change).count() >= settle_s) {
      return true;
    }
    if (std::chrono::duration<double>(now - start).count() >= timeout_s) {
      return server_id.empty() ? !servers_.empty() : IsLive(server_id);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::optional<titan::ServerStatus> ServerDirectory::Pick(const std::string& server_id,
                                                         const std::string& mission) const {
  if (!server_id.empty()) {
    const auto it = servers_.find(server_id);
    if (it == servers_.end()) return std::nullopt;
    return it->second;
  }
  const titan::ServerStatus* best = nullptr;
  auto rank = [&mission](const titan::ServerStatus& s) {
    bool has_mission = false;
    for (const auto& m : s.missions()) has_mission = has_mission || m == mission;
    const double load = static_cast<double>(s.queue_length() + s.running_jobs()) /
                        static_cast<double>(std::max(1, s.workers()));
    return std::make_tuple(has_mission ? 0 : 1, load, s.server_id());
  };
  for (const auto& [id, s] : servers_) {
    if (best == nullptr || rank(s) < rank(*best)) best = &s;
  }
  if (best == nullptr) return std::nullopt;
  return *best;
}

}  // namespace titan::client
