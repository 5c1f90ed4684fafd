// odeint's rosenbrock4 (Kaps–Rentrop 4(3), L-stable, linearly implicit) with step-size control and
// dense output, behind a boundary that keeps uBLAS out of the C++20 code: odeint's rosenbrock4 does
// not compile as C++20 with Boost 1.74, so stepper_rosenbrock.cpp is built as C++17 on its own.
//
// The interface is the one Runner in simulation.cpp uses for odeint's dense-output steppers
// (initialize, do_step, current_state, calc_state), over the same 11-entry state. The system passed
// to do_step (through std::ref) provides
//   void rhs(const double* x, double* dxdt);       // f(x), 11 entries
//   void jacobian(const double* x, double* J);     // ∂f/∂x, 11×11 row-major
// The system is autonomous within a phase (∂f/∂t = 0).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

namespace jumpsim {

class Rosenbrock4Stepper {
 public:
  using Vector = std::array<double, 11>;

  Rosenbrock4Stepper(double atol, double rtol, double max_dt);
  ~Rosenbrock4Stepper();
  Rosenbrock4Stepper(Rosenbrock4Stepper&&) noexcept;
  Rosenbrock4Stepper& operator=(Rosenbrock4Stepper&&) noexcept;

  void initialize(const Vector& x, double t, double dt);

  // One accepted step; returns (t_old, t_new).
  template <class System>
  std::pair<double, double> do_step(std::reference_wrapper<System> sys) {
    const Callbacks cb{
        &sys.get(), [](void* s, const double* x, double* f) { static_cast<System*>(s)->rhs(x, f); },
        [](void* s, const double* x, double* J) { static_cast<System*>(s)->jacobian(x, J); }};
    return step(cb);
  }

  const Vector& current_state() const { return current_; }
  // The dense output between the last two step ends, t in [t_old, t_new].
  void calc_state(double t, Vector& x) const;

  struct Callbacks {
    void* self;
    void (*rhs)(void*, const double*, double*);
    void (*jacobian)(void*, const double*, double*);
  };

 private:
  std::pair<double, double> step(const Callbacks& cb);

  struct Impl;
  std::unique_ptr<Impl> impl_;
  Vector current_{};
};

// The Kaps–Rentrop 4(3) method (the coefficient set odeint's rosenbrock4 uses), with the same
// error norm, step-size controller and dense output as odeint's rosenbrock4_controller /
// rosenbrock4_dense_output, written here on fixed-size Eigen types: no heap, and the Jacobian
// computed once per step (reused when a try is rejected, since x does not change). Same interface
// as Rosenbrock4Stepper, except that the system provides
//   void jacobian(const double* x, const double* f, double* J);   // f = f(x), already computed
// so that a finite-difference Jacobian would not need to evaluate f(x) again.
//
// The linear systems (I/(γh) − J) z = r. With NQ = 0, an N×N PartialPivLU. With NQ > 0 the state
// is read as (p[NQ], v[NQ], w[N − 2NQ]) — positions, velocities and quadratures — and where J has
// the structure of a mechanical system,
//   ∂ṗ/∂p = 0, ∂ṗ/∂v = diag(e) with e_i ∈ {0, 1}, and no entry of f depending on w,
// (checked entry by entry on every Jacobian; a J without it takes the dense path) the system is
// reduced to NQ unknowns: zp_i for e_i = 1 (then zv_i = c zp_i − rp_i, c = 1/(γh)), zv_i for e_i =
// 0 (then zp_i = rp_i / c); the velocity rows give an NQ×NQ system, and the quadrature rows are
// explicit: zw = (rw + ∂ẇ/∂p zp + ∂ẇ/∂v zv) / c.
template <int N, int NQ = 0>
class Rosenbrock4Fixed {
  static_assert(NQ >= 0 && 2 * NQ <= N,
                "Rosenbrock4Fixed: N must hold NQ positions and velocities");

 public:
  using Vector = std::array<double, N>;

  Rosenbrock4Fixed(double atol, double rtol, double max_dt)
      : atol_(atol), rtol_(rtol), max_dt_(max_dt) {}

  void initialize(const Vector& x, double t, double dt) {
    x_ = V::Map(x.data());
    t_ = t;
    dt_ = dt;
    first_step_ = true;
    last_rejected_ = false;
    current_ = x;
  }

  template <class System>
  std::pair<double, double> do_step(std::reference_wrapper<System> sys) {
    System& s = sys.get();
    x_old_ = x_;
    t_old_ = t_;
    V f0;
    s.rhs(x_.data(), f0.data());
    RowMat J;
    s.jacobian(x_.data(), f0.data(), J.data());
    structured_ = NQ > 0 && has_structure(J);
    V xnew, xerr;
    for (int fails = 0;; ++fails) {
      if (fails > 500) throw std::runtime_error("rosenbrock4: step size adjustment failed");
      if (max_dt_ > 0 && dt_ > max_dt_) dt_ = max_dt_;
      const double dt = dt_;
      if (try_step(s, f0, J, dt, xnew, xerr)) break;
    }
    x_ = xnew;
    V::Map(current_.data()) = x_;
    return {t_old_, t_};
  }

  const Vector& current_state() const { return current_; }

  void calc_state(double t, Vector& out) const {
    const double s = (t - t_old_) / (t_ - t_old_), s1 = 1.0 - s;
    V::Map(out.data()) = x_old_ * s1 + s * (x_ + s1 * (cont3_ + s * cont4_));
  }

 private:
  using V = Eigen::Matrix<double, N, 1>;
  using RowMat = Eigen::Matrix<double, N, N, Eigen::RowMajor>;
  static constexpr int NR = NQ > 0 ? NQ : 1;  // size of the reduced system (unused when NQ = 0)
  using VR = Eigen::Matrix<double, NR, 1>;
  using MatR = Eigen::Matrix<double, NR, NR>;

  // Whether every entry is finite, in one pass: an ∞ or NaN entry makes the sum ∞ or NaN. Entries
  // so large that their sum overflows also answer false, which only sends the step to the dense
  // path (Eigen's allFinite compares A − A entry by entry, several times slower).
  template <class Mat>
  static bool all_finite(const Mat& A) {
    return std::isfinite(A.sum());
  }

  // Whether J has the mechanical structure described above the class. A J with a non-finite entry
  // takes the dense path, which carries the NaN into the state (the reduced solve could lose it in
  // a 0·∞ or x/∞ and return a finite, wrong step).
  static bool has_structure(const RowMat& J) {
    if (!all_finite(J)) return false;
    for (int i = 0; i < NQ; ++i)
      for (int j = 0; j < N; ++j) {
        const double v = J(i, j);
        if (j == NQ + i ? !(v == 0.0 || v == 1.0) : v != 0.0) return false;
      }
    for (int i = 0; i < N; ++i)
      for (int j = 2 * NQ; j < N; ++j)
        if (J(i, j) != 0.0) return false;
    return true;
  }

  // (cI − J), factored: dense, or reduced to the NQ unknowns. Reduced: with E = diag(e),
  // A = ∂v̇/∂p, B = ∂v̇/∂v, the velocity rows read M u = r_v + G r_p with
  //   M = c·diag(c e + 1 − e) − A E − B (c E + 1 − E),   G = A (1 − E)/c − B E + c E,
  // so u = M⁻¹ (r_v + G r_p): M is LU-factored once per try (partial pivoting, by hand: Eigen's
  // PartialPivLU goes through blocked kernels, several times slower at this size) and each of the
  // six stage solves is a product with G and two triangular solves.
  struct Linear {
    const RowMat* J = nullptr;
    double c = 0;
    bool structured = false;
    std::array<bool, NR> e{};
    double inv_c = 0;  // 1/c = γh
    MatR G, LU;        // G; the L (unit, below the diagonal) and U factors of M, row-permuted
    VR inv_diag;       // 1 / U(k, k)
    std::array<int, NR> perm{};
    Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu;

    void factor(const RowMat& Jm, double cc, bool use_structure) {
      J = &Jm;
      c = cc;
      inv_c = 1.0 / cc;
      structured = use_structure;
      if (structured) {
        MatR M;
        for (int j = 0; j < NQ; ++j) {
          const bool ej = Jm(j, NQ + j) == 1.0;
          e[j] = ej;
          const double Vj = ej ? c : 1.0;
          for (int k = 0; k < NQ; ++k) {
            const double A = Jm(NQ + k, j), B = Jm(NQ + k, NQ + j);
            M(k, j) = -(ej ? A + B * Vj : B);
            G(k, j) = ej ? -B : A / c;
          }
          M(j, j) += c * Vj;
          G(j, j) += ej ? c : 0.0;
        }
        // An overflow in M (or a singular M): the dense path, which carries NaN into the state.
        structured = all_finite(M) && all_finite(G) && lu_factor(M) && all_finite(LU) &&
                     all_finite(inv_diag);
      }
      if (!structured) {
        Eigen::Matrix<double, N, N> A = -Jm;
        A.diagonal().array() += c;
        lu.compute(A);
      }
    }

    bool lu_factor(const MatR& M) {
      LU = M;
      for (int k = 0; k < NQ; ++k) perm[k] = k;
      for (int k = 0; k < NQ; ++k) {
        int piv = k;
        for (int i = k + 1; i < NQ; ++i)
          if (std::abs(LU(i, k)) > std::abs(LU(piv, k))) piv = i;
        if (!(LU(piv, k) != 0.0)) return false;
        if (piv != k) {
          LU.row(k).swap(LU.row(piv));
          std::swap(perm[k], perm[piv]);
        }
        inv_diag[k] = 1.0 / LU(k, k);
        for (int i = k + 1; i < NQ; ++i) {
          const double l = LU(i, k) * inv_diag[k];
          LU(i, k) = l;
          for (int j = k + 1; j < NQ; ++j) LU(i, j) -= l * LU(k, j);
        }
      }
      return true;
    }

    // M u = w.
    VR lu_solve(const VR& w) const {
      VR u;
      for (int i = 0; i < NQ; ++i) {
        double v = w[perm[i]];
        for (int j = 0; j < i; ++j) v -= LU(i, j) * u[j];
        u[i] = v;
      }
      for (int i = NQ - 1; i >= 0; --i) {
        double v = u[i];
        for (int j = i + 1; j < NQ; ++j) v -= LU(i, j) * u[j];
        u[i] = v * inv_diag[i];
      }
      return u;
    }

    V solve(const V& r) const {
      if (!structured) return lu.solve(r);
      const RowMat& Jm = *J;
      VR w;
      for (int k = 0; k < NQ; ++k) {
        double v = r[NQ + k];
        for (int j = 0; j < NQ; ++j) v += G(k, j) * r[j];
        w[k] = v;
      }
      const VR u = lu_solve(w);
      V z;
      for (int i = 0; i < NQ; ++i) {
        if (e[i]) {
          z[i] = u[i];
          z[NQ + i] = c * u[i] - r[i];
        } else {
          z[i] = r[i] * inv_c;
          z[NQ + i] = u[i];
        }
      }
      for (int i = 2 * NQ; i < N; ++i) {
        double v = r[i];
        for (int j = 0; j < 2 * NQ; ++j) v += Jm(i, j) * z[j];
        z[i] = v * inv_c;
      }
      return z;
    }
  };

  // One try of size dt from x_; on success advances t_, sets the next dt_ and the dense output.
  template <class System>
  bool try_step(System& s, const V& f0, const RowMat& J, double dt, V& xnew, V& xerr) {
    // Kaps–Rentrop coefficients (the set of odeint's default_rosenbrock_coefficients).
    constexpr double gamma = 0.25;
    constexpr double c21 = -0.5668800000000000e+01, a21 = 0.1544000000000000e+01;
    constexpr double c31 = -0.2430093356833875e+01, c32 = -0.2063599157091915e+00;
    constexpr double a31 = 0.9466785280815826e+00, a32 = 0.2557011698983284e+00;
    constexpr double c41 = -0.1073529058151375e+00, c42 = -0.9594562251023355e+01,
                     c43 = -0.2047028614809616e+02;
    constexpr double a41 = 0.3314825187068521e+01, a42 = 0.2896124015972201e+01,
                     a43 = 0.9986419139977817e+00;
    constexpr double c51 = 0.7496443313967647e+01, c52 = -0.1024680431464352e+02,
                     c53 = -0.3399990352819905e+02, c54 = 0.1170890893206160e+02;
    constexpr double a51 = 0.1221224509226641e+01, a52 = 0.6019134481288629e+01,
                     a53 = 0.1253708332932087e+02, a54 = -0.6878860361058950e+00;
    constexpr double c61 = 0.8083246795921522e+01, c62 = -0.7981132988064893e+01,
                     c63 = -0.3152159432874371e+02, c64 = 0.1631930543123136e+02,
                     c65 = -0.6058818238834054e+01;
    constexpr double d21 = 0.1012623508344586e+02, d22 = -0.7487995877610167e+01,
                     d23 = -0.3480091861555747e+02, d24 = -0.7992771707568823e+01,
                     d25 = 0.1025137723295662e+01;
    constexpr double d31 = -0.6762803392801253e+00, d32 = 0.6087714651680015e+01,
                     d33 = 0.1643084320892478e+02, d34 = 0.2476722511418386e+02,
                     d35 = -0.6594389125716872e+01;
    // The system is autonomous: ∂f/∂t = 0, so the d_i dt ∂f/∂t terms vanish.
    lin_.factor(J, 1.0 / (gamma * dt), structured_);
    const Linear& lu = lin_;
    V f, xt;
    const V g1 = lu.solve(f0);
    xt = x_ + a21 * g1;
    s.rhs(xt.data(), f.data());
    const V g2 = lu.solve(V(f + (c21 / dt) * g1));
    xt = x_ + a31 * g1 + a32 * g2;
    s.rhs(xt.data(), f.data());
    const V g3 = lu.solve(V(f + (c31 * g1 + c32 * g2) / dt));
    xt = x_ + a41 * g1 + a42 * g2 + a43 * g3;
    s.rhs(xt.data(), f.data());
    const V g4 = lu.solve(V(f + (c41 * g1 + c42 * g2 + c43 * g3) / dt));
    xt = x_ + a51 * g1 + a52 * g2 + a53 * g3 + a54 * g4;
    s.rhs(xt.data(), f.data());
    const V g5 = lu.solve(V(f + (c51 * g1 + c52 * g2 + c53 * g3 + c54 * g4) / dt));
    xt += g5;
    s.rhs(xt.data(), f.data());
    xerr = lu.solve(V(f + (c61 * g1 + c62 * g2 + c63 * g3 + c64 * g4 + c65 * g5) / dt));
    xnew = xt + xerr;

    // Error norm and step-size control of rosenbrock4_controller.
    double err = 0.0;
    for (int i = 0; i < N; ++i) {
      const double sk = atol_ + rtol_ * std::max(std::abs(x_[i]), std::abs(xnew[i]));
      err += xerr[i] * xerr[i] / (sk * sk);
    }
    err = std::sqrt(err / N);
    constexpr double safe = 0.9, fac1 = 5.0, fac2 = 1.0 / 6.0;
    // x^(1/4) as two square roots: the same value to rounding, a fraction of pow's cost.
    double fac = std::max(fac2, std::min(fac1, std::sqrt(std::sqrt(err)) / safe));
    double dt_new = dt / fac;
    // As odeint's controller: `err > 1` rejects, so a NaN error is accepted and the caller sees
    // the non-finite state (rejecting it would shrink dt until the step-adjustment limit).
    if (err > 1.0) {
      dt_ = dt_new;
      last_rejected_ = true;
      return false;
    }
    if (first_step_) {
      first_step_ = false;
    } else {
      double fac_pred = (dt_old_ / dt) * std::sqrt(std::sqrt(err * err / err_old_)) / safe;
      fac_pred = std::max(fac2, std::min(fac1, fac_pred));
      fac = std::max(fac, fac_pred);
      dt_new = dt / fac;
    }
    dt_old_ = dt;
    err_old_ = std::max(0.01, err);
    if (last_rejected_) dt_new = std::min(dt_new, dt);
    t_ += dt;
    dt_ = max_dt_ > 0 ? std::min(max_dt_, dt_new) : dt_new;
    last_rejected_ = false;
    cont3_ = d21 * g1 + d22 * g2 + d23 * g3 + d24 * g4 + d25 * g5;
    cont4_ = d31 * g1 + d32 * g2 + d33 * g3 + d34 * g4 + d35 * g5;
    return true;
  }

  double atol_, rtol_, max_dt_;
  V x_ = V::Zero(), x_old_ = V::Zero(), cont3_ = V::Zero(), cont4_ = V::Zero();
  double t_ = 0, t_old_ = 0, dt_ = 0, dt_old_ = 0, err_old_ = 1;
  bool first_step_ = true, last_rejected_ = false, structured_ = false;
  Linear lin_;
  Vector current_{};
};

}  // namespace jumpsim
