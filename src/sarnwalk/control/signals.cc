#include "sarnwalk/control/signals.h"

#include <array>

namespace sarnwalk::control {
namespace {

using neural::LocomotionSignals;

constexpr Signal<LocomotionSignals> kNetworkSignals[] = {
    {.name = "cpg_o1",
     .meaning = "CPG output neuron 1",
     .symbol = "o_1",
     .read = [](const LocomotionSignals& s, int) { return s.cpg_o1; }},
    {.name = "cpg_o2",
     .meaning = "CPG output neuron 2",
     .symbol = "o_2",
     .read = [](const LocomotionSignals& s, int) { return s.cpg_o2; }},
    {.name = "pcpg_1",
     .meaning = "PCPG output from o_1 (sawtooth)",
     .symbol = "p_1",
     .read = [](const LocomotionSignals& s, int) { return s.pcpg_1; }},
    {.name = "pcpg_2",
     .meaning = "PCPG output from o_2 (sawtooth)",
     .symbol = "p_2",
     .read = [](const LocomotionSignals& s, int) { return s.pcpg_2; }},
    {.name = "psn_10",
     .meaning = "PSN output neuron 10 (drives the middle legs' FTi)",
     .symbol = "y_10",
     .read = [](const LocomotionSignals& s, int) { return s.psn_10; }},
    {.name = "psn_11",
     .meaning = "PSN output neuron 11 (drives CTr, front and hind FTi and the VRNs)",
     .symbol = "y_11",
     .read = [](const LocomotionSignals& s, int) { return s.psn_11; }},
    {.name = "vrn_left",
     .meaning = "left VRN output",
     .symbol = "v_left",
     .read = [](const LocomotionSignals& s, int) { return s.vrn_left; }},
    {.name = "vrn_right",
     .meaning = "right VRN output",
     .symbol = "v_right",
     .read = [](const LocomotionSignals& s, int) { return s.vrn_right; }},
    {.name = "tc_premotor",
     .meaning = "TC premotor signal of the leg after its delay line",
     .symbol = "",
     .read = [](const LocomotionSignals& s, int leg) { return s.tc_premotor[leg]; },
     .index_names = kPerLeg},
    {.name = "ctr_premotor",
     .meaning = "CTr premotor signal of the leg after the swing-only step (-1 = stance): the "
                "efference copy its forward model predicts from",
     .symbol = "m_C",
     .read = [](const LocomotionSignals& s, int leg) { return s.ctr_premotor[leg]; },
     .index_names = kPerLeg},
    {.name = "fti_premotor",
     .meaning = "FTi premotor signal of the leg (with its gain)",
     .symbol = "",
     .read = [](const LocomotionSignals& s, int leg) { return s.fti_premotor[leg]; },
     .index_names = kPerLeg},
};

}  // namespace

std::span<const Signal<LocomotionSignals>> NetworkSignals() { return kNetworkSignals; }

}  // namespace sarnwalk::control
