#include "alglib_reference.h"

#include <cmath>
#include <optimization.h>

namespace fictel::qp::testing {

AlglibResult solveWithAlglib(const QpProblem& p, AlglibAlgo algo) {
  const int n = p.numVars(), me = p.numEq(), mi = p.numIneq();
  alglib::minqpstate state;
  alglib::minqpcreate(n, state);
  alglib::real_2d_array h;
  h.setlength(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) h[i][j] = i >= j ? p.H(i, j) : p.H(j, i);
  alglib::minqpsetquadraticterm(state, h, false);
  alglib::real_1d_array g, bl, bu, s;
  g.setlength(n);
  bl.setlength(n);
  bu.setlength(n);
  s.setlength(n);
  for (int i = 0; i < n; ++i) {
    g[i] = p.g(i);
    bl[i] = std::isfinite(p.lb(i)) ? p.lb(i) : alglib::fp_neginf;
    bu[i] = std::isfinite(p.ub(i)) ? p.ub(i) : alglib::fp_posinf;
    s[i] = 1.0;
  }
  alglib::minqpsetlinearterm(state, g);
  alglib::minqpsetbc(state, bl, bu);
  alglib::minqpsetscale(state, s);
  const int m = me + mi;
  if (m > 0) {
    alglib::real_2d_array a;
    alglib::real_1d_array al, au;
    a.setlength(m, n);
    al.setlength(m);
    au.setlength(m);
    for (int i = 0; i < me; ++i) {
      for (int j = 0; j < n; ++j) a[i][j] = p.A(i, j);
      al[i] = au[i] = p.b(i);
    }
    for (int i = 0; i < mi; ++i) {
      for (int j = 0; j < n; ++j) a[me + i][j] = p.C(i, j);
      al[me + i] = std::isfinite(p.l(i)) ? p.l(i) : alglib::fp_neginf;
      au[me + i] = std::isfinite(p.u(i)) ? p.u(i) : alglib::fp_posinf;
    }
    alglib::minqpsetlc2dense(state, a, al, au, m);
  }
  switch (algo) {
    case AlglibAlgo::bleic:
      alglib::minqpsetalgobleic(state, 0.0, 0.0, 1e-12, 0);
      break;
    case AlglibAlgo::dense_ipm:
      alglib::minqpsetalgodenseipm(state, 1e-12);
      break;
    case AlglibAlgo::dense_aul:
      alglib::minqpsetalgodenseaul(state, 1e-12, 1e4, 0);
      break;
  }
  alglib::minqpoptimize(state);
  alglib::real_1d_array x;
  alglib::minqpreport rep;
  alglib::minqpresults(state, x, rep);
  AlglibResult out;
  out.termination_type = static_cast<int>(rep.terminationtype);
  out.x.resize(n);
  for (int i = 0; i < n; ++i) out.x(i) = x[i];
  out.objective = p.objective(out.x);
  return out;
}

}  // namespace fictel::qp::testing
