# Labels of single tests, included by ctest after gtest_discover_tests has
# defined them (tests/CMakeLists.txt), so that a run can select or leave out
# a kind of test: `ctest -L LABEL` or `ctest -LE LABEL`. Each pattern is a
# regular expression over the ctest names (NAME_TESTS, set by each
# executable's discovered list); one that matches no test is an error, so a
# renamed test cannot drop out of its label unnoticed.

# whole_design: the tests that run one or more whole design searches (a
# `vic design`, or design::Design / design::RunSearch on the reduced
# problem). Seconds each in the release build; 1.5 to 13 minutes each under
# AddressSanitizer, so scripts/sanitize.sh leaves them out (its header says
# what of their code still runs instrumented).
# Each entry is "EXECUTABLE:PATTERN"; an executable that is not built (a
# partial build, `cmake --build build --target x_test`) has no test list and
# its patterns are skipped, so that ctest still runs what was built.
set(whole_design_patterns
    "designer_test:^Design[.]FixedSeedGivesTheSameResultTwice$"
    "designer_test:^Design[.]ReducedProblemIsCertifiedAndNoWorseThanConstant$"
    "designer_test:^Design[.]InfeasibleBoundsEndWithTheBindingConstraints$"
    "designer_test:^Design[.]EachTighteningRoundSaysWhatItChangedAndWhy$"
    "designer_test:^Design[.]AWarmStartJoinsEachFamilysStartsAndOneOfAnotherSizeDoesNot$"
    "designer_test:^Design[.]ATighteningRoundStartsInsideItsConditionsNextToTheLastDesign$"
    "search_test:^SearchScreening[.]EveryStartGetsTheScreenAndTheBestPointTheWholeBudget$"
    "search_test:^SearchScreening[.]AScreenThatFindsNothingFeasibleIsDroppedForWholeStagesFromTheStarts$"
    "pareto_test:^SweepParetoFronts[.]RunsFromTheLoosestLimitDownAndReturnsThePointsAscending$"
    "pareto_test:^SweepParetoFronts[.]EveryPointIsAtLeastASingleDesignAtItsLimitAndTheFrontIsMonotone$"
    "search_test:^([^/]+/)?Search[.]NeverLosesItsFeasibleStartAndEndsFeasible(/|$)"
    "design_export_test:^DesignCli[.]DesignsCertifiesAndExportsAReducedProblemThatReverifies$"
    "design_export_test:^DesignCli[.]AnInfeasibleProblemNamesTheBindingConstraintsAndWritesNothing$"
    "design_export_test:^DesignCli[.]ParetoSweepWritesEveryFamilyAtAscendingLimitsAndItsFigure$"
    "leg_design_problem_test:^LegDesign[.]"
    "leg_design_problem_test:^DesignCli[.]ALegProblemIsWrittenAndRunsAgainToTheSameSchedule$"
    "report_browser_test:^DesignReport[.]ShowsTheVerdictRatiosAndEveryPlotAndEmbedsTheFilesData$"
    "design_engines_test:^DesignEngines[.]")

# slow_instrumented: tests of a few seconds in the release build that take
# 5 to 10 minutes each under AddressSanitizer (about 200 times slower: the
# interval arithmetic of the all-t certifier at -O1 with every access
# checked), so scripts/sanitize.sh leaves them out too. The same code runs
# instrumented in the faster tests beside them (its header names them).
set(slow_instrumented_patterns
    "trajectory_certifier_test:^TrajectoryCertifier[.]Assumption3OnAKneeBackGeneralChainIsDecidedForAllT$"
    "trajectory_certifier_test:^TrajectoryCertifier[.]Assumption3WorstMarginEnclosuresHoldTheTrueMinimumNarrowly$"
    "verify_cli_test:^VerifyCli[.]ALongRunShowsProgressOnStderrOnlyAndQuietSilencesIt$")

function(label_tests label)
  foreach(entry IN LISTS ARGN)
    string(FIND "${entry}" ":" colon)
    string(SUBSTRING "${entry}" 0 ${colon} executable)
    math(EXPR after "${colon} + 1")
    string(SUBSTRING "${entry}" ${after} -1 pattern)
    if(NOT DEFINED ${executable}_TESTS)
      continue()
    endif()
    set(matched ${${executable}_TESTS})
    list(FILTER matched INCLUDE REGEX "${pattern}")
    if(NOT matched)
      message(SEND_ERROR "tests/test_labels.cmake: no test of ${executable} matches ${pattern}")
    else()
      set_tests_properties(${matched} PROPERTIES LABELS ${label})
    endif()
  endforeach()
endfunction()
label_tests(whole_design ${whole_design_patterns})
label_tests(slow_instrumented ${slow_instrumented_patterns})

# browser: the tests that render a report in headless chromium (skipped with
# a message when chromium is absent, except in CI, where they fail:
# tests/html_test_support.h). The design report's test is also whole_design.
if(DEFINED report_browser_test_TESTS)
  set(browser_tests ${report_browser_test_TESTS})
  list(FILTER browser_tests INCLUDE REGEX "^(Verify|Simulate|Design)Report[.]")
  if(NOT browser_tests)
    message(SEND_ERROR "tests/test_labels.cmake: no browser test in report_browser_test")
  endif()
  foreach(t IN LISTS browser_tests)
    if(t MATCHES "^DesignReport[.]")
      set_tests_properties(${t} PROPERTIES LABELS "whole_design;browser")
    else()
      set_tests_properties(${t} PROPERTIES LABELS browser)
    endif()
  endforeach()
endif()
