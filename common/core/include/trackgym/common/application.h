#pragma once
// The skeleton every TrackGym executable follows (as in the Fast DDS
// examples): an Application with run() / stop(), SIGINT / SIGTERM → stop().
//
//   int main(int argc, char** argv) {
//     trackgym::BlockShutdownSignals();      // first: later threads inherit the mask
//     ... parse flags, build MyApp (throws on bad config) ...
//     return trackgym::RunUntilShutdownSignal(app);
//   }
//
// run() returns after stop(); the app then deletes its DDS entities and
// joins its threads in its destructor. Every later signal calls hurry():
// a stop is always orderly, however many signals arrive (a child whose
// launcher died gets SIGTERM once per launcher thread within a millisecond,
// PR_SET_PDEATHSIG being per thread; a user presses Ctrl-C twice).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>

namespace trackgym {

class Application {
 public:
  virtual ~Application() = default;
  // Does the work until finished or stopped; returns the exit code. Called once.
  virtual int run() = 0;
  // Asks run() to return soon. Thread-safe, non-blocking, idempotent.
  virtual void stop() = 0;
  // A further stop request: stop sooner where the app can, still orderly.
  // Thread-safe, non-blocking. Default: the first request stands.
  virtual void hurry() {}
};

void BlockShutdownSignals();

// Runs app.run() on the calling thread; a watcher thread calls app.stop() on
// SIGINT or SIGTERM. Returns run()'s exit code.
int RunUntilShutdownSignal(Application& app);

// For main() only: runs `body` (builds the app from the parsed flags and runs
// it) and turns what it throws into an exit code with "program: message" on
// stderr: 2 for a bad config (ConfigError), 1 for any other error.
int RunMain(const char* program, const std::function<int()>& body);

// A stop request that loops can poll or sleep on. Thread-safe.
class StopToken {
 public:
  void Stop() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stopped_ = true;
    }
    cv_.notify_all();
  }
  bool stopped() const {
    std::lock_guard<std::mutex> lock(mu_);
    return stopped_;
  }
  // Sleeps up to `duration`; returns true if stopped (early or already).
  template <typename Rep, typename Period>
  bool WaitFor(std::chrono::duration<Rep, Period> duration) const {
    std::unique_lock<std::mutex> lock(mu_);
    return cv_.wait_for(lock, duration, [&] { return stopped_; });
  }

 private:
  mutable std::mutex mu_;
  mutable std::condition_variable cv_;
  bool stopped_ = false;
};

}  // namespace trackgym
