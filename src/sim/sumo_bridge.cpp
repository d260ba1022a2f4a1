// The headless back end: SUMO inside this process through libsumo, and what both back ends share.
#include "sim/sumo_bridge.hpp"

#include <libsumo/libsumo.h>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <functional>
#include <new>
#include <system_error>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "sim/sumo_bridge_impl.hpp"

namespace pfdrive::sim {

namespace {

struct LibsumoApi {
  using Simulation = libsumo::Simulation;
  using Edge = libsumo::Edge;
  using Lane = libsumo::Lane;
  using Route = libsumo::Route;
  using Vehicle = libsumo::Vehicle;
  using VehicleType = libsumo::VehicleType;

  static std::vector<std::string> collidedWith(const std::string& id) {
    std::vector<std::string> out;
    for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
      if (c.collider == id) {
        out.push_back(c.victim);
      } else if (c.victim == id) {
        out.push_back(c.collider);
      }
    }
    return out;
  }
};

// While it lives, what this process writes to stderr goes to a temporary file; text() returns it. SUMO
// prints the reason it refuses to start there and throws only "Process Error" or the like.
class StderrCapture {
 public:
  StderrCapture() {
    std::fflush(stderr);
    file_ = std::tmpfile();
    saved_ = dup(STDERR_FILENO);
    if (file_ != nullptr && saved_ >= 0) dup2(fileno(file_), STDERR_FILENO);
  }
  ~StderrCapture() {
    restore();
    if (file_ != nullptr) std::fclose(file_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Restores stderr, writes what was captured to it (nothing is lost) and returns it.
  std::string release() {
    restore();
    std::string text;
    if (file_ != nullptr) {
      std::fflush(file_);
      std::rewind(file_);
      char buf[4096];
      for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), file_)) > 0;) text.append(buf, n);
    }
    std::fputs(text.c_str(), stderr);
    return text;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, STDERR_FILENO);
    close(saved_);
    saved_ = -1;
  }
  std::FILE* file_ = nullptr;
  int saved_ = -1;
};

// SUMO's own reason, from what it printed: its "Error: " lines, joined, without the prefix.
std::string sumoReason(const std::string& printed) {
  std::istringstream in(printed);
  std::string reason;
  bool in_error = false;  // an error's message goes on over the indented lines after it
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Error: ", 0) == 0) {
      const std::string what = line.substr(7);
      in_error = what != "Quitting (on error).";
      if (in_error) reason += (reason.empty() ? "" : "; ") + what;
    } else if (in_error && !line.empty() && line.front() == ' ') {
      reason += line;
    } else {
      in_error = false;
    }
  }
  return reason;
}

// Text of SUMO's on one line: its line breaks become spaces, runs of them one.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  text.erase(std::unique(text.begin(), text.end(), [](char a, char b) { return a == ' ' && b == ' '; }), text.end());
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// The files' paths, `separator` between them.
std::string joinedPaths(const std::vector<std::filesystem::path>& files, const std::string& separator) {
  std::string list;
  for (const auto& f : files) list += (list.empty() ? "" : separator) + f.string();
  return list;
}

// The start of the message when SUMO refuses what it was given: the net, and the demand files when there are any
// (SUMO's own reason, which follows, names the file at fault).
std::string cannotLoad(const SumoOptions& options) {
  if (options.demand.empty()) return options.net_display + ": SUMO cannot load the net " + options.net.string();
  const scenario::SumoInputs& d = options.demand;
  std::vector<std::filesystem::path> all = d.routes;
  all.insert(all.end(), d.additional.begin(), d.additional.end());
  std::string files = joinedPaths(all, ", ");
  if (!d.config.empty()) files = d.config.string() + (files.empty() ? "" : " and " + files);
  return options.demand_display + ": SUMO cannot load " + files + " with the net " + options.net.string();
}

// Every file of the demand exists: "<scenario>: sumo.routes[1]: file not found: <path>".
void checkDemandFiles(const SumoOptions& options) {
  const auto check = [&](const std::filesystem::path& file, const std::string& key) {
    if (!std::filesystem::is_regular_file(file)) {
      throw InputError(options.demand_display + "." + key + ": file not found: " + file.string());
    }
  };
  const scenario::SumoInputs& d = options.demand;
  if (!d.config.empty()) check(d.config, "config");
  const bool many_routes = d.routes.size() > 1, many_additional = d.additional.size() > 1;
  for (std::size_t i = 0; i < d.routes.size(); ++i) {
    check(d.routes[i], many_routes ? "routes[" + std::to_string(i) + "]" : "routes");
  }
  for (std::size_t i = 0; i < d.additional.size(); ++i) {
    check(d.additional[i], many_additional ? "additional[" + std::to_string(i) + "]" : "additional");
  }
}

// libsumo's command line: "sumo" and the bridge's arguments.
std::vector<std::string> sumoCommand(const SumoOptions& options) {
  std::vector<std::string> cmd = {"sumo"};
  const std::vector<std::string> args = detail::sumoArguments(options);
  cmd.insert(cmd.end(), args.begin(), args.end());
  return cmd;
}

// The line of SUMO's output that says which assertion failed ("... Assertion `x' failed."), from
// "Assertion" on; empty when there is none.
std::string failedAssertion(const std::string& printed) {
  std::istringstream in(printed);
  std::string found;
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find("Assertion");
    if (at != std::string::npos) found = line.substr(at);
  }
  return found;
}

// The keys of the SUMO inputs that a load check has seen load, in memory shared with the processes forked
// after shareLoadChecks(); nullptr before. Slots are written once each (0: not yet); when it is full, checks
// just run.
struct LoadChecks {
  static constexpr std::size_t kSlots = 1024;
  std::atomic<std::uint64_t> used;
  std::atomic<std::uint64_t> keys[kSlots];
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "shared between processes");
LoadChecks* g_load_checks = nullptr;

// What a load check reads: its command and the size and time of every file SUMO is given. Never 0.
std::uint64_t loadCheckKey(const std::vector<std::string>& cmd, const SumoOptions& options) {
  std::string text;
  for (const std::string& arg : cmd) {
    text += arg;
    text += '\0';
  }
  const auto file = [&](const std::filesystem::path& p) {
    std::error_code size_ec;
    std::error_code time_ec;
    const auto size = std::filesystem::file_size(p, size_ec);
    const auto time = std::filesystem::last_write_time(p, time_ec);
    text += p.string() + '\0' + std::to_string(size_ec ? 0 : size) + '\0' +
            std::to_string(time_ec ? 0 : time.time_since_epoch().count()) + '\0';
  };
  file(options.net);
  if (!options.demand.config.empty()) file(options.demand.config);
  for (const std::filesystem::path& p : options.demand.routes) file(p);
  for (const std::filesystem::path& p : options.demand.additional) file(p);
  return std::hash<std::string>{}(text) | 1U;
}

bool seenLoading(std::uint64_t key) {
  if (g_load_checks == nullptr) return false;
  const std::uint64_t n = std::min<std::uint64_t>(g_load_checks->used.load(), LoadChecks::kSlots);
  for (std::uint64_t i = 0; i < n; ++i) {
    if (g_load_checks->keys[i].load() == key) return true;
  }
  return false;
}

void recordLoading(std::uint64_t key) {
  if (g_load_checks == nullptr || seenLoading(key)) return;
  const std::uint64_t slot = g_load_checks->used.fetch_add(1);
  if (slot < LoadChecks::kSlots) g_load_checks->keys[slot].store(key);
}

// Debian's SUMO is built with assertions, and some broken nets fail one while SUMO loads them (a junction
// whose request table does not match its logic fails NLJunctionControlBuilder::addLogicItem's), which
// aborts the whole process. So libsumo loads the net once in a child process first, without outputs: a
// child that does not end by loading it or by SUMO's own error (it dies by a signal, or a handler of the
// parent's, a sanitizer's or a fuzzer's, ends it otherwise) means a net SUMO cannot load, refused with what
// it printed. A net it loads, or refuses with an error, is left to the real start.
void refuseNetsThatAbortSumo(const SumoOptions& options) {
  constexpr int kLoaded = 0;
  constexpr int kRefused = 64;
  SumoOptions bare = options;
  bare.fcd_output.clear();
  bare.log_file.clear();
  bare.ssm_output.clear();
  const std::vector<std::string> cmd = sumoCommand(bare);
  const std::uint64_t key = loadCheckKey(cmd, options);
  if (seenLoading(key)) return;
  int fds[2];
  if (pipe(fds) != 0) return;  // no child to try it in: the start will tell
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return;
  }
  if (pid == 0) {
    for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
    close(fds[0]);
    dup2(fds[1], STDERR_FILENO);
    const int null_fd = open("/dev/null", O_WRONLY);
    if (null_fd >= 0) dup2(null_fd, STDOUT_FILENO);
    int code = kLoaded;
    try {
      libsumo::Simulation::start(cmd);
    } catch (...) {
      code = kRefused;
    }
    _exit(code);
  }
  close(fds[1]);
  std::string printed;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof(buf));
    if (n > 0) {
      printed.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == kLoaded) recordLoading(key);
  if (WIFEXITED(status) && (WEXITSTATUS(status) == kLoaded || WEXITSTATUS(status) == kRefused)) return;
  const std::string reason = sumoReason(printed);
  const std::string assertion = failedAssertion(printed);
  std::string why = reason;
  if (!assertion.empty()) why += (why.empty() ? "" : "; ") + assertion;
  const std::string how = WIFSIGNALED(status) ? std::string("it aborts (") + strsignal(WTERMSIG(status)) + ")"
                                              : "it crashes (exit code " + std::to_string(WEXITSTATUS(status)) + ")";
  throw InputError(cannotLoad(options) + ": " + how + (why.empty() ? "" : ": " + oneLine(why)));
}

}  // namespace

void shareLoadChecks() {
  if (g_load_checks != nullptr) return;
  void* p = mmap(nullptr, sizeof(LoadChecks), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) return;  // each process checks for itself
  g_load_checks = new (p) LoadChecks{};
}

std::vector<std::string> detail::sumoArguments(const SumoOptions& options) {
  std::vector<std::string> args = {"--net-file",
                                   options.net.string(),
                                   "--step-length",
                                   num(options.step_s),
                                   "--seed",
                                   std::to_string(options.seed),
                                   "--collision.action",
                                   "warn",
                                   "--collision.mingap-factor",
                                   "0",
                                   "--time-to-teleport",
                                   "-1",
                                   "--no-warnings",
                                   "true",
                                   "--no-step-log",
                                   "true",
                                   "--duration-log.disable",
                                   "true",
                                   "--xml-validation",
                                   "never",
                                   "--xml-validation.net",
                                   "never"};
  // The config first: the options after it replace its own.
  const scenario::SumoInputs& demand = options.demand;
  if (!demand.config.empty()) args.insert(args.begin(), {"--configuration-file", demand.config.string()});
  if (!demand.routes.empty()) args.insert(args.end(), {"--route-files", joinedPaths(demand.routes, ",")});
  if (!demand.additional.empty()) {
    args.insert(args.end(), {"--additional-files", joinedPaths(demand.additional, ",")});
  }
  if (!options.fcd_output.empty()) {
    args.insert(args.end(), {"--fcd-output", options.fcd_output.string()});
  }
  if (!options.ssm_output.empty()) {
    args.insert(args.end(), {"--device.ssm.explicit", options.ego_id, "--device.ssm.file", options.ssm_output.string(),
                             "--device.ssm.measures", "TTC DRAC PET", "--device.ssm.trajectories", "false"});
  }
  if (!options.log_file.empty()) {
    args.insert(args.end(), {"--log", options.log_file.string()});
  }
  return args;
}

std::unique_ptr<SumoBridge> SumoBridge::start(const SumoOptions& options) {
  if (std::getenv("SUMO_HOME") == nullptr) {
    setenv("SUMO_HOME", PFDRIVE_SUMO_HOME, 0);
  }
  if (!std::filesystem::is_regular_file(options.net)) {
    throw InputError(options.net_display + ": net file not found: " + options.net.string());
  }
  checkDemandFiles(options);
  refuseNetsThatAbortSumo(options);
  if (options.gui) {
    return detail::startGui(options);
  }
  const std::vector<std::string> cmd = sumoCommand(options);
  StderrCapture capture;
  try {
    libsumo::Simulation::start(cmd);
  } catch (const std::exception& e) {
    const std::string reason = sumoReason(capture.release());
    throw InputError(cannotLoad(options) + ": " + oneLine(reason.empty() ? e.what() : reason));
  }
  capture.release();
  if (!libsumo::Simulation::isLoaded()) {
    throw InputError(cannotLoad(options));
  }
  return std::make_unique<BridgeImpl<LibsumoApi>>(options.ego_id);
}

}  // namespace pfdrive::sim
