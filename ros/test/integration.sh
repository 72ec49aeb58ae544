#!/usr/bin/env bash
# The ROS integration test (docs/ros.md): a real rosmaster on 127.0.0.1 at a free port,
# proxemics_node, and the test client (client.cpp), then the node again on the same memory file,
# started by roslaunch from the launch file; in between, the node must refuse to start on a memory
# file made with other field parameters, and on a memory path it cannot read, leaving both as
# they are. Every process started here is stopped by its PID. The node's log must name the reason
# of every bad message the client sends.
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
    _warning_period:=60.0 _person_timeout:=3.0 _save_delay:=0.2 "${@:2}" >"$1" 2>&1 &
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

"$node" --help | grep -q "^usage: proxemics_node" || fail "proxemics_node --help"
start_node "$work/node1.log"
"$client" first "$memory" || fail "the client's checks against the first node"
logged "$work/node1.log" "personal memory: no file '$memory' yet, starting empty"
logged "$work/node1.log" "dropped a people message: person 1 ('bob'): the position is not finite"
logged "$work/node1.log" "dropped a people message: person 0 ('alice'): unknown gender 'robot'"
logged "$work/node1.log" "dropped a people message: no transform from 'nowhere' to 'map'"
logged "$work/node1.log" "dropped a people message: person 0 ('alice'): relationship '1.5' is not a number in \[0, 1\]"
logged "$work/node1.log" "make_plan: empty plan: goal_invalid: goal is in an obstacle"
logged "$work/node1.log" "make_plan: empty plan: no transform for the goal from 'nowhere' to 'map'"
logged "$work/node1.log" "approach: 'zoe' is not among the tracked people"
logged "$work/node1.log" "refused feedback for 'zoe' (trial 0): unknown person"
logged "$work/node1.log" "refused feedback for 'alice' (trial [0-9]*): other trial"
logged "$work/node1.log" "refused feedback for 'bob' (trial 0): unknown person"
logged "$work/node1.log" "refused feedback for 'alice' (trial [0-9]*): unknown kind 7"
logged "$work/node1.log" "refused feedback for 'alice' (trial [0-9]*): the value is not finite"
logged "$work/node1.log" "refused feedback for 'alice' (trial [0-9]*): ACCEPTABLE takes 1 (yes) or 0 (no)"
logged "$work/node1.log" "refused feedback for 'alice' (trial [0-9]*): no pending trial"
logged "$work/node1.log" "older than ~person_timeout (3 s): the grid is cleared"
kill -0 "$node_pid" 2>/dev/null || fail "the node exited"
kill -INT "$node_pid"
wait "$node_pid" || fail "the node's exit status after SIGINT"
pids=("$master_pid")
logged "$work/node1.log" "saved the personal memory to '$memory' at shutdown"

# Refusals at start, the file left as it is: other field parameters (each difference named), and
# a memory path that exists but cannot be read (a directory).
cp "$memory" "$work/memory.before"
start_node "$work/node_params.log" _amplitude:=2.0 _sigma_f0:=0.6
status=0; wait "$node_pid" || status=$?
pids=("$master_pid")
[ "$status" -eq 2 ] || fail "the node on a file of other field parameters: exit status $status, not 2"
logged "$work/node_params.log" "memory file '$memory' was made with other field parameters: amplitude 1 (the node's ~amplitude: 2); sigma_f0 0.5 (the node's ~sigma_f0: 0.59999"
cmp -s "$memory" "$work/memory.before" || fail "the refused memory file changed"
mkdir -p "$work/unreadable.json"
"$node" __name:=proxemics _memory_file:="$work/unreadable.json" >"$work/node_unreadable.log" 2>&1 &
node_pid=$!
pids+=($node_pid)
status=0; wait "$node_pid" || status=$?
pids=("$master_pid")
[ "$status" -eq 2 ] || fail "the node on an unreadable memory path: exit status $status, not 2"
logged "$work/node_unreadable.log" "proxemics_node: memory file .*$work/unreadable.json"
[ -d "$work/unreadable.json" ] || fail "the unreadable memory path was replaced"

# Again, from the launch file (roslaunch finds the package through ROS_PACKAGE_PATH).
ROS_PACKAGE_PATH="$(dirname "$(dirname "$node")")" roslaunch proxemics_ros proxemics.launch \
  memory_file:="$memory" >"$work/node2.log" 2>&1 &
pids+=($!)
"$client" restart "$memory" || fail "the client's checks against the node restarted by roslaunch"
logged "$work/node2.log" "loaded the personal memory from '$memory': 1 people"
logged "$work/node2.log" "refused feedback for 'alice' (trial [0-9]*): no pending trial"
echo "integration test passed" >&2
