// The sumo-gui back end: a sumo-gui process of ours, driven through libtraci (TraCI on a local port), and the
// shapes of the live view. libtraci's own Simulation::start launches through a shell and retries for a
// minute without noticing that sumo-gui died; here we launch it, so that we can tell when it exits, stop
// waiting at a deadline, and reap it.
#include <libsumo/libtraci.h>

#include <fcntl.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <map>
#include <thread>

#include "sim/sumo_bridge_impl.hpp"

extern char** environ;

namespace pfdrive::sim {

namespace {

struct LibtraciApi {
  using Simulation = libtraci::Simulation;
  using Edge = libtraci::Edge;
  using Lane = libtraci::Lane;
  using Route = libtraci::Route;
  using Vehicle = libtraci::Vehicle;
  using VehicleType = libtraci::VehicleType;

  // libtraci's Simulation::getCollisions (SUMO 1.15) is a stub that returns nothing; the step's colliding
  // vehicles are there: when `id` is one of them, the others are taken as its partners. SUMO names a lasting
  // collision there in fewer steps than in getCollisions (a rear-end run: 29 against 218 steps flagged in
  // trace.csv); the collision episodes of metrics.json came out the same.
  static std::vector<std::string> collidedWith(const std::string& id) {
    std::vector<std::string> ids = libtraci::Simulation::getCollidingVehiclesIDList();
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) return {};
    std::erase(ids, id);
    return ids;
  }
};

using Clock = std::chrono::steady_clock;
// sumo-gui loads our nets and opens its window in 1-3 s; past this it is not coming.
constexpr std::chrono::seconds kConnectTimeout{30};
constexpr std::chrono::milliseconds kConnectPoll{100};
// After the close command sumo-gui quits by itself (--quit-on-end); past this it is terminated.
constexpr std::chrono::seconds kQuitTimeout{10};
constexpr const char* kView = "View #0";
constexpr const char* kWindowSize = "1280,800";
// sumo-gui's zoom while it follows the ego [%]: about 130 m across the window.
constexpr double kFollowZoom = 250.0;
constexpr const char* kShapeType = "pfdrive";

// A TCP port free on localhost now (the kernel's choice).
int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0;
  const int err = errno;
  if (fd >= 0) ::close(fd);
  if (!ok) throw SimulatorError(std::string("--gui: no free local port for TraCI: ") + std::strerror(err));
  return ntohs(addr.sin_port);
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

// The sumo-gui process: its messages go to the terminal (stdout to /dev/null: SUMO's own log has them).
class GuiProcess {
 public:
  explicit GuiProcess(const std::vector<std::string>& cmd) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    std::vector<char*> argv;
    for (const std::string& a : cmd) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int err = posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (err != 0) {
      throw SimulatorError(std::string("--gui: cannot start sumo-gui: ") + std::strerror(err) +
                           " (it comes with Debian's package sumo)");
    }
  }
  ~GuiProcess() { stop(std::chrono::seconds(0)); }
  GuiProcess(const GuiProcess&) = delete;
  GuiProcess& operator=(const GuiProcess&) = delete;

  // True once the process has ended; `status` is how.
  bool exited(int* status) {
    if (pid_ <= 0) return true;
    if (::waitpid(pid_, status, WNOHANG) == pid_) {
      pid_ = -1;
      return true;
    }
    return false;
  }
  // Waits up to `grace` for the process to end, then terminates it.
  void stop(std::chrono::seconds grace) {
    int status = 0;
    const auto deadline = Clock::now() + grace;
    while (!exited(&status) && Clock::now() < deadline) std::this_thread::sleep_for(kConnectPoll);
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
    }
  }

 private:
  pid_t pid_ = -1;
};

template <typename F>
void guiCall(const std::string& what, F&& f) {
  detail::sumoCall("sumo-gui: " + what, std::forward<F>(f));
}

libsumo::TraCIColor traciColour(Colour c) { return libsumo::TraCIColor(c.r, c.g, c.b, c.a); }

class GuiBridge final : public BridgeImpl<LibtraciApi> {
 public:
  GuiBridge(std::unique_ptr<GuiProcess> process, std::string ego_id)
      : BridgeImpl(std::move(ego_id)), process_(std::move(process)) {}
  ~GuiBridge() override { GuiBridge::close(); }

  void close() override {
    BridgeImpl::close();
    if (process_) process_->stop(kQuitTimeout);
  }

  void step() override {
    BridgeImpl::step();
    if (!following_ && egoPresent()) {
      // The view follows the ego, close enough to see the plan and the particles.
      following_ = true;
      guiCall("following the ego", [this] {
        libtraci::GUI::trackVehicle(kView, egoId());
        libtraci::GUI::setZoom(kView, kFollowZoom);
      });
    }
  }

  bool hasGui() const override { return true; }

  void drawLine(const std::string& id, const std::vector<geometry::Vec2>& points, Colour c, double width_m,
                int layer) override {
    libsumo::TraCIPositionVector shape;
    for (const geometry::Vec2& p : points) shape.value.push_back(position(p));
    guiCall("drawing " + id, [&] { setPolygon(id, shape, c, false, layer, width_m); });
  }

  // Each dot is a small filled square: a polygon has its size in metres on every zoom, a POI does not.
  void drawPoints(const std::string& group, const std::vector<geometry::Vec2>& points, Colour c, double size_m,
                  int layer) override {
    std::size_t& shown = dots_shown_[group];
    const double h = 0.5 * size_m;
    guiCall("drawing " + group, [&] {
      libsumo::TraCIPositionVector square;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const geometry::Vec2& p = points[i];
        square.value = {position(p + geometry::Vec2(-h, -h)), position(p + geometry::Vec2(h, -h)),
                        position(p + geometry::Vec2(h, h)), position(p + geometry::Vec2(-h, h))};
        setPolygon(group + "_" + std::to_string(i), square, c, true, layer, 0.1);
      }
      for (std::size_t i = points.size(); i < shown; ++i) {
        const std::string id = group + "_" + std::to_string(i);
        libtraci::Polygon::remove(id, layer);
        polygon_colours_.erase(id);
      }
    });
    shown = points.size();
  }

  void screenshot(const std::filesystem::path& png) override {
    guiCall("screenshot", [&] { libtraci::GUI::screenshot(kView, png.string()); });
  }

 private:
  std::unique_ptr<GuiProcess> process_;
  bool following_ = false;
  std::map<std::string, Colour> polygon_colours_;  // the polygons drawn now, by id
  std::map<std::string, std::size_t> dots_shown_;  // per group: dots <group>_0 ... drawn now

  static libsumo::TraCIPosition position(const geometry::Vec2& p) {
    libsumo::TraCIPosition q;
    q.x = p.x();
    q.y = p.y();
    return q;
  }
  // Adds the polygon, or moves (and recolours) it when it is drawn already.
  void setPolygon(const std::string& id, const libsumo::TraCIPositionVector& shape, Colour c, bool fill, int layer,
                  double width_m) {
    const auto [it, added] = polygon_colours_.try_emplace(id, c);
    if (added) {
      libtraci::Polygon::add(id, shape, traciColour(c), fill, kShapeType, layer, width_m);
      return;
    }
    libtraci::Polygon::setShape(id, shape);
    if (it->second != c) {
      libtraci::Polygon::setColor(id, traciColour(c));
      it->second = c;
    }
  }
};

}  // namespace

std::unique_ptr<SumoBridge> detail::startGui(const SumoOptions& options) {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw InputError("--gui: no X display (DISPLAY is not set); run on a desktop or under xvfb-run");
  }
  // A sumo-gui that went away mid-run must end the run with an error, not kill it by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  const int port = freePort();
  std::vector<std::string> cmd = {"sumo-gui"};
  const std::vector<std::string> args = sumoArguments(options);
  cmd.insert(cmd.end(), args.begin(), args.end());
  cmd.insert(cmd.end(), {"--remote-port", std::to_string(port), "--start", "--quit-on-end", "--delay",
                         num(options.gui_delay_ms), "--window-size", kWindowSize});
  auto process = std::make_unique<GuiProcess>(cmd);

  // Connect, polling; never for ever: give up when sumo-gui exits or has not answered by the deadline.
  const auto deadline = Clock::now() + kConnectTimeout;
  for (;;) {
    int status = 0;
    if (process->exited(&status)) {
      throw SimulatorError("--gui: sumo-gui ended (" + describeStatus(status) +
                           ") before accepting the TraCI connection; is DISPLAY=" + display +
                           " a working X display? See its messages above and in " + options.log_file.string());
    }
    try {
      libtraci::Simulation::init(port, 0);
      break;
    } catch (const std::exception&) {
      // Not listening yet.
    }
    if (Clock::now() > deadline) {
      throw SimulatorError("--gui: sumo-gui did not accept the TraCI connection within " +
                           std::to_string(kConnectTimeout.count()) + " s");
    }
    std::this_thread::sleep_for(kConnectPoll);
  }
  return std::make_unique<GuiBridge>(std::move(process), options.ego_id);
}

}  // namespace pfdrive::sim
