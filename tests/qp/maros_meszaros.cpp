#include "maros_meszaros.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fictel::qp::testing {
namespace {

struct Triplet {
  int row, col;
  double value;
};

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error(path + ": cannot open");
  }

  // Next non-comment line, split into words.
  std::vector<std::string> words() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_no_;
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ss(line);
      std::vector<std::string> out;
      for (std::string w; ss >> w;) out.push_back(w);
      if (!out.empty()) return out;
    }
    fail("unexpected end of file");
  }

  std::string keyed(const std::string& key) {
    const auto w = words();
    if (w.size() != 2 || w[0] != key) fail("expected '" + key + " <value>'");
    return w[1];
  }

  void header(const std::string& key) {
    const auto w = words();
    if (w.size() != 1 || w[0] != key) fail("expected '" + key + "'");
  }

  double number(const std::string& s) {
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size()) fail("not a number: '" + s + "'");
    return v;
  }

  int count(const std::string& s, int limit) {
    const double v = number(s);
    if (!(v >= 0 && v <= limit) || v != std::floor(v)) fail("bad count '" + s + "'");
    return static_cast<int>(v);
  }

  std::vector<Triplet> triplets(const std::string& key, int rows, int cols) {
    const auto w = words();
    if (w.size() != 2 || w[0] != key) fail("expected '" + key + " <count>'");
    const int nnz = count(w[1], rows * cols);
    std::vector<Triplet> out;
    for (int k = 0; k < nnz; ++k) {
      const auto t = words();
      if (t.size() != 3) fail("expected 'row col value'");
      const int i = count(t[0], rows - 1), j = count(t[1], cols - 1);
      out.push_back({i, j, number(t[2])});
    }
    return out;
  }

  Eigen::VectorXd vector(const std::string& key, int size) {
    header(key);
    Eigen::VectorXd v(size);
    for (int k = 0; k < size; ++k) {
      const auto t = words();
      if (t.size() != 1) fail("expected one value");
      v(k) = number(t[0]);
    }
    return v;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line_no_) + ": " + what);
  }

 private:
  std::string path_;
  std::ifstream in_;
  int line_no_ = 0;
};

}  // namespace

std::string marosDataDir() {
  return FICTEL_SOURCE_DIR "/tests/qp/data/maros_meszaros";
}

std::vector<std::pair<std::string, double>> marosReferences() {
  const std::string path = marosDataDir() + "/reference_objectives.txt";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<std::pair<std::string, double>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string name;
    double value = 0.0;
    if (!(ss >> name >> value)) throw std::runtime_error(path + ": bad line '" + line + "'");
    out.emplace_back(name, value);
  }
  return out;
}

MarosProblem loadMarosProblem(const std::string& name, double reference) {
  Reader r(marosDataDir() + "/" + name + ".txt");
  MarosProblem out;
  out.name = r.keyed("name");
  if (out.name != name) r.fail("file names problem '" + out.name + "'");
  constexpr int kMaxSize = 100000;
  const int n = r.count(r.keyed("vars"), kMaxSize);
  const int m = r.count(r.keyed("rows"), kMaxSize);
  out.constant = r.number(r.keyed("constant"));
  out.reference = reference;
  const auto h = r.triplets("H", n, n);
  const Eigen::VectorXd g = r.vector("g", n);
  const auto c = r.triplets("C", m, n);
  const Eigen::VectorXd l = r.vector("l", m), u = r.vector("u", m);
  const Eigen::VectorXd lb = r.vector("lb", n), ub = r.vector("ub", n);

  Eigen::MatrixXd dense_c = Eigen::MatrixXd::Zero(m, n);
  for (const auto& t : c) dense_c(t.row, t.col) += t.value;
  std::vector<int> eq_rows, in_rows;
  for (int i = 0; i < m; ++i) (l(i) == u(i) ? eq_rows : in_rows).push_back(i);
  QpProblem& p = out.qp;
  p.resize(n, static_cast<int>(eq_rows.size()), static_cast<int>(in_rows.size()));
  for (const auto& t : h) {
    if (t.row < t.col) r.fail("H triplet above the diagonal");
    p.H(t.row, t.col) += t.value;
    if (t.row != t.col) p.H(t.col, t.row) += t.value;
  }
  p.g = g;
  for (std::size_t k = 0; k < eq_rows.size(); ++k) {
    p.A.row(static_cast<Eigen::Index>(k)) = dense_c.row(eq_rows[k]);
    p.b(static_cast<Eigen::Index>(k)) = l(eq_rows[k]);
  }
  for (std::size_t k = 0; k < in_rows.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    p.C.row(kk) = dense_c.row(in_rows[k]);
    p.l(kk) = l(in_rows[k]);
    p.u(kk) = u(in_rows[k]);
  }
  p.lb = lb;
  p.ub = ub;
  return out;
}

double relativeViolation(const QpProblem& p, const Eigen::VectorXd& x) {
  double worst = 0.0;
  auto side = [&](double v, double lo, double hi) {
    if (std::isfinite(lo)) worst = std::max(worst, (lo - v) / (1.0 + std::abs(lo)));
    if (std::isfinite(hi)) worst = std::max(worst, (v - hi) / (1.0 + std::abs(hi)));
  };
  for (Eigen::Index i = 0; i < p.A.rows(); ++i) {
    const double v = p.A.row(i).dot(x);
    worst = std::max(worst, std::abs(v - p.b(i)) / (1.0 + std::abs(p.b(i))));
  }
  for (Eigen::Index j = 0; j < p.C.rows(); ++j) side(p.C.row(j).dot(x), p.l(j), p.u(j));
  for (Eigen::Index k = 0; k < x.size(); ++k) side(x(k), p.lb(k), p.ub(k));
  return worst;
}

}  // namespace fictel::qp::testing
