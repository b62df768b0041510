// Work-precision benchmark of the GSL odeiv2 steppers on the trapping ODE (issue 3, sec. 6).
//
// Three problems, each with an exact solution to measure the error against:
//  r-grow:    dr/dt = c / r, the paper's equation for the infinite trap, growing (theta = 50 deg,
//             r0 = 1e-3 cm, 1000 s); exact r = sqrt(r0^2 + 2 c t).
//  r-collapse: the same shrinking (theta = 100 deg, r0 = 0.1 cm) up to (1 - 1e-6) t*, where
//             r = 1e-4 cm and dr/dt is 1e3 times its initial value: the singular end.
//  u-supply:  du/dt = g(u), u = r^2, the finite-supply model the library integrates
//             (theta = 30 deg, phi_r/F = 1.2, L = 4.5 cm, r0 = 1e-3 cm, up to 90% of the
//             filling time);
//             exact t(u) in closed form, so the error in u is g(u) (t(u) - t).
// For each stepper and tolerance it prints the maximum relative error over 20 output times, the
// right-hand-side and Jacobian evaluations, and the wall time per solve.
//
// Usage: ode-work-precision [--quick] [--out FILE]   (FILE is written whole, then renamed)
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "aggregate_ode.h"
#include "closed_form.h"
#include "finite_trap.h"
#include "steppers.h"

using namespace abrods::theory;

namespace {

struct Problem {
  std::string name;
  double y0, t_end;
  double (*f)(double y, const void* ctx);
  double (*dfdy)(double y, const void* ctx);
  double (*exact_rel_err)(double t, double y, const void* ctx);
  const void* ctx;
};

struct Counters {
  const Problem* pb;
  long rhs = 0, jac = 0;
};

int sys_f(double, const double y[], double f[], void* p) {
  auto* c = static_cast<Counters*>(p);
  ++c->rhs;
  f[0] = c->pb->f(y[0], c->pb->ctx);
  return std::isfinite(f[0]) ? GSL_SUCCESS : GSL_EBADFUNC;
}

int sys_j(double, const double y[], double* dfdy, double dfdt[], void* p) {
  auto* c = static_cast<Counters*>(p);
  ++c->jac;
  dfdy[0] = c->pb->dfdy(y[0], c->pb->ctx);
  dfdt[0] = 0;
  return GSL_SUCCESS;
}

// r-form: dr/dt = c / r.
struct RForm {
  double c, r0;
};
double r_f(double r, const void* x) { return static_cast<const RForm*>(x)->c / r; }
double r_j(double r, const void* x) { return -static_cast<const RForm*>(x)->c / (r * r); }
double r_err(double t, double r, const void* x) {
  const auto* p = static_cast<const RForm*>(x);
  const double ex = std::sqrt(p->r0 * p->r0 + 2 * p->c * t);
  return std::fabs(r - ex) / ex;
}

// u-supply: g(u) = 2 [(a - b A) / (Q - A)], A = u theta / 2, with a = k P - m Q, b = k - m,
// k = v^2 tau / theta, m = D theta^alpha, P = S A_t, Q = A_box. Then
// t(A) = [(A - A0) - ((b Q - a) / b) ln((a - b A) / (a - b A0))] / (theta b).
struct USupply {
  FiniteTrap trap;
  double a, b, Q, A0;
  double time_of(double A) const {
    return ((A - A0) - ((b * Q - a) / b) * std::log((a - b * A) / (a - b * A0))) / (trap.theta * b);
  }
};
double u_f(double u, const void* x) { return static_cast<const USupply*>(x)->trap.area_rate(u); }
double u_j(double u, const void* x) {
  const auto* p = static_cast<const USupply*>(x);
  const double A = 0.5 * u * p->trap.theta;
  // d/du of 2 (a - b A) / (Q - A) = theta (a - b Q) / (Q - A)^2.
  return p->trap.theta * (p->a - p->b * p->Q) / ((p->Q - A) * (p->Q - A));
}
double u_err(double t, double u, const void* x) {
  const auto* p = static_cast<const USupply*>(x);
  const double dt = p->time_of(0.5 * u * p->trap.theta) - t;
  return std::fabs(p->trap.area_rate(u) * dt) / u;
}

struct Run {
  double err = 0, wall = 0;
  long rhs = 0, jac = 0;
  std::string status = "ok";
};

Run solve_once(const Problem& pb, const std::string& stepper, double tol, int n_out) {
  Counters cnt{&pb};
  gsl_odeiv2_system sys{sys_f, sys_j, 1, &cnt};
  // Absolute tolerance on the solution's own scale (y0), as the library does.
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, stepper_by_name(stepper),
                                                       1e-6 * pb.t_end, tol * pb.y0, tol);
  gsl_odeiv2_driver_set_nmax(d, 20000000);
  Run run;
  double t = 0, y[1] = {pb.y0};
  for (int i = 1; i <= n_out; ++i) {
    const double ti = pb.t_end * i / n_out;
    const int s = gsl_odeiv2_driver_apply(d, &t, ti, y);
    if (s != GSL_SUCCESS) {
      run.status = gsl_strerror(s);
      break;
    }
    run.err = std::max(run.err, pb.exact_rel_err(t, y[0], pb.ctx));
  }
  gsl_odeiv2_driver_free(d);
  run.rhs = cnt.rhs;
  run.jac = cnt.jac;
  return run;
}

Run measure(const Problem& pb, const std::string& stepper, double tol, bool quick) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  Run r = solve_once(pb, stepper, tol, 20);
  double total = std::chrono::duration<double>(clock::now() - start).count();
  int reps = 1;
  // Repeat fast solves until 50 ms have passed, so the clock's resolution does not dominate.
  while (!quick && total < 0.05 && r.status == "ok") {
    const auto s = clock::now();
    solve_once(pb, stepper, tol, 20);
    total += std::chrono::duration<double>(clock::now() - s).count();
    ++reps;
  }
  r.wall = total / reps;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string out_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out_path = argv[++i];
    else {
      std::cerr << "usage: ode-work-precision [--quick] [--out FILE]\n";
      return 2;
    }
  }
  gsl_set_error_handler_off();

  Params p;
  const RForm grow{0.5 * area_rate(p, deg_to_rad(50)), 1e-3};
  const RForm shrink{0.5 * area_rate(p, deg_to_rad(100)), 0.1};
  const double t_star = exact_collapse_time(p, deg_to_rad(100), 0.1);

  Params ps = p;
  ps.supply = 1.2;
  USupply us{{ps, deg_to_rad(30)}, 0, 0, 0, 0};
  {
    const double k = ps.v * ps.v * ps.tau / us.trap.theta, m = escape_term(ps, us.trap.theta);
    const double P = ps.supply * us.trap.trap_area();
    us.Q = P / ps.phi;
    us.a = k * P - m * us.Q;
    us.b = k - m;
    us.A0 = 0.5 * 1e-6 * us.trap.theta;  // r0 = 1e-3 cm
  }
  const double t_fill = us.time_of(us.trap.trap_area());

  const std::vector<Problem> problems = {
      {"r-grow", 1e-3, 1000.0, r_f, r_j, r_err, &grow},
      {"r-collapse", 0.1, (1 - 1e-6) * t_star, r_f, r_j, r_err, &shrink},
      {"u-supply", 1e-6, 0.9 * t_fill, u_f, u_j, u_err, &us},
  };
  std::vector<double> tols;
  if (quick)
    tols = {1e-3, 1e-6};
  else
    for (int e = 3; e <= 12; ++e) tols.push_back(std::pow(10.0, -e));

  std::ostringstream csv;
  csv << "problem,stepper,tol,max_rel_err,rhs_evals,jac_evals,wall_s,status\n";
  for (const auto& pb : problems)
    for (const auto& st : stepper_names())
      for (double tol : tols) {
        const Run r = measure(pb, st, tol, quick);
        char line[256];
        std::snprintf(line, sizeof line, "%s,%s,%.0e,%.3e,%ld,%ld,%.3e,%s\n", pb.name.c_str(),
                      st.c_str(), tol, r.err, r.rhs, r.jac, r.wall, r.status.c_str());
        csv << line;
        if (!out_path.empty()) std::cerr << line;
      }

  if (out_path.empty()) {
    std::cout << csv.str();
    return 0;
  }
  const std::string tmp = out_path + ".tmp";
  {
    std::ofstream f(tmp);
    f << csv.str();
    if (!f) {
      std::cerr << "ode-work-precision: cannot write " << tmp << "\n";
      return 1;
    }
  }
  if (std::rename(tmp.c_str(), out_path.c_str()) != 0) {
    std::cerr << "ode-work-precision: cannot rename " << tmp << " to " << out_path << "\n";
    return 1;
  }
  return 0;
}
