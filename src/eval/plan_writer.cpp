#include "eval/plan_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/errors.hpp"

namespace pfdrive::eval {

PlanWriter::PlanWriter(const std::filesystem::path& file, const std::filesystem::path& particles_file) : out_(file) {
  if (!out_) {
    throw InputError(file.string() + ": cannot create file");
  }
  if (!particles_file.empty()) {
    particles_.open(particles_file);
    if (!particles_) throw InputError(particles_file.string() + ": cannot create file");
    particles_ << "cycle,t_cycle_s,k,t_s,x_m,y_m\n";
  }
  out_ << "cycle,t_cycle_s,status,mode,calls,calls_added,tree_nodes,cost,k,t_s,x_m,y_m,psi_rad,v_mps,delta_rad,"
          "a_mps2,delta_dot_rad_s\n";
}

void PlanWriter::write(double t_cycle_s, const planner::PlanResult& r) {
  const planner::Trajectory& t = r.trajectory;
  char buf[512];
  for (std::size_t k = 0; k < t.x.size(); ++k) {
    const model::State& x = t.x[k];
    const model::Input u = k < t.u.size() ? t.u[k] : model::Input::Zero();
    std::snprintf(buf, sizeof(buf), "%d,%.3f,%s,%s,%d,%d,%d,%.4f,%zu,%.3f,%.4f,%.4f,%.6f,%.4f,%.6f,%.4f,%.6f\n", cycle_,
                  t_cycle_s, planner::statusName(r.status), planner::modeName(r.mode), r.diag.calls, r.diag.calls_added,
                  r.diag.tree_nodes, t.cost, k, t.t0_s + t.dt_s * static_cast<double>(k), x[0], x[1], x[2], x[3], x[4],
                  u[0], u[1]);
    out_ << buf;
  }
  out_.flush();
  if (particles_.is_open()) {
    for (const planner::ParticlePoint& p : r.particles) {
      std::snprintf(buf, sizeof(buf), "%d,%.3f,%d,%.3f,%.3f,%.3f\n", cycle_, t_cycle_s, p.k, p.t_s, p.x_m, p.y_m);
      particles_ << buf;
    }
    particles_.flush();
  }
  ++cycle_;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size()));
  const std::size_t i = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return values[std::min(i, values.size() - 1)];
}

}  // namespace pfdrive::eval
