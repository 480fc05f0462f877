#pragma once
// Sections that several HTML reports share: the certifier's verdict per
// condition, the figures with their captions, and how the page was made
// (command line, tool version, time taken).

#include <string>
#include <vector>

#include "vic/certifier.h"
#include "vic/report/html_page.h"
#include "vic/report/plot.h"

namespace vic::report {

/// `v` with 4 significant digits ("0.6612", "1.2e+04"); "–" when not finite.
std::string Num(double v);

/// "[0.12, 0.15] s, [0.4, 0.41] s" or "none".
std::string Intervals(const std::vector<TimeInterval>& intervals);

/// One row per condition: condition, formula, verdict, method, eps, the
/// worst margin lambda_min(S) - eps and its time, the first witness and the
/// violated intervals. The verdict cell is marked ok / bad.
void ConditionTable(const std::vector<ConditionResult>& results, HtmlPage* page);

/// Every figure with its caption, and a paragraph saying they were skipped
/// when `svgs` is empty (the run asked for no plots).
void Figures(const std::vector<std::string>& svgs, const std::vector<std::string>& captions,
             HtmlPage* page);

/// What made the page.
struct RunInfo {
  std::string command_line;  ///< as typed (CommandLine())
  std::string tool;          ///< "vic 0.1.0"
  double seconds = 0.0;      ///< wall time of the command
};

/// The section "How this page was made": the command line, the tool
/// version, the time taken.
void RunInfoSection(const RunInfo& info, HtmlPage* page);

/// The command line of this process (/proc/self/cmdline), words joined by
/// spaces and quoted where they hold a space; "" where unavailable.
std::string CommandLine();

}  // namespace vic::report
