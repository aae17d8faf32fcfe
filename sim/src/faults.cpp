#include "ltl2cbf/sim/faults.hpp"

#include <cmath>
#include <cstdio>

#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

std::optional<std::string> check_faults(const FaultModel& m) {
  struct Bound {
    const char* name;
    double value, max;
    const char* unit;
  };
  const Bound bounds[] = {{"position_noise", m.position_noise, 1.0, " m"},
                          {"heading_noise", m.heading_noise, 3.15, " rad"},
                          {"delay", m.delay, 10.0, " s"},
                          {"disturbance", m.disturbance, 100.0, " m/s"},
                          {"drop_rate", m.drop_rate, 1.0, ""},
                          {"start_noise", m.start_noise, 1.0, " m"}};
  for (const Bound& b : bounds)
    if (!(b.value >= 0 && b.value <= b.max))
      return std::string(b.name) + " must be in [0, " + short_text(b.max) + "]" + b.unit + ", not " +
             short_text(b.value);
  return std::nullopt;
}

std::string faults_text(const FaultModel& m) {
  const std::string kind = m.noise == FaultModel::Noise::Gaussian ? "Gaussian σ " : "uniform ±";
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (m.position_noise > 0) add(kind + short_text(m.position_noise) + " m position");
  if (m.heading_noise > 0) add(kind + short_text(m.heading_noise) + " rad heading");
  if (m.delay > 0) add(short_text(m.delay) + " s delay");
  if (m.disturbance > 0) add("disturbance up to " + short_text(m.disturbance) + " m/s");
  if (m.drop_rate > 0) add(short_text(m.drop_rate) + " of the control steps lost");
  if (m.start_noise > 0) add("starts displaced up to ±" + short_text(m.start_noise) + " m");
  return (out.empty() ? std::string("none") : out) + " (seed " + std::to_string(m.seed) + ")";
}

void FaultInjector::perturb_start(std::vector<double>& poses) {
  if (!(model_.start_noise > 0)) return;
  std::uniform_real_distribution<double> shift(-model_.start_noise, model_.start_noise);
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    poses[3 * a] += shift(random_);
    poses[3 * a + 1] += shift(random_);
  }
}

mission::ParameterOverrides declared_bounds(const FaultModel& m) {
  const double spread = m.noise == FaultModel::Noise::Gaussian ? 3.0 : 1.0;
  auto text = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return std::string(buffer);
  };
  return {{"position_error", text(std::sqrt(2.0) * spread * m.position_noise)},
          {"heading_error", text(spread * m.heading_noise)},
          {"delay", text(m.delay)},
          {"disturbance", text(m.disturbance)}};
}

std::string declared_text(const mission::Mission& m) {
  const auto& u = m.params.uncertainty;
  if (!u.any()) return "rows for exact poses (no uncertainty declared)";
  std::string out;
  auto add = [&](double v, const char* what) {
    if (v > 0) out += (out.empty() ? "" : ", ") + short_text(v, 3) + what;
  };
  add(u.position_error, " m position error");
  add(u.heading_error, " rad heading error");
  add(u.delay, " s delay");
  add(u.disturbance, " m/s disturbance");
  return "rows robust to " + out + " (declared)";
}

FaultInjector::FaultInjector(const mission::Mission& mission, const FaultModel& model, double period, int substeps)
    : mission_(mission), model_(model), random_(model.seed) {
  const double step = period / std::max(1, substeps);
  lag_ = static_cast<std::size_t>(std::llround(model.delay / step));
  disturbance_.assign(2 * mission.agents.size(), 0.0);
}

void FaultInjector::record(const std::vector<double>& poses) {
  history_.push_back(poses);
  while (history_.size() > lag_ + 1) history_.pop_front();
}

double FaultInjector::noise(double scale) {
  if (scale <= 0) return 0;
  if (model_.noise == FaultModel::Noise::Gaussian) return std::normal_distribution<double>(0, scale)(random_);
  return std::uniform_real_distribution<double>(-scale, scale)(random_);
}

const std::vector<double>& FaultInjector::measure() {
  measured_ = history_.front();  // lag_ substeps ago, once that much is recorded
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    measured_[3 * a] += noise(model_.position_noise);
    measured_[3 * a + 1] += noise(model_.position_noise);
    if (mission_.agents[a].dynamics == mission::Dynamics::Unicycle)
      measured_[3 * a + 2] = std::remainder(measured_[3 * a + 2] + noise(model_.heading_noise), 2 * kPi);
  }
  return measured_;
}

bool FaultInjector::drop_step() {
  return model_.drop_rate > 0 && std::uniform_real_distribution<double>(0, 1)(random_) < model_.drop_rate;
}

const std::vector<double>& FaultInjector::draw_disturbance() {
  if (model_.disturbance <= 0) return disturbance_;
  std::uniform_real_distribution<double> unit(0, 1);
  for (std::size_t a = 0; a < mission_.agents.size(); ++a) {
    // Uniform in the disc: the radius as the square root of a uniform draw.
    const double r = model_.disturbance * std::sqrt(unit(random_)), angle = 2 * kPi * unit(random_);
    disturbance_[2 * a] = r * std::cos(angle);
    disturbance_[2 * a + 1] = r * std::sin(angle);
  }
  return disturbance_;
}

}  // namespace ltl2cbf::sim
