#pragma once
/// @file
/// @brief The personal memory (proxemics/personal/memory.hpp) as the node's `~memory_file`: the
/// library's file (io/memory_json.hpp: versioned JSON holding the memory's parameters and
/// everything resuming needs), and the checks the node makes when it loads one.

#include <proxemics/io/memory_json.hpp>
#include <proxemics/personal/memory.hpp>
#include <proxemics/social/field.hpp>

#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace proxemics_ros {

namespace personal = proxemics::personal;

/// @brief A memory file that cannot be read or written: the message names the file and the key.
class MemoryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using proxemics::personal::observation_of;  // what the memory observes of a tracked person

/// @brief Writes `memory` to `path` (atomically: io::save_memory).
/// @throws MemoryFileError naming the file if it cannot be written.
inline void save_memory_file(const personal::PersonalMemory& memory, const std::string& path) {
  try {
    proxemics::io::save_memory(memory, path);
  } catch (const proxemics::io::Error& e) {
    throw MemoryFileError(std::string("memory file ") + e.what());
  }
}

/// @brief Reads a memory written by save_memory_file (the file holds its parameters).
/// @throws MemoryFileError naming the file and the key, for every failure.
inline personal::PersonalMemory load_memory_file(const std::string& path) {
  try {
    return proxemics::io::load_memory(path);
  } catch (const proxemics::io::Error& e) {
    throw MemoryFileError(std::string("memory file ") + e.what());
  }
}

/// @brief The memory in `path`, or nothing if (and only if) the file does not exist.
/// @throws MemoryFileError naming the file for every other failure (permissions, a read error,
///   a corrupt file): the caller must not write over it.
inline std::optional<personal::PersonalMemory> load_memory_file_if_exists(const std::string& path) {
  try {
    return proxemics::io::load_memory_if_exists(path);
  } catch (const proxemics::io::Error& e) {
    throw MemoryFileError(std::string("memory file ") + e.what());
  }
}

/// @brief Each field parameter (A, σ_f0, γ_f) in which `file` differs from `node`, as
/// "amplitude 1 (the node's ~amplitude: 2)", joined by "; "; empty if none does.
inline std::string field_differences(const proxemics::social::FieldParameters<double>& file,
                                     const proxemics::social::FieldParameters<double>& node) {
  std::ostringstream os;
  os.precision(17);
  const auto compare = [&](const char* name, double a, double b) {
    if (a == b) return;
    if (os.tellp() > 0) os << "; ";
    os << name << " " << a << " (the node's ~" << name << ": " << b << ")";
  };
  compare("amplitude", file.amplitude, node.amplitude);
  compare("sigma_f0", file.sigma_f0, node.sigma_f0);
  compare("gamma_f", file.gamma_f, node.gamma_f);
  return os.str();
}

}  // namespace proxemics_ros
