# Sourced by the scripts (after they set $here): --help prints the script's
# header comment, --version the marsim version, and the script exits 0.
#   answer_help_version "$0" "$@"
# The version is the CMake project version, CMakeLists.txt's project() line
# (which the build's generated marsim/version.h carries too); installed
# (cmake --install, $here = P/share/marsim), the file VERSION that says so.
marsim_version() {
  if [ -f "$here/VERSION" ]; then cat "$here/VERSION"; return; fi
  sed -n 's/^project(marsim VERSION \([0-9.]*\).*/\1/p' "$here/CMakeLists.txt"
}
script_help() { awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$1"; }
script_version() { echo "$(basename "$1") (marsim $(marsim_version))"; }
answer_help_version() {
  local script="$1"
  case "${2:-}" in
    -h|--help) script_help "$script"; exit 0 ;;
    --version) script_version "$script"; exit 0 ;;
  esac
}

# A script's numeric options are checked before it does anything, each once:
# a bad one is named with its valid range, and the script exits 2 (bad input,
# docs/exit-codes.md).
#   check_number WHO OPTION VALUE RANGE   a finite decimal number in RANGE,
#                                         an interval: [0, 1)  (0, inf)
#   check_integer WHO OPTION VALUE LO HI  a whole number, LO <= VALUE <= HI
#                                         (0 <= LO, HI < 2^63)
check_number() {
  local who="$1" opt="$2" v="$3" range="$4"
  local re='^[+-]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][+-]?[0-9]+)?$'
  if [[ "$v" =~ $re ]] && awk -v v="$v" -v r="$range" 'BEGIN {
      x = v + 0
      if (!(x == x && x <= 1.7976931348623157e308 && x >= -1.7976931348623157e308)) exit 1  # not finite
      gsub(/ /, "", r); n = length(r)
      split(substr(r, 2, n - 2), b, ",")
      if (b[1] != "-inf" && (substr(r, 1, 1) == "[" ? x < b[1] + 0 : x <= b[1] + 0)) exit 1
      if (b[2] != "inf" && (substr(r, n, 1) == "]" ? x > b[2] + 0 : x >= b[2] + 0)) exit 1
      exit 0 }'; then
    return 0
  fi
  echo "$who: $opt '$v': must be a finite number in $range" >&2
  exit 2
}
_digits_below() { [ ${#1} -lt ${#2} ] || { [ ${#1} -eq ${#2} ] && [[ "$1" < "$2" ]]; }; }
check_integer() {
  local who="$1" opt="$2" v="$3" lo="$4" hi="$5" d
  d="${v#"${v%%[!0]*}"}"; d="${d:-0}"  # no leading zeros
  # Compared as digit strings (exact up to 2^63 - 1): by length, then by digits.
  if [[ "$v" =~ ^[0-9]+$ ]] && ! _digits_below "$d" "$lo" && ! _digits_below "$hi" "$d"; then return 0; fi
  echo "$who: $opt '$v': must be a whole number in [$lo, $hi]" >&2
  exit 2
}
