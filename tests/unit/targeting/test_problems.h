#pragma once
// Analytic test problems with published or closed-form optima for the targeting layer. Each
// counts and records the points it is evaluated at (thread-safe) so tests can check the cache.

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "common/targeting/problem.h"

namespace titan::targeting::test_problems {

//! Problem from closed-form functions: Value (objective maximised, constraints) and Gradient.
class AnalyticProblem : public Problem {
 public:
  AnalyticProblem(std::vector<ControlInfo> controls, std::vector<ConstraintInfo> constraints)
      : controls_(std::move(controls)), constraints_(std::move(constraints)) {}

  const std::vector<ControlInfo>& controls() const override { return controls_; }
  const std::vector<ConstraintInfo>& constraints() const override { return constraints_; }

  Evaluation Evaluate(const Eigen::VectorXd& x) const override {
    Record(x);
    Evaluation e;
    e.constraints.resize(static_cast<Eigen::Index>(constraints_.size()));
    Value(x, &e.objective, &e.constraints);
    return e;
  }
  bool HasGradients() const override { return gradients_; }
  bool EvaluateWithGradients(const Eigen::VectorXd& x, Evaluation* value,
                             Eigen::VectorXd* d_objective,
                             Eigen::MatrixXd* d_constraints) const override {
    if (!gradients_) return false;
    ++gradient_calls_;
    *value = Evaluate(x);
    d_objective->resize(x.size());
    d_constraints->resize(static_cast<Eigen::Index>(constraints_.size()), x.size());
    Gradient(x, d_objective, d_constraints);
    return true;
  }

  //! objective (maximised) and constraints at x.
  virtual void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const = 0;
  //! their derivatives.
  virtual void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df,
                        Eigen::MatrixXd* dc) const = 0;

  void set_gradients(bool on) { gradients_ = on; }
  //! Evaluate calls, including those EvaluateWithGradients makes.
  int calls() const { return calls_.load(); }
  int gradient_calls() const { return gradient_calls_.load(); }  //!< EvaluateWithGradients calls
  std::vector<Eigen::VectorXd> points() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return points_;
  }
  std::vector<ControlInfo>& mutable_controls() { return controls_; }
  std::vector<ConstraintInfo>& mutable_constraints() { return constraints_; }

 private:
  void Record(const Eigen::VectorXd& x) const {
    ++calls_;
    std::lock_guard<std::mutex> lock(mutex_);
    points_.push_back(x);
  }

  std::vector<ControlInfo> controls_;
  std::vector<ConstraintInfo> constraints_;
  bool gradients_ = false;
  mutable std::atomic<int> calls_{0};
  mutable std::atomic<int> gradient_calls_{0};
  mutable std::mutex mutex_;
  mutable std::vector<Eigen::VectorXd> points_;
};

constexpr double kInf = HUGE_VAL;

//! Hock-Schittkowski problem 71: min x1 x4 (x1 + x2 + x3) + x3 s.t. x1 x2 x3 x4 >= 25,
//! x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5; seed (1, 5, 5, 1); optimum
//! x* = (1, 4.74299963, 3.82114998, 1.37940829), f* = 17.0140173. Objective here: -f.
class Hs071 : public AnalyticProblem {
 public:
  Hs071()
      : AnalyticProblem({{"x1", 1, 5, 1}, {"x2", 1, 5, 1}, {"x3", 1, 5, 1}, {"x4", 1, 5, 1}},
                        {{"product", 25, kInf}, {"sum_squares", 40, 40}}) {}
  static Eigen::VectorXd Seed() { return Eigen::Vector4d(1, 5, 5, 1); }
  static Eigen::VectorXd Optimum() {
    return Eigen::Vector4d(1.0, 4.74299963, 3.82114998, 1.37940829);
  }
  static constexpr double kOptimum = 17.0140173;

  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const override {
    *f = -(x(0) * x(3) * (x(0) + x(1) + x(2)) + x(2));
    (*c)(0) = x(0) * x(1) * x(2) * x(3);
    (*c)(1) = x.squaredNorm();
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df, Eigen::MatrixXd* dc) const override {
    const double s = x(0) + x(1) + x(2);
    *df << -(x(3) * s + x(0) * x(3)), -x(0) * x(3), -(x(0) * x(3) + 1.0), -x(0) * s;
    dc->row(0) << x(1) * x(2) * x(3), x(0) * x(2) * x(3), x(0) * x(1) * x(3), x(0) * x(1) * x(2);
    dc->row(1) = 2.0 * x.transpose();
  }
};

//! Hock-Schittkowski problem 5 (bounds only, interior optimum): min sin(x1 + x2) +
//! (x1 - x2)^2 - 1.5 x1 + 2.5 x2 + 1, -1.5 <= x1 <= 4, -3 <= x2 <= 3; seed (0, 0); optimum
//! x* = (-pi/3 + 1/2, -pi/3 - 1/2), f* = -sqrt(3)/2 - pi/3. Objective here: -f.
class Hs005 : public AnalyticProblem {
 public:
  Hs005() : AnalyticProblem({{"x1", -1.5, 4, 1}, {"x2", -3, 3, 1}}, {}) {}
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* /*c*/) const override {
    const double d = x(0) - x(1);
    *f = -(std::sin(x(0) + x(1)) + d * d - 1.5 * x(0) + 2.5 * x(1) + 1.0);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df,
                Eigen::MatrixXd* /*dc*/) const override {
    const double cs = std::cos(x(0) + x(1));
    const double d = x(0) - x(1);
    *df << -(cs + 2 * d - 1.5), -(cs - 2 * d + 2.5);
  }
};

//! Hock-Schittkowski problem 4 (bounds only, both active): min (x1 + 1)^3 / 3 + x2,
//! 1 <= x1 (<= 10 here), 0 <= x2 (<= 10 here); seed (1.125, 0.125); optimum (1, 0),
//! f* = 8/3. Objective here: -f.
class Hs004 : public AnalyticProblem {
 public:
  Hs004() : AnalyticProblem({{"x1", 1, 10, 1}, {"x2", 0, 10, 1}}, {}) {}
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* /*c*/) const override {
    *f = -(std::pow(x(0) + 1.0, 3) / 3.0 + x(1));
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df,
                Eigen::MatrixXd* /*dc*/) const override {
    *df << -(x(0) + 1.0) * (x(0) + 1.0), -1.0;
  }
};

//! Hock-Schittkowski problem 35 (one linear inequality, bounds): min 9 - 8 x1 - 6 x2 - 4 x3 +
//! 2 x1^2 + 2 x2^2 + x3^2 + 2 x1 x2 + 2 x1 x3 s.t. x1 + x2 + 2 x3 <= 3, x >= 0 (<= 10 here);
//! seed (0.5, 0.5, 0.5); optimum (4/3, 7/9, 4/9), f* = 1/9. Objective here: -f.
class Hs035 : public AnalyticProblem {
 public:
  Hs035()
      : AnalyticProblem({{"x1", 0, 10, 1}, {"x2", 0, 10, 1}, {"x3", 0, 10, 1}},
                        {{"linear", -kInf, 3}}) {}
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const override {
    *f = -(9 - 8 * x(0) - 6 * x(1) - 4 * x(2) + 2 * x(0) * x(0) + 2 * x(1) * x(1) + x(2) * x(2) +
           2 * x(0) * x(1) + 2 * x(0) * x(2));
    (*c)(0) = x(0) + x(1) + 2 * x(2);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df, Eigen::MatrixXd* dc) const override {
    *df << -(-8 + 4 * x(0) + 2 * x(1) + 2 * x(2)), -(-6 + 4 * x(1) + 2 * x(0)),
        -(-4 + 2 * x(2) + 2 * x(0));
    dc->row(0) << 1, 1, 2;
  }
};

//! Two-sided constraint 1 <= x1 + x2 <= 2 with min ||x - (a, a)||^2, -5 <= x <= 5, seed 0:
//! a = 3 -> the upper side is active, optimum (1, 1), f* = 8; a = -3 -> the lower side,
//! optimum (0.5, 0.5), f* = 24.5. Objective here: -f.
class TwoSided : public AnalyticProblem {
 public:
  explicit TwoSided(double a)
      : AnalyticProblem({{"x1", -5, 5, 1}, {"x2", -5, 5, 1}}, {{"sum", 1, 2}}), a_(a) {}
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const override {
    *f = -((x(0) - a_) * (x(0) - a_) + (x(1) - a_) * (x(1) - a_));
    (*c)(0) = x(0) + x(1);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df, Eigen::MatrixXd* dc) const override {
    *df << -2 * (x(0) - a_), -2 * (x(1) - a_);
    dc->row(0) << 1, 1;
  }

 private:
  double a_;
};

//! A margin-like maximisation: maximise 10000 - 10 ||x - (3, 4, 12)||^2 [kg] subject to the
//! "orbit" equality ||x||^2 = 25 and the "load" x3 <= 4, -10 <= x <= 10, seed (1, 1, 1).
//! Closed form: the load is active (unloaded optimum 5/13 (3, 4, 12) has x3 = 4.615), then
//! (x1, x2) is the point of the circle of radius 3 nearest (3, 4): x* = (1.8, 2.4, 4),
//! margin* = 10000 - 10 (1.2^2 + 1.6^2 + 8^2) = 9320.
class Margin : public AnalyticProblem {
 public:
  Margin()
      : AnalyticProblem({{"x1", -10, 10, 1}, {"x2", -10, 10, 1}, {"x3", -10, 10, 1}},
                        {{"orbit", 25, 25}, {"load", -kInf, 4}}) {}
  static constexpr double kOptimum = 9320.0;
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const override {
    *f = 10000.0 - 10.0 * (x - Eigen::Vector3d(3, 4, 12)).squaredNorm();
    (*c)(0) = x.squaredNorm();
    (*c)(1) = x(2);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df, Eigen::MatrixXd* dc) const override {
    *df = -20.0 * (x - Eigen::Vector3d(3, 4, 12));
    dc->row(0) = 2.0 * x.transpose();
    dc->row(1) << 0, 0, 1;
  }
};

//! Another problem in other units: x_outer = k .* x_inner (controls), c_outer = g .* c_inner
//! (constraints, bounds and tolerances), same objective. honest_scales: each control's scale
//! is k_j times the inner one (what a user who knows the units gives); otherwise 1.
class Rescaled : public AnalyticProblem {
 public:
  Rescaled(const AnalyticProblem& inner, Eigen::VectorXd k, Eigen::VectorXd g, bool honest_scales,
           double inner_tolerance)
      : AnalyticProblem(inner.controls(), inner.constraints()),
        inner_(inner),
        k_(std::move(k)),
        g_(std::move(g)) {
    for (std::size_t j = 0; j < mutable_controls().size(); ++j) {
      ControlInfo& c = mutable_controls()[j];
      const double kj = k_(static_cast<Eigen::Index>(j));
      c.lower *= kj;
      c.upper *= kj;
      c.scale = honest_scales ? c.scale * kj : 1.0;
    }
    for (std::size_t i = 0; i < mutable_constraints().size(); ++i) {
      ConstraintInfo& c = mutable_constraints()[i];
      const double gi = g_(static_cast<Eigen::Index>(i));
      c.lower *= gi;
      c.upper *= gi;
      c.tolerance = inner_tolerance * gi;
    }
  }
  Eigen::VectorXd Outer(const Eigen::VectorXd& x_inner) const { return k_.cwiseProduct(x_inner); }
  void Value(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* c) const override {
    inner_.Value(x.cwiseQuotient(k_), f, c);
    *c = c->cwiseProduct(g_);
  }
  void Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* df, Eigen::MatrixXd* dc) const override {
    inner_.Gradient(x.cwiseQuotient(k_), df, dc);
    *df = df->cwiseQuotient(k_);
    *dc = g_.asDiagonal() * *dc * k_.cwiseInverse().asDiagonal();
  }

 private:
  const AnalyticProblem& inner_;
  Eigen::VectorXd k_;
  Eigen::VectorXd g_;
};

}  // namespace titan::targeting::test_problems
