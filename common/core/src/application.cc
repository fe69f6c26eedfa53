#include "trackgym/common/application.h"

#include <pthread.h>
#include <signal.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstdio>
#include <thread>

#include "trackgym/common/config_error.h"

namespace trackgym {

namespace {

sigset_t ShutdownSignalSet() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

void BlockShutdownSignals() {
  const sigset_t set = ShutdownSignalSet();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

int RunUntilShutdownSignal(Application& app) {
  BlockShutdownSignals();  // in case main did not: at least this thread and later ones
  std::atomic<bool> finished{false};
  std::thread watcher([&] {
    const sigset_t set = ShutdownSignalSet();
    const timespec poll{0, 100 * 1000 * 1000};
    bool stopping = false;
    while (!finished.load()) {
      const int sig = sigtimedwait(&set, nullptr, &poll);
      if (sig < 0) continue;  // EAGAIN (poll timeout) or EINTR
      if (stopping) {
        spdlog::info("signal {} again while stopping", sig);
        app.hurry();
        continue;
      }
      stopping = true;
      spdlog::info("signal {} received: stopping", sig);
      app.stop();
    }
  });
  int code = app.run();
  finished.store(true);
  watcher.join();
  return code;
}

int RunMain(const char* program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace trackgym
