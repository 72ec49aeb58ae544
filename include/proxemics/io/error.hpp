#pragma once
/// @file
/// @brief The one error type of the I/O component: a file that cannot be read or written, with
/// the file, the key path (or line) and the reason as fields.

#include <stdexcept>
#include <string>

namespace proxemics::io {

/// @brief A configuration or data file that cannot be read or written.
///
/// what() is "<file>: <key>: <reason>" (the key part left out when empty).
class Error : public std::runtime_error {
 public:
  Error(std::string file, std::string key, std::string reason)
      : std::runtime_error(compose(file, key, reason)),
        file_(std::move(file)),
        key_(std::move(key)),
        reason_(std::move(reason)) {}

  /// The file (as given by the caller).
  const std::string& file() const noexcept { return file_; }
  /// The key path inside the document (e.g. "people[3].answers"), or a line ("line 12"); may be
  /// empty.
  const std::string& key() const noexcept { return key_; }
  /// What is wrong.
  const std::string& reason() const noexcept { return reason_; }

 private:
  static std::string compose(const std::string& file, const std::string& key,
                             const std::string& reason) {
    return file + ": " + (key.empty() ? std::string() : key + ": ") + reason;
  }
  std::string file_, key_, reason_;
};

}  // namespace proxemics::io
