#include "bridge/ros2/dds_entities.hpp"

#include <memory>
#include <stdexcept>
#include <utility>

namespace ramp::bridge::ros2 {

namespace {

constexpr int kTakeBatch = 16;  ///< samples taken at once in a listener [samples]

std::string failed(const std::string& what, dds_return_t rc) { return what + ": " + dds_strretcode(rc); }

/// The entity, or std::runtime_error if it is an error code.
DdsEntity checked(dds_entity_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error(failed(what, e));
  return DdsEntity(e);
}

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

/// A ROS 2 profile as DDS QoS; writers offer XCDR1 only (as ROS 2's writers do), readers take
/// XCDR1 and XCDR2.
Qos qos_of(const QosProfile& p, bool writer) {
  Qos q(dds_create_qos());
  dds_qset_reliability(q.get(), p.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, p.depth);
  const dds_data_representation_id_t xcdr[] = {DDS_DATA_REPRESENTATION_XCDR1, DDS_DATA_REPRESENTATION_XCDR2};
  dds_qset_data_representation(q.get(), writer ? 1 : 2, xcdr);
  return q;
}

DdsEntity make_topic(const DdsEntity& participant, const dds_topic_descriptor_t& type, const std::string& topic) {
  return checked(dds_create_topic(participant.get(), &type, topic.c_str(), nullptr, nullptr),
                 "cannot create DDS topic " + topic + " (" + type.m_typename + ")");
}

}  // namespace

DdsEntity& DdsEntity::operator=(DdsEntity&& o) noexcept {
  if (this != &o) {
    reset();
    e_ = std::exchange(o.e_, 0);
  }
  return *this;
}

void DdsEntity::reset() {
  if (e_ > 0) dds_delete(e_);
  e_ = 0;
}

DdsEntity make_participant(int domain) {
  return checked(dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr),
                 "cannot join DDS domain " + std::to_string(domain) + " (is CYCLONEDDS_URI a valid configuration?)");
}

DdsWriter::DdsWriter(const DdsEntity& participant, const dds_topic_descriptor_t& type, const std::string& topic,
                     const QosProfile& qos)
    : topic_(make_topic(participant, type, topic)) {
  const Qos q = qos_of(qos, true);
  writer_ = checked(dds_create_writer(participant.get(), topic_.get(), q.get(), nullptr),
                    "cannot create a DDS writer on " + topic);
}

bool DdsWriter::write(const void* sample) const { return dds_write(writer_.get(), sample) == DDS_RETCODE_OK; }

DdsReader::DdsReader(const DdsEntity& participant, const dds_topic_descriptor_t& type, const std::string& topic,
                     const QosProfile& qos, OnSample on_sample)
    : on_sample_(std::move(on_sample)), topic_(make_topic(participant, type, topic)) {
  const Qos q = qos_of(qos, false);
  dds_listener_t* l = dds_create_listener(this);
  dds_lset_data_available(l, &DdsReader::on_data_available);
  const dds_entity_t r = dds_create_reader(participant.get(), topic_.get(), q.get(), l);
  dds_delete_listener(l);  // the reader keeps a copy
  reader_ = checked(r, "cannot create a DDS reader on " + topic);
}

DdsReader::~DdsReader() { reader_.reset(); }

void DdsReader::on_data_available(dds_entity_t reader, void* self) {
  auto* r = static_cast<DdsReader*>(self);
  while (true) {
    void* samples[kTakeBatch] = {nullptr};  // nullptr: Cyclone lends the samples
    dds_sample_info_t infos[kTakeBatch];
    const dds_return_t n = dds_take(reader, samples, infos, kTakeBatch, kTakeBatch);  // loaned
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;  // a writer went away (unregister or dispose): no message
      try {
        r->on_sample_(samples[i]);
      } catch (...) {  // nothing may unwind into Cyclone's thread; a failed message is a lost message
      }
    }
    dds_return_loan(reader, samples, n);
    if (n < kTakeBatch) return;
  }
}

}  // namespace ramp::bridge::ros2
