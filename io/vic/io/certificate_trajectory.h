#pragma once
// The certificate re-check of Assumption 3 and Theorem 1 (certificate_check.h,
// item 3): each is decided again for all t over the tube its entry records
// (trajectory_certifier.h), on the leg and gait the schedule file carries
// (its `certified_for` block), at the certificate's eps; Theorem 1 for the
// observer gain its entry records. Internal to certificate_check.cc.
//
// The verdict must be the same, and the recorded enclosure [lower, worst]
// must meet the one found again (both hold the true minimum over the
// tube), and the recorded worst margin must be the margin of the desired
// motion at its recorded time (to the round-off allowance).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vic/io/certificate_check.h"
#include "vic/leg_model.h"
#include "vic/schedule.h"
#include "vic/stability_conditions.h"

namespace vic::io {

/// Re-checks the certificate entry `entry` of `id` (A3.lower, A3.upper or
/// T1) of schedule `s`, adding its findings to `findings` or the reason it
/// cannot be to `not_checked`: a sampled entry (the fast mode), a schedule
/// file without `certified_for` (leg, gait null), a T1 without its gain.
void RecheckTrajectoryCondition(const nlohmann::json& entry, ConditionId id,
                                const ImpedanceSchedule& s, const std::optional<LegModel>& leg,
                                const std::optional<GaitParameters>& gait, double eps,
                                std::vector<CertificateFinding>* findings,
                                std::vector<std::string>* not_checked);

}  // namespace vic::io
