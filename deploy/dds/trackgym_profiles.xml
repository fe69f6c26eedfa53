<?xml version="1.0" encoding="UTF-8" ?>
<!--
  QoS of every TrackGym topic (Fast DDS 2.9). Transports, discovery and the
  shared-memory segment size are set in code from the `transport` config
  section, so that one YAML file decides them.

  Data-sharing is off everywhere: with it, Fast DDS 2.9 can spin forever at
  exit and lose samples silently. The code enforces this too.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="trackgym_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Loss-free bounded stream (experience, episode results): RELIABLE +
         KEEP_ALL with resource limits on both sides, so that a slow reader
         pushes back on writers instead of losing samples or growing memory. -->
    <data_writer profile_name="stream_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>200</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>200</max_samples_per_instance>
          <allocated_samples>20</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- Experience from actors: the same, with few samples in flight per
         actor and frequent heartbeats. While the replay server's rate
         limiter holds inserts back, its reader history fills and refuses
         samples; the writer re-sends what is unacknowledged, so a deep
         writer history turns back-pressure into a retransmission storm
         (measured: a third of a core per actor, as much in the server). -->
    <data_writer profile_name="experience_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>16</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="stream_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>200</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>200</max_samples_per_instance>
          <allocated_samples>20</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- Latest value for late joiners (weights, status): TRANSIENT_LOCAL +
         KEEP_LAST 1. Large samples (weights, megabytes) are fragmented. -->
    <data_writer profile_name="latest_value_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="latest_value_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- Request / reply (sample requests, batches, priority updates):
         RELIABLE, VOLATILE, KEEP_ALL with bounded resources. -->
    <data_writer profile_name="request_reply_writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
          <allocated_samples>4</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="request_reply_reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>64</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
          <allocated_samples>4</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
