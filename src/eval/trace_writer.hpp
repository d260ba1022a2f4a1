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
