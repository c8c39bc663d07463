#include "maglev.hpp"

#include "common/config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mfal::plugins::arch {
namespace {

namespace cfg = simulators;

std::vector<double> vector_of(const cfg::Json &j, const std::string &key, size_t n) {
  if (!j.contains(key)) throw sdk::InvalidArgument("/" + key + ": missing");
  return cfg::number_array(j.at(key), "/" + key, n);
}

std::vector<std::array<double, 4>> matrix_of(const cfg::Json &j, const std::string &key) {
  if (!j.contains(key) || !j.at(key).is_array() || j.at(key).size() != 9)
    throw sdk::InvalidArgument("/" + key + ": expected 9 rows");
  std::vector<std::array<double, 4>> m;
  for (size_t r = 0; r < 9; ++r) {
    const auto row = cfg::number_array(j.at(key).at(r), "/" + key + "/" + std::to_string(r), 4);
    m.push_back({row[0], row[1], row[2], row[3]});
  }
  return m;
}

double tansig(double n) { return 2.0 / (1.0 + std::exp(-2.0 * n)) - 1.0; }

}  // namespace

NarmaL2 NarmaL2::load(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw sdk::Error(MFAL_ERR_IO, "cannot read the NARMA-L2 weights '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  const cfg::Json j = cfg::parse_config(text.str());
  auto num = [&](const std::string &key) { return cfg::as_number(j.contains(key) ? j.at(key) : cfg::Json(), "/" + key); };
  if (num("Ni") != 3 || num("Nj") != 2)
    throw sdk::InvalidArgument(path + ": the controller's delays must be Ni = 3, Nj = 2");
  NarmaL2 n;
  n.Ts = num("Ts");
  n.min_i = num("min_i");
  n.max_i = num("max_i");
  n.minp = num("minp");
  n.maxp = num("maxp");
  n.mint = num("mint");
  n.maxt = num("maxt");
  n.IW1 = matrix_of(j, "IW1_1");
  n.IW3 = matrix_of(j, "IW3_2");
  n.B1 = vector_of(j, "B1", 9);
  n.LW2 = vector_of(j, "LW2_1", 9);
  n.B3 = vector_of(j, "B3", 9);
  n.LW4 = vector_of(j, "LW4_3", 9);
  n.B2 = num("B2");
  n.B4 = num("B4");
  n.g_gain = num("LW6_5") * num("LW5_4") * num("IW5_3");
  n.f_gain = num("LW6_2");
  return n;
}

void Maglev::check_step(double h) const {
  require_step_divides(net_.Ts, h, "the controller's sample time " + std::to_string(net_.Ts) + " s");
}

void Maglev::reset(const double *) {
  y_ = 0.5;
  v_ = 0.0;
  i_ = 0.0;
  y_prev_n_ = i_prev_n_ = i_prev2_n_ = 0.0;
  ticks_ = 0;
}

void Maglev::control(double ref) {
  const NarmaL2 &n = net_;
  auto out_n = [&](double x) { return (x - n.mint) * 2.0 / (n.maxt - n.mint) - 1.0; };
  const double y_n = out_n(y_);
  const std::array<double, 4> z{y_n, y_prev_n_, i_prev_n_, i_prev2_n_};
  double f = n.B2, g = n.B4;
  for (size_t r = 0; r < 9; ++r) {
    double a1 = n.B1[r], a3 = n.B3[r];
    for (size_t c = 0; c < 4; ++c) {
      a1 += n.IW1[r][c] * z[c];
      a3 += n.IW3[r][c] * z[c];
    }
    f += n.LW2[r] * tansig(a1);
    g += n.LW4[r] * tansig(a3);
  }
  f *= n.f_gain;
  g *= n.g_gain;
  const double i_n = (out_n(ref) - f) / g;
  const double i = (i_n + 1.0) * (n.maxp - n.minp) / 2.0 + n.minp;
  i_ = std::clamp(std::isfinite(i) ? i : (i_n > 0 ? n.max_i : n.min_i), n.min_i, n.max_i);
  y_prev_n_ = y_n;
  i_prev2_n_ = i_prev_n_;
  i_prev_n_ = (i_ - n.minp) * 2.0 / (n.maxp - n.minp) - 1.0;
}

void Maglev::advance(const double *u, double h, int substeps) {
  ticks_per_sample_ = std::llround(net_.Ts / h);
  auto accel = [&](double y, double v) { return 15.0 * i_ * std::abs(i_) / (3.0 * y) - 9.8 - 12.0 * v / 3.0; };
  for (int s = 0; s < substeps; ++s) {
    if (ticks_ % ticks_per_sample_ == 0) control(u[0]);
    const double k1y = v_, k1v = accel(y_, v_);
    const double k2y = v_ + h / 2 * k1v, k2v = accel(y_ + h / 2 * k1y, v_ + h / 2 * k1v);
    const double k3y = v_ + h / 2 * k2v, k3v = accel(y_ + h / 2 * k2y, v_ + h / 2 * k2v);
    const double k4y = v_ + h * k3v, k4v = accel(y_ + h * k3y, v_ + h * k3v);
    y_ += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    v_ += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    ++ticks_;
  }
}

void Maglev::read(double *out) const {
  out[0] = y_;
  out[1] = i_;
}

}  // namespace mfal::plugins::arch
