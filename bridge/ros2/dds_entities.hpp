#pragma once
// Cyclone DDS entities the ROS 2 transport uses, each owning its handle: a participant in a
// domain, a writer and a reader of one topic with a ROS 2 QoS profile. Samples go on the wire
// as ROS 2 puts them: XCDR1 (plain CDR, encapsulation CDR_LE on this machine), the types of
// bridge/ros2/idl/ compiled by idlc.

#include <cstdint>
#include <functional>
#include <string>

#include <dds/dds.h>

#include "bridge/ros2/ros2_qos.hpp"

namespace ramp::bridge::ros2 {

/// A DDS handle deleted with its owner (dds_delete, which deletes the entity's children too and
/// waits for its listeners to return).
class DdsEntity {
 public:
  DdsEntity() = default;
  explicit DdsEntity(dds_entity_t e) : e_(e) {}
  ~DdsEntity() { reset(); }
  DdsEntity(DdsEntity&& o) noexcept : e_(o.e_) { o.e_ = 0; }
  DdsEntity& operator=(DdsEntity&& o) noexcept;
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;

  dds_entity_t get() const { return e_; }
  void reset();

 private:
  dds_entity_t e_{0};
};

/// A participant of DDS domain `domain`; the configuration is Cyclone's ($CYCLONEDDS_URI).
/// Throws std::runtime_error if Cyclone DDS cannot start.
DdsEntity make_participant(int domain);

/// A writer of samples of type `type` on DDS topic `topic`.
class DdsWriter {
 public:
  /// Throws std::runtime_error if the topic or the writer cannot be created.
  DdsWriter(const DdsEntity& participant, const dds_topic_descriptor_t& type, const std::string& topic,
            const QosProfile& qos);
  /// Write one sample (a pointer to the generated struct); false if DDS refused it. Thread-safe.
  bool write(const void* sample) const;

 private:
  DdsEntity topic_;   // deleted after the writer
  DdsEntity writer_;
};

/// A reader of samples of type `type` on DDS topic `topic`, handing each sample with data to
/// `on_sample` on Cyclone's receiving thread (or the local writer's, within one participant).
class DdsReader {
 public:
  using OnSample = std::function<void(const void* sample)>;
  /// Throws std::runtime_error if the topic or the reader cannot be created.
  DdsReader(const DdsEntity& participant, const dds_topic_descriptor_t& type, const std::string& topic,
            const QosProfile& qos, OnSample on_sample);
  /// Deletes the reader first: on_sample is not called once it returns.
  ~DdsReader();
  DdsReader(const DdsReader&) = delete;
  DdsReader& operator=(const DdsReader&) = delete;

 private:
  static void on_data_available(dds_entity_t reader, void* self);

  OnSample on_sample_;
  DdsEntity topic_;
  DdsEntity reader_;
};

}  // namespace ramp::bridge::ros2
