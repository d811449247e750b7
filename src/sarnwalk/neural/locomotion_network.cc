#include "sarnwalk/neural/locomotion_network.h"

#include <cmath>

#include "sarnwalk/common/error.h"
#include "sarnwalk/common/params.h"
#include "sarnwalk/neural/premotor.h"

namespace sarnwalk::neural {

Direction ParseDirection(std::string_view name) {
  for (size_t i = 0; i < kDirectionNames.size(); ++i) {
    if (kDirectionNames[i] == name) return static_cast<Direction>(i);
  }
  throw UserError("unknown direction '" + std::string(name) +
                  "'; valid: forward, backward, left, right");
}

std::array<double, 2> VrnInputs(Direction d) {
  switch (d) {
    case Direction::kForward:
      return {-1.0, -1.0};
    case Direction::kBackward:
      return {1.0, 1.0};
    case Direction::kLeft:
      return {1.0, -1.0};
    case Direction::kRight:
      return {-1.0, 1.0};
    case Direction::kCount:
      break;
  }
  return {-1.0, -1.0};
}

LocomotionNetwork::LocomotionNetwork(const LocomotionParams& params) : params_(params) {
  Validate(params_);
  Reset();
}

void LocomotionNetwork::Reset() {
  cpg_params_ = CpgParams{};
  cpg_params_.mi = params_.mi;
  cpg_ = InitialCpgState(cpg_params_);
  pcpg_[0] = PcpgState{};
  pcpg_[1] = PcpgState{};
  psn_ = PsnState{};
  vrn_left_ = VrnState{};
  vrn_right_ = VrnState{};
  SetDirection(ParseDirection(params_.direction));
  for (DelayLine* line :
       {&tc_left_line_, &tc_right_line_, &ctr_line_, &fti_line_, &fti_mid_line_}) {
    line->Clear();
  }
  ctr_prev_delayed_.fill(0.0);
  command_.fill(0.0);
  signals_ = LocomotionSignals{};
  steps_ = 0;
}

void LocomotionNetwork::SetMi(double mi) {
  if (!(mi >= 0.0 && mi <= 0.5)) {
    throw UserError("mi must be in [0, 0.5], got " + FormatNumber(mi));
  }
  cpg_params_.mi = mi;
}

void LocomotionNetwork::SetDirection(Direction direction) {
  const auto in = VrnInputs(direction);
  i3_ = in[0];
  i4_ = in[1];
}

const MotorCommand& LocomotionNetwork::Step(const LegAdaptation& adaptation) {
  // 1-2. rhythm and its post-processing
  neural::Step(cpg_params_, cpg_);
  const double p1 = neural::Step(PcpgParams{}, pcpg_[0], cpg_.o1);
  const double p2 = neural::Step(PcpgParams{}, pcpg_[1], cpg_.o2);
  // 3-4. phase switching and direction
  neural::Step(psn_, p1, p2, static_cast<double>(params_.psn_input));
  const double y10 = psn_.y[10], y11 = psn_.y[11];
  neural::Step(vrn_left_, y11, i3_);
  neural::Step(vrn_right_, y11, i4_);
  // 5. premotor source neurons (hind legs, premotor.h)
  tc_right_line_.Push(std::tanh(kTcSourceWeight * vrn_right_.v));
  tc_left_line_.Push(std::tanh(kTcSourceWeight * vrn_left_.v));
  ctr_line_.Push(std::tanh(kCtrSourceWeight * y11 + kSourceBias));
  fti_line_.Push(std::tanh(kFtiSourceWeight * y11 + kSourceBias));
  fti_mid_line_.Push(std::tanh(kFtiMiddleSourceWeight * y10 + kSourceBias));
  // 6. delay lines, CTr swing-only post-processing, FTi gains
  Premotor pm;
  for (int i = 0; i < kNumLegs; ++i) {
    const Leg leg = static_cast<Leg>(i);
    const bool left = IsLeft(leg);
    pm.tc[i] = (left ? tc_left_line_ : tc_right_line_).At(kTcDelay[i]);
    const double ctr = ctr_line_.At(kCtrDelay[i]);
    pm.ctr[i] = ctr < ctr_prev_delayed_[i] ? -1.0 : ctr;  // falling: leg down (stance)
    ctr_prev_delayed_[i] = ctr;
    const double side_input = left ? i3_ : i4_;
    switch (LegPosition(leg)) {
      case 0:
        pm.fti[i] = kFtiFrontGain * (-side_input) * fti_line_.At(kFtiDelay[i]);
        break;
      case 1:
        pm.fti[i] = kFtiMiddleGain * fti_mid_line_.At(kFtiDelay[i]);
        break;
      default:
        pm.fti[i] = kFtiHindGain * (-side_input) * fti_line_.At(kFtiDelay[i]);
        break;
    }
  }
  // 7. motor mapping
  MapToMotors(pm, adaptation, command_);

  signals_.cpg_o1 = cpg_.o1;
  signals_.cpg_o2 = cpg_.o2;
  signals_.pcpg_1 = p1;
  signals_.pcpg_2 = p2;
  signals_.psn_10 = y10;
  signals_.psn_11 = y11;
  signals_.vrn_left = vrn_left_.v;
  signals_.vrn_right = vrn_right_.v;
  signals_.tc_premotor = pm.tc;
  signals_.ctr_premotor = pm.ctr;
  signals_.fti_premotor = pm.fti;
  ++steps_;
  return command_;
}

}  // namespace sarnwalk::neural
