#pragma once
/// @file
/// @brief Membership functions (linguistic terms) with the formulas of fuzzylite 6, and the
/// `MembershipFunction` concept for user-defined terms.
///
/// Every built-in term is a small value type templated on the scalar `T` with
/// - `T operator()(T x) const`: the membership degree of `x` (NaN for NaN input, except Constant);
/// - `T height() const`: the degree at the top of the term (last optional constructor argument,
///   default 1, validated to [0, 1]);
/// - `static constexpr const char* fll_name`: the term's name in fuzzylite's FLL format;
/// - `static constexpr std::size_t parameter_count`: how many FLL parameters it takes (height
///   excluded; Discrete takes any even number, see there);
/// - `static X from_parameters(const std::vector<T>& p, std::string_view term_name = {})`: builds
///   the term from its FLL parameter list, in FLL order, optionally followed by the height (exactly
///   `parameter_count` or `parameter_count + 1` values, as fuzzylite). When `term_name` is given,
///   error messages are prefixed with "term '<name>': ".
/// - `std::vector<T> parameters() const`: the FLL parameter list back (height appended when not 1).
///
/// Constructors validate their parameters and throw `std::invalid_argument` with a message naming
/// the term type, the parameter and its value, e.g. "proxemics::fuzzy::Gaussian: standard deviation
/// must be > 0, got -1".

#include <proxemics/constants.hpp>
#include <proxemics/fuzzy/detail/scalar.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace proxemics::fuzzy {

namespace detail {

/// What a term's constructor requires of one parameter; the names are those of the messages.
struct ParameterRule {
  enum class Kind { number, finite, positive };
  const char* name;
  Kind kind;
};
/// Not NaN (infinities allowed: they make a side of the term flat).
constexpr ParameterRule number(const char* name) { return {name, ParameterRule::Kind::number}; }
constexpr ParameterRule finite(const char* name) { return {name, ParameterRule::Kind::finite}; }
/// Finite and > 0.
constexpr ParameterRule positive(const char* name) { return {name, ParameterRule::Kind::positive}; }

/// Whether the parameters, in FLL order, must not decrease (vertices, spline ends).
enum class Order { any, ascending };

template <class T>
void require(std::string_view type, const ParameterRule& rule, const T& value) {
  switch (rule.kind) {
    case ParameterRule::Kind::number: require_not_nan(type, rule.name, value); break;
    case ParameterRule::Kind::finite: require_finite(type, rule.name, value); break;
    case ParameterRule::Kind::positive: require_positive(type, rule.name, value); break;
  }
}

/// FixedArityTerm's checks: one function per scalar type, not one per term type. Not cold: a
/// term is built wherever a caller evaluates many means; only its failures are.
template <class T>
void check_parameters(const char* type, const T* values, const T& height,
                      const ParameterRule* rules, std::size_t n, Order order) {
  require_height(type, height);
  for (std::size_t i = 0; i < n; ++i) require(type, rules[i], values[i]);
  if (order == Order::ascending) {
    for (std::size_t i = 1; i < n; ++i)
      require_ordered(type, rules[i - 1].name, values[i - 1], rules[i].name, values[i]);
  }
}

/// 2 * u^2, the quadratic pieces of the S-, Z- and Pi-shapes.
template <class T>
T twice_square(T u) {
  return T(2) * u * u;
}

/// The S-shaped spline from 0 at `start` to 1 at `end`.
template <class T>
T s_spline(T x, T start, T end) {
  if (x <= start) return T(0);
  if (x <= T(0.5) * (start + end)) return twice_square((x - start) / (end - start));
  if (x < end) return T(1) - twice_square((x - end) / (end - start));
  return T(1);
}

/// The Z-shaped spline from 1 at `start` to 0 at `end`.
template <class T>
T z_spline(T x, T start, T end) {
  if (x <= start) return T(1);
  if (x <= T(0.5) * (start + end)) return T(1) - twice_square((x - start) / (end - start));
  if (x < end) return twice_square((x - end) / (end - start));
  return T(0);
}

template <class T>
T logistic(T x, T inflection, T slope) {
  using std::exp;
  return T(1) / (T(1) + exp(-slope * (x - inflection)));
}

}  // namespace detail

/// @brief What every built-in term with a fixed number of FLL parameters shares (CRTP base):
/// the parameters and the height, their validation, `from_parameters` and `parameters()`.
///
/// `Derived` names `fll_name`, and passes its parameters in FLL order with one rule each; its
/// constructor keeps the signature of the FLL list. A user-defined term need not derive from it
/// (see docs/concepts.md, "Membership function").
/// @tparam Derived the term type.
/// @tparam T scalar type.
/// @tparam N the number of FLL parameters, height excluded.
template <class Derived, class T, std::size_t N>
class FixedArityTerm {
 public:
  using scalar_type = T;
  static constexpr std::size_t parameter_count = N;

  /// @brief Builds the term from its FLL parameters (`N` values, optionally followed by the
  /// height).
  /// @param p FLL parameters in FLL order.
  /// @param term_name when not empty, prefixes error messages with "term '<name>': ".
  static Derived from_parameters(const std::vector<T>& p, std::string_view term_name = {}) {
    return detail::with_term_name(term_name,
                                  [&] { return make(p, std::make_index_sequence<N>{}); });
  }

  /// @brief Degree at the top of the term, in [0, 1].
  T height() const { return height_; }

  /// @brief The FLL parameter list, in FLL order, with the height appended when it is not 1.
  std::vector<T> parameters() const {
    std::vector<T> p(values_.begin(), values_.end());
    if (height_ != T(1)) p.push_back(height_);
    return p;
  }

 protected:
  /// Checks the height, then each parameter against its rule in order, then (Order::ascending)
  /// each consecutive pair: the first failure throws std::invalid_argument naming the parameter.
  FixedArityTerm(const std::array<T, N>& values, T height,
                 const std::array<detail::ParameterRule, N>& rules,
                 detail::Order order = detail::Order::any)
      : values_(values), height_(height) {
    detail::check_parameters(Derived::fll_name, values_.data(), height_, rules.data(), N, order);
  }

  std::array<T, N> values_;  // FLL order
  T height_;

 private:
  template <std::size_t... I>
  static Derived make(const std::vector<T>& p, std::index_sequence<I...>) {
    if (p.size() != N && p.size() != N + 1) {
      detail::fail_message(Derived::fll_name, "expected " + std::to_string(N) +
                                                  " parameters (+ optional height), got " +
                                                  std::to_string(p.size()));
    }
    const T h = p.size() > N ? p[N] : T(1);
    return Derived(p[I]..., h);
  }
};

/// @brief Triangle with vertices a ≤ b ≤ c: 0 outside [a, c], 1 at b, linear in between.
/// @tparam T scalar type.
///
/// fuzzylite edges: at x == b the degree is the height even when a == b or b == c; a = -inf (c =
/// +inf) makes the left (right) side flat at the height.
template <class T = double>
class Triangle : public FixedArityTerm<Triangle<T>, T, 3> {
  using Base = FixedArityTerm<Triangle<T>, T, 3>;

 public:
  static constexpr const char* fll_name = "Triangle";
  /// @pre a ≤ b ≤ c, none NaN.
  Triangle(T vertex_a, T vertex_b, T vertex_c, T height = T(1))
      : Base({vertex_a, vertex_b, vertex_c}, height,
             {detail::number("vertex a"), detail::number("vertex b"), detail::number("vertex c")},
             detail::Order::ascending) {}
  T operator()(T x) const {
    const T a = vertex_a(), b = vertex_b(), c = vertex_c(), h = this->height_;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (x < a || x > c) return T(0);
    if (x == b) return h;
    if (x < b) return a == -detail::infinity<T>() ? h : h * (x - a) / (b - a);
    return c == detail::infinity<T>() ? h : h * (c - x) / (c - b);
  }
  T vertex_a() const { return this->values_[0]; }
  T vertex_b() const { return this->values_[1]; }
  T vertex_c() const { return this->values_[2]; }
};

/// @brief Trapezoid a ≤ b ≤ c ≤ d: rises on [a, b], flat on [b, c], falls on [c, d].
///
/// fuzzylite edges: 0 at x == d (finite d) and at x == a (finite a < b); infinite a or d make that
/// side flat.
template <class T = double>
class Trapezoid : public FixedArityTerm<Trapezoid<T>, T, 4> {
  using Base = FixedArityTerm<Trapezoid<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "Trapezoid";
  /// @pre a ≤ b ≤ c ≤ d, none NaN.
  Trapezoid(T vertex_a, T vertex_b, T vertex_c, T vertex_d, T height = T(1))
      : Base({vertex_a, vertex_b, vertex_c, vertex_d}, height,
             {detail::number("vertex a"), detail::number("vertex b"), detail::number("vertex c"),
              detail::number("vertex d")},
             detail::Order::ascending) {}
  T operator()(T x) const {
    using std::min;
    const T inf = detail::infinity<T>();
    const T a = vertex_a(), b = vertex_b(), c = vertex_c(), d = vertex_d(), h = this->height_;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (x < a || x > d) return T(0);
    if (x < b) return a == -inf ? h : h * min(T(1), (x - a) / (b - a));
    if (x <= c) return h;
    if (x < d) return d == inf ? h : h * (d - x) / (d - c);
    return d == inf ? h : T(0);
  }
  T vertex_a() const { return this->values_[0]; }
  T vertex_b() const { return this->values_[1]; }
  T vertex_c() const { return this->values_[2]; }
  T vertex_d() const { return this->values_[3]; }
};

/// @brief Rectangle: the height on [start, end] (both ends included), 0 elsewhere.
template <class T = double>
class Rectangle : public FixedArityTerm<Rectangle<T>, T, 2> {
  using Base = FixedArityTerm<Rectangle<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Rectangle";
  /// @pre start ≤ end, none NaN.
  Rectangle(T start, T end, T height = T(1))
      : Base({start, end}, height, {detail::number("start"), detail::number("end")},
             detail::Order::ascending) {}
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return (x < start() || x > end()) ? T(0) : this->height_;
  }
  T start() const { return this->values_[0]; }
  T end() const { return this->values_[1]; }
};

/// @brief Gaussian h·exp(−(x − μ)² / (2 s²)) (the paper's Eq. 7 and Eq. 8 terms).
template <class T = double>
class Gaussian : public FixedArityTerm<Gaussian<T>, T, 2> {
  using Base = FixedArityTerm<Gaussian<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Gaussian";
  /// @pre mean finite, standard_deviation > 0 and finite.
  Gaussian(T mean, T standard_deviation, T height = T(1))
      : Base({mean, standard_deviation}, height,
             {detail::finite("mean"), detail::positive("standard deviation")}) {}
  T operator()(T x) const {
    using std::exp;
    const T mu = mean(), sd = standard_deviation();
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * exp(-(x - mu) * (x - mu) / (T(2) * sd * sd));
  }
  T mean() const { return this->values_[0]; }
  T standard_deviation() const { return this->values_[1]; }
};

/// @brief Product of a left Gaussian flank (for x < mean a) and a right one (for x > mean b); 1
/// between.
template <class T = double>
class GaussianProduct : public FixedArityTerm<GaussianProduct<T>, T, 4> {
  using Base = FixedArityTerm<GaussianProduct<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "GaussianProduct";
  /// @pre means finite, standard deviations > 0 and finite.
  GaussianProduct(T mean_a, T standard_deviation_a, T mean_b, T standard_deviation_b,
                  T height = T(1))
      : Base({mean_a, standard_deviation_a, mean_b, standard_deviation_b}, height,
             {detail::finite("mean a"), detail::positive("standard deviation a"),
              detail::finite("mean b"), detail::positive("standard deviation b")}) {}
  T operator()(T x) const {
    using std::exp;
    const T mu_a = mean_a(), sd_a = standard_deviation_a(), mu_b = mean_b(),
            sd_b = standard_deviation_b();
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    T a = T(1);
    if (x < mu_a) a = exp(-(x - mu_a) * (x - mu_a) / (T(2) * sd_a * sd_a));
    T b = T(1);
    if (x > mu_b) b = exp(-(x - mu_b) * (x - mu_b) / (T(2) * sd_b * sd_b));
    return this->height_ * a * b;
  }
  T mean_a() const { return this->values_[0]; }
  T standard_deviation_a() const { return this->values_[1]; }
  T mean_b() const { return this->values_[2]; }
  T standard_deviation_b() const { return this->values_[3]; }
};

/// @brief Generalised bell h / (1 + |(x − center) / width|^(2 slope)).
template <class T = double>
class Bell : public FixedArityTerm<Bell<T>, T, 3> {
  using Base = FixedArityTerm<Bell<T>, T, 3>;

 public:
  static constexpr const char* fll_name = "Bell";
  /// @pre center and slope finite, width > 0.
  Bell(T center, T width, T slope, T height = T(1))
      : Base({center, width, slope}, height,
             {detail::finite("center"), detail::positive("width"), detail::finite("slope")}) {}
  T operator()(T x) const {
    using std::abs;
    using std::pow;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ / (T(1) + pow(abs((x - center()) / width()), T(2) * slope()));
  }
  T center() const { return this->values_[0]; }
  T width() const { return this->values_[1]; }
  T slope() const { return this->values_[2]; }
};

/// @brief Raised cosine h·(1 + cos(2π (x − center) / width)) / 2 on [center − width/2, center +
/// width/2], 0 outside.
template <class T = double>
class Cosine : public FixedArityTerm<Cosine<T>, T, 2> {
  using Base = FixedArityTerm<Cosine<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Cosine";
  /// @pre center finite, width > 0.
  Cosine(T center, T width, T height = T(1))
      : Base({center, width}, height, {detail::finite("center"), detail::positive("width")}) {}
  T operator()(T x) const {
    using std::cos;
    const T c = center(), w = width();
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (x < c - T(0.5) * w || x > c + T(0.5) * w) return T(0);
    return this->height_ * T(0.5) * (T(1) + cos(T(2) / w * pi_v<T> * (x - c)));
  }
  T center() const { return this->values_[0]; }
  T width() const { return this->values_[1]; }
};

/// @brief Spike h·exp(−|10 (x − center) / width|).
template <class T = double>
class Spike : public FixedArityTerm<Spike<T>, T, 2> {
  using Base = FixedArityTerm<Spike<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Spike";
  /// @pre center finite, width > 0.
  Spike(T center, T width, T height = T(1))
      : Base({center, width}, height, {detail::finite("center"), detail::positive("width")}) {}
  T operator()(T x) const {
    using std::abs;
    using std::exp;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * exp(-abs(T(10) / width() * (x - center())));
  }
  T center() const { return this->values_[0]; }
  T width() const { return this->values_[1]; }
};

/// @brief Pi-shape: an S-spline from bottom left to top left times a Z-spline from top right to
/// bottom right.
template <class T = double>
class PiShape : public FixedArityTerm<PiShape<T>, T, 4> {
  using Base = FixedArityTerm<PiShape<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "PiShape";
  /// @pre bottom_left ≤ top_left ≤ top_right ≤ bottom_right, all finite.
  PiShape(T bottom_left, T top_left, T top_right, T bottom_right, T height = T(1))
      : Base({bottom_left, top_left, top_right, bottom_right}, height,
             {detail::finite("bottom left"), detail::finite("top left"),
              detail::finite("top right"), detail::finite("bottom right")},
             detail::Order::ascending) {}
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::s_spline(x, bottom_left(), top_left()) *
           detail::z_spline(x, top_right(), bottom_right());
  }
  T bottom_left() const { return this->values_[0]; }
  T top_left() const { return this->values_[1]; }
  T top_right() const { return this->values_[2]; }
  T bottom_right() const { return this->values_[3]; }
};

/// @brief Logistic sigmoid h / (1 + exp(−slope (x − inflection))) (the paper's Eq. 6 terms).
///
/// A negative slope gives a decreasing sigmoid (the paper's Near term, slope −0.35).
template <class T = double>
class Sigmoid : public FixedArityTerm<Sigmoid<T>, T, 2> {
  using Base = FixedArityTerm<Sigmoid<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Sigmoid";
  /// @pre inflection and slope finite.
  Sigmoid(T inflection, T slope, T height = T(1))
      : Base({inflection, slope}, height, {detail::finite("inflection"), detail::finite("slope")}) {
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::logistic(x, inflection(), slope());
  }
  T inflection() const { return this->values_[0]; }
  T slope() const { return this->values_[1]; }
};

/// @brief The parameters that SigmoidDifference and SigmoidProduct share: two sigmoids, one at
/// `left` with slope `rising`, one at `right` with slope `falling` (FLL order: left, rising,
/// falling, right), all finite.
template <class Derived, class T>
class SigmoidPair : public FixedArityTerm<Derived, T, 4> {
  using Base = FixedArityTerm<Derived, T, 4>;

 public:
  T left() const { return this->values_[0]; }
  T rising() const { return this->values_[1]; }
  T falling() const { return this->values_[2]; }
  T right() const { return this->values_[3]; }

 protected:
  SigmoidPair(T left, T rising, T falling, T right, T height)
      : Base({left, rising, falling, right}, height,
             {detail::finite("left"), detail::finite("rising"), detail::finite("falling"),
              detail::finite("right")}) {}
  /// The two sigmoids at `x`.
  std::pair<T, T> sigmoids(T x) const {
    return {detail::logistic(x, left(), rising()), detail::logistic(x, right(), falling())};
  }
};

/// @brief |sigmoid(left, rising) − sigmoid(right, falling)| times the height.
template <class T = double>
class SigmoidDifference : public SigmoidPair<SigmoidDifference<T>, T> {
 public:
  static constexpr const char* fll_name = "SigmoidDifference";
  /// @pre all parameters finite.
  SigmoidDifference(T left, T rising, T falling, T right, T height = T(1))
      : SigmoidPair<SigmoidDifference<T>, T>(left, rising, falling, right, height) {}
  T operator()(T x) const {
    using std::abs;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    const auto [a, b] = this->sigmoids(x);
    return this->height_ * abs(a - b);
  }
};

/// @brief sigmoid(left, rising) · sigmoid(right, falling) times the height (falling is usually
/// negative).
template <class T = double>
class SigmoidProduct : public SigmoidPair<SigmoidProduct<T>, T> {
 public:
  static constexpr const char* fll_name = "SigmoidProduct";
  /// @pre all parameters finite.
  SigmoidProduct(T left, T rising, T falling, T right, T height = T(1))
      : SigmoidPair<SigmoidProduct<T>, T>(left, rising, falling, right, height) {}
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    const auto [a, b] = this->sigmoids(x);
    return this->height_ * a * b;
  }
};

/// @brief S-shaped spline: 0 up to start, 1 from end, two quadratic pieces meeting at the midpoint.
template <class T = double>
class SShape : public FixedArityTerm<SShape<T>, T, 2> {
  using Base = FixedArityTerm<SShape<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "SShape";
  /// @pre start ≤ end, both finite.
  SShape(T start, T end, T height = T(1))
      : Base({start, end}, height, {detail::finite("start"), detail::finite("end")},
             detail::Order::ascending) {}
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::s_spline(x, start(), end());
  }
  T start() const { return this->values_[0]; }
  T end() const { return this->values_[1]; }
};

/// @brief Z-shaped spline: 1 up to start, 0 from end (the mirror of SShape).
template <class T = double>
class ZShape : public FixedArityTerm<ZShape<T>, T, 2> {
  using Base = FixedArityTerm<ZShape<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "ZShape";
  /// @pre start ≤ end, both finite.
  ZShape(T start, T end, T height = T(1))
      : Base({start, end}, height, {detail::finite("start"), detail::finite("end")},
             detail::Order::ascending) {}
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::z_spline(x, start(), end());
  }
  T start() const { return this->values_[0]; }
  T end() const { return this->values_[1]; }
};

/// @brief Ramp: 0 at start, the height at end, linear between, flat beyond.
///
/// Direction follows the parameter order: start < end rises, start > end falls; start == end is 0
/// everywhere (as fuzzylite).
template <class T = double>
class Ramp : public FixedArityTerm<Ramp<T>, T, 2> {
  using Base = FixedArityTerm<Ramp<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Ramp";
  /// @pre start and end finite.
  Ramp(T start, T end, T height = T(1))
      : Base({start, end}, height, {detail::finite("start"), detail::finite("end")}) {}
  T operator()(T x) const {
    const T s = start(), e = end(), h = this->height_;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (s == e) return T(0);
    if (s < e) {
      if (x <= s) return T(0);
      if (x >= e) return h;
      return h * (x - s) / (e - s);
    }
    if (x >= s) return T(0);
    if (x <= e) return h;
    return h * (s - x) / (s - e);
  }
  T start() const { return this->values_[0]; }
  T end() const { return this->values_[1]; }
};

/// @brief Concave: reaches the height at end and 0.5 · height at inflection; flat at the height
/// past end.
///
/// inflection ≤ end increases: h (e − i) / (2e − i − x) for x < end; inflection > end decreases:
/// h (i − e) / (i − 2e + x) for x > end (fuzzylite's formulas).
template <class T = double>
class Concave : public FixedArityTerm<Concave<T>, T, 2> {
  using Base = FixedArityTerm<Concave<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Concave";
  /// @pre inflection and end finite.
  Concave(T inflection, T end, T height = T(1))
      : Base({inflection, end}, height, {detail::finite("inflection"), detail::finite("end")}) {}
  T operator()(T x) const {
    const T i = inflection(), e = end(), h = this->height_;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (i <= e) {
      if (x < e) return h * (e - i) / (T(2) * e - i - x);
      return h;
    }
    if (x > e) return h * (i - e) / (i - T(2) * e + x);
    return h;
  }
  T inflection() const { return this->values_[0]; }
  T end() const { return this->values_[1]; }
};

/// @brief Binary (crisp) term: the height on the side of start that direction points to, start
/// included.
///
/// direction > start: x ≥ start; direction < start: x ≤ start (±inf are the usual directions). The
/// paper's gender input (Eq. 5, M → 0, Fe → 1) uses Binary terms.
template <class T = double>
class Binary : public FixedArityTerm<Binary<T>, T, 2> {
  using Base = FixedArityTerm<Binary<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Binary";
  /// @pre start finite; direction not NaN and ≠ start.
  Binary(T start, T direction, T height = T(1))
      : Base({start, direction}, height, {detail::finite("start"), detail::number("direction")}) {
    if (direction == start) detail::fail(fll_name, "direction must differ from start", direction);
  }
  T operator()(T x) const {
    const T s = start(), d = direction();
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (d > s && x >= s) return this->height_;
    if (d < s && x <= s) return this->height_;
    return T(0);
  }
  T start() const { return this->values_[0]; }
  T direction() const { return this->values_[1]; }
};

/// @brief Constant: the value everywhere, whatever x (NaN included); no height (as fuzzylite, which
/// rejects a second parameter). Used mostly as a Takagi–Sugeno output term.
template <class T = double>
class Constant {
 public:
  using scalar_type = T;
  static constexpr const char* fll_name = "Constant";
  static constexpr std::size_t parameter_count = 1;
  /// @pre value finite.
  explicit Constant(T value) : value_(value) { detail::require_finite(fll_name, "value", value_); }
  /// @brief Builds the term from exactly one FLL parameter.
  static Constant from_parameters(const std::vector<T>& p, std::string_view term_name = {}) {
    return detail::with_term_name(term_name, [&] {
      if (p.size() != 1)
        detail::fail_message(fll_name, "expected 1 parameter, got " + std::to_string(p.size()));
      return Constant(p[0]);
    });
  }
  T operator()(T /*x*/) const { return value_; }
  /// The value; a Constant has no separate height.
  T height() const { return value_; }
  T value() const { return value_; }
  std::vector<T> parameters() const { return {value_}; }

 private:
  T value_;
};

/// @brief Piecewise linear term through (x, y) pairs with strictly increasing x; constant (first or
/// last y) outside [x_first, x_last], as fuzzylite.
///
/// FLL parameters: x1 y1 x2 y2 … (an even count ≥ 2), optionally followed by the height (an odd
/// count).
template <class T = double>
class Discrete {
 public:
  using scalar_type = T;
  static constexpr const char* fll_name = "Discrete";
  /// Number of FLL parameters per point; Discrete takes any number of points.
  static constexpr std::size_t parameter_count = 2;
  using Point = std::pair<T, T>;

  /// @pre at least one point; x finite and strictly increasing; y in [0, 1].
  explicit Discrete(std::vector<Point> points, T height = T(1))
      : points_(std::move(points)), height_(height) {
    detail::require_height(fll_name, height_);
    if (points_.empty()) detail::fail_message(fll_name, "needs at least one (x, y) point");
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const std::string at = " of point " + std::to_string(i);
      detail::require_finite(fll_name, "x" + at, points_[i].first);
      if (!(points_[i].second >= T(0) && points_[i].second <= T(1)))
        detail::fail(fll_name, "y" + at + " must be in [0, 1]", points_[i].second);
      if (i > 0 && !(points_[i - 1].first < points_[i].first))
        detail::fail(fll_name,
                     "x" + at + " must be > the previous x (" +
                         detail::format_value(points_[i - 1].first) + ")",
                     points_[i].first);
    }
  }
  /// @brief Builds the term from x1 y1 x2 y2 … [height].
  static Discrete from_parameters(const std::vector<T>& p, std::string_view term_name = {}) {
    return detail::with_term_name(term_name, [&] {
      if (p.size() < 2)
        detail::fail_message(fll_name, "expected x y pairs (+ optional height), got " +
                                           std::to_string(p.size()) + " parameters");
      std::vector<Point> pts;
      pts.reserve(p.size() / 2);
      for (std::size_t i = 0; i + 1 < p.size(); i += 2) pts.emplace_back(p[i], p[i + 1]);
      return Discrete(std::move(pts), p.size() % 2 == 1 ? p.back() : T(1));
    });
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (x <= points_.front().first) return height_ * points_.front().second;
    if (x >= points_.back().first) return height_ * points_.back().second;
    std::size_t lo = 0, hi = points_.size() - 1;  // invariant: x_lo < x < x_hi
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (points_[mid].first <= x)
        lo = mid;
      else
        hi = mid;
    }
    const Point& a = points_[lo];
    const Point& b = points_[hi];
    return height_ * (a.second + (b.second - a.second) * (x - a.first) / (b.first - a.first));
  }
  T height() const { return height_; }
  const std::vector<Point>& points() const { return points_; }
  std::vector<T> parameters() const {
    std::vector<T> p;
    for (const Point& q : points_) {
      p.push_back(q.first);
      p.push_back(q.second);
    }
    if (height_ != T(1)) p.push_back(height_);
    return p;
  }

 private:
  std::vector<Point> points_;
  T height_;
};

/// @brief Every built-in term type for scalar `T`, e.g. to dispatch on `fll_name` when reading FLL.
template <class T = double>
using BuiltinTerms =
    std::tuple<Triangle<T>, Trapezoid<T>, Rectangle<T>, Gaussian<T>, GaussianProduct<T>, Bell<T>,
               Cosine<T>, Spike<T>, PiShape<T>, Sigmoid<T>, SigmoidDifference<T>, SigmoidProduct<T>,
               SShape<T>, ZShape<T>, Ramp<T>, Concave<T>, Binary<T>, Constant<T>, Discrete<T>>;

/// @brief Detection trait: `F` is a membership function over `T` when `const F` is callable with a
/// `T` and the result converts to `T` (see docs/concepts.md, "Membership function").
template <class F, class T, class = void>
struct is_membership_function : std::false_type {};
template <class F, class T>
struct is_membership_function<F, T,
                              std::void_t<decltype(std::declval<const F&>()(std::declval<T>()))>>
    : std::is_convertible<decltype(std::declval<const F&>()(std::declval<T>())), T> {};
template <class F, class T>
inline constexpr bool is_membership_function_v = is_membership_function<F, T>::value;

#if defined(__cpp_concepts) && __cpp_concepts >= 201907L
/// @brief C++20 spelling of `is_membership_function_v`.
template <class F, class T>
concept MembershipFunction = is_membership_function_v<F, T>;
#endif

/// @brief Evaluates a user or built-in membership function, rejecting a non-conforming type with a
/// readable message.
template <class T, class F>
T membership(const F& f, T x) {
  static_assert(
      is_membership_function_v<F, T>,
      "proxemics::fuzzy: the type is not a membership function: it needs `T operator()(T x) const` "
      "returning a value convertible to T (see docs/concepts.md, \"Membership function\")");
  return static_cast<T>(f(x));
}

}  // namespace proxemics::fuzzy
