// A pool of forked worker processes that answer requests one at a time, so that a request that
// crashes its process (any signal, abort), never returns, or exhausts memory costs one answer, not
// the run: the parent turns the death into a Completion with a status ("crashed", "time_limit",
// "memory_limit") and a message naming the signal or the limit, and the next request gets a fresh
// worker.
//
// Protocol: parent and worker share a Unix socket pair; each message is an 8-byte little-endian
// length and that many bytes. The worker reads a request, calls the handler (in the worker, on its
// copy of the parent's memory as it was at fork time) and writes the handler's answer; it exits
// when the parent closes the socket or dies (PR_SET_PDEATHSIG). Workers ignore SIGINT and SIGTERM
// (a Ctrl-C reaches the whole process group: the parent decides and kills its workers).
//
// Fork safety: workers are forked lazily, when a request finds no live idle worker, and the
// parent must not have started any thread (a forked child would hold a copy of another thread's
// locks). The runner uses threads only when isolation is off. A program that embeds the runner
// in an interpreter (the Python module) sets ForkHooks, which run around each fork as the
// interpreter's own fork does (CPython: PyOS_BeforeFork, PyOS_AfterFork_Parent/_Child).
//
// Limits, per request: `timeout_s` of wall time from sending the request (then SIGKILL, status
// time_limit); `memory_mb` (0: none) of address space set with setrlimit(RLIMIT_AS) in the worker,
// where a failed operator new ends the worker with kMemoryExitCode (status memory_limit); the
// parent also watches the worker's resident size every poll slice (a build under AddressSanitizer
// cannot set RLIMIT_AS, and not every library allocates through operator new).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smoothbench {

struct WorkerLimits {
  double timeout_s = 300.0;  // wall time of one request, seconds (> 0)
  long memory_mb = 0;        // address space of a worker, MiB; 0 = no limit
};

/// Exit code of a worker whose allocation failed (set_new_handler).
inline constexpr int kMemoryExitCode = 86;

/// How one request ended. `status` is "" when the worker answered (`reply` holds the answer),
/// else "crashed", "time_limit" or "memory_limit" with `message` saying what happened.
struct Completion {
  std::size_t task = 0;
  std::string status;
  std::string message;
  std::string reply;
};

/// Half the machine's physical memory in MiB (the default --solve-memory-mb); 0 if unknown.
long defaultWorkerMemoryMb();

/// "SIGSEGV (Segmentation fault)" for 11, and so on; "signal N" for one without a known name.
std::string describeSignal(int signal_number);

/// Called around every fork of a worker: `before` in the parent, then `parent` in it or `child`
/// in the worker (before anything else runs there). Each may be null.
struct ForkHooks {
  void (*before)() = nullptr;
  void (*parent)() = nullptr;
  void (*child)() = nullptr;
};
/// Sets the hooks of every later fork (default: none). Not thread-safe; set before a run.
void setForkHooks(ForkHooks hooks);

// The pieces of the pool, for a caller that gives a worker one long job (the timing pass).

struct WorkerProcess {
  pid_t pid = -1;
  int socket = -1;  // the parent's end
};

/// Forks a worker set up as above (no core files, RLIMIT_AS, SIGINT/SIGTERM ignored, dies with
/// the parent, a failed operator new exits with kMemoryExitCode) that runs body(its socket) and
/// exits. `close_in_child`: the parent's sockets of other workers. Empty when fork fails.
std::optional<WorkerProcess> forkWorker(const WorkerLimits& limits,
                                        const std::function<void(int socket)>& body,
                                        const std::vector<int>& close_in_child = {});
/// Kills (SIGKILL), reaps and closes the worker; returns its wait status.
int endWorker(WorkerProcess& worker);
/// The status ("crashed" or "memory_limit") and message of a worker that ended unasked with wait
/// status `status`.
Completion describeDeath(int status, const WorkerLimits& limits);
/// Resident size of a process, MiB; -1 when it cannot be read.
long residentMb(pid_t pid);
/// One message: 8-byte little-endian length, then the bytes. False when the peer is gone.
bool sendFrame(int socket, std::string_view payload);
bool readFrame(int socket, std::string& payload);

class WorkerPool {
 public:
  using Handler = std::function<std::string(std::string_view request)>;

  /// `workers` >= 1 processes at most; none is started before the first submit().
  WorkerPool(int workers, WorkerLimits limits, Handler handler);
  /// Kills (SIGKILL) and reaps every worker.
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  bool hasIdleWorker() const;
  std::size_t busyWorkers() const;

  /// Sends `request` to an idle worker (forked now if its slot has none). Precondition:
  /// hasIdleWorker(). A worker that cannot be started or reached gives a "crashed" completion
  /// from the next wait().
  void submit(std::size_t task, std::string_view request);

  /// Waits at most `slice` for busy workers to answer, die or pass their limits; returns the
  /// requests that ended (possibly none). Never throws.
  std::vector<Completion> wait(std::chrono::milliseconds slice);

 private:
  struct Worker {
    pid_t pid = -1;
    int socket = -1;
    bool busy = false;
    std::size_t task = 0;
    std::chrono::steady_clock::time_point deadline;
    std::chrono::steady_clock::time_point next_memory_check;
    std::string received;
  };

  bool start(Worker& worker);
  void serve(int socket);
  // Kills and reaps the worker; its slot is free for a fresh one.
  int reap(Worker& worker);
  Completion death(Worker& worker);

  std::vector<Worker> workers_;
  WorkerLimits limits_;
  Handler handler_;
  std::vector<Completion> pending_;  // failures found in submit(), reported by the next wait()
};

}  // namespace smoothbench
