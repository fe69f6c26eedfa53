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

    <!-- The discovery server that `trackgym train` runs for other hosts
         (fast-discovery-server, given discovery_server@THIS_FILE), which
         reads only XML: UDP alone. It carries discovery traffic only, and with the
         built-in shared-memory transport it leaves its port files
         (/dev/shm/fastrtps_port7411*) behind when it exits. -->
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>discovery_server_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="discovery_server">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>discovery_server_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- Writers are KEEP_LAST: a reader that stops acknowledging (a foreign
         one that never takes, a stuck process) can never block one; the
         oldest sample of a full history is replaced instead. What must not
         be lost is kept below the depth by the application: experience by
         the replay server's acknowledgements (common/experience_publisher.h),
         batches by the learner's credits. Readers stay KEEP_ALL with resource
         limits, so that memory stays bounded.

         Stream (episode results): RELIABLE, a few per second; 200 kept. -->
    <data_writer profile_name="stream_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>200</depth></historyQos>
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
    <!-- Experience from actors: 32 kept, 8 at most in flight (unacknowledged
         by the replay server; ExperiencePublisher checks that the depth is
         larger). The replay server's rate limiter holds actors back by
         withholding acknowledgements, so its reader history never fills and
         never refuses samples: the retransmission storms of back-pressure
         through a full reader history (a third of a core per actor, as much
         in the server, when this stream was KEEP_ALL) do not happen. -->
    <data_writer profile_name="experience_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>32</max_samples_per_instance>
          <allocated_samples>32</allocated_samples>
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

    <!-- Request / reply (sample requests, priority updates): RELIABLE,
         VOLATILE, KEEP_LAST 16. A few dozen per second, received at once
         into the reader's KEEP_ALL history of 64 however slowly they are
         taken. Shallow, because a reader that holds its history full asks
         again at every heartbeat for every sample it lacks. -->
    <data_writer profile_name="request_reply_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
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

    <!-- Sample batches (replay server to learner): the same; in flight are
         at most replay.max_credits_per_learner (8) per learner. -->
    <data_writer profile_name="batch_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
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
