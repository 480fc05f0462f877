#include "design_records.h"

#include <sstream>

namespace vic::cli {

io::ExportRecord ExportRecordOf(const design::DesignProblem& problem, const design::Assessment& a,
                                const std::string& tool, const std::string& schedule_source,
                                const std::string& problem_source) {
  io::ExportRecord r;
  r.tool = tool;
  r.schedule_source = schedule_source;
  r.problem = problem_source;
  r.assessment = a;
  r.assessment.traces.clear();  // samples for plots: no part of the certificate
  r.scenarios = problem.scenarios;
  r.limits = problem.limits;
  r.eps = problem.eps;
  r.leg = "'" + problem.leg.name + "'";
  std::ostringstream g;
  g << "period " << problem.gait.period_s << " s, swing " << problem.gait.swing_s
    << " s, the search's samples every " << problem.trajectory_step_s * 1e3 << " ms";
  r.gait = g.str();
  r.design = nullptr;
  return r;
}

}  // namespace vic::cli
