#include "spectral/bases/mapped_log_matrix.hpp"

#include <array>
#include <cmath>
#include <map>
#include <mutex>

#include "spectral/bases/legendre.hpp"
#include "spectral/bases/lobatto_grid.hpp"
#include "spectral/detail/shared_cache.hpp"
#include "spectral/detail/parallel_policy.hpp"

namespace punchkit {

namespace {

Eigen::MatrixXd log_matrix(int n, double beta) {
    const std::shared_ptr<const SineMappedGrid> grid = sine_mapped_grid(n, beta);
    const SineMappedGrid& g = *grid;
    std::vector<std::array<double, 2>> images(n);  // c+* and c-* of each row
    for (int k = 0; k < n; ++k) images[k] = {g.map.image(g.c[k], 1), g.map.image(g.c[k], -1)};
    Eigen::MatrixXd moments(n, n);  // row k: mu_m at c_k and at its real images, scaled by m + 1/2
#pragma omp parallel for schedule(dynamic, 4) if (n >= detail::parallel_min_build_n)
    for (int k = 0; k < n; ++k) {
        std::vector<double> sum = legendre_log_moments(g.c[k], n);
        for (double star : images[k]) {
            if (std::isnan(star)) continue;
            const std::vector<double> b = legendre_log_moments(star, n);
            for (int j = 0; j < n; ++j) sum[j] += b[j];
        }
        for (int j = 0; j < n; ++j) moments(k, j) = sum[j] * (j + 1 < n ? j + 0.5 : 0.5 * (n - 1.0));
    }
    Eigen::MatrixXd L = moments * g.legendre;
    std::vector<MappedPoint> nodes(n);  // the map's shared pieces, once per node and image (sine_map_log_remainder)
    std::vector<std::array<MappedPoint, 2>> stars(n);
    for (int k = 0; k < n; ++k) nodes[k] = g.map.point(g.c[k]), stars[k] = {g.map.point(images[k][0]), g.map.point(images[k][1])};
#pragma omp parallel for schedule(static) if (n >= detail::parallel_min_build_n)
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) L(k, j) = g.weight[j] * (L(k, j) + sine_map_log_remainder(g.map, nodes[k], nodes[j], stars[k]));
    return L;
}

}  // namespace

std::shared_ptr<const Eigen::MatrixXd> sine_mapped_log_matrix(int n, double beta) {
    static std::map<std::pair<int, double>, std::shared_ptr<const Eigen::MatrixXd>> cache;
    static std::mutex m;
    return detail::shared_cached(cache, m, std::make_pair(n, beta),
                                 [&] { return std::make_shared<const Eigen::MatrixXd>(log_matrix(n, beta)); },
                                 detail::mapped_cache_entries);
}

}  // namespace punchkit
