// Parameters declared once. Each parameter struct has, next to it, a function template
//
//   template <class P, class V> requires params::Describes<P, Struct>
//   void describeParams(P& p, V& v) { v(p.k0, {"stiffness", "N/m", kPositive, "K0: ..."}); ... }
//
// that lists every field a user sets: its YAML key (relative to the struct's section), unit,
// allowed values and a one-line meaning. Everything else is derived from that one list: the
// validation of a struct (Checker, here), the loading from YAML (config::ParamLoader) and the
// documented table (TableWriter, `fictel params`, docs/parameters.md). A field the list leaves
// out (the control period, limits taken from the robot model) is set by code and checked by the
// struct's own validate().
//
// For configure time only: building messages allocates, never on the 1 kHz path.
#pragma once

#include <cmath>
#include <concepts>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fictel/math/types.h>

namespace fictel::params {

/// The values a number may take: an interval, either end open or closed. NaN and ±Inf never
/// pass, whatever the interval.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (lo_open ? !(v > lo) : !(v >= lo)) return false;
    if (hi_open ? !(v < hi) : !(v <= hi)) return false;
    return true;
  }
  /// "positive", ">= 0", "in (0, 1]", "finite": what a message says the value must be.
  std::string describe() const {
    const bool no_lo = std::isinf(lo), no_hi = std::isinf(hi);
    if (no_lo && no_hi) return "finite";
    if (no_hi && lo == 0.0) return lo_open ? "positive" : ">= 0";
    char buf[96];
    if (no_hi) {
      std::snprintf(buf, sizeof buf, "%s %g", lo_open ? ">" : ">=", lo);
    } else if (no_lo) {
      std::snprintf(buf, sizeof buf, "%s %g", hi_open ? "<" : "<=", hi);
    } else {
      std::snprintf(buf, sizeof buf, "in %c%g, %g%c", lo_open ? '(' : '[', lo, hi,
                    hi_open ? ')' : ']');
    }
    return buf;
  }
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Bounds kPositive{0.0, kInf, true, false};
inline constexpr Bounds kNonNegative{0.0, kInf, false, false};
inline constexpr Bounds kAnyFinite{};
inline constexpr Bounds kUnitInterval{0.0, 1.0, false, false};  ///< [0, 1]
inline constexpr Bounds kFraction{0.0, 1.0, true, false};       ///< (0, 1]
inline constexpr Bounds kOpenUnitInterval{0.0, 1.0, true, true};

/// One parameter as a user sees it.
struct Info {
  const char* key;   ///< YAML key within the struct's section, e.g. "stiffness"
  const char* unit;  ///< SI unit, e.g. "N/m"; "" when dimensionless
  Bounds bounds;     ///< for numbers (each entry of a vector); ignored for flags and names
  const char* doc;   ///< what it does, one line
  /// A config may leave it out (the struct's default stays); else loading requires it.
  bool optional = false;
};
inline constexpr bool kOptional = true;

/// One name of an enumeration read and shown by name.
template <class E>
struct Named {
  const char* name;
  E value;
};

/// An enumeration field (E may be const) with its names: `v(choice(p.method, kNames), info)`.
template <class E>
struct Choice {
  E& value;
  std::span<const Named<std::remove_const_t<E>>> names;

  /// The name of the current value, nullptr when it has none.
  const char* name() const {
    for (const auto& n : names) {
      if (n.value == value) return n.name;
    }
    return nullptr;
  }
  /// "a | b | c".
  std::string alternatives() const {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : " | ") + std::string(n.name);
    return s;
  }
};
template <class E, std::size_t N>
Choice<E> choice(E& value, const Named<std::remove_const_t<E>> (&names)[N]) {
  return {value, std::span<const Named<std::remove_const_t<E>>>(names, N)};
}

/// `P` is `Struct` or `const Struct`: one describeParams serves reading and writing.
template <class P, class Struct>
concept Describes = std::same_as<std::remove_const_t<P>, Struct>;

/// Enters a nested section for the lifetime of the object (v.enter / v.leave).
template <class V>
class Section {
 public:
  Section(V& v, const char* key) : v_(v) { v_.enter(key); }
  ~Section() { v_.leave(); }
  Section(const Section&) = delete;
  Section& operator=(const Section&) = delete;

 private:
  V& v_;
};

/// Describes `part` as the nested section `key`, through its own describeParams (found by ADL).
template <class V, class Part>
void describeSection(V& v, const char* key, Part& part) {
  Section<V> s(v, key);
  describeParams(part, v);
}

/// Dotted paths below a prefix, shared by the visitors.
class PathStack {
 public:
  explicit PathStack(std::string_view prefix) : prefix_(prefix) {}
  void enter(const char* key) { stack_.emplace_back(key); }
  void leave() { stack_.pop_back(); }
  /// "<prefix>.<sections…>.<key>" (no leading dot when the prefix is empty).
  std::string path(const char* key) const {
    std::string s = prefix_;
    for (const std::string& part : stack_) append(s, part);
    append(s, key);
    return s;
  }

 private:
  static void append(std::string& s, std::string_view part) {
    if (!s.empty()) s += '.';
    s += part;
  }
  std::string prefix_;
  std::vector<std::string> stack_;
};

/// Checks a struct against its declarations; error() names the first bad field by its YAML
/// path: "interaction.nlpd.linear.stiffness (0) must be positive".
class Checker {
 public:
  explicit Checker(std::string_view prefix) : paths_(prefix) {}
  void enter(const char* key) { paths_.enter(key); }
  void leave() { paths_.leave(); }

  void operator()(double v, const Info& info) { check(paths_.path(info.key), v, info); }
  void operator()(const JointVec& v, const Info& info) { checkEach(v, info); }
  void operator()(const Vec3& v, const Info& info) { checkEach(v, info); }
  void operator()(bool /*v*/, const Info& /*info*/) {}
  void operator()(const std::string& v, const Info& info) {
    if (error_.empty() && v.empty()) error_ = paths_.path(info.key) + " must not be empty";
  }
  template <std::integral T>
  requires(!std::same_as<T, bool>) void operator()(T v, const Info& info) {
    check(paths_.path(info.key), static_cast<double>(v), info);
  }
  template <class E>
  void operator()(const Choice<E>& c, const Info& info) {
    if (error_.empty() && c.name() == nullptr) {
      error_ = paths_.path(info.key) + " must be one of " + c.alternatives();
    }
  }

  bool ok() const { return error_.empty(); }
  /// "" when every field passed, else the first failure.
  const std::string& error() const { return error_; }

 private:
  template <class Vec>
  void checkEach(const Vec& v, const Info& info) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      check(paths_.path(info.key) + "[" + std::to_string(i) + "]", v[i], info);
    }
  }
  void check(const std::string& path, double v, const Info& info) {
    if (!error_.empty() || info.bounds.contains(v)) return;
    char buf[64];
    std::snprintf(buf, sizeof buf, " (%g) must be ", v);
    error_ = path + buf + (std::isfinite(v) ? info.bounds.describe() : std::string("finite"));
  }
  PathStack paths_;
  std::string error_;
};

/// The first declaration error of `p` under `prefix`, or "" (calls describeParams by ADL).
template <class Struct>
std::string checkDeclared(const Struct& p, std::string_view prefix) {
  Checker c(prefix);
  describeParams(p, c);
  return c.error();
}

/// One row of the documented table.
struct TableRow {
  std::string key;     ///< full YAML path
  std::string unit;    ///< "" when dimensionless
  std::string bounds;  ///< Bounds::describe(), "true / false" or "a name"
  std::string value;   ///< the value in the struct described
  std::string doc;
};

/// Collects every declared parameter of a struct, with its current value, into rows.
class TableWriter {
 public:
  explicit TableWriter(std::string_view prefix) : paths_(prefix) {}
  void enter(const char* key) { paths_.enter(key); }
  void leave() { paths_.leave(); }

  void operator()(double v, const Info& info) { add(info, info.bounds.describe(), number(v)); }
  void operator()(const JointVec& v, const Info& info) { add(info, eachBound(info), list(v)); }
  void operator()(const Vec3& v, const Info& info) { add(info, eachBound(info), list(v)); }
  void operator()(bool v, const Info& info) { add(info, "true / false", v ? "true" : "false"); }
  void operator()(const std::string& v, const Info& info) { add(info, "a name", v); }
  template <std::integral T>
  requires(!std::same_as<T, bool>) void operator()(T v, const Info& info) {
    add(info, "integer, " + info.bounds.describe(), std::to_string(v));
  }
  template <class E>
  void operator()(const Choice<E>& c, const Info& info) {
    add(info, c.alternatives(), c.name() ? c.name() : "?");
  }

  const std::vector<TableRow>& rows() const { return rows_; }

 private:
  static std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  template <class Vec>
  static std::string list(const Vec& v) {
    std::string s = "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number(v[i]);
    return s + "]";
  }
  static std::string eachBound(const Info& info) { return "each " + info.bounds.describe(); }
  void add(const Info& info, std::string bounds, std::string value) {
    if (info.optional) bounds += " (optional)";
    rows_.push_back(
        {paths_.path(info.key), info.unit, std::move(bounds), std::move(value), info.doc});
  }
  PathStack paths_;
  std::vector<TableRow> rows_;
};

}  // namespace fictel::params
