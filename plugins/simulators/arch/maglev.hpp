// Magnetic levitation with its NARMA-L2 neural controller (ARCH-COMP FALS
// "NN", after MathWorks' narmamaglev model).
//
// Plant (position y of the magnet above the electromagnet, current i):
//   y' = v,   v' = 15 i |i| / (3 y) - 9.8 - 12 v / 3,   y(0) = 0.5, v(0) = 0.
// Controller, sampled every Ts = 0.01 s, on normalised signals (plant
// output and reference with [mint, maxt], current with [minp, maxp], each
// mapped to [-1, 1]):
//   z = (y_n(k), y_n(k-1), i_n(k-1), i_n(k-2))   (delays start at 0)
//   f = LW6_2 (LW2_1 tansig(IW1_1 z + B1) + B2)
//   g = LW6_5 LW5_4 IW5_3 (LW4_3 tansig(IW3_2 z + B3) + B4)
//   i(k) = clamp(denormalise((ref_n(k) - f) / g), min_i, max_i)
// held over the sample. Signals: Pos (y) and current (i). The weights are the trained ones stored in the
// competition's model (narmamaglev.json next to the manifests).
#pragma once

#include "model.hpp"

#include <array>
#include <string>
#include <vector>

namespace mfal::plugins::arch {

struct NarmaL2 {
  double Ts, min_i, max_i, minp, maxp, mint, maxt;
  std::vector<std::array<double, 4>> IW1, IW3;  // 9 x 4 each
  std::vector<double> B1, LW2, B3, LW4;         // 9 each
  double B2, B4, g_gain, f_gain;                // g_gain = LW6_5 LW5_4 IW5_3, f_gain = LW6_2

  // Reads the file (InvalidArgument naming the key when it is malformed).
  static NarmaL2 load(const std::string &path);
};

class Maglev : public Model {
 public:
  explicit Maglev(NarmaL2 net) : net_(std::move(net)) {}

  std::vector<sdk::InputSignal> inputs() const override { return {{"Ref", 1.0, 3.0}}; }
  std::vector<std::string> outputs() const override { return {"Pos", "current"}; }
  double horizon() const override { return 40.0; }
  void check_step(double h) const override;
  void reset(const double *params) override;
  void advance(const double *u, double h, int substeps) override;
  void read(double *out) const override;

  double current() const { return i_; }

 private:
  void control(double ref);

  NarmaL2 net_;
  double y_ = 0.5, v_ = 0.0, i_ = 0.0;
  double y_prev_n_ = 0.0, i_prev_n_ = 0.0, i_prev2_n_ = 0.0;
  long long ticks_ = 0;           // integration steps taken
  long long ticks_per_sample_ = 1;
};

}  // namespace mfal::plugins::arch
