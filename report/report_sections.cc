#include "vic/report/report_sections.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "vic/format_number.h"
#include "vic/stability_conditions.h"

namespace vic::report {

// (+0.0 turns a -0 into 0: a centre of mass on an axis reads "0", not "-0".)
std::string Num(double v) { return std::isfinite(v) ? FormatNumber(v + 0.0, "%.4g") : "–"; }

std::string Intervals(const std::vector<TimeInterval>& intervals) {
  if (intervals.empty()) return "none";
  std::string out;
  for (const TimeInterval& i : intervals) {
    out += (out.empty() ? "[" : ", [") + Num(i.begin_s) + ", " + Num(i.end_s) + "] s";
  }
  return out;
}

void ConditionTable(const std::vector<ConditionResult>& results, HtmlPage* page) {
  std::vector<std::vector<std::string>> rows;
  for (const ConditionResult& r : results) {
    const bool ok = r.verdict == Verdict::kCertified || r.verdict == Verdict::kSampledOk;
    const std::string unit = ConditionUnit(r.id);
    rows.push_back({Escape(ConditionName(r.id)), Escape(ConditionFormula(r.id)),
                    "<span class=\"" + std::string(ok ? "ok" : "bad") + "\">" +
                        Escape(VerdictName(r.verdict)) + "</span>",
                    Escape(MethodName(r.method)), Escape(Num(r.eps) + " " + unit),
                    Escape(Num(r.worst_margin) + " " + unit),
                    Escape(Num(r.worst_margin_time_s) + " s"),
                    r.has_witness ? Escape("t = " + Num(r.witness_time_s) + " s, margin " +
                                           Num(r.witness_margin) + " " + unit)
                                  : "none",
                    Escape(Intervals(r.violated_intervals))});
  }
  page->Table(
      {"condition", "formula", "verdict", "method", "ε", "worst margin λ<sub>min</sub>(S) − ε",
       "at t", "first witness", "violated intervals"},
      rows);
}

void Figures(const std::vector<std::string>& svgs, const std::vector<std::string>& captions,
             HtmlPage* page) {
  if (svgs.empty()) {
    page->Paragraph("Plots skipped: the run was asked for none.", "note");
    return;
  }
  for (std::size_t i = 0; i < svgs.size(); ++i) {
    page->Figure(svgs[i], i < captions.size() ? captions[i] : std::string());
  }
}

void RunInfoSection(const RunInfo& info, HtmlPage* page) {
  page->Section("run", "How this page was made");
  page->Table({"", ""}, {{"command line", "<code>" + Escape(info.command_line) + "</code>"},
                         {"tool", Escape(info.tool)},
                         {"time taken", Escape(FormatNumber(info.seconds, "%.1f") + " s")}});
}

std::string CommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  std::string out, word;
  for (char c : bytes.str() + std::string(1, '\0')) {
    if (c != '\0') {
      word += c;
      continue;
    }
    if (word.empty()) continue;
    const bool quote = word.find_first_of(" \t'\"") != std::string::npos;
    out += (out.empty() ? "" : " ") + (quote ? "'" + word + "'" : word);
    word.clear();
  }
  return out;
}

}  // namespace vic::report
