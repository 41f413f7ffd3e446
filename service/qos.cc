#include "service/qos.h"

namespace titan::service {

namespace dds = eprosima::fastdds::dds;

namespace {

dds::DataWriterQos WriterQos(dds::DurabilityQosPolicyKind durability, int depth) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  return qos;
}

dds::DataReaderQos ReaderQos(dds::DurabilityQosPolicyKind durability, int depth) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  return qos;
}

}  // namespace

dds::DataWriterQos StatusWriterQos() { return WriterQos(dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1); }
dds::DataReaderQos StatusReaderQos() { return ReaderQos(dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1); }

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
