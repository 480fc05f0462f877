#pragma once
// The certificate's record of a schedule assessed against a design problem
// (io/certificate_json.h), which takes the designer's assessment, scenarios
// and limits as they are. Used by `vic design` and `vic export`.

#include <string>

#include "vic/designer/acceptance.h"
#include "vic/designer/design_problem.h"
#include "vic/io/certificate_json.h"

namespace vic::cli {

/// The certificate's record of a schedule assessed against `problem`.
io::ExportRecord ExportRecordOf(const design::DesignProblem& problem, const design::Assessment& a,
                                const std::string& tool, const std::string& schedule_source,
                                const std::string& problem_source);

}  // namespace vic::cli
