#!/usr/bin/env bash
# The node under load (docs/ros.md, "Benchmark"): a rosmaster on 127.0.0.1 at a free port,
# proxemics_node with its defaults, and proxemics_ros_load (people at 30 Hz, make_plan every
# second); every process started here is stopped by its PID.
#   load.sh <proxemics_node> <proxemics_ros_load> [proxemics_ros_load options]
set -euo pipefail
if [ $# -lt 2 ] || [ "$1" = "--help" ]; then
  echo "usage: load.sh <proxemics_node> <proxemics_ros_load> [--people N --rate HZ --seconds S ...]"
  exit 2
fi
node="$1"
load="$2"
shift 2
work=$(mktemp -d)
pids=()
stop() {
  local pid
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap stop EXIT
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME="$work" ROS_LOG_DIR="$work/log"
rosmaster --core -p "$port" >"$work/rosmaster.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  /usr/bin/python3 -c "import socket; socket.create_connection(('127.0.0.1', $port), 0.2)" 2>/dev/null && break
  sleep 0.1
done
# shellcheck disable=SC2086  # NODE_ARGS: extra node parameters, e.g. _plan_max_time:=2.0
"$node" __name:=proxemics ${NODE_ARGS:-} >"$work/node.log" 2>&1 &
pids+=($!)
status=0
"$load" "$@" || status=$?
exit $status
