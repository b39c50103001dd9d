#pragma once
#include "forcedist/registry.hpp"

namespace forcedist::objectives {

/// Σ_i ||Σ_j (p_ij − a_i) × f_ij||²: squared moment about each contact's effort point (paper eq. 17).
TermPlugin ankleEffortPlugin();
/// ρ0 exp(−r0 f_min) + ρ1 L exp(r1 (F_max/L − 1)) per polygon contact (paper eq. 22, 23).
TermPlugin copMarginPlugin();
/// Σ ||f||² over the chosen contacts' forces.
TermPlugin forceNormPlugin();
/// ‖W τ_a‖² over the actuated joints of the stack's robot.
TermPlugin jointTorquePlugin();
/// force_weight ‖s_f‖² + moment_weight ‖s_m‖² of the wrench slack s: the wrench as a soft target.
TermPlugin wrenchTrackingPlugin();
/// Σ (L ‖CoP − point‖)² per polygon contact.
TermPlugin copTrackingPlugin();
/// Σ ||f − f_prev||² against the previous instance's answer.
TermPlugin forceRatePlugin();
void registerBuiltins(Registries& registries);

}  // namespace forcedist::objectives
