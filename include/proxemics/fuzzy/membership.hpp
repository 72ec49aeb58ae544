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
/// - `static constexpr std::size_t parameter_count`: how many FLL parameters it takes (height excluded;
///   Discrete takes any even number, see there);
/// - `static X from_parameters(const std::vector<T>& p, std::string_view term_name = {})`: builds the
///   term from its FLL parameter list, in FLL order, optionally followed by the height (exactly
///   `parameter_count` or `parameter_count + 1` values, as fuzzylite). When `term_name` is given,
///   error messages are prefixed with "term '<name>': ".
/// - `std::vector<T> parameters() const`: the FLL parameter list back (height appended when not 1).
///
/// Constructors validate their parameters and throw `std::invalid_argument` with a message naming the
/// term type, the parameter and its value, e.g. "proxemics::fuzzy::Gaussian: standard deviation must be > 0, got -1".

#include <proxemics/constants.hpp>
#include <proxemics/fuzzy/detail/scalar.hpp>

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

/// Shared part of the terms with a fixed number of FLL parameters: height storage and
/// `from_parameters` (arity check, optional trailing height).
template <class Derived, class T, std::size_t N>
class FixedArityTerm {
 public:
  using scalar_type = T;
  static constexpr std::size_t parameter_count = N;

  /// @brief Builds the term from its FLL parameters (`N` values, optionally followed by the height).
  /// @param p FLL parameters in FLL order.
  /// @param term_name when not empty, prefixes error messages with "term '<name>': ".
  static Derived from_parameters(const std::vector<T>& p, std::string_view term_name = {}) {
    return with_term_name(term_name, [&] { return make(p, std::make_index_sequence<N>{}); });
  }

  /// @brief Degree at the top of the term, in [0, 1].
  T height() const { return height_; }

 protected:
  explicit FixedArityTerm(T height) : height_(height) { require_height(Derived::fll_name, height); }

  /// FLL parameter list of `values` with the height appended when it is not 1.
  std::vector<T> with_height(std::vector<T> values) const {
    if (height_ != T(1)) values.push_back(height_);
    return values;
  }

  T height_;

 private:
  template <std::size_t... I>
  static Derived make(const std::vector<T>& p, std::index_sequence<I...>) {
    if (p.size() != N && p.size() != N + 1) {
      fail_message(Derived::fll_name, "expected " + std::to_string(N) + " parameters (+ optional height), got " +
                                          std::to_string(p.size()));
    }
    const T h = p.size() > N ? p[N] : T(1);
    return Derived(p[I]..., h);
  }
};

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

/// @brief Triangle with vertices a ≤ b ≤ c: 0 outside [a, c], 1 at b, linear in between.
/// @tparam T scalar type.
///
/// fuzzylite edges: at x == b the degree is the height even when a == b or b == c; a = -inf (c = +inf)
/// makes the left (right) side flat at the height.
template <class T = double>
class Triangle : public detail::FixedArityTerm<Triangle<T>, T, 3> {
  using Base = detail::FixedArityTerm<Triangle<T>, T, 3>;

 public:
  static constexpr const char* fll_name = "Triangle";
  /// @pre a ≤ b ≤ c, none NaN.
  Triangle(T vertex_a, T vertex_b, T vertex_c, T height = T(1)) : Base(height), a_(vertex_a), b_(vertex_b), c_(vertex_c) {
    detail::require_not_nan(fll_name, "vertex a", a_);
    detail::require_not_nan(fll_name, "vertex b", b_);
    detail::require_not_nan(fll_name, "vertex c", c_);
    detail::require_ordered(fll_name, "vertex a", a_, "vertex b", b_);
    detail::require_ordered(fll_name, "vertex b", b_, "vertex c", c_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (x < a_ || x > c_) return T(0);
    if (x == b_) return this->height_;
    if (x < b_) return a_ == -detail::infinity<T>() ? this->height_ : this->height_ * (x - a_) / (b_ - a_);
    return c_ == detail::infinity<T>() ? this->height_ : this->height_ * (c_ - x) / (c_ - b_);
  }
  T vertex_a() const { return a_; }
  T vertex_b() const { return b_; }
  T vertex_c() const { return c_; }
  std::vector<T> parameters() const { return this->with_height({a_, b_, c_}); }

 private:
  T a_, b_, c_;
};

/// @brief Trapezoid a ≤ b ≤ c ≤ d: rises on [a, b], flat on [b, c], falls on [c, d].
///
/// fuzzylite edges: 0 at x == d (finite d) and at x == a (finite a < b); infinite a or d make that side flat.
template <class T = double>
class Trapezoid : public detail::FixedArityTerm<Trapezoid<T>, T, 4> {
  using Base = detail::FixedArityTerm<Trapezoid<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "Trapezoid";
  /// @pre a ≤ b ≤ c ≤ d, none NaN.
  Trapezoid(T vertex_a, T vertex_b, T vertex_c, T vertex_d, T height = T(1))
      : Base(height), a_(vertex_a), b_(vertex_b), c_(vertex_c), d_(vertex_d) {
    detail::require_not_nan(fll_name, "vertex a", a_);
    detail::require_not_nan(fll_name, "vertex b", b_);
    detail::require_not_nan(fll_name, "vertex c", c_);
    detail::require_not_nan(fll_name, "vertex d", d_);
    detail::require_ordered(fll_name, "vertex a", a_, "vertex b", b_);
    detail::require_ordered(fll_name, "vertex b", b_, "vertex c", c_);
    detail::require_ordered(fll_name, "vertex c", c_, "vertex d", d_);
  }
  T operator()(T x) const {
    using std::min;
    const T inf = detail::infinity<T>();
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (x < a_ || x > d_) return T(0);
    if (x < b_) return a_ == -inf ? this->height_ : this->height_ * min(T(1), (x - a_) / (b_ - a_));
    if (x <= c_) return this->height_;
    if (x < d_) return d_ == inf ? this->height_ : this->height_ * (d_ - x) / (d_ - c_);
    return d_ == inf ? this->height_ : T(0);
  }
  T vertex_a() const { return a_; }
  T vertex_b() const { return b_; }
  T vertex_c() const { return c_; }
  T vertex_d() const { return d_; }
  std::vector<T> parameters() const { return this->with_height({a_, b_, c_, d_}); }

 private:
  T a_, b_, c_, d_;
};

/// @brief Rectangle: the height on [start, end] (both ends included), 0 elsewhere.
template <class T = double>
class Rectangle : public detail::FixedArityTerm<Rectangle<T>, T, 2> {
  using Base = detail::FixedArityTerm<Rectangle<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Rectangle";
  /// @pre start ≤ end, none NaN.
  Rectangle(T start, T end, T height = T(1)) : Base(height), start_(start), end_(end) {
    detail::require_not_nan(fll_name, "start", start_);
    detail::require_not_nan(fll_name, "end", end_);
    detail::require_ordered(fll_name, "start", start_, "end", end_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return (x < start_ || x > end_) ? T(0) : this->height_;
  }
  T start() const { return start_; }
  T end() const { return end_; }
  std::vector<T> parameters() const { return this->with_height({start_, end_}); }

 private:
  T start_, end_;
};

/// @brief Gaussian h·exp(−(x − μ)² / (2 s²)) (the paper's Eq. 7 and Eq. 8 terms).
template <class T = double>
class Gaussian : public detail::FixedArityTerm<Gaussian<T>, T, 2> {
  using Base = detail::FixedArityTerm<Gaussian<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Gaussian";
  /// @pre mean finite, standard_deviation > 0 and finite.
  Gaussian(T mean, T standard_deviation, T height = T(1)) : Base(height), mean_(mean), sd_(standard_deviation) {
    detail::require_finite(fll_name, "mean", mean_);
    detail::require_positive(fll_name, "standard deviation", sd_);
  }
  T operator()(T x) const {
    using std::exp;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * exp(-(x - mean_) * (x - mean_) / (T(2) * sd_ * sd_));
  }
  T mean() const { return mean_; }
  T standard_deviation() const { return sd_; }
  std::vector<T> parameters() const { return this->with_height({mean_, sd_}); }

 private:
  T mean_, sd_;
};

/// @brief Product of a left Gaussian flank (for x < mean a) and a right one (for x > mean b); 1 between.
template <class T = double>
class GaussianProduct : public detail::FixedArityTerm<GaussianProduct<T>, T, 4> {
  using Base = detail::FixedArityTerm<GaussianProduct<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "GaussianProduct";
  /// @pre means finite, standard deviations > 0 and finite.
  GaussianProduct(T mean_a, T standard_deviation_a, T mean_b, T standard_deviation_b, T height = T(1))
      : Base(height), mean_a_(mean_a), sd_a_(standard_deviation_a), mean_b_(mean_b), sd_b_(standard_deviation_b) {
    detail::require_finite(fll_name, "mean a", mean_a_);
    detail::require_positive(fll_name, "standard deviation a", sd_a_);
    detail::require_finite(fll_name, "mean b", mean_b_);
    detail::require_positive(fll_name, "standard deviation b", sd_b_);
  }
  T operator()(T x) const {
    using std::exp;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    T a = T(1);
    if (x < mean_a_) a = exp(-(x - mean_a_) * (x - mean_a_) / (T(2) * sd_a_ * sd_a_));
    T b = T(1);
    if (x > mean_b_) b = exp(-(x - mean_b_) * (x - mean_b_) / (T(2) * sd_b_ * sd_b_));
    return this->height_ * a * b;
  }
  T mean_a() const { return mean_a_; }
  T standard_deviation_a() const { return sd_a_; }
  T mean_b() const { return mean_b_; }
  T standard_deviation_b() const { return sd_b_; }
  std::vector<T> parameters() const { return this->with_height({mean_a_, sd_a_, mean_b_, sd_b_}); }

 private:
  T mean_a_, sd_a_, mean_b_, sd_b_;
};

/// @brief Generalised bell h / (1 + |(x − center) / width|^(2 slope)).
template <class T = double>
class Bell : public detail::FixedArityTerm<Bell<T>, T, 3> {
  using Base = detail::FixedArityTerm<Bell<T>, T, 3>;

 public:
  static constexpr const char* fll_name = "Bell";
  /// @pre center and slope finite, width > 0.
  Bell(T center, T width, T slope, T height = T(1)) : Base(height), center_(center), width_(width), slope_(slope) {
    detail::require_finite(fll_name, "center", center_);
    detail::require_positive(fll_name, "width", width_);
    detail::require_finite(fll_name, "slope", slope_);
  }
  T operator()(T x) const {
    using std::abs;
    using std::pow;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ / (T(1) + pow(abs((x - center_) / width_), T(2) * slope_));
  }
  T center() const { return center_; }
  T width() const { return width_; }
  T slope() const { return slope_; }
  std::vector<T> parameters() const { return this->with_height({center_, width_, slope_}); }

 private:
  T center_, width_, slope_;
};

/// @brief Raised cosine h·(1 + cos(2π (x − center) / width)) / 2 on [center − width/2, center + width/2], 0 outside.
template <class T = double>
class Cosine : public detail::FixedArityTerm<Cosine<T>, T, 2> {
  using Base = detail::FixedArityTerm<Cosine<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Cosine";
  /// @pre center finite, width > 0.
  Cosine(T center, T width, T height = T(1)) : Base(height), center_(center), width_(width) {
    detail::require_finite(fll_name, "center", center_);
    detail::require_positive(fll_name, "width", width_);
  }
  T operator()(T x) const {
    using std::cos;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (x < center_ - T(0.5) * width_ || x > center_ + T(0.5) * width_) return T(0);
    return this->height_ * T(0.5) * (T(1) + cos(T(2) / width_ * pi_v<T> * (x - center_)));
  }
  T center() const { return center_; }
  T width() const { return width_; }
  std::vector<T> parameters() const { return this->with_height({center_, width_}); }

 private:
  T center_, width_;
};

/// @brief Spike h·exp(−|10 (x − center) / width|).
template <class T = double>
class Spike : public detail::FixedArityTerm<Spike<T>, T, 2> {
  using Base = detail::FixedArityTerm<Spike<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Spike";
  /// @pre center finite, width > 0.
  Spike(T center, T width, T height = T(1)) : Base(height), center_(center), width_(width) {
    detail::require_finite(fll_name, "center", center_);
    detail::require_positive(fll_name, "width", width_);
  }
  T operator()(T x) const {
    using std::abs;
    using std::exp;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * exp(-abs(T(10) / width_ * (x - center_)));
  }
  T center() const { return center_; }
  T width() const { return width_; }
  std::vector<T> parameters() const { return this->with_height({center_, width_}); }

 private:
  T center_, width_;
};

/// @brief Pi-shape: an S-spline from bottom left to top left times a Z-spline from top right to bottom right.
template <class T = double>
class PiShape : public detail::FixedArityTerm<PiShape<T>, T, 4> {
  using Base = detail::FixedArityTerm<PiShape<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "PiShape";
  /// @pre bottom_left ≤ top_left ≤ top_right ≤ bottom_right, all finite.
  PiShape(T bottom_left, T top_left, T top_right, T bottom_right, T height = T(1))
      : Base(height), bl_(bottom_left), tl_(top_left), tr_(top_right), br_(bottom_right) {
    detail::require_finite(fll_name, "bottom left", bl_);
    detail::require_finite(fll_name, "top left", tl_);
    detail::require_finite(fll_name, "top right", tr_);
    detail::require_finite(fll_name, "bottom right", br_);
    detail::require_ordered(fll_name, "bottom left", bl_, "top left", tl_);
    detail::require_ordered(fll_name, "top left", tl_, "top right", tr_);
    detail::require_ordered(fll_name, "top right", tr_, "bottom right", br_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::s_spline(x, bl_, tl_) * detail::z_spline(x, tr_, br_);
  }
  T bottom_left() const { return bl_; }
  T top_left() const { return tl_; }
  T top_right() const { return tr_; }
  T bottom_right() const { return br_; }
  std::vector<T> parameters() const { return this->with_height({bl_, tl_, tr_, br_}); }

 private:
  T bl_, tl_, tr_, br_;
};

/// @brief Logistic sigmoid h / (1 + exp(−slope (x − inflection))) (the paper's Eq. 6 terms).
///
/// A negative slope gives a decreasing sigmoid (the paper's Near term, slope −0.35).
template <class T = double>
class Sigmoid : public detail::FixedArityTerm<Sigmoid<T>, T, 2> {
  using Base = detail::FixedArityTerm<Sigmoid<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Sigmoid";
  /// @pre inflection and slope finite.
  Sigmoid(T inflection, T slope, T height = T(1)) : Base(height), inflection_(inflection), slope_(slope) {
    detail::require_finite(fll_name, "inflection", inflection_);
    detail::require_finite(fll_name, "slope", slope_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::logistic(x, inflection_, slope_);
  }
  T inflection() const { return inflection_; }
  T slope() const { return slope_; }
  std::vector<T> parameters() const { return this->with_height({inflection_, slope_}); }

 private:
  T inflection_, slope_;
};

/// @brief |sigmoid(left, rising) − sigmoid(right, falling)| times the height.
template <class T = double>
class SigmoidDifference : public detail::FixedArityTerm<SigmoidDifference<T>, T, 4> {
  using Base = detail::FixedArityTerm<SigmoidDifference<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "SigmoidDifference";
  /// @pre all parameters finite.
  SigmoidDifference(T left, T rising, T falling, T right, T height = T(1))
      : Base(height), left_(left), rising_(rising), falling_(falling), right_(right) {
    detail::require_finite(fll_name, "left", left_);
    detail::require_finite(fll_name, "rising", rising_);
    detail::require_finite(fll_name, "falling", falling_);
    detail::require_finite(fll_name, "right", right_);
  }
  T operator()(T x) const {
    using std::abs;
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * abs(detail::logistic(x, left_, rising_) - detail::logistic(x, right_, falling_));
  }
  T left() const { return left_; }
  T rising() const { return rising_; }
  T falling() const { return falling_; }
  T right() const { return right_; }
  std::vector<T> parameters() const { return this->with_height({left_, rising_, falling_, right_}); }

 private:
  T left_, rising_, falling_, right_;
};

/// @brief sigmoid(left, rising) · sigmoid(right, falling) times the height (falling is usually negative).
template <class T = double>
class SigmoidProduct : public detail::FixedArityTerm<SigmoidProduct<T>, T, 4> {
  using Base = detail::FixedArityTerm<SigmoidProduct<T>, T, 4>;

 public:
  static constexpr const char* fll_name = "SigmoidProduct";
  /// @pre all parameters finite.
  SigmoidProduct(T left, T rising, T falling, T right, T height = T(1))
      : Base(height), left_(left), rising_(rising), falling_(falling), right_(right) {
    detail::require_finite(fll_name, "left", left_);
    detail::require_finite(fll_name, "rising", rising_);
    detail::require_finite(fll_name, "falling", falling_);
    detail::require_finite(fll_name, "right", right_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::logistic(x, left_, rising_) * detail::logistic(x, right_, falling_);
  }
  T left() const { return left_; }
  T rising() const { return rising_; }
  T falling() const { return falling_; }
  T right() const { return right_; }
  std::vector<T> parameters() const { return this->with_height({left_, rising_, falling_, right_}); }

 private:
  T left_, rising_, falling_, right_;
};

/// @brief S-shaped spline: 0 up to start, 1 from end, two quadratic pieces meeting at the midpoint.
template <class T = double>
class SShape : public detail::FixedArityTerm<SShape<T>, T, 2> {
  using Base = detail::FixedArityTerm<SShape<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "SShape";
  /// @pre start ≤ end, both finite.
  SShape(T start, T end, T height = T(1)) : Base(height), start_(start), end_(end) {
    detail::require_finite(fll_name, "start", start_);
    detail::require_finite(fll_name, "end", end_);
    detail::require_ordered(fll_name, "start", start_, "end", end_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::s_spline(x, start_, end_);
  }
  T start() const { return start_; }
  T end() const { return end_; }
  std::vector<T> parameters() const { return this->with_height({start_, end_}); }

 private:
  T start_, end_;
};

/// @brief Z-shaped spline: 1 up to start, 0 from end (the mirror of SShape).
template <class T = double>
class ZShape : public detail::FixedArityTerm<ZShape<T>, T, 2> {
  using Base = detail::FixedArityTerm<ZShape<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "ZShape";
  /// @pre start ≤ end, both finite.
  ZShape(T start, T end, T height = T(1)) : Base(height), start_(start), end_(end) {
    detail::require_finite(fll_name, "start", start_);
    detail::require_finite(fll_name, "end", end_);
    detail::require_ordered(fll_name, "start", start_, "end", end_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    return this->height_ * detail::z_spline(x, start_, end_);
  }
  T start() const { return start_; }
  T end() const { return end_; }
  std::vector<T> parameters() const { return this->with_height({start_, end_}); }

 private:
  T start_, end_;
};

/// @brief Ramp: 0 at start, the height at end, linear between, flat beyond.
///
/// Direction follows the parameter order: start < end rises, start > end falls; start == end is 0
/// everywhere (as fuzzylite).
template <class T = double>
class Ramp : public detail::FixedArityTerm<Ramp<T>, T, 2> {
  using Base = detail::FixedArityTerm<Ramp<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Ramp";
  /// @pre start and end finite.
  Ramp(T start, T end, T height = T(1)) : Base(height), start_(start), end_(end) {
    detail::require_finite(fll_name, "start", start_);
    detail::require_finite(fll_name, "end", end_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (start_ == end_) return T(0);
    if (start_ < end_) {
      if (x <= start_) return T(0);
      if (x >= end_) return this->height_;
      return this->height_ * (x - start_) / (end_ - start_);
    }
    if (x >= start_) return T(0);
    if (x <= end_) return this->height_;
    return this->height_ * (start_ - x) / (start_ - end_);
  }
  T start() const { return start_; }
  T end() const { return end_; }
  std::vector<T> parameters() const { return this->with_height({start_, end_}); }

 private:
  T start_, end_;
};

/// @brief Concave: reaches the height at end and 0.5 · height at inflection; flat at the height past end.
///
/// inflection ≤ end increases: h (e − i) / (2e − i − x) for x < end; inflection > end decreases:
/// h (i − e) / (i − 2e + x) for x > end (fuzzylite's formulas).
template <class T = double>
class Concave : public detail::FixedArityTerm<Concave<T>, T, 2> {
  using Base = detail::FixedArityTerm<Concave<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Concave";
  /// @pre inflection and end finite.
  Concave(T inflection, T end, T height = T(1)) : Base(height), inflection_(inflection), end_(end) {
    detail::require_finite(fll_name, "inflection", inflection_);
    detail::require_finite(fll_name, "end", end_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (inflection_ <= end_) {
      if (x < end_) return this->height_ * (end_ - inflection_) / (T(2) * end_ - inflection_ - x);
      return this->height_;
    }
    if (x > end_) return this->height_ * (inflection_ - end_) / (inflection_ - T(2) * end_ + x);
    return this->height_;
  }
  T inflection() const { return inflection_; }
  T end() const { return end_; }
  std::vector<T> parameters() const { return this->with_height({inflection_, end_}); }

 private:
  T inflection_, end_;
};

/// @brief Binary (crisp) term: the height on the side of start that direction points to, start included.
///
/// direction > start: x ≥ start; direction < start: x ≤ start (±inf are the usual directions). The
/// paper's gender input (Eq. 5, M → 0, Fe → 1) uses Binary terms.
template <class T = double>
class Binary : public detail::FixedArityTerm<Binary<T>, T, 2> {
  using Base = detail::FixedArityTerm<Binary<T>, T, 2>;

 public:
  static constexpr const char* fll_name = "Binary";
  /// @pre start finite; direction not NaN and ≠ start.
  Binary(T start, T direction, T height = T(1)) : Base(height), start_(start), direction_(direction) {
    detail::require_finite(fll_name, "start", start_);
    detail::require_not_nan(fll_name, "direction", direction_);
    if (direction_ == start_) detail::fail(fll_name, "direction must differ from start", direction_);
  }
  T operator()(T x) const {
    if (detail::is_nan(x)) return detail::quiet_nan<T>();
    if (direction_ > start_ && x >= start_) return this->height_;
    if (direction_ < start_ && x <= start_) return this->height_;
    return T(0);
  }
  T start() const { return start_; }
  T direction() const { return direction_; }
  std::vector<T> parameters() const { return this->with_height({start_, direction_}); }

 private:
  T start_, direction_;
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
      if (p.size() != 1) detail::fail_message(fll_name, "expected 1 parameter, got " + std::to_string(p.size()));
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
/// FLL parameters: x1 y1 x2 y2 … (an even count ≥ 2), optionally followed by the height (an odd count).
template <class T = double>
class Discrete {
 public:
  using scalar_type = T;
  static constexpr const char* fll_name = "Discrete";
  /// Number of FLL parameters per point; Discrete takes any number of points.
  static constexpr std::size_t parameter_count = 2;
  using Point = std::pair<T, T>;

  /// @pre at least one point; x finite and strictly increasing; y in [0, 1].
  explicit Discrete(std::vector<Point> points, T height = T(1)) : points_(std::move(points)), height_(height) {
    detail::require_height(fll_name, height_);
    if (points_.empty()) detail::fail_message(fll_name, "needs at least one (x, y) point");
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const std::string at = " of point " + std::to_string(i);
      detail::require_finite(fll_name, "x" + at, points_[i].first);
      if (!(points_[i].second >= T(0) && points_[i].second <= T(1)))
        detail::fail(fll_name, "y" + at + " must be in [0, 1]", points_[i].second);
      if (i > 0 && !(points_[i - 1].first < points_[i].first))
        detail::fail(fll_name, "x" + at + " must be > the previous x (" + detail::format_value(points_[i - 1].first) + ")",
                     points_[i].first);
    }
  }
  /// @brief Builds the term from x1 y1 x2 y2 … [height].
  static Discrete from_parameters(const std::vector<T>& p, std::string_view term_name = {}) {
    return detail::with_term_name(term_name, [&] {
      if (p.size() < 2) detail::fail_message(fll_name, "expected x y pairs (+ optional height), got " + std::to_string(p.size()) + " parameters");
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
      if (points_[mid].first <= x) lo = mid; else hi = mid;
    }
    const Point& a = points_[lo];
    const Point& b = points_[hi];
    return height_ * (a.second + (b.second - a.second) * (x - a.first) / (b.first - a.first));
  }
  T height() const { return height_; }
  const std::vector<Point>& points() const { return points_; }
  std::vector<T> parameters() const {
    std::vector<T> p;
    for (const Point& q : points_) { p.push_back(q.first); p.push_back(q.second); }
    if (height_ != T(1)) p.push_back(height_);
    return p;
  }

 private:
  std::vector<Point> points_;
  T height_;
};

/// @brief Every built-in term type for scalar `T`, e.g. to dispatch on `fll_name` when reading FLL.
template <class T = double>
using BuiltinTerms = std::tuple<Triangle<T>, Trapezoid<T>, Rectangle<T>, Gaussian<T>, GaussianProduct<T>, Bell<T>,
                                Cosine<T>, Spike<T>, PiShape<T>, Sigmoid<T>, SigmoidDifference<T>, SigmoidProduct<T>,
                                SShape<T>, ZShape<T>, Ramp<T>, Concave<T>, Binary<T>, Constant<T>, Discrete<T>>;

/// @brief Detection trait: `F` is a membership function over `T` when `const F` is callable with a `T`
/// and the result converts to `T` (see docs/concepts.md, "Membership function").
template <class F, class T, class = void>
struct is_membership_function : std::false_type {};
template <class F, class T>
struct is_membership_function<F, T, std::void_t<decltype(std::declval<const F&>()(std::declval<T>()))>>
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
  static_assert(is_membership_function_v<F, T>,
                "proxemics::fuzzy: the type is not a membership function: it needs `T operator()(T x) const` "
                "returning a value convertible to T (see docs/concepts.md, \"Membership function\")");
  return static_cast<T>(f(x));
}

}  // namespace proxemics::fuzzy
