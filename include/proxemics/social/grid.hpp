#pragma once
/// @file
/// @brief Rasterizing the social field (Eq. 1) on an axis-aligned grid, vectorized with Eigen's
/// array exp, with an optional per-person cut-off and threads; the social map error between two
/// grids (mean and max |ΔF|, as the paper reports).

#include <proxemics/social/field.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace proxemics::social {

/// @brief An axis-aligned grid of square cells, as ROS map_server lays one out.
///
/// Cell (row, col) covers [x0 + col·res, x0 + (col+1)·res) × [y0 + row·res, y0 + (row+1)·res),
/// (x0, y0) = origin; values are taken at cell centres. Row 0 is the lowest y.
/// @tparam T the scalar type.
template <class T = double>
struct Grid {
  using Vector2 = Eigen::Matrix<T, 2, 1>;

  Vector2 origin = Vector2::Zero();  ///< world position of the lower-left corner of cell (0, 0), m.
  T resolution = T(0.05);            ///< cell side, metres; > 0.
  Eigen::Index rows = 0;             ///< cells along y; ≥ 0.
  Eigen::Index cols = 0;             ///< cells along x; ≥ 0.

  /// @brief x of the centre of column col, metres.
  T x(Eigen::Index col) const { return origin.x() + (T(col) + T(0.5)) * resolution; }
  /// @brief y of the centre of row row, metres.
  T y(Eigen::Index row) const { return origin.y() + (T(row) + T(0.5)) * resolution; }
  /// @brief The centre of cell (row, col), metres.
  Vector2 cell_center(Eigen::Index row, Eigen::Index col) const { return Vector2(x(col), y(row)); }

  /// @brief The grid of cells of side `resolution` covering [lower, upper] (metres).
  /// @throws std::invalid_argument if resolution ≤ 0 or the box is empty or not finite.
  static Grid covering(const Vector2& lower, const Vector2& upper, T resolution) {
    Grid g;
    g.origin = lower;
    g.resolution = resolution;
    g.check_geometry();
    if (!(upper.x() > lower.x()) || !(upper.y() > lower.y()) ||
        !detail::is_finite_value(upper.x()) || !detail::is_finite_value(upper.y()))
      detail::fail("Grid", "the box to cover must have upper > lower and be finite, upper",
                   detail::format_point(upper));
    // A box that is a whole number of cells up to rounding (7 m / 0.05 m) gets exactly that many.
    using std::ceil;
    const T slack = T(1) - T(64) * std::numeric_limits<T>::epsilon();
    g.cols = static_cast<Eigen::Index>(ceil((upper.x() - lower.x()) / resolution * slack));
    g.rows = static_cast<Eigen::Index>(ceil((upper.y() - lower.y()) / resolution * slack));
    return g;
  }

  /// @brief Throws std::invalid_argument naming the parameter if the grid is unusable.
  void validate() const {
    check_geometry();
    if (rows < 0 || cols < 0)
      detail::fail("Grid", "'rows' and 'cols' must be non-negative",
                   std::to_string(rows) + " x " + std::to_string(cols));
  }

 private:
  void check_geometry() const {
    if (!(resolution > T(0)) || !detail::is_finite_value(resolution))
      detail::fail("Grid", "'resolution' must be positive and finite, in metres", resolution);
    if (!detail::is_finite_value(origin.x()) || !detail::is_finite_value(origin.y()))
      detail::fail("Grid", "'origin' must be finite", detail::format_point(origin));
  }
};

/// @brief Grid values: row-major, value(row, col) at Grid::cell_center(row, col).
template <class T = double>
using GridArray = Eigen::Array<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// @brief Options of rasterize().
template <class T = double>
struct RasterOptions {
  /// Skip, person by person, the cells where f_i < cutoff_epsilon (outside the level set
  /// f_i = ε, found in closed form on each row). Error per cell: below k·ε where k ≤ n is the
  /// number of people skipped there (sum); below ε (max).
  bool cutoff = false;
  T cutoff_epsilon = T(1e-6);  ///< ε, in units of F; > 0.
  unsigned threads = 1;        ///< rows are split among this many threads; 0 = hardware threads.
};

/// @brief The radius beyond which f_i < epsilon: max(σ_front, σ_behind, σ_si) √(2 ln(A/ε)).
/// Zero if A ≤ ε. @throws std::invalid_argument if epsilon ≤ 0.
template <class T>
T cutoff_radius(const PersonTerms<T>& terms, T amplitude, T epsilon) {
  if (!(epsilon > T(0))) detail::fail("cutoff_radius", "'epsilon' must be positive", epsilon);
  using std::log;
  using std::sqrt;
  if (amplitude <= epsilon) return T(0);
  const T sigma = std::max(terms.sigma_front, std::max(terms.sigma_behind, terms.sigma_si));
  return sigma * sqrt(T(2) * log(amplitude / epsilon));
}

namespace detail {

// The block length of the row kernel: aligned like Eigen's allocations, so that every segment
// is aligned and has no scalar remainder (a scalar exp on the edges of each segment would cost
// more than the packets in between). Eigen's alignment EIGEN_MAX_ALIGN_BYTES (public, unlike
// its packet sizes) is at least the widest packet it vectorizes with; 16 bytes (SSE2, NEON) when
// alignment is turned off.
template <class T>
constexpr Eigen::Index row_block() {
  constexpr Eigen::Index bytes =
      std::max<Eigen::Index>(Eigen::Index(EIGEN_MAX_ALIGN_BYTES), Eigen::Index(16));
  return std::max<Eigen::Index>(Eigen::Index(1), bytes / Eigen::Index(sizeof(T)));
}

// The smallest exponent passed to exp: exp of it is a normal number (≈ 6.6e-305 in double,
// 3.5e-35 in float). Far cells would otherwise produce subnormal intermediates, which x86
// handles in microcode (measured: exp twice as slow over [−800, 0] as over [−20, 0]).
template <class T>
T exponent_floor() {
  using std::log;
  return log(std::numeric_limits<T>::min()) + T(8);
}

template <class T>
using AlignedRow = Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>, Eigen::AlignedMax>;
template <class T>
using AlignedConstRow = Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>, Eigen::AlignedMax>;

template <class T, bool IsMax, class Expression>
void combine(T* acc, Eigen::Index length, const Expression& term) {
  AlignedRow<T> a(acc, length);
  if constexpr (IsMax)
    a = a.max(term);
  else
    a += term;
}

// One spread's part of a row, [begin, end) aligned: A exp(−(k u² + kl w²)) with
// u = u_ref + du t, w = w_ref + dw t, t = j − j_ref (Eq. 2, 4, 9) is exp of a quadratic in t,
// evaluated by Horner (two FMAs and a packet exp per cell, one fused Eigen expression).
// Expanding around the person's column j_ref keeps the coefficients of the size of β itself.
template <class T, bool IsMax>
void accumulate_spread(T* acc, const T* column_index, Eigen::Index begin, Eigen::Index end, T j_ref,
                       T u_ref, T du, T w_ref, T dw, T k, T kl, T log_amplitude, T exp_floor) {
  if (end <= begin) return;
  const T a2 = k * du * du + kl * dw * dw;
  const T a1 = T(2) * (k * u_ref * du + kl * w_ref * dw);
  const T a0 = log_amplitude - (k * u_ref * u_ref + kl * w_ref * w_ref);
  const AlignedConstRow<T> j(column_index + begin, end - begin);
  const auto t = j - j_ref;
  combine<T, IsMax>(acc + begin, end - begin, (((-a2) * t - a1) * t + a0).max(exp_floor).exp());
}

// The interval of t = x − p_x where a t² + b t + c < level (a > 0), as [lo, hi]; false if empty.
template <class T>
bool quadratic_below(T a, T b, T c, T level, T& lo, T& hi) {
  using std::sqrt;
  const T disc = b * b - T(4) * a * (c - level);
  if (!(disc >= T(0))) return false;
  const T root = sqrt(disc);
  lo = (-b - root) / (T(2) * a);
  hi = (-b + root) / (T(2) * a);
  return true;
}

// The columns [lo, hi) of a row where f_i ≥ ε may lie: β along the row for each spread k is
// (k c² + kl s²) t² + 2 dy c s (k − kl) t + dy² (k s² + kl c²), t = x − p_x; the kept cells lie
// within the hull of both intervals where β < ln(A/ε), widened by one cell against rounding.
template <class T>
bool cutoff_columns(const PersonTerms<T>& t, T dx0, T dy, T res, T level, Eigen::Index cols,
                    Eigen::Index& lo, Eigen::Index& hi) {
  const T c = t.cos_facing;
  const T s = t.sin_facing;
  T tlo = std::numeric_limits<T>::infinity();
  T thi = -std::numeric_limits<T>::infinity();
  for (const T k : {t.k_front, t.k_behind}) {
    T a_lo;
    T a_hi;
    if (quadratic_below(k * c * c + t.k_lateral * s * s, T(2) * dy * c * s * (k - t.k_lateral),
                        dy * dy * (k * s * s + t.k_lateral * c * c), level, a_lo, a_hi)) {
      tlo = std::min(tlo, a_lo);
      thi = std::max(thi, a_hi);
    }
  }
  if (!(tlo <= thi)) return false;
  using std::ceil;
  using std::floor;
  const T jlo = ceil((tlo - dx0) / res) - T(1);
  const T jhi = floor((thi - dx0) / res) + T(2);
  if (jhi <= T(0) || jlo >= T(cols)) return false;
  lo = jlo <= T(0) ? Eigen::Index(0) : static_cast<Eigen::Index>(jlo);
  hi = jhi >= T(cols) ? cols : static_cast<Eigen::Index>(jhi);
  return lo < hi;
}

template <class T, bool IsMax>
void rasterize_rows(const std::vector<PersonTerms<T>>& terms, T amplitude, const Grid<T>& grid,
                    const RasterOptions<T>& options, const Eigen::Array<T, Eigen::Dynamic, 1>& jv,
                    GridArray<T>& out, Eigen::Index row_begin, Eigen::Index row_end) {
  using std::log;
  constexpr Eigen::Index block = row_block<T>();
  const Eigen::Index cols = grid.cols;
  const Eigen::Index padded = jv.size();  // cols rounded up to whole blocks
  const T res = grid.resolution;
  const T xc0 = grid.x(0);
  const T level = options.cutoff ? log(amplitude / options.cutoff_epsilon) : T(0);
  const T log_amplitude = log(amplitude);
  const T exp_floor = exponent_floor<T>();
  // Rows of whole aligned blocks are accumulated in place; others in an aligned scratch row.
  const bool in_place =
      padded == cols && reinterpret_cast<std::uintptr_t>(out.data()) % EIGEN_MAX_ALIGN_BYTES == 0;
  Eigen::Array<T, Eigen::Dynamic, 1> scratch(in_place ? Eigen::Index(0) : padded);
  for (Eigen::Index r = row_begin; r < row_end; ++r) {
    T* const acc = in_place ? out.data() + r * cols : scratch.data();
    std::fill(acc, acc + padded, T(0));
    const T y = grid.y(r);
    for (const auto& t : terms) {
      const T c = t.cos_facing;
      const T s = t.sin_facing;
      const T dx0 = xc0 - t.position.x();
      const T dy = y - t.position.y();
      Eigen::Index lo = 0;
      Eigen::Index hi = cols;
      if (options.cutoff) {
        if (level <= T(0)) continue;  // A ≤ ε: f_i ≤ ε everywhere
        if (!cutoff_columns(t, dx0, dy, res, level, cols, lo, hi)) continue;
      }
      // Whole aligned blocks: the extra cells get their exact value (or are padding).
      lo = lo / block * block;
      hi = std::min(padded, (hi + block - 1) / block * block);
      const T u0 = c * dx0 + s * dy;  // u at column 0
      const T du = c * res;
      const T w0 = c * dy - s * dx0;
      const T dw = -s * res;
      // u is affine in the column index, so its sign changes at most once on a row (Eq. 4:
      // cos(θ − θ_i) ≤ 0 → behind). Split the row there: each part has one spread.
      const auto front = [&](Eigen::Index j) { return u0 + du * T(j) > T(0); };
      const bool first_front = front(lo);
      Eigen::Index split = hi;  // first column of the second part
      if (front(hi - 1) != first_front) {
        // The crossing lies inside: start from the closed-form column and fix up rounding.
        using std::ceil;
        const T guess = ceil(-u0 / du);
        split = guess <= T(lo + 1)
                    ? lo + 1
                    : (guess >= T(hi - 1) ? hi - 1 : static_cast<Eigen::Index>(guess));
        while (split > lo + 1 && front(split - 1) != first_front) --split;
        while (split < hi - 1 && front(split) == first_front) ++split;
      }
      using std::round;
      const T person_column = round(-dx0 / res);
      const T j_ref = person_column <= T(0)
                          ? T(0)
                          : (person_column >= T(cols - 1) ? T(cols - 1) : person_column);
      const T u_ref = u0 + du * j_ref;
      const T w_ref = w0 + dw * j_ref;
      const T k1 = first_front ? t.k_front : t.k_behind;
      const T k2 = first_front ? t.k_behind : t.k_front;
      // The block holding the split mixes both spreads: evaluate it cell by cell.
      const Eigen::Index split_lo = split / block * block;
      const Eigen::Index split_hi = split == split_lo ? split : split_lo + block;
      accumulate_spread<T, IsMax>(acc, jv.data(), lo, split_lo, j_ref, u_ref, du, w_ref, dw, k1,
                                  t.k_lateral, log_amplitude, exp_floor);
      if (split_hi > split_lo) {
        Eigen::Array<T, block, 1> exponent;
        for (Eigen::Index q = 0; q < block; ++q) {
          const Eigen::Index j = split_lo + q;
          const T u = u0 + du * T(j);
          const T w = w0 + dw * T(j);
          exponent[q] =
              log_amplitude - ((front(j) ? t.k_front : t.k_behind) * u * u + t.k_lateral * w * w);
        }
        combine<T, IsMax>(acc + split_lo, block, exponent.max(exp_floor).exp());
      }
      accumulate_spread<T, IsMax>(acc, jv.data(), split_hi, hi, j_ref, u_ref, du, w_ref, dw, k2,
                                  t.k_lateral, log_amplitude, exp_floor);
    }
    if (!in_place) std::copy(acc, acc + cols, out.data() + r * cols);
  }
}

template <class T>
void rasterize_terms(const std::vector<PersonTerms<T>>& terms, T amplitude, Combination combination,
                     const Grid<T>& grid, const RasterOptions<T>& options, GridArray<T>& out) {
  grid.validate();
  if (options.cutoff &&
      (!(options.cutoff_epsilon > T(0)) || !is_finite_value(options.cutoff_epsilon)))
    fail("rasterize", "option 'cutoff_epsilon' must be positive and finite",
         options.cutoff_epsilon);
  if (out.rows() != grid.rows || out.cols() != grid.cols) out.resize(grid.rows, grid.cols);
  if (grid.rows == 0 || grid.cols == 0) return;
  constexpr Eigen::Index block = row_block<T>();
  const Eigen::Index padded = (grid.cols + block - 1) / block * block;
  const Eigen::Array<T, Eigen::Dynamic, 1> jv =
      Eigen::Array<T, Eigen::Dynamic, 1>::LinSpaced(padded, T(0), T(padded - 1));
  const auto run = [&](Eigen::Index r0, Eigen::Index r1) {
    if (combination == Combination::max)
      rasterize_rows<T, true>(terms, amplitude, grid, options, jv, out, r0, r1);
    else
      rasterize_rows<T, false>(terms, amplitude, grid, options, jv, out, r0, r1);
  };
  unsigned threads = options.threads == 0 ? std::thread::hardware_concurrency() : options.threads;
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(grid.rows)));
  if (threads == 1) {
    run(0, grid.rows);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(threads);
  const Eigen::Index chunk = (grid.rows + Eigen::Index(threads) - 1) / Eigen::Index(threads);
  for (unsigned k = 0; k < threads; ++k) {
    const Eigen::Index r0 = Eigen::Index(k) * chunk;
    const Eigen::Index r1 = std::min(grid.rows, r0 + chunk);
    if (r0 < r1) pool.emplace_back(run, r0, r1);
  }
  for (auto& th : pool) th.join();
}

}  // namespace detail

/// @brief rasterize() into an existing array, resized only if its shape differs from the grid's
/// (so a map updated every cycle allocates once).
template <class T>
void rasterize_into(const SocialField<T>& field, const Grid<T>& grid, GridArray<T>& out,
                    const RasterOptions<T>& options = {}) {
  detail::rasterize_terms(field.terms(), field.parameters().amplitude,
                          field.parameters().combination, grid, options, out);
}

/// @brief F at every cell centre of the grid (Eq. 1, or max with Combination::max).
///
/// Per row and person the values are one fused Eigen array expression (β is a quadratic in the
/// column on each side of the person, one packet exp per cell and person). Terms below ≈ 6.6e-305
/// (double; 3.5e-35 float) come out as that value instead of a subnormal number. Equals
/// field.cost(grid.cell_center(r, c)) up to rounding. With options.cutoff, see RasterOptions for
/// the error bound.
/// @throws std::invalid_argument for a bad grid or cut-off.
template <class T>
GridArray<T> rasterize(const SocialField<T>& field, const Grid<T>& grid,
                       const RasterOptions<T>& options = {}) {
  GridArray<T> out;
  rasterize_into(field, grid, out, options);
  return out;
}

/// @brief f_i at every cell centre (one person's term, Eq. 2).
/// @pre i < field.size(). @throws std::out_of_range otherwise.
template <class T>
GridArray<T> rasterize_person(const SocialField<T>& field, std::size_t i, const Grid<T>& grid,
                              const RasterOptions<T>& options = {}) {
  const std::vector<PersonTerms<T>> one{field.terms(i)};
  GridArray<T> out;
  detail::rasterize_terms(one, field.parameters().amplitude, Combination::sum, grid, options, out);
  return out;
}

/// @brief The social map error between two maps of the same grid.
template <class T = double>
struct MapError {
  T mean = T(0);  ///< mean over cells of |a − b|.
  T max = T(0);   ///< max over cells of |a − b|.
};

/// @brief Mean and max |a − b| over the cells (the paper's social map error is the mean).
/// @throws std::invalid_argument if the shapes differ or the maps are empty.
template <class DerivedA, class DerivedB>
MapError<typename DerivedA::Scalar> map_error(const Eigen::ArrayBase<DerivedA>& a,
                                              const Eigen::ArrayBase<DerivedB>& b) {
  using T = typename DerivedA::Scalar;
  if (a.rows() != b.rows() || a.cols() != b.cols())
    detail::fail("map_error",
                 "the maps must have the same shape (" + std::to_string(a.rows()) + "x" +
                     std::to_string(a.cols()) + ")",
                 std::to_string(b.rows()) + "x" + std::to_string(b.cols()));
  if (a.size() == 0) detail::fail("map_error", "the maps must not be empty");
  const auto diff = (a.derived() - b.derived()).abs();
  MapError<T> e;
  e.mean = diff.mean();
  e.max = diff.maxCoeff();
  return e;
}

using Gridd = Grid<double>;
using Gridf = Grid<float>;

}  // namespace proxemics::social
