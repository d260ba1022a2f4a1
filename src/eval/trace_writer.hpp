#pragma once
// trace.csv: one row per simulation step, flushed as the run goes so a crash loses at most a second.
#include <filesystem>
#include <fstream>
#include <string>

#include "model/vehicle_model.hpp"

namespace pfdrive::eval {

struct TraceRow {
  double t_s = 0.0;
  model::State x = model::State::Zero();
  model::Input u = model::Input::Zero();  // applied from t_s on
  int lane = -1;
  double s_m = 0.0;
  double d_m = 0.0;
  double distance_m = 0.0;
  std::string nearest_ov;
  double gap_m = 0.0;  // to nearest_ov; empty cell when there is none
  bool collision = false;
  bool off_road = false;
  // With a planner: the plan's reference steering and speed at t_s, and the tracker's predicted ones
  // (empty cells when absent).
  bool has_reference = false;
  double ref_delta_rad = 0.0;
  double ref_v_mps = 0.0;
  bool has_prediction = false;
  double pred_delta_rad = 0.0;
  double pred_v_mps = 0.0;
  // Where the nearest OV is along the road: its centre's arc length minus the ego's, + ahead [m]
  // (empty when there is none); and the leader: the nearest OV ahead reaching into the ego's lane, its
  // bumper-to-bumper gap along the road and its speed (empty cells when there is none).
  double nearest_ds_m = 0.0;
  std::string lead_ov;
  double lead_gap_m = 0.0;
  double lead_v_mps = 0.0;
  // A junction holding the ego at its stop line (driver/right_of_way.hpp): the reason ("red light", "yield",
  // ...) and the distance from the front bumper to the line [m]; empty cells when none does.
  std::string hold;
  double hold_m = 0.0;
};

class TraceWriter {
 public:
  // Throws InputError when the file cannot be created.
  TraceWriter(const std::filesystem::path& file, int flush_every_rows);
  void write(const TraceRow& r);
  void flush();

 private:
  std::ofstream out_;
  int flush_every_;
  int since_flush_ = 0;
};

}  // namespace pfdrive::eval
