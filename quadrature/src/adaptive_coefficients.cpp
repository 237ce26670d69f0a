#include "quadrature/src/adaptive_coefficients.hpp"

#include "spectral/detail/gsl_calls.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>

namespace punchkit {
namespace {
using Fn = std::function<double(double)>;
double call(double x, void* p) { return (*static_cast<const Fn*>(p))(x); }

Estimate qag(const Fn& f, double tol, gsl_integration_workspace* w) {
    gsl_function F{&call, const_cast<Fn*>(&f)};
    double r = 0, e = 0;
    gsl_integration_qag(&F, 0.0, M_PI, tol, 1e-12, 1000, GSL_INTEG_GAUSS41, w, &r, &e);
    return {r, e};
}
}  // namespace

Estimate adaptive_coefficient(const std::function<double(double)>& k, int m, int n, double abs_tol) {
    const detail::QuietGsl quiet;
    gsl_integration_workspace* outer = gsl_integration_workspace_alloc(1000);
    gsl_integration_workspace* inner = gsl_integration_workspace_alloc(1000);
    const double un = std::sqrt(2.0 / M_PI), vm = m == 0 ? 1.0 / std::sqrt(M_PI) : un;
    double inner_error = 0;
    Fn over_psi = [&](double psi) {
        const double c = std::cos(psi);
        Fn over_theta = [&](double th) { return k(std::cos(th) - c) * std::sin(th) * un * std::sin(n * th); };
        const Estimate e = qag(over_theta, abs_tol, inner);
        inner_error = std::max(inner_error, e.error);
        return e.value * vm * std::cos(m * psi);
    };
    Estimate r = qag(over_psi, abs_tol, outer);
    r.error += M_PI * inner_error;
    gsl_integration_workspace_free(outer);
    gsl_integration_workspace_free(inner);
    return r;
}

}  // namespace punchkit
