// TEB-VS's split state: storage, binding, constraint values from residuals.
#include "teb/split_state.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace tebvs {

std::array<bool, kNumFamilies> SplitFamilies(const AdmmOptions& admm) {
  std::array<bool, kNumFamilies> out{};
  if (!admm.split.empty()) {
    for (const std::string& name : admm.split) {
      if (std::optional<Family> f = FamilyFromName(name))
        out[static_cast<int>(*f)] = true;
    }
  } else if (admm.preset == "paper") {
    out[static_cast<int>(Family::kVelocity)] = true;
    out[static_cast<int>(Family::kAngularVelocity)] = true;
  } else {
    // Default: every limit and the kinematics equality; forward drive stays a
    // penalty (split, it is a sign constraint on every segment that the
    // examples never need hard, and it stalled car_like_turn). Measured in the
    // README (Status).
    out.fill(true);
    out[static_cast<int>(Family::kForwardDrive)] = false;
  }
  return out;
}

void SplitState::Configure(const std::array<bool, kNumFamilies>& families,
                           const AdmmOptions& admm) {
  families_ = families;
  rho = admm.rho;
  gamma = admm.gamma;
  joint_slack_ = admm.joint_slack;
  active = true;
  BeginProblem();
}

void SplitState::BeginProblem() {
  chunk_ = 0;
  used_ = 0;
  components_.clear();
  ++generation_;
}

SplitBinding SplitState::Bind(int n, const bool* split, const char* term,
                              bool equality, const int* family, int anchor_pose,
                              int obstacle, int block) {
  const size_t need = 2 * static_cast<size_t>(std::max(n, 0));
  while (chunk_ < storage_.size() && used_ + need > storage_[chunk_].size) {
    ++chunk_;
    used_ = 0;
  }
  if (chunk_ == storage_.size()) {
    const size_t size = std::max(kChunkSize, need);
    storage_.push_back({std::make_unique<double[]>(size), size});
    used_ = 0;
  }
  double* slack = storage_[chunk_].data.get() + used_;
  used_ += need;
  std::fill(slack, slack + need, 0.0);  // slacks and multipliers 0
  double* multiplier = slack + n;
  for (int i = 0; i < n; ++i) {
    if (!split[i]) continue;
    components_.push_back({static_cast<Family>(family[i]), equality, term,
                           anchor_pose, i, obstacle, block, slack + i,
                           multiplier + i});
  }
  SplitBinding out;
  out.slack = joint_slack_ && !equality ? nullptr : slack;
  out.multiplier = multiplier;
  out.rho = equality ? &gamma : &rho;
  out.active = &active;
  out.no_margin = &no_margin;
  return out;
}

void SplitState::ToConstraintValues(std::vector<double>* r,
                                    SplitJacobian* rows) const {
  const double sqrt_rho = std::sqrt(rho), sqrt_gamma = std::sqrt(gamma);
  for (size_t k = 0; k < components_.size(); ++k) {
    const SplitComponent& c = components_[k];
    const double penalty = c.equality ? gamma : rho;
    const double root = c.equality ? sqrt_gamma : sqrt_rho;
    double& value = (*r)[k];
    bool zero_row = false;
    if (c.equality) {
      value = value / root - *c.multiplier / penalty;
    } else if (joint_slack_) {
      zero_row = value <= 0.0;
      value = value / root - *c.multiplier / penalty;
    } else {
      value = value / root - *c.multiplier / penalty - *c.slack;
    }
    if (rows == nullptr) continue;
    for (int e = rows->row_start[k]; e < rows->row_start[k + 1]; ++e) {
      double& d = rows->entries[e].second;
      d = zero_row ? 0.0 : d / root;
    }
  }
}

}  // namespace tebvs
