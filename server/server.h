#pragma once
// The targeting server: DDS intake of requests and cancels, the job queue and its worker
// threads, one pool of threads for the trajectory evaluations of all running jobs, progress and
// results to the requesting client, the status announcement. The request listener only validates
// and enqueues (or answers at once: REJECTED, a repeated request id); simulations and optimisations
// run on the workers. A Cancel, the requesting client going away (cancel_on_disconnect) or Stop
// interrupt a running optimisation. docs/protocol.md describes the protocol.

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/rtps/common/SampleIdentity.h>

#include <atomic>
#include <chrono>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/targeting/solver.h"
#include "server/job_queue.h"
#include "server/mission_catalog.h"
#include "server/server_log.h"
#include "server/worker_pool.h"
#include "service/participant.h"
#include "titan.h"

namespace titan::server {

struct ServerOptions {
  std::string server_id;  //!< announced on the status topic; requests must name it
  std::string version;    //!< announced on the status topic
  int domain = 0;         //!< DDS domain id
  int jobs = 1;           //!< jobs run at the same time (worker threads)
  //! threads for trajectory evaluations, shared by all running jobs: the finite-difference
  //! columns of every optimisation's Jacobians (in this many partitions) run on one pool of
  //! this many threads, each job's own thread helping with its own columns (a simulation and
  //! the line-search flights run on the job's thread); at most jobs + threads threads compute
  //! at once
  int threads = 1;
  double result_lifetime_s = 600.0;  //!< [s] a result instance is unregistered this long after
  //! [s] each job takes at least this long (the worker waits after the flight): a testing aid
  //! that keeps jobs queued long enough to exercise cancel and shutdown
  double min_job_s = 0.0;
};

class Server {
 public:
  Server(ServerOptions options, MissionCatalog missions, Log& log);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  //! Creates the DDS entities, starts the workers and announces readiness (status and log).
  void Start();
  //! Publishes the status once a second and unregisters results older than their lifetime;
  //! call it often (every 100 ms or so).
  void Tick();
  //! Stops intake (later requests are REJECTED), answers the queued jobs CANCELLED, stops the
  //! running optimisations (answered CANCELLED with their best point), lets the running
  //! simulations finish, waits briefly for the results to be acknowledged and disposes the
  //! status. Idempotent.
  void Stop();

 private:
  enum class State { kQueued, kRunning, kFinished };
  struct Record {
    std::string client_id;
    State state = State::kQueued;
    eprosima::fastrtps::rtps::SampleIdentity request_identity;
    std::chrono::steady_clock::time_point accepted{};
    std::chrono::steady_clock::time_point started{};
    std::chrono::steady_clock::time_point finished{};
    std::optional<titan::Result> result;  //!< once finished
    std::shared_ptr<JobStop> stop;        //!< shared with the job (accepted jobs)
    bool simulate_only = true;
    bool cancel_on_disconnect = false;
    eprosima::fastrtps::rtps::GUID_t writer;  //!< the client's request writer
    std::size_t position = 0;                 //!< the queue position last sent in a QUEUED progress
  };

  class RequestListener;
  class CancelListener;

  void OnRequest(const titan::TargetingRequest& request,
                 const eprosima::fastrtps::rtps::SampleIdentity& identity);
  void OnCancel(const titan::Cancel& cancel);
  //! A request writer no longer matches (its client went away): its unfinished requests with
  //! cancel_on_disconnect are cancelled.
  void OnWriterGone(const eprosima::fastrtps::rtps::GUID_t& writer);
  //! Cancels request `id`: a queued job is answered CANCELLED at once; a running optimisation
  //! is asked to stop (it answers CANCELLED); a running simulation finishes. `who` for the log.
  void CancelRequest(const std::string& id, StopReason reason, const std::string& who);
  void Work();
  void Finish(const std::string& request_id, titan::Result result);
  void PublishProgress(const std::string& request_id, const std::string& client_id,
                       const char* state, std::size_t queue_position, long evaluations,
                       double elapsed_s, const eprosima::fastrtps::rtps::SampleIdentity& related,
                       const targeting::IterationReport* iteration = nullptr);
  void PublishResult(const titan::Result& result,
                     const eprosima::fastrtps::rtps::SampleIdentity& related);
  //! Sends QUEUED progress to every waiting job whose position in the run order changed since
  //! its last QUEUED message (the queue moved, a job was cancelled, or another client's job
  //! was queued ahead of it).
  void PublishQueuePositions();
  //! Unregisters the request's progress instance once it is FINISHED (bounded histories).
  void ForgetProgress(const std::string& request_id);
  void PublishStatus();
  double Seconds(std::chrono::steady_clock::time_point from) const;

  ServerOptions options_;
  MissionCatalog missions_;
  Log& log_;
  JobQueue queue_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_status_{};

  std::mutex mutex_;         // records_ and running_
  std::mutex intake_mutex_;  // a job's QUEUED progress goes out before its RUNNING
  // One PublishQueuePositions at a time, so that the last positions sent are the latest order.
  std::mutex positions_mutex_;
  // Serialises writes and unregistrations on the progress and result writers: the key
  // computation of fastddsgen 2.3 types (getKey) uses a buffer inside the shared type object,
  // so two threads writing keyed samples at once race on it (found with ThreadSanitizer).
  std::mutex write_mutex_;
  std::map<std::string, Record> records_;
  int running_ = 0;
  std::atomic<bool> stopping_{false};
  bool started_ = false;
  bool stopped_ = false;

  // Listeners outlive the participant that calls them (members are destroyed in reverse).
  std::unique_ptr<RequestListener> request_listener_;
  std::unique_ptr<CancelListener> cancel_listener_;
  std::unique_ptr<service::Participant> participant_;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* progress_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* result_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* request_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* cancel_reader_ = nullptr;
  titan::ServerStatus status_;
  std::unique_ptr<WorkerPool> pool_;  // from Start; outlives the workers that use it
  std::vector<std::thread> workers_;
};

}  // namespace titan::server
