#include "solvers/src/scheme_policy.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "punchkit/errors.hpp"
#include "spectral/assembly/collocation_matrix.hpp"

namespace punchkit {

// Retardation spectra: the choices below are made on one effective term with the dominant term's mu (largest
// kl_i/mu_i, LayerParameters::dominant) and kl/mu = sum_i kl_i/mu_i: the coefficient of the kernel's w ln|w| part,
// which sets the edge layer's width ~1/sum(kl_i/mu_i) (terms of equal mu then choose as their sum does). A separable
// split needs every term's mu_i >= 1. One term: p itself.
namespace {
LayerParameters policy_term(const LayerParameters& p) {
    if (p.term_count() <= 1) return p.dominant();
    LayerParameters d = p.dominant();
    d.kl = p.total_kl_over_mu() * d.mu;
    return d;
}
// The stretching is a rule of thumb (measured optimum broad: docs/method.md §4); on a grid of 1/32 nearby
// parameter sets share one set of cached O(n^3) mapped rules instead of building one each.
double quantized_beta(double beta) { return std::round(beta * 32.0) / 32.0; }
}  // namespace

double sine_map_beta(const LayerParameters& q, double l) {
    if (!q.viscous()) return 0.0;
    const LayerParameters p = policy_term(q);
    const double r = p.kl * l / p.mu;
    return r < sine_map_stretch_from
               ? 0.0
               : quantized_beta(std::min(sine_map_max_beta, sine_map_beta_per_decade * std::log10(r / sine_map_stretch_from)));
}

bool uses_sine_map(Variant v, const LayerParameters& q, double l, Nodes nodes, int n) {
    if (v == Variant::paper || nodes == Nodes::chebyshev) return false;
    if (nodes == Nodes::sine_mapped) return true;
    const LayerParameters p = policy_term(q);
    if (!p.viscous()) return false;
    if (has_windowed_term(q)) {
        const double r = p.kl * l / p.mu;
        return n > 0 ? n < windowed_chebyshev_n_per_sqrt_ratio * std::sqrt(r) : r >= windowed_sine_map_min_kl_over_mu;
    }
    return p.kl * l >= sine_map_min_kl_over_mu * p.mu && !thin_layer_on_chebyshev_nodes(p, l, n);
}

bool thin_layer_on_chebyshev_nodes(const LayerParameters& q, double l, int n) {
    const LayerParameters p = policy_term(q);
    const double r = p.kl * l / p.mu;
    return p.eps / l < thin_layer_chebyshev_eps_max && r <= thin_layer_chebyshev_max_kl_over_mu &&
           (n <= 0 || n >= thin_layer_chebyshev_n_per_sqrt_ratio * std::sqrt(r));
}

const char* singular_scheme(Variant v, const LayerParameters& p, double l, Nodes nodes) {
    if (v == Variant::paper) return "paper";
    if (uses_sine_map(v, p, l, nodes)) return "sine-mapped";
    if (!p.viscous()) return "elastic";
    if (p.term_count() > 1) {  // each term its own split
        bool separable = false, windowed = false;
        for (const ViscousTerm& t : p.terms()) (t.mu >= separable_mu_min ? separable : windowed) = true;
        return separable && windowed ? "separable+windowed" : separable ? "separable" : "windowed";
    }
    return p.mu >= separable_mu_min ? "separable" : "windowed";
}

bool parabolic_uses_sine_map(Variant v, const LayerParameters& p, Nodes nodes, int n) {
    if (nodes != Nodes::automatic) {
        const bool mapped = uses_sine_map(v, p, 1.0, nodes);
        if (mapped && n > 2 * parabolic_sine_map_max_n)
            throw InvalidParameter("n", n, "<= " + std::to_string(2 * parabolic_sine_map_max_n) +
                                               " for sine-mapped nodes (O(n^3) set-up); use chebyshev nodes");
        return mapped;
    }
    const LayerParameters d = policy_term(p);
    if (v != Variant::spectral || !p.viscous()) return false;
    if (has_windowed_term(p)) {  // mu < 1: the mapped nodes up to parabolic_sine_map_max_n (scheme_policy.hpp)
        const double mu = p.smallest_mu();
        // there no n of Chebyshev nodes resolves the scale mu: the mapped nodes as far as they go (--tol doubling)
        if (mu < parabolic_windowed_chebyshev_mu_min) return n <= 2 * parabolic_sine_map_max_n;
        return n <= parabolic_sine_map_max_n;
    }
    return n <= parabolic_sine_map_max_n && d.kl >= parabolic_sine_map_min_kl_over_mu * d.mu &&
           !thin_layer_on_chebyshev_nodes(p, 1.0, n);
}

double parabolic_sine_map_beta(const LayerParameters& q) {
    const LayerParameters p = policy_term(q);
    const double r = p.viscous() ? p.kl / p.mu : 0.0;
    if (r < 1000.0) return sine_map_beta(p);  // log10(kl/(100 mu)) in [0, 1)
    return quantized_beta(std::min(1.0 + 2.0 * std::log10(r / 1000.0), 2.5));
}


}  // namespace punchkit
