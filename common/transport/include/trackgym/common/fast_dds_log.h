#pragma once
// Fast DDS's own log (warnings and errors) into the default spdlog logger.

namespace trackgym {

// Sends Fast DDS log entries to the default spdlog logger instead of stdout
// and registers Fast DDS's flush with FlushLogs(). Idempotent, thread-safe;
// every DdsParticipant calls it before it touches Fast DDS.
void RouteFastDdsLogToSpdlog();

}  // namespace trackgym
