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
set(whole_design_patterns
    "^Design[.]FixedSeedGivesTheSameResultTwice$"
    "^Design[.]ReducedProblemIsCertifiedAndNoWorseThanConstant$"
    "^Design[.]InfeasibleBoundsEndWithTheBindingConstraints$"
    "^Design[.]EachTighteningRoundSaysWhatItChangedAndWhy$"
    "^SearchScreening[.]EveryStartGetsTheScreenAndTheBestPointTheWholeBudget$"
    "^([^/]+/)?Search[.]NeverLosesItsFeasibleStartAndEndsFeasible(/|$)"
    "^DesignCli[.]DesignsCertifiesAndExportsAReducedProblemThatReverifies$"
    "^DesignCli[.]AnInfeasibleProblemNamesTheBindingConstraintsAndWritesNothing$"
    "^DesignCli[.]ParetoSweepWritesEveryFamilyAtAscendingLimitsAndItsFigure$")

set(vic_all_tests)
get_cmake_property(vic_variables VARIABLES)
foreach(v IN LISTS vic_variables)
  if(v MATCHES "_TESTS$")
    list(APPEND vic_all_tests ${${v}})
  endif()
endforeach()
foreach(pattern IN LISTS whole_design_patterns)
  set(matched ${vic_all_tests})
  list(FILTER matched INCLUDE REGEX "${pattern}")
  if(NOT matched)
    message(SEND_ERROR "tests/test_labels.cmake: no test matches ${pattern}")
  else()
    set_tests_properties(${matched} PROPERTIES LABELS whole_design)
  endif()
endforeach()
