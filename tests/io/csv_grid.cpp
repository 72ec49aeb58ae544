// proxemics::io's CSV grid reader: values, comments and blanks, and every error as an io::Error
// with the file, the place ("line L, column C") and the reason as fields.
#include <proxemics/io/cost_grid.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

using proxemics::io::Error;
using proxemics::io::read_csv_grid;
using proxemics::io::read_csv_grid_file;

namespace {
// The error read_csv_grid() throws for `text` (fails the test if it throws none).
Error csv_error(const std::string& text, const proxemics::io::MapLimits& limits = {}) {
  std::istringstream in(text);
  try {
    (void)read_csv_grid(in, "g.csv", limits);
  } catch (const Error& e) {
    return e;
  }
  FAIL("no error for: " << text);
  return Error("", "", "");
}
}  // namespace

TEST_CASE("CSV grids: rows in order, comments, blanks and nan", "[io][csv]") {
  std::istringstream in("# comment\n0,1,2\n3, 4 ,5\n\n nan inf -1e-3\n");
  const auto m = read_csv_grid(in);
  REQUIRE(m.rows() == 3);
  REQUIRE(m.cols() == 3);
  CHECK(m(1, 2) == 5.0);
  CHECK(std::isnan(m(2, 0)));
  CHECK(std::isinf(m(2, 1)));
  CHECK(m(2, 2) == -1e-3);
}

TEST_CASE("CSV errors name the file, the line and the column as fields", "[io][csv]") {
  const Error bad = csv_error("0,1\n2, x7\n");
  CHECK(bad.file() == "g.csv");
  CHECK(bad.key() == "line 2, column 4");
  CHECK(bad.reason() == "'x7' is not a number");
  CHECK(std::string(bad.what()) == "g.csv: line 2, column 4: 'x7' is not a number");

  const Error ragged = csv_error("0,1\n2\n");
  CHECK(ragged.key() == "line 2");
  CHECK(ragged.reason() == "has 1 values, the first row 2");

  const Error overflow = csv_error("1,1e400\n");
  CHECK(overflow.key() == "line 1, column 3");
  CHECK(overflow.reason() == "'1e400' is out of the range of double");

  proxemics::io::MapLimits small;
  small.max_side = 3;
  small.max_cells = 4;
  const Error wide = csv_error("0,1,2,3\n", small);
  CHECK(wide.key() == "line 1, column 7");
  CHECK(wide.reason() == "more than 3 values in a row (the limit)");
  const Error many = csv_error("0,1,2\n0,1,2\n", small);
  CHECK(many.key() == "line 2");

  const Error empty = csv_error("# nothing\n\n");
  CHECK(empty.key().empty());
  CHECK(std::string(empty.what()) == "g.csv: no values");
}

TEST_CASE("CSV files: a missing file or a directory is named", "[io][csv]") {
  CHECK_THROWS_WITH(read_csv_grid_file("/nonexistent.csv"),
                    Catch::Matchers::StartsWith("/nonexistent.csv: cannot open"));
  try {
    (void)read_csv_grid_file(PROXEMICS_BINARY_DIR);
    FAIL("a directory was read");
  } catch (const Error& e) {
    CHECK(e.file() == PROXEMICS_BINARY_DIR);
    CHECK(e.reason() == "is a directory, not a file");
  }
  const auto hill =
      read_csv_grid_file(std::string(PROXEMICS_SOURCE_DIR) + "/examples/data/planning_hill.csv");
  CHECK(hill.size() > 0);
}
