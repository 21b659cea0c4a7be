// newton's Hessian against difference quotients of the generalized force, on the extensor
// model at states of the +-10 mm study where newton used to stall (docs/physics.md, "Stalls
// at +-10 mm"): sphere wraps with their great circle's plane free (geometry/wrap.cpp
// sphere_length_hessian), cylinder wraps, several-surface paths and nodes pressed on the
// phalanx. Compared on the contacts' tangent planes (newton adds a normal penalty spring
// there; the quotients project the node back onto its surface). Units: N, mm.
#include <Eigen/Dense>

#include "runtime/packed.hpp"
#include "runtime/solvers.hpp"
#include "study.hpp"

using namespace sinew;

namespace {

struct Sample {
  const char* case_name;
  std::vector<std::string> sets;
};

/// The largest |H - FD| entry over all rows, relative to the largest |FD| entry of its row
/// block (a node's coordinates), at newton's state after `iterations` iterations.
double worst_relative_error(const Sample& sample, int iterations) {
  const ir::Model ir = extensor_test::compile({"topology=garcia_elias"}, sample.sets);
  std::optional<ir::CaseId> which;
  for (size_t c = 0; c < ir.cases.size(); ++c)
    if (ir.cases[c].name == sample.case_name) which = ir::CaseId(static_cast<int32_t>(c));
  REQUIRE(which);
  const runtime::Model m = runtime::lower(ir, which);
  runtime::NewtonSolver newton(m, runtime::SolverOptions{});
  for (int k = 0; k < iterations && newton.iterate(); ++k) {
  }
  const runtime::Workspace& ws = newton.workspace();
  runtime::Workspace trial;
  runtime::init_workspace(m, trial);
  auto force_at = [&](const Eigen::VectorXd& q) {
    trial.q = q;
    runtime::project_contacts(m, trial.q, trial.x, &ws.contact_active);
    runtime::evaluate(m, trial);
    return Eigen::VectorXd(trial.gen_force);
  };
  Eigen::MatrixXd fd(m.dof, m.dof);
  const double h = 1e-6;  // mm
  for (Eigen::Index j = 0; j < m.dof; ++j) {
    Eigen::VectorXd up = ws.q, down = ws.q;
    up[j] += h;
    down[j] -= h;
    fd.col(j) = -(force_at(up) - force_at(down)) / (2 * h);
  }
  Eigen::MatrixXd p = Eigen::MatrixXd::Identity(m.dof, m.dof);  // onto the tangent planes
  for (size_t c = 0; c < m.contacts.size(); ++c) {
    const auto node = static_cast<size_t>(m.contacts[c].node);
    if (!ws.contact_active[c] || m.dof_offset[node] < 0) continue;
    const int k = m.dof_count[node];
    Eigen::VectorXd n = m.basis[node].leftCols(k).transpose() * ws.contact_normal[c];
    if (n.norm() == 0) continue;
    n.normalize();
    p.block(m.dof_offset[node], m.dof_offset[node], k, k) -= n * n.transpose();
  }
  const Eigen::MatrixXd hessian = p * newton.hessian(true) * p;
  fd = p * fd * p;
  // A tension-only strand within the quotients' reach of its rest length (near an equilibrium
  // where it sits at its kink, T ~ 0) makes them average the law's two sides: its nodes'
  // rows are no test of the Hessian there.
  std::vector<uint8_t> at_kink(m.nodes(), 0);
  for (size_t e = 0; e < m.elements(); ++e)
    if (!m.compresses[e] && std::abs(ws.length[e] - m.laws[e].rest_length) < 10 * h)
      for (uint32_t k = m.path_begin[e]; k < m.path_begin[e + 1]; ++k)
        at_kink[static_cast<size_t>(m.path_nodes[k])] = 1;
  double worst = 0;
  size_t compared = 0, movable = 0;
  for (size_t i = 0; i < m.nodes(); ++i) {
    if (m.dof_offset[i] < 0 || m.dof_count[i] == 0) continue;
    ++movable;
    if (at_kink[i]) continue;
    ++compared;
    const auto rows = Eigen::seqN(m.dof_offset[i], m.dof_count[i]);
    const double scale = fd(rows, Eigen::all).cwiseAbs().maxCoeff();
    const double error = (hessian(rows, Eigen::all) - fd(rows, Eigen::all)).cwiseAbs().maxCoeff();
    INFO("node " << ir.nodes[i].name << ": |H - FD| " << error << " of " << scale);
    CHECK(error <= 1e-6 * scale + 1e-6);
    if (scale > 0) worst = std::max(worst, error / scale);
  }
  CHECK(2 * compared >= movable);  // most of the model is compared
  return worst;
}

}  // namespace

TEST_CASE("newton's Hessian is the derivative of its forces where it used to stall",
          "[extensor][newton][hessian]") {
  const std::vector<Sample> samples = {
      // seed 21 sample 457: AB 0.007 mm long at 16 N, F pressed on the phalanx
      {"III",
       {"shift_F=9.634359mm", "shift_G=7.610954mm", "shift_B=-9.993110mm", "shift_I=-3.890413mm"}},
      // seed 21 sample 250: DI and PI over the MCP sphere (its plane turns with I)
      {"II",
       {"shift_F=-0.201347mm", "shift_G=-1.234723mm", "shift_B=-0.340326mm", "shift_I=9.172561mm"}},
      // seed 21 sample 575
      {"II",
       {"shift_F=8.570781mm", "shift_G=-8.494236mm", "shift_B=-1.901789mm", "shift_I=-6.612127mm"}},
      {"I", {}}};  // the model as calibrated, mid-solve
  for (const Sample& s : samples)
    for (int iterations : {3, 12, 40}) {
      INFO("case " << s.case_name << " after " << iterations << " iterations");
      CHECK(worst_relative_error(s, iterations) < 1e-6);
    }
}
