#pragma once
/// @file
/// @brief The personal memory (proxemics/personal/memory.hpp) as a file, for the node's
/// `memory_file`: everything resuming needs, so a restarted node continues where it stopped;
/// written through a temporary file and a rename, so a crash never leaves half a file.
/// The file is the library's (io/memory_json.hpp): versioned JSON holding the memory's
/// parameters too.

#include <proxemics/io/memory_json.hpp>
#include <proxemics/personal/memory.hpp>
#include <proxemics/social/person.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace proxemics_ros {

namespace personal = proxemics::personal;

/// @brief A memory file that cannot be read or written: the message names the file and the key.
class MemoryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using proxemics::personal::observation_of;  // what the memory observes of a tracked person

/// @brief Writes `memory` to `path` (through a temporary file and a rename).
/// @throws MemoryFileError naming the file if it cannot be written.
inline void save_memory_file(const personal::PersonalMemory& memory, const std::string& path) {
  try {
    proxemics::io::save_memory(memory, path);
  } catch (const proxemics::io::Error& e) {
    throw MemoryFileError(std::string("memory file ") + e.what());
  }
}

/// @brief Reads a memory written by save_memory_file; the file holds its parameters, so
/// `parameters` is not used.
/// @throws MemoryFileError naming the file and the key.
inline personal::PersonalMemory load_memory_file(const std::string& path,
                                                 const personal::MemoryParameters& parameters) {
  (void)parameters;
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw MemoryFileError("memory file '" + path + "': cannot be opened");
  try {
    return proxemics::io::load_memory(path);
  } catch (const proxemics::io::Error& e) {
    throw MemoryFileError(std::string("memory file ") + e.what());
  }
}

}  // namespace proxemics_ros
