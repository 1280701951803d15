// Soft contacts and joints stated as a spring–damper, converted to ODE's ERP/CFM for a time step.
//
// ODE's ERP and CFM depend on the time step h; stating softness as stiffness kp (N/m) and
// damping kd (N·s/m) keeps the physics the same when h changes (measured: fixed ERP/CFM
// changed a hexapod's distance by half between two time steps). From the ODE manual:
//   ERP = h·kp / (h·kp + kd),   CFM = 1 / (h·kp + kd).
#pragma once

#include <ode/ode.h>

namespace leggen::sim {

struct ErpCfm {
  double erp;
  double cfm;
};

/// ERP and CFM equivalent to a spring kp (N/m) and damper kd (N·s/m) at time step h (s).
inline ErpCfm springDamperToErpCfm(double kp, double kd, double h) {
  const double denominator = h * kp + kd;
  return {h * kp / denominator, 1.0 / denominator};
}

/// The surface of every robot–ground contact: Coulomb friction mu with the friction pyramid
/// approximation (dContactApprox1: mu is a coefficient, not a force), soft by kp/kd at step h.
inline dSurfaceParameters groundSurface(double mu, double kp, double kd, double h) {
  const ErpCfm soft = springDamperToErpCfm(kp, kd, h);
  dSurfaceParameters s{};
  s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  s.mu = mu;
  s.soft_erp = soft.erp;
  s.soft_cfm = soft.cfm;
  return s;
}

}  // namespace leggen::sim
