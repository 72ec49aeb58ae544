#pragma once
// The example programs' command line and output: one checked option parser, checked writes and
// one top-level handler, so that every program fails the same clear way.
//
//   int main(int argc, char** argv) {
//     return cli::run(program, [&] {
//       cli::Args args(argc, argv);
//       while (args.next()) {
//         if (args.is("--seeds")) seeds = args.count(1, 10000);
//         else if (args.is("--json")) json = args.text();
//         else args.unknown();
//       }
//       ...
//       return 0;
//     });
//   }
//
// Exit status: 0 success (and --help / -h, which print the usage to stdout); 2 a bad command line
// ("<program>: <option>: <reason>" and the usage on stderr); Program::failure (1 unless the
// program says otherwise) anything else, with "<program>: <what>" on stderr: a bad input file, an
// output that could not be written in full (standard output included: it is flushed and checked
// before exiting), any exception. The planners (plan_grid, ompl_social_planning) keep 1 for "a
// query was not solved", a planning outcome, and give 2 for every error.

#include <proxemics/detail/number.hpp>

#include <array>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace proxemics::examples::cli {

/// A program's name (for messages) and its usage: the synopsis lines, then what --help adds.
struct Program {
  const char* name;
  const char* synopsis;  ///< "usage: NAME ..." lines, each ending in '\n'
  const char* details;   ///< the options explained, printed by --help after the synopsis
  int failure = 1;       ///< the exit status of a failed run (not of a bad command line: 2)
};

/// A bad command line: `what()` is "<option>: <reason>" (exit status 2).
class UsageError : public std::invalid_argument {
 public:
  UsageError(const std::string& option, const std::string& reason)
      : std::invalid_argument(option.empty() ? reason : option + ": " + reason) {}
};

/// An output that could not be written: "cannot write <file>: <strerror>" (exit status 1).
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& file, int error)
      : std::runtime_error("cannot write " + file + ": " +
                           (error ? std::strerror(error) : "write error")) {}
};

namespace detail {
struct HelpRequested {};
}  // namespace detail

/// The arguments of one program, read left to right. `next()` moves to the next argument (and
/// answers --help / -h); then `is(option)` tests it and `text()`, `number()`, `count()` take the
/// option's value, each checked.
class Args {
 public:
  Args(int argc, char** argv) : argc_(argc), argv_(argv) {}

  /// Moves to the next argument; false when there is none.
  bool next() {
    if (++i_ >= argc_) return false;
    current_ = argv_[i_];
    if (current_ == "--help" || current_ == "-h") throw detail::HelpRequested{};
    return true;
  }

  /// The current argument.
  const std::string& current() const { return current_; }
  /// Whether the current argument is `option`.
  bool is(const char* option) const { return current_ == option; }
  /// Whether the current argument is not an option (a file name, say; "-" counts as one).
  bool positional() const { return current_.empty() || current_[0] != '-' || current_ == "-"; }

  /// The value of the current option (the next argument, whatever it is).
  std::string text() {
    if (i_ + 1 >= argc_) throw UsageError(current_, "needs a value");
    return argv_[++i_];
  }

  /// The value as a finite number in [lo, hi] (either bound may be infinite).
  double number(double lo = -infinity, double hi = infinity) {
    return checked_number(lo, hi, false);
  }

  /// The value as a finite number in (lo, hi].
  double number_above(double lo, double hi = infinity) { return checked_number(lo, hi, true); }

  /// The next N arguments as finite numbers (a point "X Y", say); an error names the option.
  template <std::size_t N>
  std::array<double, N> numbers() {
    std::array<double, N> values{};
    for (double& v : values) v = number();
    return values;
  }

  /// The value as a file name: not empty ("-" is left to the program: stdin or stdout).
  std::string path() {
    const std::string option = current_;
    std::string v = text();
    if (v.empty()) throw UsageError(option, "needs a file name, got ''");
    return v;
  }

  /// The value as one of `names`: its index in them.
  std::size_t choice(std::initializer_list<const char*> names) {
    const std::string option = current_;
    const std::string v = text();
    std::size_t k = 0;
    std::string list;
    for (const char* name : names) {
      if (v == name) return k;
      list += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + std::string(name);
      ++k;
    }
    throw UsageError(option, "must be " + list + ", got '" + v + "'");
  }

  /// The value as a whole number in [lo, hi] (decimal digits only: no sign, fraction or exponent).
  unsigned long long count(unsigned long long lo, unsigned long long hi) {
    const std::string option = current_;
    const std::string v = text();
    const auto n = proxemics::detail::whole_count(v);
    if (!n) {
      const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
      throw UsageError(option, "'" + v + "' is not " +
                                   (digits ? "an integer below 2^64" : "a non-negative integer"));
    }
    if (*n < lo || *n > hi)
      throw UsageError(option, "'" + v + "' is out of range [" + std::to_string(lo) + ", " +
                                   std::to_string(hi) + "]");
    return *n;
  }

  /// Refuses the current argument.
  [[noreturn]] void unknown() const {
    if (positional()) throw UsageError("", "unexpected argument '" + current_ + "'");
    throw UsageError(current_, "unknown option");
  }

 private:
  static constexpr double infinity = std::numeric_limits<double>::infinity();

  static std::string format(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
  }

  // A finite number in [lo, hi], or (lo, hi] when `above`; the message names the range.
  double checked_number(double lo, double hi, bool above) {
    const std::string option = current_;
    const std::string v = text();
    const auto x = proxemics::detail::whole_number(v);
    if (!x) throw UsageError(option, "'" + v + "' is not a finite number");
    if (above ? !(*x > lo && *x <= hi) : !(*x >= lo && *x <= hi)) {
      // "is not > 0" rather than "is out of range (0, inf]": the one bound there is.
      if (hi == infinity)
        throw UsageError(option, "'" + v + "' is not " + (above ? "> " : ">= ") + format(lo));
      if (lo == -infinity) throw UsageError(option, "'" + v + "' is not <= " + format(hi));
      throw UsageError(option, "'" + v + "' is out of range " + (above ? "(" : "[") + format(lo) +
                                   ", " + format(hi) + "]");
    }
    return *x;
  }

  int argc_;
  char** argv_;
  int i_ = 0;
  std::string current_;
};

/// Writes a whole file: opens it, lets `write(std::ostream&)` fill it, flushes and closes it,
/// and throws OutputError naming the file if any step fails.
template <class Write>
void write_file(const std::string& path, Write&& write, std::ios::openmode mode = std::ios::out) {
  errno = 0;
  std::ofstream out(path, mode | std::ios::out | std::ios::trunc);
  if (!out) throw OutputError(path, errno);
  std::forward<Write>(write)(out);
  out.flush();
  if (!out) throw OutputError(path, errno);
  out.close();
  if (out.fail()) throw OutputError(path, errno);
}

/// Flushes and closes standard output (nothing may be written to it afterwards) and checks that
/// everything written to it arrived; throws OutputError("standard output", ...) if not.
inline void finish_stdout() {
  int error = 0;
  if (!std::cout || std::ferror(stdout)) {
    error = errno;  // an earlier write failed; errno is most likely still its reason
  } else {
    errno = 0;
    std::cout.flush();
    if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) || std::fclose(stdout) != 0)
      error = errno;
    else
      return;
  }
  throw OutputError("standard output", error);
}

/// Throws if reading standard input failed (rather than reached its end): a directory, an I/O
/// error.
inline void check_stdin() {
  if (std::cin.bad() || std::ferror(stdin))
    throw std::runtime_error(std::string("cannot read stdin: ") +
                             (errno ? std::strerror(errno) : "read error"));
}

/// Runs a program's body under the common handler: no exception leaves it, standard output is
/// checked before returning, and the exit status follows the convention above.
template <class Body>
int run(const Program& program, Body&& body) noexcept {
  const auto say = [&](const std::string& what) {
    std::cerr << program.name << ": " << what << '\n';
  };
  int status = program.failure;
  bool closing = false;  // finish_stdout() may have closed stdout
  // Reading stdin would flush stdout first, and a failure there would lose its errno.
  std::cin.tie(nullptr);
  try {
    try {
      status = std::forward<Body>(body)();
    } catch (const detail::HelpRequested&) {
      std::cout << program.synopsis << program.details;
      status = 0;
    }
    closing = true;
    finish_stdout();
    return status;
  } catch (const UsageError& e) {
    say(e.what());
    std::cerr << program.synopsis << "('" << program.name << " --help' explains the options)\n";
    return 2;
  } catch (const std::bad_alloc&) {
    say("out of memory");
  } catch (const std::exception& e) {
    say(e.what());
  } catch (...) {
    say("unknown error");
  }
  // A failed run's partial standard output is still flushed; its errors were reported above.
  if (!closing) {
    std::cout.flush();
    std::fflush(stdout);
  }
  return program.failure;
}

}  // namespace proxemics::examples::cli
