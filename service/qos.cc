#include "service/qos.h"

namespace titan::service {

namespace dds = eprosima::fastdds::dds;

namespace {

constexpr uint32_t kHeartbeatNs = 100'000'000;  // [ns] 0.1 s

// Topics keyed by request id have one instance per request: the Fast DDS default of at most 10
// instances per endpoint would refuse the eleventh. Instances are bounded instead by being
// unregistered when done (results after their lifetime, progress when finished, requests when
// answered).
// (Finite limits: Fast DDS 2.9 sizes a KEEP_LAST writer history as depth * max_instances, which
// LENGTH_UNLIMITED turns negative, and every write then fails.)
void OneInstancePerRequest(dds::ResourceLimitsQosPolicy& limits, int depth) {
  limits.max_instances = kMaxRequestInstances;
  limits.max_samples_per_instance = depth;
  limits.max_samples = kMaxRequestInstances * depth;
}

dds::DataWriterQos WriterQos(dds::DurabilityQosPolicyKind durability, int depth,
                             bool per_request = true) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  if (per_request) OneInstancePerRequest(qos.resource_limits(), depth);
  // A reader acknowledges in answer to a heartbeat. With the user transports of the profiles
  // (deploy/dds/) Fast DDS 2.9 sent no heartbeat with the data here, so a sample waited for the
  // periodic one (default every 3 s) to be acknowledged: wait_for_acknowledgments after each
  // request (titan-client) and at shutdown (titan-server) took up to 3 s. Heartbeats are sent
  // only while samples are unacknowledged.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, kHeartbeatNs);
  return qos;
}

dds::DataReaderQos ReaderQos(dds::DurabilityQosPolicyKind durability, int depth,
                             bool per_request = true) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  if (per_request) OneInstancePerRequest(qos.resource_limits(), depth);
  return qos;
}

}  // namespace

dds::DataWriterQos StatusWriterQos() {
  return WriterQos(dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1, false);
}
dds::DataReaderQos StatusReaderQos() {
  return ReaderQos(dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1, false);
}

dds::DataWriterQos RequestWriterQos() { return WriterQos(dds::VOLATILE_DURABILITY_QOS, 1); }
dds::DataReaderQos RequestReaderQos() { return ReaderQos(dds::VOLATILE_DURABILITY_QOS, 1); }

dds::DataWriterQos ProgressWriterQos() {
  return WriterQos(dds::VOLATILE_DURABILITY_QOS, kProgressDepth);
}
dds::DataReaderQos ProgressReaderQos() {
  return ReaderQos(dds::VOLATILE_DURABILITY_QOS, kProgressDepth);
}

dds::DataWriterQos ResultWriterQos() { return WriterQos(dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1); }
dds::DataReaderQos ResultReaderQos() { return ReaderQos(dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1); }

dds::DataWriterQos CancelWriterQos() { return WriterQos(dds::VOLATILE_DURABILITY_QOS, 1); }
dds::DataReaderQos CancelReaderQos() { return ReaderQos(dds::VOLATILE_DURABILITY_QOS, 1); }

}  // namespace titan::service
