#include <proxemics/version.hpp>

#include <catch2/catch.hpp>

#include <string>

TEST_CASE("the version string agrees with the version macros") {
  const std::string expected = std::to_string(PROXEMICS_VERSION_MAJOR) + "." +
                               std::to_string(PROXEMICS_VERSION_MINOR) + "." +
                               std::to_string(PROXEMICS_VERSION_PATCH);
  CHECK(expected == proxemics::version_string);
}
