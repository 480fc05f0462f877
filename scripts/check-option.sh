# shellcheck shell=bash disable=SC2034  # check is the caller's
# The one option of a script that writes generated docs (sourced by
# scripts/docs-figures.sh and scripts/performance.sh): `--check` sets
# check=true (compare instead of write), `-h` or `--help` prints the
# script's header comment (lines 2 to HELP_END) and exits 0, anything else
# is an error (exit 2).
#   parse_check_option NAME HELP_END "$@"
parse_check_option() {
  local name=$1 help_end=$2
  shift 2
  check=false
  case "${1:-}" in
    --check) check=true ;;
    "") ;;
    -h | --help)
      sed -n "2,${help_end}p" "$0" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *)
      echo "$name: unknown option '$1' (expected --check or nothing)" >&2
      exit 2
      ;;
  esac
}
