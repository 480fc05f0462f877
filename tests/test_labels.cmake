# Labels of single tests, included by ctest after gtest_discover_tests has
# defined them (tests/CMakeLists.txt), so that a run can select or leave out
# a kind of test: `ctest -L LABEL` or `ctest -LE LABEL`. A test renamed
# without this list makes ctest report "Can not find test to add properties to".

# whole_design: the tests that run one or more whole design searches (a
# `vic design` or design::Design / design::Search on the reduced problem and
# beyond). Seconds each in the release build; 1.5 to 13 minutes each under
# AddressSanitizer, so scripts/sanitize.sh leaves them out (its header says
# what of their code still runs instrumented).
set_tests_properties(
  Design.FixedSeedGivesTheSameResultTwice
  Design.ReducedProblemIsCertifiedAndNoWorseThanConstant
  Design.InfeasibleBoundsEndWithTheBindingConstraints
  Search.NeverLosesItsFeasibleStartAndEndsFeasible
  DesignCli.DesignsCertifiesAndExportsAReducedProblemThatReverifies
  DesignCli.AnInfeasibleProblemNamesTheBindingConstraintsAndWritesNothing
  DesignCli.ParetoSweepWritesEveryFamilyAtAscendingLimitsAndItsFigure
  PROPERTIES LABELS whole_design)
