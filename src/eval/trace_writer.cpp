#include "eval/trace_writer.hpp"

#include <cmath>
#include <cstdio>

#include "common/errors.hpp"

namespace pfdrive::eval {

TraceWriter::TraceWriter(const std::filesystem::path& file, int flush_every_rows)
    : out_(file), flush_every_(std::max(1, flush_every_rows)) {
  if (!out_) {
    throw InputError(file.string() + ": cannot create file");
  }
  out_ << "t_s,x_m,y_m,psi_rad,v_mps,delta_rad,a_mps2,delta_dot_rad_s,lane,s_m,d_m,distance_m,"
          "nearest_ov,gap_m,collision,off_road,ref_delta_rad,ref_v_mps,nmpc_delta_rad,nmpc_v_mps,"
          "nearest_ds_m,lead_ov,lead_gap_m,lead_v_mps,hold,hold_m\n";
}

void TraceWriter::write(const TraceRow& r) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), "%.3f,%.4f,%.4f,%.6f,%.4f,%.6f,%.4f,%.6f,%d,%.3f,%.4f,%.3f,", r.t_s, r.x[0], r.x[1],
                r.x[2], r.x[3], r.x[4], r.u[0], r.u[1], r.lane, r.s_m, r.d_m, r.distance_m);
  out_ << buf << r.nearest_ov << ',';
  if (!r.nearest_ov.empty() && std::isfinite(r.gap_m)) {
    std::snprintf(buf, sizeof(buf), "%.4f", r.gap_m);
    out_ << buf;
  }
  out_ << ',' << (r.collision ? 1 : 0) << ',' << (r.off_road ? 1 : 0) << ',';
  // A steering angle and a speed, or two empty cells.
  auto steerSpeed = [&](bool present, double delta_rad, double v_mps) {
    if (present) {
      std::snprintf(buf, sizeof(buf), "%.6f,%.4f", delta_rad, v_mps);
      out_ << buf;
    } else {
      out_ << ',';
    }
  };
  steerSpeed(r.has_reference, r.ref_delta_rad, r.ref_v_mps);
  out_ << ',';
  steerSpeed(r.has_prediction, r.pred_delta_rad, r.pred_v_mps);
  out_ << ',';
  if (!r.nearest_ov.empty()) {
    std::snprintf(buf, sizeof(buf), "%.3f", r.nearest_ds_m);
    out_ << buf;
  }
  out_ << ',' << r.lead_ov << ',';
  if (!r.lead_ov.empty()) {
    std::snprintf(buf, sizeof(buf), "%.3f,%.3f", r.lead_gap_m, r.lead_v_mps);
    out_ << buf;
  } else {
    out_ << ',';
  }
  out_ << ',' << r.hold << ',';
  if (!r.hold.empty()) {
    std::snprintf(buf, sizeof(buf), "%.3f", r.hold_m);
    out_ << buf;
  }
  out_ << '\n';
  if (++since_flush_ >= flush_every_) {
    flush();
  }
}

void TraceWriter::flush() {
  out_.flush();
  since_flush_ = 0;
}

}  // namespace pfdrive::eval
