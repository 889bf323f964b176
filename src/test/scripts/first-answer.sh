#!/usr/bin/env bash
# "JVM start to first answer" of the command-line solver: each run is a fresh JVM that loads a
# shipped robot and solves one reachable full pose. Prints each run's wall time and the median.
# Usage (after mvn -q -DskipTests package): bash src/test/scripts/first-answer.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/../../.."
runs=${1:-7}
jar=$(ls target/iksolver-*.jar | head -n 1)
robots=src/test/resources/robots
for robot in "ur5 base_link ee_link 0.4,0.2,0.3,0,1,0,0" \
             "panda panda_link0 panda_link8 0.4,0.1,0.5,0,1,0,0" \
             "iiwa14 iiwa_link_0 iiwa_link_ee 0.5,0.1,0.6,0,1,0,0"; do
  set -- $robot
  times=()
  for _ in $(seq 1 "$runs"); do
    start=$(date +%s%N)
    java -jar "$jar" solve --urdf "$robots/$1.urdf" --base "$2" --tip "$3" --pose "$4" > /dev/null
    times+=($(( ($(date +%s%N) - start) / 1000000 )))
  done
  sorted=($(printf '%s\n' "${times[@]}" | sort -n))
  echo "$1: ${times[*]} ms; median ${sorted[$((runs / 2))]} ms"
done
