#!/usr/bin/env bash
# The ROS integration test (docs/ros.md): a real rosmaster on 127.0.0.1 at a free port,
# proxemics_node, and the test client (client.cpp), then the node again on the same memory file,
# started by roslaunch from the launch file. Every process started here is stopped by its PID.
# The node's log must name the reason of every bad message the client sends.
#   integration.sh <proxemics_node> <proxemics_ros_client> <work directory>
set -euo pipefail
node="$1"
client="$2"
work="$3"
rm -rf "$work"
mkdir -p "$work"
pids=()
stop() {
  local pid
  for pid in "${pids[@]}"; do
    kill -INT "$pid" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  pids=()
}
trap stop EXIT

port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME="$work/ros_home" ROS_LOG_DIR="$work/ros_home/log" ROSCONSOLE_STDOUT_LINE_BUFFERED=1
rosmaster --core -p "$port" >"$work/rosmaster.log" 2>&1 &
pids+=($!)
master_pid=$!
# The master is up once its port answers.
for _ in $(seq 100); do
  if /usr/bin/python3 -c "import socket,sys; socket.create_connection(('127.0.0.1', $port), 0.2)" 2>/dev/null; then break; fi
  kill -0 "$master_pid" 2>/dev/null || { cat "$work/rosmaster.log"; echo "rosmaster exited" >&2; exit 1; }
  sleep 0.1
done
memory="$work/memory.json"
# bob's attributes come from the parameter server (~people/bob), the others' from tags.
rosparam set /proxemics/people "{bob: {gender: female, relationship: 0.3}}"

start_node() {  # $1: log file
  "$node" __name:=proxemics _memory_file:="$memory" _robot_x:=0.0 _robot_y:=0.0 _publish_rate:=5.0 \
    _warning_period:=60.0 >"$1" 2>&1 &
  node_pid=$!
  pids+=($node_pid)
}
fail() {
  echo "FAILED: $1" >&2
  for f in "$work"/node*.log; do echo "---- $f"; cat "$f"; done >&2
  exit 1
}

logged() {  # $1: log file, $2: text the log must hold (a grep pattern)
  grep -q -- "$2" "$1" || fail "$(basename "$1") holds: $2"
  echo "ok: $(basename "$1") holds: $2" >&2
}

start_node "$work/node1.log"
"$client" first "$memory" || fail "the client's checks against the first node"
logged "$work/node1.log" "personal memory: no file '$memory' yet, starting empty"
logged "$work/node1.log" "dropped a people message: person 1 ('bob'): the position is not finite"
logged "$work/node1.log" "dropped a people message: person 0 ('alice'): unknown gender 'robot'"
logged "$work/node1.log" "dropped a people message: frame 'odom' is not the grid frame 'map'"
logged "$work/node1.log" "dropped a people message: person 0 ('alice'): relationship '1.5' is not a number in \[0, 1\]"
logged "$work/node1.log" "make_plan: empty plan: goal_invalid: goal is in an obstacle"
logged "$work/node1.log" "dropped feedback for 'zoe': .*unknown person 'zoe'"
logged "$work/node1.log" "dropped feedback for 'alice': unknown kind 7"
logged "$work/node1.log" "dropped feedback for 'alice': the value is not finite"
logged "$work/node1.log" "dropped feedback for 'alice': ACCEPTABLE takes 1 (yes) or 0 (no)"
kill -0 "$node_pid" 2>/dev/null || fail "the node exited"
kill -INT "$node_pid"
wait "$node_pid" || fail "the node's exit status after SIGINT"
pids=("$master_pid")
logged "$work/node1.log" "saved the personal memory to '$memory' at shutdown"

# Again, from the launch file (roslaunch finds the package through ROS_PACKAGE_PATH).
ROS_PACKAGE_PATH="$(dirname "$(dirname "$node")")" roslaunch proxemics_ros proxemics.launch \
  memory_file:="$memory" >"$work/node2.log" 2>&1 &
pids+=($!)
"$client" restart "$memory" || fail "the client's checks against the node restarted by roslaunch"
logged "$work/node2.log" "loaded the personal memory from '$memory': 3 people"
echo "integration test passed" >&2
