#include "app/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "app/bench.hpp"
#include "app/embedded.hpp"
#include "common/errors.hpp"
#include "scenario/generator.hpp"
#include "scenario/loader.hpp"
#include "sim/sumo_bridge.hpp"

namespace pfdrive::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Rewrites the file only when its content changes: a resumed sweep keeps its finished runs.
void writeIfChanged(const fs::path& file, const std::string& text) {
  if (fs::exists(file) && readText(file) == text) return;
  std::ofstream(file, std::ios::binary) << text;
}

double number(const json& m, const char* key, double otherwise) {
  return m.is_object() && m.contains(key) && m[key].is_number() ? m[key].get<double>() : otherwise;
}

struct PlannerTally {
  int runs = 0;
  int failed = 0;            // the process crashed or could not run
  int simulator_errors = 0;  // exit 3
  int episodes_with_collision = 0;
  int collisions = 0;
  int collisions_ego_at_fault = 0;
  int episodes_with_departure = 0;
  int departures = 0;
  long fallbacks = 0;
  long brake_fallbacks = 0;
  int expectations_met = 0;
  std::vector<double> min_ttc;  // per episode with a finite TTC
  double speed_sum = 0.0;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)))];
}

void writeReports(const SweepOptions& o, const std::vector<BenchRun>& runs) {
  std::map<std::string, PlannerTally> tally;
  std::ofstream csv(o.bench.out_dir / "sweep.csv");
  csv << "episode,planner,outcome,exit_code,collisions,collisions_ego_at_fault,road_departures,fallbacks,"
         "min_ttc_s,mean_speed_mps,collision_log\n";
  for (const BenchRun& r : runs) {
    const std::optional<BenchRecord> rec = readBenchRecord(o.bench.out_dir / "runs" / r.id);
    if (!rec) continue;
    PlannerTally& t = tally[r.planner];
    ++t.runs;
    const json& m = rec->metrics;
    const bool ran = m.is_object() && (rec->exit_code == 0 || rec->exit_code == 1 || rec->exit_code == 3);
    if (!ran) {
      ++t.failed;
      csv << rec->scenario << "," << r.planner << ",failed," << rec->exit_code << ",,,,,,,\n";
      continue;
    }
    if (rec->exit_code == 3) ++t.simulator_errors;
    const int collisions = static_cast<int>(number(m, "collisions", 0));
    const int at_fault = static_cast<int>(number(m, "collisions_ego_at_fault", 0));
    const int departures = static_cast<int>(number(m, "road_departures", 0));
    const double ttc = m.contains("ttc") && m["ttc"]["min_s"].is_number() ? m["ttc"]["min_s"].get<double>()
                                                                          : std::numeric_limits<double>::infinity();
    t.collisions += collisions;
    t.collisions_ego_at_fault += at_fault;
    t.episodes_with_collision += collisions > 0 ? 1 : 0;
    t.departures += departures;
    t.episodes_with_departure += departures > 0 ? 1 : 0;
    t.fallbacks += static_cast<long>(number(m, "fallbacks", 0));
    t.brake_fallbacks += static_cast<long>(number(m, "fallbacks_brake", 0));
    t.expectations_met += m.value("expectations_met", false) ? 1 : 0;
    if (std::isfinite(ttc)) t.min_ttc.push_back(ttc);
    t.speed_sum += number(m, "mean_speed_mps", 0.0);
    std::string log;
    for (const auto& c : m.value("collision_log", json::array())) {
      log += (log.empty() ? "" : "; ") + fixed(c["t_s"].get<double>(), 2) + " s " + c["what"].get<std::string>();
    }
    csv << rec->scenario << "," << r.planner << "," << rec->outcome << "," << rec->exit_code << "," << collisions << ","
        << at_fault << "," << departures << "," << number(m, "fallbacks", 0) << ","
        << (std::isfinite(ttc) ? fixed(ttc, 3) : "") << "," << fixed(number(m, "mean_speed_mps", 0.0), 3) << ",\""
        << log << "\"\n";
  }

  std::ofstream md(o.bench.out_dir / "sweep.md");
  md << "| planner | episodes | failed | sim. errors | with collision | ego at fault | not ego's fault | "
        "with departure | departures | fallbacks / ep. | brake fallbacks | min TTC [s] | TTC p5 [s] | "
        "mean speed [m/s] | expectations met |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& p : o.bench.planners) {
    const PlannerTally& t = tally[p];
    const int ran = t.runs - t.failed;
    const auto per = [&](double v) { return ran > 0 ? v / ran : 0.0; };
    md << "| " << p << " | " << t.runs << " | " << t.failed << " | " << t.simulator_errors << " | "
       << t.episodes_with_collision << " | " << t.collisions_ego_at_fault << " | "
       << t.collisions - t.collisions_ego_at_fault << " | " << t.episodes_with_departure << " | " << t.departures
       << " | " << fixed(per(static_cast<double>(t.fallbacks)), 2) << " | " << t.brake_fallbacks << " | "
       << (t.min_ttc.empty() ? "–" : fixed(quantile(t.min_ttc, 0.0), 2)) << " | "
       << (t.min_ttc.empty() ? "–" : fixed(quantile(t.min_ttc, 0.05), 2)) << " | " << fixed(per(t.speed_sum), 2)
       << " | " << t.expectations_met << " |\n";
  }
  md << "\n"
     << o.episodes << " episodes of " << fixed(o.duration_s, 0) << " s from seed " << o.seed
     << " (episodes/ep_NNNN.yaml). Collisions are contact episodes with an OV; the ego is not at fault when it "
        "was standing, was hit from behind, or the OV cut in with a TTC below 2 s (collision_log in each run's "
        "metrics.json says which). min TTC: the smallest over all episodes; TTC p5: the 5th "
        "percentile of the episodes' minima. Per-episode rows: sweep.csv.\n";
}

}  // namespace

int runSweep(const SweepOptions& o) {
  if (o.episodes < 1 || o.episodes > 100000) throw InputError("--episodes: must be in 1..100000");
  if (!(std::isfinite(o.duration_s) && o.duration_s >= 15.0 && o.duration_s <= 3600.0)) {
    throw InputError("--duration: must be in 15..3600 s for a sweep episode");
  }
  const fs::path episodes_dir = o.bench.out_dir / "episodes";
  std::error_code ec;
  fs::create_directories(episodes_dir, ec);
  if (ec) throw InputError(o.bench.out_dir.string() + ": cannot create the sweep directory: " + ec.message());

  // The embedded default net, and its circuit as SUMO builds it.
  const EmbeddedScenario& e = embeddedDefault();
  const fs::path net = o.bench.out_dir / e.net_name;
  writeIfChanged(net, e.net_xml);
  scenario::EpisodeSpec spec;
  {
    sim::SumoOptions so;
    so.net = net;
    so.net_display = net.string();
    const std::unique_ptr<sim::SumoBridge> bridge = sim::SumoBridge::start(so);
    spec.route = bridge->circuitEdges({}, net.string() + ": route");
    const road::Road road = bridge->buildRoad(spec.route, net.string() + ": net");
    spec.circuit_length_m = road.length();
    spec.lanes = road.laneCount();
    bridge->close();
  }
  spec.sweep_seed = o.seed;
  spec.duration_s = o.duration_s;
  spec.preferred_lane = spec.lanes - 1;
  spec.net = "../" + e.net_name;

  BenchOptions bo = o.bench;
  bo.seeds = {o.seed};
  for (int i = 0; i < o.episodes; ++i) {
    spec.index = i;
    char name[32];
    std::snprintf(name, sizeof(name), "ep_%04d.yaml", i);
    const fs::path file = fs::absolute(episodes_dir / name);
    writeIfChanged(file, scenario::generateEpisode(spec));
    // The generator's output goes through the same checks as a hand-written scenario.
    const scenario::Scenario s = scenario::loadScenario(file);
    scenario::validateAgainstRoad(s, spec.lanes, spec.circuit_length_m);
    bo.scenarios.push_back(file);
  }
  if (!o.bench.quiet) {
    std::fprintf(stderr, "sweep: %d episodes in %s\n", o.episodes, episodes_dir.string().c_str());
  }
  if (o.generate_only) return 0;

  const int rc = runBench(bo);
  writeReports(o, planRuns(bo));
  if (!o.bench.quiet) {
    std::fprintf(stderr, "sweep: %s/sweep.md, %s/sweep.csv\n", bo.out_dir.string().c_str(),
                 bo.out_dir.string().c_str());
  }
  return rc;
}

}  // namespace pfdrive::app
