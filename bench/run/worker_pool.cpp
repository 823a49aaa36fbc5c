#include "bench/run/worker_pool.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <optional>

// Sanitizers reserve terabytes of address space: RLIMIT_AS cannot be used under them, and the
// parent's watch of the resident size is then the memory limit.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SMOOTHBENCH_SANITIZED_BUILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define SMOOTHBENCH_SANITIZED_BUILD 1
#endif
#endif

namespace smoothbench {
namespace {

constexpr int kHandlerErrorExitCode = 87;

ForkHooks fork_hooks;
constexpr std::size_t kLengthBytes = 8;
// How often the resident size of a busy worker is read (reading /proc costs ~10 us: not per
// answer).
constexpr std::chrono::milliseconds kMemoryCheckInterval(50);

std::string encodeLength(std::size_t length) {
  std::string bytes(kLengthBytes, '\0');
  for (std::size_t i = 0; i < kLengthBytes; ++i) {
    bytes[i] = static_cast<char>((static_cast<std::uint64_t>(length) >> (8 * i)) & 0xffU);
  }
  return bytes;
}

std::size_t decodeLength(std::string_view bytes) {
  std::uint64_t length = 0;
  for (std::size_t i = 0; i < kLengthBytes; ++i) {
    length |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[i])) << (8 * i);
  }
  return static_cast<std::size_t>(length);
}

// Writes all of `data`; false when the peer is gone (no SIGPIPE: MSG_NOSIGNAL).
bool sendAll(int socket, std::string_view data) {
  while (!data.empty()) {
    const ssize_t sent = ::send(socket, data.data(), data.size(), MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) return false;
    data.remove_prefix(static_cast<std::size_t>(sent));
  }
  return true;
}

bool readAll(int socket, char* out, std::size_t count) {
  while (count > 0) {
    const ssize_t got = ::read(socket, out, count);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    out += got;
    count -= static_cast<std::size_t>(got);
  }
  return true;
}

[[noreturn]] void exitOutOfMemory() {
  ::_exit(kMemoryExitCode);
}

}  // namespace

bool sendFrame(int socket, std::string_view payload) {
  return sendAll(socket, encodeLength(payload.size())) && sendAll(socket, payload);
}

bool readFrame(int socket, std::string& payload) {
  std::string length(kLengthBytes, '\0');
  if (!readAll(socket, length.data(), kLengthBytes)) return false;
  payload.assign(decodeLength(length), '\0');
  return readAll(socket, payload.data(), payload.size());
}

long residentMb(pid_t pid) {
  std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
  long total_pages = 0;
  long resident_pages = 0;
  if (!(statm >> total_pages >> resident_pages)) return -1;
  return resident_pages * (::sysconf(_SC_PAGESIZE) / 1024) / 1024;
}

long defaultWorkerMemoryMb() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return 0;
  return static_cast<long>(static_cast<double>(pages) * static_cast<double>(page_size) / 2.0 /
                           (1024.0 * 1024.0));
}

std::string describeSignal(int signal_number) {
  static const std::array<std::pair<int, const char*>, 18> names = {{
      {SIGHUP, "SIGHUP"},
      {SIGINT, "SIGINT"},
      {SIGQUIT, "SIGQUIT"},
      {SIGILL, "SIGILL"},
      {SIGTRAP, "SIGTRAP"},
      {SIGABRT, "SIGABRT"},
      {SIGBUS, "SIGBUS"},
      {SIGFPE, "SIGFPE"},
      {SIGKILL, "SIGKILL"},
      {SIGUSR1, "SIGUSR1"},
      {SIGSEGV, "SIGSEGV"},
      {SIGUSR2, "SIGUSR2"},
      {SIGPIPE, "SIGPIPE"},
      {SIGALRM, "SIGALRM"},
      {SIGTERM, "SIGTERM"},
      {SIGXCPU, "SIGXCPU"},
      {SIGXFSZ, "SIGXFSZ"},
      {SIGSYS, "SIGSYS"},
  }};
  const char* description = ::strsignal(signal_number);
  for (const auto& [number, name] : names) {
    if (number == signal_number) {
      return description ? fmt::format("{} ({})", name, description) : std::string(name);
    }
  }
  return fmt::format("signal {}", signal_number);
}

WorkerPool::WorkerPool(int workers, WorkerLimits limits, Handler handler)
    : workers_(static_cast<std::size_t>(std::max(workers, 1))),
      limits_(limits),
      handler_(std::move(handler)) {}

WorkerPool::~WorkerPool() {
  for (auto& worker : workers_) {
    if (worker.pid > 0) reap(worker);
  }
}

bool WorkerPool::hasIdleWorker() const {
  return std::any_of(workers_.begin(), workers_.end(), [](const Worker& w) { return !w.busy; });
}

std::size_t WorkerPool::busyWorkers() const {
  return static_cast<std::size_t>(
      std::count_if(workers_.begin(), workers_.end(), [](const Worker& w) { return w.busy; }));
}

void setForkHooks(ForkHooks hooks) {
  fork_hooks = hooks;
}

std::optional<WorkerProcess> forkWorker(const WorkerLimits& limits,
                                        const std::function<void(int socket)>& body,
                                        const std::vector<int>& close_in_child) {
  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) return std::nullopt;
  std::fflush(nullptr);  // buffered output would otherwise be written twice
  const pid_t parent = ::getpid();
  if (fork_hooks.before) fork_hooks.before();
  const pid_t pid = ::fork();
  if (pid != 0 && fork_hooks.parent) fork_hooks.parent();
  if (pid == 0 && fork_hooks.child) fork_hooks.child();
  if (pid < 0) {
    ::close(sockets[0]);
    ::close(sockets[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    ::close(sockets[0]);
    // The other workers' sockets: holding them would keep those workers from seeing EOF.
    for (int other : close_in_child) {
      if (other >= 0) ::close(other);
    }
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(0);
    ::signal(SIGINT, SIG_IGN);
    ::signal(SIGTERM, SIG_IGN);
    const rlimit no_core{0, 0};  // a deliberately crashing solver leaves no core files
    ::setrlimit(RLIMIT_CORE, &no_core);
#ifndef SMOOTHBENCH_SANITIZED_BUILD
    if (limits.memory_mb > 0) {
      const auto bytes = static_cast<rlim_t>(limits.memory_mb) * 1024 * 1024;
      const rlimit address_space{bytes, bytes};
      ::setrlimit(RLIMIT_AS, &address_space);
    }
#else
    static_cast<void>(limits);  // the parent's watch of the resident size is the limit
#endif
    std::set_new_handler(exitOutOfMemory);
    try {
      body(sockets[1]);
    } catch (const std::bad_alloc&) {
      exitOutOfMemory();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "smoothbench worker: %s\n", e.what());
      ::_exit(kHandlerErrorExitCode);
    } catch (...) {
      ::_exit(kHandlerErrorExitCode);
    }
    ::_exit(0);
  }
  ::close(sockets[1]);
  return WorkerProcess{pid, sockets[0]};
}

int endWorker(WorkerProcess& worker) {
  int status = 0;
  ::kill(worker.pid, SIGKILL);  // a worker already dying keeps the status it dies with
  while (::waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::close(worker.socket);
  worker = WorkerProcess{};
  return status;
}

Completion describeDeath(int status, const WorkerLimits& limits) {
  Completion done;
  done.status = "crashed";
  if (WIFEXITED(status) && WEXITSTATUS(status) == kMemoryExitCode) {
    done.status = "memory_limit";
    done.message = fmt::format(
        "the worker process ran out of memory (an allocation failed under the limit of {} MiB "
        "of address space, --solve-memory-mb)",
        limits.memory_mb);
  } else if (WIFEXITED(status)) {
    done.message = fmt::format("the worker process exited with code {}", WEXITSTATUS(status));
  } else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) {
    done.message =
        "the worker process was killed by SIGKILL from outside the run (the system's "
        "out-of-memory killer?)";
  } else if (WIFSIGNALED(status)) {
    done.message =
        fmt::format("the worker process was killed by {}", describeSignal(WTERMSIG(status)));
  } else {
    done.message = "the worker process ended";
  }
  return done;
}

bool WorkerPool::start(Worker& worker) {
  std::vector<int> others;
  for (const auto& other : workers_) others.push_back(other.socket);
  auto process = forkWorker(
      limits_, [this](int socket) { serve(socket); }, others);
  if (!process) return false;
  worker.pid = process->pid;
  worker.socket = process->socket;
  worker.received.clear();
  return true;
}

void WorkerPool::serve(int socket) {
  std::string request;
  while (readFrame(socket, request)) {
    if (!sendFrame(socket, handler_(request))) break;
  }
}

int WorkerPool::reap(Worker& worker) {
  WorkerProcess process{worker.pid, worker.socket};
  const int status = endWorker(process);
  worker.pid = -1;
  worker.socket = -1;
  worker.busy = false;
  worker.received.clear();
  return status;
}

Completion WorkerPool::death(Worker& worker) {
  const std::size_t task = worker.task;
  Completion done = describeDeath(reap(worker), limits_);
  done.task = task;
  return done;
}

void WorkerPool::submit(std::size_t task, std::string_view request) {
  auto slot =
      std::find_if(workers_.begin(), workers_.end(), [](const Worker& w) { return !w.busy; });
  if (slot == workers_.end()) return;
  Worker& worker = *slot;
  worker.task = task;
  // An idle worker that died since its last answer (killed from outside) is replaced once.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (worker.pid < 0 && !start(worker)) {
      pending_.push_back({task, "crashed",
                          std::string("could not start a worker process: ") + std::strerror(errno),
                          ""});
      return;
    }
    if (sendFrame(worker.socket, request)) {
      worker.busy = true;
      worker.next_memory_check = std::chrono::steady_clock::now() + kMemoryCheckInterval;
      worker.deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limits_.timeout_s));
      return;
    }
    reap(worker);
  }
  pending_.push_back({task, "crashed", "could not send the request to a fresh worker process", ""});
}

std::vector<Completion> WorkerPool::wait(std::chrono::milliseconds slice) {
  std::vector<Completion> done = std::move(pending_);
  pending_.clear();
  if (!done.empty()) return done;
  std::vector<pollfd> polled;
  std::vector<Worker*> owners;
  auto now = std::chrono::steady_clock::now();
  auto until = now + slice;
  for (auto& worker : workers_) {
    if (!worker.busy) continue;
    polled.push_back({worker.socket, POLLIN, 0});
    owners.push_back(&worker);
    until = std::min(until, worker.deadline);
  }
  if (polled.empty()) return done;
  const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(until - now).count();
  const int ready =
      ::poll(polled.data(), polled.size(), static_cast<int>(std::max<long long>(wait_ms, 0) + 1));
  if (ready > 0) {
    for (std::size_t i = 0; i < polled.size(); ++i) {
      if (polled[i].revents == 0) continue;
      Worker& worker = *owners[i];
      char buffer[65536];
      const ssize_t got = ::read(worker.socket, buffer, sizeof(buffer));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        done.push_back(death(worker));
        continue;
      }
      worker.received.append(buffer, static_cast<std::size_t>(got));
      if (worker.received.size() < kLengthBytes) continue;
      const std::size_t length = decodeLength(worker.received);
      if (worker.received.size() < kLengthBytes + length) continue;
      done.push_back({worker.task, "", "", worker.received.substr(kLengthBytes, length)});
      worker.busy = false;
      worker.received.clear();
    }
  }
  now = std::chrono::steady_clock::now();
  for (auto& worker : workers_) {
    if (!worker.busy) continue;
    if (now >= worker.deadline) {
      Completion late{
          worker.task, "time_limit",
          fmt::format("killed after the time limit of {:g} s (--solve-timeout)", limits_.timeout_s),
          ""};
      reap(worker);
      done.push_back(std::move(late));
      continue;
    }
    if (limits_.memory_mb <= 0 || now < worker.next_memory_check) continue;
    worker.next_memory_check = now + kMemoryCheckInterval;
    if (const long resident = residentMb(worker.pid); resident > limits_.memory_mb) {
      Completion big{worker.task, "memory_limit",
                     fmt::format("killed at {} MiB resident, over the limit of {} MiB "
                                 "(--solve-memory-mb)",
                                 resident, limits_.memory_mb),
                     ""};
      reap(worker);
      done.push_back(std::move(big));
    }
  }
  return done;
}

}  // namespace smoothbench
