# Finds SLEEF (vectorised elementary functions), whose Debian package
# libsleef-dev 3.5 ships a pkg-config file but no CMake config. Defines the
# imported target Sleef::sleef. The leg's dynamics take the sines and
# cosines of their three joint angles from it in one vector call
# (src/vic/sincos.h).
find_path(SLEEF_INCLUDE_DIR sleef.h)
find_library(SLEEF_LIBRARY NAMES sleef)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Sleef
  REQUIRED_VARS SLEEF_INCLUDE_DIR SLEEF_LIBRARY
  REASON_FAILURE_MESSAGE
    "the leg dynamics need SLEEF: on Debian `apt-get install libsleef-dev` (scripts/setup.sh installs it)")

if(Sleef_FOUND AND NOT TARGET Sleef::sleef)
  add_library(Sleef::sleef INTERFACE IMPORTED)
  set_target_properties(Sleef::sleef PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SLEEF_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SLEEF_LIBRARY}"
    INTERFACE_COMPILE_DEFINITIONS VIC_HAVE_SLEEF)
endif()
mark_as_advanced(SLEEF_INCLUDE_DIR SLEEF_LIBRARY)
