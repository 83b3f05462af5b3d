#!/usr/bin/env bash
# Starts LCM's lcm-spy with marsim's message types, so every MARSIM_* channel
# decodes (docs/tools.md). Debian's lcm-spy wrapper passes -Xincgc, which
# JDK 17 refuses; this runs the spy's class directly instead.
# Usage: scripts/spy.sh [--lcm-url URL]    (BUILD_DIR: where the jar was built; default build)
# Installed (cmake --install) as P/bin/marsim-spy, with P/share/java/marsim_types.jar.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jar_dir="${BUILD_DIR:-$here/build}/java"
if [ -f "$here/share/marsim/VERSION" ]; then jar_dir="$here/share/java" here="$here/share/marsim"; fi  # installed: $here is P
source "$here/scripts/tool_info.sh"; answer_help_version "$0" "$@"
url=""
while [ $# -gt 0 ]; do
  case "$1" in
    --lcm-url) [ $# -ge 2 ] || { echo "spy.sh: --lcm-url needs a URL" >&2; exit 2; }; url="$2"; shift 2 ;;
    --lcm-url=*) url="${1#--lcm-url=}"; shift ;;
    *) echo "spy.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
lcm_jar="${MARSIM_LCM_JAR:-/usr/share/java/lcm.jar}"
chart_jar="${MARSIM_JCHART2D_JAR:-/usr/share/java/jchart2d.jar}"  # the spy's plots
types_jar="$jar_dir/marsim_types.jar"
[ -f "$lcm_jar" ] || { echo "spy.sh: no $lcm_jar (apt-get install liblcm-java)" >&2; exit 2; }
[ -f "$chart_jar" ] || { echo "spy.sh: no $chart_jar (apt-get install libjchart2d-java)" >&2; exit 2; }
[ -f "$types_jar" ] || { echo "spy.sh: no $types_jar: build with a JDK and liblcm-java (scripts/setup.sh)" >&2; exit 2; }
command -v java >/dev/null || { echo "spy.sh: no java (apt-get install default-jdk-headless)" >&2; exit 2; }
exec java -Djava.net.preferIPv4Stack=true -Xmx128m -cp "$lcm_jar:$chart_jar:$types_jar" lcm.spy.Spy ${url:+--lcm-url="$url"}
