#include "app/batch_runner.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/executive.hpp"

namespace ramp::app {

namespace {

using Clock = std::chrono::steady_clock;

struct Fault {
  std::string kind;  ///< error | crash | hang
  std::uint64_t seed{0};
};

std::vector<Fault> parse_faults() {
  std::vector<Fault> faults;
  const char* env = std::getenv("RAMP_BATCH_FAULT");
  if (!env || !*env) return faults;
  const std::string text = env;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t at = item.find('@');
    const std::string kind = item.substr(0, at);
    const std::string seed = at == std::string::npos ? "" : item.substr(at + 1);
    if ((kind != "error" && kind != "crash" && kind != "hang") || seed.empty() ||
        seed.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("RAMP_BATCH_FAULT: '" + item + "' is not KIND@SEED with KIND error, crash or hang");
    faults.push_back({kind, std::strtoull(seed.c_str(), nullptr, 10)});
    start = comma + 1;
  }
  return faults;
}

std::string fault_for(const std::vector<Fault>& faults, std::uint64_t seed) {
  for (const auto& f : faults)
    if (f.seed == seed) return f.kind;
  return "";
}

void null_leaves(Json& j) {
  if (j.is_object()) {
    for (auto& v : j) null_leaves(v);
  } else {
    j = nullptr;
  }
}

double budget_of(const RunJob& job, const RunnerOptions& opt) {
  return opt.budget_s > 0.0 ? opt.budget_s : std::max(job.scenario->duration, kMinDefaultBudget);
}

std::string budget_text(double s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "no result within its wall-clock budget of %g s", s);
  return buf;
}

/// The robot's ground-truth path every kPathPeriod, and its last pose, rounded to 1 mm.
Json path_json(const sim::Recording& rec, const sim::Scenario& sc) {
  const std::size_t every = std::max<long>(1, std::lround(kPathPeriod * sc.sim.physics_hz));
  Json x = Json::array(), y = Json::array();
  const auto add = [&](const sim::Frame& f) {
    x.push_back(std::round(f.bodies[0].pose.x * 1000.0) / 1000.0);
    y.push_back(std::round(f.bodies[0].pose.y * 1000.0) / 1000.0);
  };
  for (std::size_t i = 0; i < rec.frames.size(); i += every) add(rec.frames[i]);
  if (!rec.frames.empty() && (rec.frames.size() - 1) % every != 0) add(rec.frames.back());
  return {{"dt", every / sc.sim.physics_hz}, {"x", std::move(x)}, {"y", std::move(y)}};
}

Json empty_path() { return {{"dt", kPathPeriod}, {"x", Json::array()}, {"y", Json::array()}}; }

/// One run in this process. `cooperative_deadline`: stop the run between physics steps once
/// the deadline passed and report it hung (thread isolation; processes are killed instead).
RunOutput run_here(const RunJob& job, const std::string& fault, Clock::time_point deadline,
                   bool cooperative_deadline, double budget) {
  sim::Scenario sc = *job.scenario;
  sc.seed = job.seed;
  bool first_step = true, hung = false;
  sim::RunOptions opt;
  opt.on_step = [&](double) {
    if (first_step) {
      first_step = false;
      if (fault == "error") throw std::runtime_error("fault injected by RAMP_BATCH_FAULT");
      if (fault == "crash") {
        std::signal(SIGSEGV, SIG_DFL);  // die by the signal even under a sanitizer's handler
        std::raise(SIGSEGV);
      }
      if (fault == "hang")
        while (!cooperative_deadline || Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (cooperative_deadline && Clock::now() >= deadline) {
      hung = true;
      return false;
    }
    return true;
  };
  const sim::RunResult r = sim::run_scenario(sc, opt);
  if (hung) return {failed_row(sc, job.seed, kOutcomeHung, budget_text(budget)), empty_path()};
  RunOutput out;
  out.row = summary_to_json(r.summary);
  out.row["failure"] = "";
  out.path = path_json(r.recording, sc);
  return out;
}

// ---- thread isolation ----

std::vector<RunOutput> execute_in_threads(const std::vector<RunJob>& jobs, const RunnerOptions& opt,
                                          const std::vector<Fault>& faults) {
  std::vector<RunOutput> out(jobs.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex m;
  std::condition_variable cv;
  auto work = [&] {
    for (std::size_t i; (i = next++) < jobs.size();) {
      const RunJob& job = jobs[i];
      const double budget = budget_of(job, opt);
      const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget));
      RunOutput o;
      try {
        o = run_here(job, fault_for(faults, job.seed), deadline, true, budget);
      } catch (const std::exception& e) {
        o = {failed_row(*job.scenario, job.seed, kOutcomeError, e.what()), empty_path()};
      }
      std::lock_guard<std::mutex> g(m);
      out[i] = std::move(o);
      ++done;
      cv.notify_one();
    }
  };
  std::vector<std::thread> workers;
  const int n = std::max(1, std::min<int>(opt.jobs, static_cast<int>(jobs.size())));
  for (int k = 0; k < n; ++k) workers.emplace_back(work);
  {
    std::unique_lock<std::mutex> g(m);
    while (done < jobs.size()) {
      cv.wait_for(g, std::chrono::milliseconds(250));
      const std::size_t d = done;
      g.unlock();
      if (opt.on_progress) opt.on_progress(d, jobs.size());
      g.lock();
    }
  }
  for (auto& w : workers) w.join();
  return out;
}

// ---- process isolation: a pool of forked workers ----
//
// Protocol: the parent writes a run's index (8 bytes) to a worker's request pipe; the worker
// runs it and writes back one frame, an 8-byte length and a JSON object: {"row", "path"} or
// {"error": message}. End of file on the request pipe ends the worker. A worker that dies or
// overruns its run's budget is reaped (killed) and replaced by a new fork.

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t w = ::write(fd, p, size);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    size -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size) {
  char* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t r = ::read(fd, p, size);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    size -= static_cast<std::size_t>(r);
  }
  return true;
}

[[noreturn]] void worker_main(const std::vector<RunJob>& jobs, const std::vector<Fault>& faults, int req_fd,
                              int res_fd, int err_fd) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // die with the batch
  ::dup2(err_fd, STDERR_FILENO);
  std::uint64_t index = 0;
  while (read_all(req_fd, &index, sizeof index)) {
    std::string frame;
    try {
      const RunJob& job = jobs.at(index);
      const RunOutput o = run_here(job, fault_for(faults, job.seed), Clock::time_point::max(), false, 0.0);
      frame = Json{{"row", o.row}, {"path", o.path}}.dump();
    } catch (const std::exception& e) {
      frame = Json{{"error", e.what()}}.dump();
    } catch (...) {
      frame = Json{{"error", "unknown exception"}}.dump();
    }
    const std::uint64_t size = frame.size();
    if (!write_all(res_fd, &size, sizeof size) || !write_all(res_fd, frame.data(), frame.size())) break;
  }
  ::_exit(0);  // no atexit handlers or static destructors of the parent's libraries
}

struct Worker {
  pid_t pid{-1};
  int req_fd{-1}, res_fd{-1}, err_fd{-1};
  bool busy{false};
  std::size_t index{0};  ///< the run in progress when busy
  std::string res, err;  ///< bytes received; err since the run in progress began
  Clock::time_point deadline;
  double budget{0.0};
};

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

/// Read what is available; closes the fd at end of file or on an error.
void drain(int& fd, std::string& into) {
  char buf[65536];
  while (fd >= 0) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r > 0) into.append(buf, static_cast<std::size_t>(r));
    else if (r < 0 && errno == EAGAIN) return;
    else if (!(r < 0 && errno == EINTR)) close_fd(fd);
  }
}

/// The last non-empty line of a worker's stderr, at most 300 characters.
std::string last_line(const std::string& text) {
  const std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  const std::size_t nl = text.rfind('\n', end);
  const std::size_t begin = nl == std::string::npos ? 0 : nl + 1;
  std::string line = text.substr(begin, end - begin + 1);
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line;
}

/// Fork a worker. It closes its copies of the other workers' pipes: holding another worker's
/// request pipe open would keep that worker from seeing the end of its requests.
Worker spawn_worker(const std::vector<RunJob>& jobs, const std::vector<Fault>& faults,
                    const std::vector<Worker>& others) {
  int req[2], res[2], err[2];
  if (::pipe2(req, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  if (::pipe2(res, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(req[1]);
    ::close(res[0]);
    ::close(err[0]);
    for (const Worker& o : others)
      for (int fd : {o.req_fd, o.res_fd, o.err_fd})
        if (fd >= 0) ::close(fd);
    worker_main(jobs, faults, req[0], res[1], err[1]);
  }
  ::close(req[0]);
  ::close(res[1]);
  ::close(err[1]);
  for (int fd : {res[0], err[0]}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  Worker w;
  w.pid = pid;
  w.req_fd = req[1];
  w.res_fd = res[0];
  w.err_fd = err[0];
  return w;
}

/// Close a worker's pipes and reap it (killed first if `kill`); returns its wait status and
/// counts its largest resident memory in `stats`.
int reap(Worker& w, bool kill, RunnerStats& stats) {
  if (kill) ::kill(w.pid, SIGKILL);
  close_fd(w.req_fd);
  int status = 0;
  rusage usage{};
  while (::wait4(w.pid, &status, 0, &usage) < 0 && errno == EINTR) {}
  stats.max_rss_kb = std::max(stats.max_rss_kb, static_cast<long>(usage.ru_maxrss));
  drain(w.res_fd, w.res);
  drain(w.err_fd, w.err);
  close_fd(w.res_fd);
  close_fd(w.err_fd);
  w.pid = -1;
  return status;
}

/// The output of a run whose worker died with `status` before answering.
RunOutput died(const RunJob& job, const Worker& w, int status) {
  const std::string said = last_line(w.err);
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    std::string why = "signal " + std::to_string(sig) + " (" + ::strsignal(sig) + ")";
    if (!said.empty()) why += ": " + said;
    return {failed_row(*job.scenario, job.seed, kOutcomeCrashed, why), empty_path()};
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return {failed_row(*job.scenario, job.seed, kOutcomeError,
                     "the worker exited with code " + std::to_string(code) + (said.empty() ? "" : ": " + said)),
          empty_path()};
}

/// A complete answer frame at the front of `buf`, removed from it; false if not all there.
bool take_frame(std::string& buf, std::string& frame) {
  std::uint64_t size = 0;
  if (buf.size() < sizeof size) return false;
  std::memcpy(&size, buf.data(), sizeof size);
  if (buf.size() < sizeof size + size) return false;
  frame = buf.substr(sizeof size, size);
  buf.erase(0, sizeof size + size);
  return true;
}

RunOutput answer(const RunJob& job, const std::string& frame) {
  try {
    const Json j = Json::parse(frame);
    if (j.contains("error")) return {failed_row(*job.scenario, job.seed, kOutcomeError, j["error"].get<std::string>()), empty_path()};
    return {j.at("row"), j.at("path")};
  } catch (const std::exception& e) {
    return {failed_row(*job.scenario, job.seed, kOutcomeError, std::string("unreadable result: ") + e.what()), empty_path()};
  }
}

std::vector<RunOutput> execute_in_processes(const std::vector<RunJob>& jobs, const RunnerOptions& opt,
                                            const std::vector<Fault>& faults, RunnerStats& stats) {
  std::vector<RunOutput> out(jobs.size());
  const std::size_t pool = std::min<std::size_t>(std::max(1, opt.jobs), jobs.size());
  std::vector<Worker> workers(pool);
  std::size_t next = 0, done = 0;
  auto last_report = Clock::now();
  const auto record = [&](std::size_t index, RunOutput o) {
    out[index] = std::move(o);
    ++done;
  };
  while (done < jobs.size()) {
    // Give every idle worker a run; start (or restart) workers while runs are left.
    for (Worker& w : workers) {
      if (next >= jobs.size()) break;
      if (w.pid < 0) {
        w = spawn_worker(jobs, faults, workers);
        ++stats.workers_started;
      }
      if (w.busy) continue;
      const std::uint64_t index = next++;
      w.busy = true;
      w.index = index;
      w.err.clear();
      w.budget = budget_of(jobs[index], opt);
      w.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(w.budget));
      if (!write_all(w.req_fd, &index, sizeof index)) {  // died while idle: a fresh worker takes the run
        reap(w, true, stats);
        w = spawn_worker(jobs, faults, workers);
        ++stats.workers_started;
        w.busy = true;
        w.index = index;
        w.budget = budget_of(jobs[index], opt);
        w.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(w.budget));
        if (!write_all(w.req_fd, &index, sizeof index)) throw std::runtime_error("cannot reach a new batch worker");
      }
    }
    // Wait for answers, messages, a worker's end or the nearest deadline, at most 250 ms.
    std::vector<pollfd> fds;
    auto wake = Clock::now() + std::chrono::milliseconds(250);
    for (const Worker& w : workers) {
      if (w.pid < 0) continue;
      for (int fd : {w.res_fd, w.err_fd})
        if (fd >= 0) fds.push_back({fd, POLLIN, 0});
      if (w.busy) wake = std::min(wake, w.deadline);
    }
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(wake - Clock::now()).count();
    ::poll(fds.data(), fds.size(), static_cast<int>(std::max<long long>(0, wait_ms) + 1));

    bool ended = false;
    for (Worker& w : workers) {
      if (w.pid < 0) continue;
      drain(w.err_fd, w.err);
      drain(w.res_fd, w.res);
      std::string frame;
      if (w.busy && take_frame(w.res, frame)) {
        record(w.index, answer(jobs[w.index], frame));
        w.busy = false;
        ended = true;
      }
      if (w.res_fd < 0) {  // the worker is gone
        const int status = reap(w, false, stats);
        if (w.busy) {
          record(w.index, died(jobs[w.index], w, status));
          ended = true;
        }
        w = Worker{};
      } else if (w.busy && Clock::now() >= w.deadline) {
        reap(w, true, stats);
        record(w.index, {failed_row(*jobs[w.index].scenario, jobs[w.index].seed, kOutcomeHung, budget_text(w.budget)),
                         empty_path()});
        ended = true;
        w = Worker{};
      }
    }
    if (opt.on_progress && (ended || Clock::now() - last_report >= std::chrono::milliseconds(250))) {
      opt.on_progress(done, jobs.size());
      last_report = Clock::now();
    }
  }
  for (Worker& w : workers)
    if (w.pid >= 0) reap(w, false, stats);  // end of file on its requests ends it
  return out;
}

}  // namespace

Json failed_row(const sim::Scenario& scenario, std::uint64_t seed, const std::string& outcome, const std::string& why) {
  Json row = summary_to_json(sim::RunSummary{});
  null_leaves(row);
  row["scenario"] = scenario.name;
  row["seed"] = seed;
  row["mode"] = scenario.planner.mode;
  row["outcome"] = outcome;
  row["failure"] = why;
  return row;
}

void check_fault_environment() { parse_faults(); }

std::vector<RunOutput> execute_runs(const std::vector<RunJob>& jobs, const RunnerOptions& options,
                                    RunnerStats* stats) {
  const std::vector<Fault> faults = parse_faults();
  RunnerStats local;
  RunnerStats& st = stats ? *stats : local;
  st = RunnerStats{};
  if (jobs.empty()) return {};
  if (options.isolation == Isolation::process) return execute_in_processes(jobs, options, faults, st);
  std::vector<RunOutput> out = execute_in_threads(jobs, options, faults);
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  st.max_rss_kb = usage.ru_maxrss;
  return out;
}

}  // namespace ramp::app
