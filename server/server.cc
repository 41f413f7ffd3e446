#include "server/server.h"

#include <fastdds/rtps/common/WriteParams.h>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "server/job_runner.h"
#include "server/request_validation.h"
#include "server/result_builder.h"
#include "service/client_filter.h"
#include "service/qos.h"
#include "service/topics.h"
#include "titanPubSubTypes.h"

namespace titan::server {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SampleIdentity;
using Clock = std::chrono::steady_clock;

class Server::RequestListener : public dds::DataReaderListener {
 public:
  explicit RequestListener(Server& server) : server_(server) {}
  void on_data_available(dds::DataReader* reader) override {
    titan::TargetingRequest request;
    dds::SampleInfo info;
    while (reader->take_next_sample(&request, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) server_.OnRequest(request, info.sample_identity);
    }
  }
  void on_subscription_matched(dds::DataReader* /*reader*/,
                               const dds::SubscriptionMatchedStatus& info) override {
    if (info.current_count_change < 0) {
      server_.OnWriterGone(eprosima::fastrtps::rtps::iHandle2GUID(info.last_publication_handle));
    }
  }

 private:
  Server& server_;
};

class Server::CancelListener : public dds::DataReaderListener {
 public:
  explicit CancelListener(Server& server) : server_(server) {}
  void on_data_available(dds::DataReader* reader) override {
    titan::Cancel cancel;
    dds::SampleInfo info;
    while (reader->take_next_sample(&cancel, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) server_.OnCancel(cancel);
    }
  }

 private:
  Server& server_;
};

Server::Server(ServerOptions options, MissionCatalog missions, Log& log)
    : options_(std::move(options)), missions_(std::move(missions)), log_(log) {
  if (options_.server_id.empty()) throw std::invalid_argument("server id: must not be empty");
  if (options_.jobs < 1) throw std::invalid_argument("jobs: must be at least 1");
  if (options_.threads < 1) throw std::invalid_argument("threads: must be at least 1");
  if (!(options_.result_lifetime_s > 0.0)) {
    throw std::invalid_argument("result lifetime: must be > 0 s");
  }
  if (missions_.empty()) throw std::invalid_argument("missions: none loaded");
}

Server::~Server() {
  try {
    Stop();
  } catch (const std::exception& e) {
    log_.Error(std::string("while stopping: ") + e.what());
  }
}

double Server::Seconds(Clock::time_point from) const {
  return std::chrono::duration<double>(Clock::now() - from).count();
}

void Server::Start() {
  if (started_) return;
  started_ = true;
  start_ = Clock::now();
  participant_ =
      std::make_unique<service::Participant>(options_.domain, "titan-server " + options_.server_id);
  auto* p = participant_.get();
  service::RegisterClientIdFilter(p->get());
  auto* status_topic =
      p->Topic(service::kStatusTopic, dds::TypeSupport(new titan::ServerStatusPubSubType()));
  auto* request_topic =
      p->Topic(service::kRequestTopic, dds::TypeSupport(new titan::TargetingRequestPubSubType()));
  auto* cancel_topic =
      p->Topic(service::kCancelTopic, dds::TypeSupport(new titan::CancelPubSubType()));
  auto* progress_topic =
      p->Topic(service::kProgressTopic, dds::TypeSupport(new titan::ProgressPubSubType()));
  auto* result_topic =
      p->Topic(service::kResultTopic, dds::TypeSupport(new titan::ResultPubSubType()));
  status_writer_ = p->Writer(status_topic, service::StatusWriterQos());
  progress_writer_ = p->Writer(progress_topic, service::ProgressWriterQos());
  result_writer_ = p->Writer(result_topic, service::ResultWriterQos());

  pool_ = std::make_unique<WorkerPool>(options_.threads);
  for (int i = 0; i < options_.jobs; ++i) workers_.emplace_back([this] { Work(); });

  request_listener_ = std::make_unique<RequestListener>(*this);
  cancel_listener_ = std::make_unique<CancelListener>(*this);
  request_reader_ = p->Reader(request_topic, service::RequestReaderQos(), request_listener_.get());
  cancel_reader_ = p->Reader(cancel_topic, service::CancelReaderQos(), cancel_listener_.get());

  status_.server_id(options_.server_id);
  status_.version(options_.version);
  status_.missions(missions_.Names());
  status_.workers(options_.jobs);
  PublishStatus();
  std::string names;
  for (const auto& name : missions_.Names()) names += (names.empty() ? "" : ", ") + name;
  std::ostringstream ready;
  ready << "titan-server " << options_.server_id << " ready on domain " << options_.domain
        << ": missions " << names << "; " << options_.jobs << " job(s) at a time, "
        << options_.threads
        << " thread(s) for trajectory evaluations shared by the jobs; results kept "
        << options_.result_lifetime_s << " s";
  log_.Info(ready.str());
  for (const auto& name : missions_.Names()) {
    if (missions_.Targeting(name) == nullptr) {
      log_.Warn("mission " + name + ": simulations only, optimisation requests are rejected: " +
                missions_.TargetingError(name));
    }
  }
}

void Server::PublishStatus() {
  {
    const std::lock_guard lock(mutex_);
    status_.running_jobs(running_);
  }
  status_.queue_length(static_cast<int32_t>(queue_.size()));
  status_.uptime_s(Seconds(start_));
  status_writer_->write(&status_);
  last_status_ = Clock::now();
}

void Server::Tick() {
  if (!started_ || stopped_) return;
  if (Seconds(last_status_) >= 1.0) PublishStatus();
  std::vector<std::string> expired;
  {
    const std::lock_guard lock(mutex_);
    for (auto it = records_.begin(); it != records_.end();) {
      const Record& r = it->second;
      if (r.state == State::kFinished &&
          std::chrono::duration<double>(Clock::now() - r.finished).count() >=
              options_.result_lifetime_s) {
        expired.push_back(it->first);
        it = records_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const auto& id : expired) {
    titan::Result key;
    key.request_id(id);
    {
      const std::lock_guard write(write_mutex_);
      result_writer_->unregister_instance(&key, dds::HANDLE_NIL);
    }
    log_.Debug("request " + id + ": result lifetime over, instance unregistered");
  }
}

void Server::PublishProgress(const std::string& request_id, const std::string& client_id,
                             const char* state, std::size_t queue_position, long evaluations,
                             double elapsed_s, const SampleIdentity& related,
                             const targeting::IterationReport* iteration) {
  titan::Progress p;
  p.request_id(request_id);
  p.client_id(client_id);
  p.server_id(options_.server_id);
  p.state(state);
  p.queue_position(static_cast<int32_t>(queue_position));
  p.evaluations(static_cast<int32_t>(evaluations));
  p.elapsed_s(elapsed_s);
  if (iteration != nullptr) {
    p.iteration(iteration->iteration);
    p.objective(iteration->objective);
    p.max_constraint_violation(iteration->max_violation);
    p.step_norm(iteration->step_norm);
  }
  eprosima::fastrtps::rtps::WriteParams wp;
  wp.related_sample_identity(related);
  const std::lock_guard write(write_mutex_);
  if (!progress_writer_->write(&p, wp)) {
    log_.Warn("request " + request_id + ": progress " + state + " could not be written");
  }
}

void Server::PublishResult(const titan::Result& result, const SampleIdentity& related) {
  eprosima::fastrtps::rtps::WriteParams wp;
  wp.related_sample_identity(related);
  const std::lock_guard write(write_mutex_);
  if (!result_writer_->write(const_cast<titan::Result*>(&result), wp)) {
    log_.Error("request " + result.request_id() + ": result could not be written");
  }
}

void Server::OnRequest(const titan::TargetingRequest& request, const SampleIdentity& identity) {
  const std::string& id = request.request_id();
  if (!request.target_server_id().empty() && request.target_server_id() != options_.server_id) {
    log_.Debug("request " + id + ": for server " + request.target_server_id() + ", ignored");
    return;
  }
  // A repeated request id: answered from the existing job, never run twice.
  {
    std::unique_lock lock(mutex_);
    if (const auto it = records_.find(id); it != records_.end()) {
      Record& r = it->second;
      if (r.client_id != request.client_id()) {
        lock.unlock();
        log_.Warn("request " + id + ": id already used by client " + r.client_id +
                  "; ignored from client " + request.client_id());
        return;
      }
      r.request_identity = identity;
      r.writer = identity.writer_guid();
      const State state = r.state;
      const std::optional<titan::Result> result = r.result;
      const double elapsed = std::chrono::duration<double>(Clock::now() - r.accepted).count();
      lock.unlock();
      log_.Info("request " + id + ": repeated by client " + request.client_id() +
                ", answered from the existing job");
      if (state == State::kQueued) {
        PublishProgress(id, request.client_id(), "QUEUED", queue_.Position(id), 0, elapsed,
                        identity);
      } else if (state == State::kRunning) {
        PublishProgress(id, request.client_id(), "RUNNING", 0, 0, elapsed, identity);
      } else {
        PublishProgress(id, request.client_id(), "FINISHED", 0, result->evaluations(), elapsed,
                        identity);
        PublishResult(*result, identity);
        ForgetProgress(id);
      }
      return;
    }
  }

  auto reject = [&](const std::string& message) {
    titan::Result result =
        AnswerResult(id, request.client_id(), options_.server_id, "REJECTED", message);
    result.model(request.options().model());
    {
      const std::lock_guard lock(mutex_);
      Record& r = records_[id];
      r.client_id = request.client_id();
      r.state = State::kFinished;
      r.accepted = r.started = r.finished = Clock::now();
      r.request_identity = identity;
      r.result = result;
    }
    log_.Info("request " + id + " from " + request.client_id() + ": REJECTED: " + message);
    PublishProgress(id, request.client_id(), "FINISHED", 0, 0, 0.0, identity);
    PublishResult(result, identity);
    ForgetProgress(id);
  };
  if (id.empty()) {
    log_.Warn("request without request_id from client " + request.client_id() + ", ignored");
    return;
  }
  if (stopping_) {
    reject("server " + options_.server_id + " is shutting down");
    return;
  }
  Job job;
  try {
    job = ValidateRequest(request, missions_, options_.server_id);
  } catch (const std::invalid_argument& e) {
    reject(e.what());
    return;
  }
  job.accepted = Clock::now();
  const std::string client = job.client_id;
  {
    const std::lock_guard lock(mutex_);
    Record& r = records_[id];
    r.client_id = client;
    r.state = State::kQueued;
    r.accepted = job.accepted;
    r.request_identity = identity;
    r.stop = job.stop;
    r.simulate_only = job.simulate_only;
    r.cancel_on_disconnect = job.cancel_on_disconnect;
    r.writer = identity.writer_guid();
  }
  std::size_t position = 0;
  {
    // The worker that pops this job waits for this lock, so QUEUED goes out before RUNNING.
    const std::lock_guard intake(intake_mutex_);
    try {
      position = queue_.Push(std::move(job));
    } catch (const std::logic_error&) {
      position = 0;
    }
    if (position > 0) {
      {
        const std::lock_guard lock(mutex_);
        records_[id].position = position;
      }
      PublishProgress(id, client, "QUEUED", position, 0, 0.0, identity);
      log_.Info("request " + id + " from " + client + ": queued at position " +
                std::to_string(position) + " (" +
                (request.options().simulate_only() ? "simulate" : "optimize") + ", " +
                request.mission() + ", " + request.options().model() + ", " +
                std::to_string(request.wind().size()) + " wind rows, " +
                std::to_string(request.seeds().size()) + " seeds)");
    }
  }
  if (position == 0) {
    {
      const std::lock_guard lock(mutex_);
      records_.erase(id);
    }
    reject("server " + options_.server_id + " is shutting down");
    return;
  }
  // Queued ahead of other clients' jobs (fair share): their positions moved back.
  PublishQueuePositions();
}

void Server::OnCancel(const titan::Cancel& cancel) {
  CancelRequest(cancel.request_id(), StopReason::kCancel, "cancel from " + cancel.client_id());
}

void Server::OnWriterGone(const eprosima::fastrtps::rtps::GUID_t& writer) {
  std::vector<std::string> ids;
  {
    const std::lock_guard lock(mutex_);
    for (const auto& [id, r] : records_) {
      if (r.state != State::kFinished && r.cancel_on_disconnect && r.writer == writer) {
        ids.push_back(id);
      }
    }
  }
  for (const auto& id : ids) {
    CancelRequest(id, StopReason::kDisconnect, "its client went away");
  }
}

void Server::CancelRequest(const std::string& id, StopReason reason, const std::string& who) {
  std::optional<Job> job = queue_.Remove(id);
  if (!job) {
    std::string where = "unknown here";
    {
      const std::lock_guard lock(mutex_);
      if (const auto it = records_.find(id); it != records_.end()) {
        const Record& r = it->second;
        if (r.state == State::kFinished) {
          where = "already finished";
        } else if (r.simulate_only || r.stop == nullptr) {
          where = "running; a running simulation is not interrupted, it finishes";
        } else {
          // Also a job that a worker has just taken (its record not yet RUNNING): the worker's
          // optimisation sees the request at its first evaluation.
          where = r.stop->Request(reason) ? "running; the optimisation stops"
                                          : "running; already asked to stop";
        }
      }
    }
    log_.Info("cancel of request " + id + " (" + who + "): " + where);
    return;
  }
  const std::string message = reason == StopReason::kDisconnect
                                  ? "cancelled while queued: the requesting client went away"
                                  : "cancelled while queued";
  log_.Info("request " + id + ": " + message + " (" + who + ")");
  titan::Result result = AnswerResult(id, job->client_id, options_.server_id, "CANCELLED", message);
  result.model(job->model);
  result.queue_s(Seconds(job->accepted));
  Finish(id, std::move(result));
  PublishQueuePositions();
}

void Server::Finish(const std::string& request_id, titan::Result result) {
  SampleIdentity related;
  double elapsed = 0.0;
  {
    const std::lock_guard lock(mutex_);
    Record& r = records_[request_id];
    if (r.state == State::kRunning) --running_;
    r.state = State::kFinished;
    r.finished = Clock::now();
    r.result = result;
    related = r.request_identity;
    elapsed = std::chrono::duration<double>(r.finished - r.accepted).count();
  }
  PublishProgress(request_id, result.client_id(), "FINISHED", 0, result.evaluations(), elapsed,
                  related);
  PublishResult(result, related);
  ForgetProgress(request_id);
}

void Server::ForgetProgress(const std::string& request_id) {
  titan::Progress key;
  key.request_id(request_id);
  const std::lock_guard write(write_mutex_);
  progress_writer_->unregister_instance(&key, dds::HANDLE_NIL);
}

void Server::PublishQueuePositions() {
  const std::lock_guard positions(positions_mutex_);
  const auto waiting = queue_.Waiting();
  for (std::size_t i = 0; i < waiting.size(); ++i) {
    std::string client;
    SampleIdentity related;
    double elapsed = 0.0;
    {
      const std::lock_guard lock(mutex_);
      const auto it = records_.find(waiting[i]);
      if (it == records_.end() || it->second.state != State::kQueued) continue;
      if (it->second.position == i + 1) continue;  // unchanged
      it->second.position = i + 1;
      client = it->second.client_id;
      related = it->second.request_identity;
      elapsed = std::chrono::duration<double>(Clock::now() - it->second.accepted).count();
    }
    PublishProgress(waiting[i], client, "QUEUED", i + 1, 0, elapsed, related);
  }
}

void Server::Work() {
  while (std::optional<Job> job = queue_.Pop()) {
    { const std::lock_guard intake(intake_mutex_); }  // its QUEUED progress is out
    const auto started = Clock::now();
    SampleIdentity related;
    {
      const std::lock_guard lock(mutex_);
      Record& r = records_[job->request_id];
      r.state = State::kRunning;
      r.started = started;
      related = r.request_identity;
      ++running_;
    }
    const double queue_s = std::chrono::duration<double>(started - job->accepted).count();
    PublishProgress(job->request_id, job->client_id, "RUNNING", 0, 0, queue_s, related);
    PublishQueuePositions();
    titan::Result result;
    if (job->simulate_only) {
      log_.Info("request " + job->request_id + ": running simulate (" + job->model +
                ") of mission " + job->mission_name);
      result = RunSimulation(*job, options_.server_id);
    } else {
      std::ostringstream what;
      what << "request " << job->request_id << ": running optimize (" << job->model << ", "
           << (job->gradient_method == "nave" ? "NAVE partials"
                                              : job->gradient_method + " differences")
           << " on the shared pool of " << options_.threads << " thread(s), at most "
           << job->max_iterations << " iterations";
      if (job->max_time_s > 0.0) what << " and " << job->max_time_s << " s";
      what << ") of mission " << job->mission_name;
      log_.Info(what.str());
      const Job& running = *job;
      result = RunOptimisation(
          running, options_.server_id, *pool_,
          [this, &running, &related](const targeting::IterationReport& report) {
            const double elapsed = Seconds(running.accepted);
            PublishProgress(running.request_id, running.client_id, "RUNNING", 0, report.evaluations,
                            elapsed, related, &report);
            std::ostringstream line;
            line << "request " << running.request_id << ": iteration " << report.iteration
                 << ", objective " << report.objective << ", max violation " << report.max_violation
                 << ", " << report.evaluations << " evaluations, " << report.elapsed_s << " s";
            log_.Info(line.str());
          });
    }
    if (options_.min_job_s > 0.0 && !job->stop->Requested()) {
      std::this_thread::sleep_until(started +
                                    std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(options_.min_job_s)));
    }
    result.queue_s(queue_s);
    result.run_s(Seconds(started));
    std::ostringstream done;
    done << "request " << job->request_id << ": " << result.status() << " in " << result.run_s()
         << " s";
    if (!job->simulate_only) {
      done << ", " << result.iterations() << " iterations, " << result.evaluations()
           << " evaluations";
    }
    if (result.has_flight()) done << ", margin " << result.margin_kg() << " kg";
    if (!result.message().empty()) done << " (" << result.message() << ")";
    log_.Info(done.str());
    Finish(job->request_id, std::move(result));
  }
}

void Server::Stop() {
  if (!started_ || stopped_) return;
  stopping_ = true;
  log_.Info(
      "stopping: intake closed, queued jobs cancelled, running optimisations stopped, running "
      "simulations finish");
  for (Job& job : queue_.Close()) {
    titan::Result result =
        AnswerResult(job.request_id, job.client_id, options_.server_id, "CANCELLED",
                     "server " + options_.server_id + " stopped before the job ran");
    result.model(job.model);
    result.queue_s(Seconds(job.accepted));
    Finish(job.request_id, std::move(result));
  }
  {
    const std::lock_guard lock(mutex_);
    for (auto& [id, r] : records_) {
      if (r.state != State::kFinished && !r.simulate_only && r.stop != nullptr) {
        r.stop->Request(StopReason::kShutdown);
      }
    }
  }
  for (auto& worker : workers_) worker.join();
  workers_.clear();
  // Let the last results reach their clients before the participant goes.
  result_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  progress_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  status_writer_->dispose(&status_, dds::HANDLE_NIL);
  status_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  request_reader_->set_listener(nullptr);
  cancel_reader_->set_listener(nullptr);
  stopped_ = true;
  log_.Info("titan-server " + options_.server_id + ": stopped");
}

}  // namespace titan::server
