# Sourced by the scripts (after they set $here): --help prints the script's
# header comment, --version the marsim version, and the script exits 0.
#   answer_help_version "$0" "$@"
# The version is the CMake project version, CMakeLists.txt's project() line
# (which the build's generated marsim/version.h carries too).
marsim_version() { sed -n 's/^project(marsim VERSION \([0-9.]*\).*/\1/p' "$here/CMakeLists.txt"; }
answer_help_version() {
  local script="$1"
  case "${2:-}" in
    -h|--help) awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$script"; exit 0 ;;
    --version) echo "$(basename "$script") (marsim $(marsim_version))"; exit 0 ;;
  esac
}
