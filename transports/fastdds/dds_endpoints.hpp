#pragma once
// One participant with forcedist's two topics, and the readers and writers on
// them, set up from DdsSettings (internal to the transport).
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "forcedist/transports/dds_settings.hpp"

namespace forcedist::transports {

class DdsEndpoints {
 public:
  /// Throws std::runtime_error naming what DDS refused (participant, topic, …).
  explicit DdsEndpoints(const DdsSettings& settings);
  ~DdsEndpoints();
  DdsEndpoints(const DdsEndpoints&) = delete;
  DdsEndpoints& operator=(const DdsEndpoints&) = delete;

  eprosima::fastdds::dds::DataWriter* requestWriter();
  eprosima::fastdds::dds::DataReader* requestReader();
  /// `matched`, when given, hears of the readers this writer matches from its creation on.
  eprosima::fastdds::dds::DataWriter* solutionWriter(eprosima::fastdds::dds::DataWriterListener* matched = nullptr);
  eprosima::fastdds::dds::DataReader* solutionReader();

 private:
  DdsSettings settings_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Topic* requests_ = nullptr;
  eprosima::fastdds::dds::Topic* solutions_ = nullptr;
  eprosima::fastdds::dds::DataWriter* request_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* request_reader_ = nullptr;
  eprosima::fastdds::dds::DataWriter* solution_writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* solution_reader_ = nullptr;
};

}  // namespace forcedist::transports
