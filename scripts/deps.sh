# Sourced by the scripts here: installs the Debian packages a job needs, if any is missing.
# Needs root (or sudo) only when something must be installed.
proxemics_install_deps() {
  local missing=()
  local p
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "== installing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then sudo="sudo"; else
      echo "error: missing packages (${missing[*]}) and not root; install them or rerun as root" >&2
      return 1
    fi
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The ROS 1 node (ros/) and its integration test, from Debian's ROS packages.
PROXEMICS_ROS_DEPS=(pkg-config libroscpp-dev libnav-msgs-dev libvisualization-msgs-dev
  libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-msgs-dev
  libgeometry-msgs-dev libstd-msgs-dev ros-geometry-msgs ros-std-msgs python3-gencpp python3-genmsg
  python3-rosmaster python3-rosparam python3-roslaunch)

# The Python module (python/, docs/python.md) built against Debian's python3, its pytest tests and
# the example they run (matplotlib).
PROXEMICS_PYTHON_DEPS=(pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
  python3-matplotlib)

# What building everything needs: the core (Eigen), tests (Catch2), examples (JSON, images,
# k-d tree), benchmarks and their peers (Google Benchmark, fuzzylite, OMPL), fuzzers (clang), the
# style test (clang-format-14),
# the ROS 1 node with its integration test (ros/, docs/ros.md: roscpp, tf2, the message headers
# and definitions, gencpp, rosmaster, rosparam, roslaunch) and the Python module.
PROXEMICS_BUILD_DEPS=(cmake make g++ libeigen3-dev catch2 nlohmann-json3-dev libstb-dev
  libnanoflann-dev libbenchmark-dev libompl-dev libboost-dev libfuzzylite-dev clang-format-14
  "${PROXEMICS_ROS_DEPS[@]}" "${PROXEMICS_PYTHON_DEPS[@]}")
PROXEMICS_FUZZ_DEPS=(clang-14 libclang-rt-14-dev)
# scripts/fuzzy_reference.sh: fuzzylite 6, the binary and the library its generators link.
PROXEMICS_REFERENCE_DEPS=(g++ fuzzylite libfuzzylite-dev)
PROXEMICS_PLOT_DEPS=(python3 python3-matplotlib python3-numpy)
