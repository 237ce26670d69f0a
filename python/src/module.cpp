// punchkit.punchkit_core: Python bindings of the punchkit library (pybind11, issue 19).
//
// Everything the Python package needs from C++ is in this one file. It uses only the library's public entry
// points (LayerParameters, KernelTable, the flat / unilateral / parabolic solvers, solve_physical_case, the
// errors, parse_variant / parse_nodes, version.hpp), so that the
// public-API restructuring (issue 16) only touches the includes and scheme_of() below.
//
// Threading: every long computation (kernel construction, vectorized kernel and pressure evaluation, solves,
// sweeps) runs with the GIL released. A Kernel is immutable after construction and its tables are shared
// through the library's thread-safe cache, so one Kernel may be used from several Python threads at once, and
// solves in different threads are independent.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/eval.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "punchkit/punchkit.hpp"

namespace py = pybind11;
using namespace punchkit;

namespace {

// ------------------------------------------------------------------------------------------------ errors
// An invalid argument found by the bindings themselves (an array element, a keyword the library does not see):
// raised in Python as punchkit.InvalidParameter (a ValueError) like the library's InvalidParameter.
struct BindingInvalid : std::invalid_argument {
    BindingInvalid(std::string param, const std::string& message) : std::invalid_argument(message), parameter(std::move(param)) {}
    std::string parameter;
};

[[noreturn]] void invalid(const std::string& name, const std::string& value, const std::string& allowed) {
    throw InvalidParameter(name, value, allowed);  // the library's message format
}

// punchkit.InvalidParameter and punchkit.NumericalFailure, set in the module init; owned references that are
// deliberately never released (no Python call may run in static destructors after the interpreter's end).
PyObject* invalid_parameter_type = nullptr;
PyObject* numerical_failure_type = nullptr;

void raise_invalid(const std::string& parameter, const char* message) {
    py::object type = py::reinterpret_borrow<py::object>(invalid_parameter_type);
    py::object e = type(message);
    e.attr("parameter") = parameter;
    PyErr_SetObject(invalid_parameter_type, e.ptr());
}

// ------------------------------------------------------------------------------------------------ helpers
// Validates the options the CLI's PunchArgs::check validates beyond what the solvers check themselves.
struct SolveOptions {
    LayerParameters p;
    int n;
    std::optional<double> tol;
    int max_n;
    Variant v;
    Nodes nodes;
};

SolveOptions solve_options(double kappa, double eps, double mu, double kl, int n, std::optional<double> tol, int max_n,
                           const std::string& variant, const std::string& nodes) {
    SolveOptions o{{kappa, eps, mu, kl}, n, tol, max_n, parse_variant(variant), parse_nodes(nodes)};
    o.p.validate();
    if (o.nodes == Nodes::sine_mapped && o.v != Variant::spectral)
        invalid("nodes", nodes, "auto or chebyshev with variant 'paper'");
    require_in_range("n", n, 2, punchkit::largest_n);
    if (tol) require_in_range("tol", *tol, 1e-15, 1.0);
    require_in_range("max_n", max_n, 4, punchkit::largest_n);
    if (max_n < n) throw InvalidParameter("max_n", max_n, ">= n (" + std::to_string(n) + ")");
    return o;
}

std::string index_text(std::size_t flat, const std::vector<py::ssize_t>& shape) {
    if (shape.empty()) return "";
    std::vector<py::ssize_t> idx(shape.size());
    for (std::size_t d = shape.size(); d-- > 0;) {
        idx[d] = static_cast<py::ssize_t>(flat % static_cast<std::size_t>(shape[d]));
        flat /= static_cast<std::size_t>(shape[d]);
    }
    std::string s = " (at index ";
    if (idx.size() > 1) s += "(";
    for (std::size_t d = 0; d < idx.size(); ++d) s += (d ? ", " : "") + std::to_string(idx[d]);
    if (idx.size() > 1) s += ")";
    return s + ")";
}

// Real-valued input as a C-contiguous double array: ints and floats (and lists of them) are converted; complex,
// boolean, string and object input is refused (TypeError naming the argument) instead of being cast silently.
py::array_t<double, py::array::c_style | py::array::forcecast> real_array(py::handle x, const char* name) {
    py::array a = py::array::ensure(x);
    if (!a) {
        PyErr_Clear();
        throw py::type_error(std::string("punchkit: '") + name + "' must be a real number or an array of them");
    }
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u')
        throw py::type_error(std::string("punchkit: '") + name + "' must be a real number or an array of real numbers (got dtype " +
                             std::string(py::str(a.dtype())) + ")");
    return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

// out[i] = f(x[i]) over an array of any shape, in C++ with the GIL released. A 0-d input (a Python float)
// gives a float. An element the function rejects raises ValueError naming the argument and the element's index.
template <class F>
py::object map_array(py::handle x, const char* name, F&& f) {
    auto in = real_array(x, name);
    const std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
    py::array_t<double> out(shape);
    const double* src = in.data();
    double* dst = out.mutable_data();
    const std::size_t count = static_cast<std::size_t>(in.size());
    std::size_t i = 0;
    std::exception_ptr error;
    {
        py::gil_scoped_release release;
        try {
            for (; i < count; ++i) dst[i] = f(src[i]);
        } catch (...) {
            error = std::current_exception();
        }
    }
    if (error) {
        try {
            std::rethrow_exception(error);
        } catch (const InvalidParameter& e) {
            throw BindingInvalid(e.parameter(), e.what() + index_text(i, shape));
        } catch (const NumericalFailure& e) {
            throw NumericalFailure(e.what() + index_text(i, shape));
        }
    }
    if (in.ndim() == 0) return py::float_(dst[0]);
    return out;
}

// A KernelTable member function of one variable (named `name` in errors) on arrays of any shape; the member is a
// template argument so that the per-element call stays direct (inlinable) in the loop.
template <double (KernelTable::*f)(double) const>
auto on_arrays(const char* name) {
    return [name](const KernelTable& k, py::handle x) { return map_array(x, name, [&k](double v) { return (k.*f)(v); }); };
}

py::array_t<double> to_numpy(const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

// ------------------------------------------------------------------------------------------------ solutions
// The solution structs with what the CLI adds to them: whether a tolerance was met (the CLI's "resolved" =
// tolerance met and error estimate <= 1e-6).
struct Parabolic {
    ParabolicPunchSolution s;
    bool tolerance_met = true;
    bool resolved() const { return tolerance_met && s.resolved(); }
};

struct Rectangular {
    FlatPunchSolution s;
    bool tolerance_met = true;
    bool resolved() const { return tolerance_met && s.resolved(); }
};

struct Unilateral {
    UnilateralFlatPunchSolution u;
    int n = 0;
    bool resolved() const { return u.resolved(); }
    // as apps/rectangular_command.cpp: a corner that separated carries no singularity
    double sif_left() const { return u.c1 == -1.0 ? u.zone.sif_left : 0.0; }
    double sif_right() const { return u.c2 == 1.0 ? u.zone.sif_right : 0.0; }
};

struct Physical {
    PhysicalSolution s;
    double V = 0;
    bool resolved() const { return s.resolved() && s.tolerance_met; }
};

using Spectrum = std::optional<std::vector<std::pair<double, double>>>;

// spectrum=[(kl, mu), ...] (a retardation spectrum, issue 17): replaces kl and mu (validated with the layer).
void apply_spectrum(LayerParameters& p, const Spectrum& spectrum) {
    if (!spectrum) return;
    p.spectrum.clear();
    for (const auto& [kl, mu] : *spectrum) p.spectrum.push_back({kl, mu});
    p = p.normalized_fields();
    p.validate();
}

Parabolic solve_parabolic(double kappa, double eps, double mu, double kl, int n, std::optional<double> tol, int max_n,
                          const std::string& variant, const std::string& nodes, bool error_estimate, bool indentation,
                          const Spectrum& spectrum) {
    SolveOptions o = solve_options(kappa, eps, mu, kl, n, tol, max_n, variant, nodes);
    apply_spectrum(o.p, spectrum);
    py::gil_scoped_release release;
    const KernelTable kernel(o.p);
    const ParabolicPunchOptions po{.n = o.n, .variant = o.v, .error_estimate = error_estimate, .indentation = indentation,
                                   .nodes = o.nodes};
    Parabolic r;
    r.s = o.tol ? solve_parabolic_punch_to_tolerance(kernel, *o.tol, po, o.max_n) : solve_parabolic_punch(kernel, po);
    r.tolerance_met = !o.tol || r.s.error_estimate <= *o.tol;
    return r;
}

py::object solve_rectangular(double kappa, double eps, double mu, double kl, int n, std::optional<double> tol, int max_n,
                             const std::string& variant, const std::string& nodes, const std::string& contact,
                             bool error_estimate, const Spectrum& spectrum) {
    SolveOptions o = solve_options(kappa, eps, mu, kl, n, tol, max_n, variant, nodes);
    apply_spectrum(o.p, spectrum);
    if (contact != "full" && contact != "unilateral") invalid("contact", contact, "full or unilateral");
    const FlatPunchOptions fo{.n = o.n, .variant = o.v, .error_estimate = error_estimate, .nodes = o.nodes};
    if (contact == "unilateral") {
        if (tol) throw InvalidParameter("tol", *tol, "None with contact='unilateral' (choose n)");
        Unilateral u;
        {
            py::gil_scoped_release release;
            const KernelTable kernel(o.p);
            u.u = solve_unilateral_flat_punch(kernel, fo);
            u.n = o.n;
        }
        return py::cast(std::move(u));
    }
    Rectangular r;
    {
        py::gil_scoped_release release;
        const KernelTable kernel(o.p);
        r.s = o.tol ? solve_flat_punch_to_tolerance(kernel, *o.tol, fo, o.max_n) : solve_flat_punch(kernel, fo);
            r.tolerance_met = !o.tol || std::max(r.s.error_P, r.s.error_e) <= *o.tol;  // as the CLI: tol judges P and e
    }
    return py::cast(std::move(r));
}

// ------------------------------------------------------------------------------------------------ sweep
// The semantics of apps/sweep_command.cpp: the cartesian product kappa x eps x mu x kl (kl fastest), only the
// requested outputs, the error estimate for `resolved` unless estimate=False, failures recorded per case.
const std::vector<std::string> flat_outputs{"P_per_g", "e_over_a", "sif_left", "sif_right", "min_Phi", "error_estimate",
                                            "error_P_per_g", "error_e_over_a"};
const std::vector<std::string> parabolic_outputs{"a", "gamma", "e", "g", "P_hat", "error_estimate", "friction"};
constexpr std::size_t max_sweep_cases = 100000;

struct SweepSpec {
    bool flat = false;
    std::vector<std::string> want;
    int n = 64;
    Variant v = Variant::spectral;
    Nodes nodes = Nodes::automatic;
    bool estimate = true;
};

SweepSpec sweep_spec(const std::string& punch, const std::optional<std::vector<std::string>>& outputs, int n,
                     const std::string& variant, const std::string& nodes, bool estimate) {
    if (punch != "parabolic" && punch != "rectangular") invalid("punch", punch, "parabolic or rectangular");
    SweepSpec s;
    s.flat = punch == "rectangular";
    s.v = parse_variant(variant);
    s.nodes = parse_nodes(nodes);
    require_in_range("n", n, 2, punchkit::largest_n);
    s.n = n;
    s.estimate = estimate;
    const auto& known = s.flat ? flat_outputs : parabolic_outputs;
    s.want = outputs ? *outputs : known;
    if (s.want.empty()) invalid("outputs", "[]", "a non-empty list of the " + punch + " outputs");
    for (const auto& w : s.want)
        if (std::find(known.begin(), known.end(), w) == known.end()) {
            std::string names;
            for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
            invalid("outputs", w, "one of the " + punch + " outputs: " + names);
        }
    for (std::size_t i = 0; i < s.want.size(); ++i)
        if (std::find(s.want.begin(), s.want.begin() + i, s.want[i]) != s.want.begin() + i)
            invalid("outputs", s.want[i], "listed once");
    const bool estimate_wanted =
        std::any_of(s.want.begin(), s.want.end(), [](const std::string& w) { return w.rfind("error_", 0) == 0; });
    if (!estimate && estimate_wanted) invalid("estimate", "False", "True when an error output is requested");
    return s;
}

struct CaseResult {
    std::vector<double> values;  // in SweepSpec::want order
    double error_estimate = std::nan("");
    std::string failure;
};

CaseResult solve_case(const SweepSpec& spec, const LayerParameters& p) {
    const KernelTable k(p);  // cached tables are shared between cases with the same kappa, mu/eps
    std::map<std::string, double> v;
    CaseResult r;
    if (spec.flat) {
        const FlatPunchSolution s = solve_flat_punch(k, {.n = spec.n, .variant = spec.v, .error_estimate = spec.estimate, .nodes = spec.nodes});
        v = {{"P_per_g", s.P_per_g}, {"e_over_a", s.e_over_a}, {"sif_left", s.sif_left}, {"sif_right", s.sif_right},
             {"min_Phi", s.min_Phi}, {"error_estimate", s.error_estimate}, {"error_P_per_g", s.error_P},
             {"error_e_over_a", s.error_e}};
        r.error_estimate = s.error_estimate;
    } else {
        const bool indentation = std::count(spec.want.begin(), spec.want.end(), "g") > 0;
        const ParabolicPunchSolution s = solve_parabolic_punch(
            k, {.n = spec.n, .variant = spec.v, .error_estimate = spec.estimate, .indentation = indentation, .nodes = spec.nodes});
        v = {{"a", s.a}, {"gamma", s.gamma}, {"e", s.e}, {"g", s.g}, {"P_hat", s.P_hat}, {"friction", s.friction()},
             {"error_estimate", s.error_estimate}};
        r.error_estimate = s.error_estimate;
    }
    for (const auto& w : spec.want) r.values.push_back(v.at(w));
    return r;
}

// The cases on `threads` std::threads (each builds its own KernelTable; OpenMP inside a case is switched off as
// in the CLI). Called with the GIL released; every 100 ms the caller takes the GIL to check for KeyboardInterrupt
// and stops the workers if one arrived (returns false then).
bool run_cases(const SweepSpec& spec, const std::vector<LayerParameters>& cases, unsigned threads,
               std::vector<CaseResult>& results) {
    results.assign(cases.size(), CaseResult{});
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::size_t done = 0;
    std::mutex m;
    std::condition_variable cv;
    auto work = [&] {
        omp_set_num_threads(1);  // parallel over cases, not inside them
        for (std::size_t i; !stop && (i = next++) < cases.size();) {
            try {
                results[i] = solve_case(spec, cases[i]);
            } catch (const NumericalFailure& e) {
                results[i].failure = e.what();
            } catch (const InvalidParameter& e) {  // e.g. mu < 0.01 with kl > 0, forced sine-mapped nodes
                results[i].failure = e.what();
            } catch (const std::exception& e) {  // e.g. bad_alloc at a large n on many threads
                results[i].failure = std::string("error: ") + e.what();
            }
            std::lock_guard<std::mutex> lock(m);
            ++done;
            cv.notify_one();
        }
    };
    std::vector<std::thread> pool;
    threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(cases.size(), 1))));
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    bool interrupted = false;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(m);
            if (cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return done == cases.size(); })) break;
        }
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) {  // KeyboardInterrupt: the error stays set for the caller
            interrupted = true;
            stop = true;
            break;
        }
    }
    for (auto& t : pool) t.join();
    return !interrupted;
}

std::vector<double> axis(py::handle x, const char* name) {
    auto a = real_array(x, name);
    if (a.ndim() > 1) invalid(name, std::to_string(a.ndim()) + "-dimensional array", "a number or a 1-D sequence of numbers");
    if (a.size() == 0) invalid(name, "[]", "at least one value");
    return std::vector<double>(a.data(), a.data() + a.size());
}

// The grid in case order (kappa slowest, kl fastest), validated; its size is checked before it is built.
py::dict sweep_grid(py::handle kappa, py::handle eps, py::handle mu, py::handle kl) {
    const auto ks = axis(kappa, "kappa"), es = axis(eps, "eps"), ms = axis(mu, "mu"), ls = axis(kl, "kl");
    const double count = static_cast<double>(ks.size()) * es.size() * ms.size() * ls.size();
    if (count > max_sweep_cases)
        throw InvalidParameter("grid", count,
                               "at most " + std::to_string(max_sweep_cases) + " cases (kappa x eps x mu x kl values)");
    std::vector<double> K, E, M, L;
    for (double k : ks)
        for (double e : es)
            for (double m : ms)
                for (double l : ls) {
                    LayerParameters{k, e, m, l}.validate();
                    K.push_back(k), E.push_back(e), M.push_back(m), L.push_back(l);
                }
    py::dict d;
    d["kappa"] = to_numpy(K);
    d["eps"] = to_numpy(E);
    d["mu"] = to_numpy(M);
    d["kl"] = to_numpy(L);
    return d;
}

// Solves the given cases (four 1-D arrays of equal length, one element per case) and returns the dict of the
// Python sweep: the four parameter arrays, one array per output (NaN where a case failed), `resolved` (bool)
// and `failure` (a list of None or the failure message).
py::dict sweep_cases(const std::string& punch, py::handle kappa, py::handle eps, py::handle mu, py::handle kl,
                     const std::optional<std::vector<std::string>>& outputs, int n, const std::string& variant,
                     const std::string& nodes, bool estimate, std::optional<int> threads) {
    const SweepSpec spec = sweep_spec(punch, outputs, n, variant, nodes, estimate);
    const auto ks = axis(kappa, "kappa"), es = axis(eps, "eps"), ms = axis(mu, "mu"), ls = axis(kl, "kl");
    if (es.size() != ks.size() || ms.size() != ks.size() || ls.size() != ks.size())
        invalid("cases", "arrays of lengths " + std::to_string(ks.size()) + ", " + std::to_string(es.size()) + ", " +
                             std::to_string(ms.size()) + ", " + std::to_string(ls.size()),
                "kappa, eps, mu, kl of equal length");
    if (ks.size() > max_sweep_cases) throw InvalidParameter("grid", static_cast<double>(ks.size()), "at most 100000 cases");
    if (threads) require_in_range("threads", *threads, 1, 256);
    std::vector<LayerParameters> cases;
    for (std::size_t i = 0; i < ks.size(); ++i) {
        cases.push_back({ks[i], es[i], ms[i], ls[i]});
        cases.back().validate();
    }
    const unsigned workers = threads ? static_cast<unsigned>(*threads) : std::max(1u, std::thread::hardware_concurrency());
    std::vector<CaseResult> results;
    bool completed;
    {
        py::gil_scoped_release release;
        completed = run_cases(spec, cases, workers, results);
    }
    if (!completed) throw py::error_already_set();
    py::dict d;
    d["kappa"] = to_numpy(ks);
    d["eps"] = to_numpy(es);
    d["mu"] = to_numpy(ms);
    d["kl"] = to_numpy(ls);
    for (std::size_t c = 0; c < spec.want.size(); ++c) {
        std::vector<double> col(cases.size());
        for (std::size_t i = 0; i < cases.size(); ++i)
            col[i] = results[i].failure.empty() ? results[i].values[c] : std::nan("");
        d[py::str(spec.want[c])] = to_numpy(col);
    }
    py::array_t<bool> resolved(static_cast<py::ssize_t>(cases.size()));
    py::list failure;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const bool ok = results[i].failure.empty();
        resolved.mutable_data()[i] = ok && results[i].error_estimate <= resolved_threshold;
        failure.append(ok ? py::object(py::none()) : py::object(py::str(results[i].failure)));
    }
    d["resolved"] = resolved;
    d["failure"] = failure;
    return d;
}

// ------------------------------------------------------------------------------------------------ physical
Physical solve_physical(const std::string& punch, double P, double R, double a, double delta, double h, double V,
                        double lambda, double beta, std::optional<double> kl, double G, double nu, int n,
                        const std::string& variant, std::optional<double> tol, int max_n, const std::string& nodes,
                        const std::string& contact, py::object x, int points) {
    PhysicalCase c;
    c.punch = punch;
    c.P = P, c.R = R, c.a = a, c.delta = delta, c.h = h, c.V = V, c.lambda = lambda, c.beta = beta, c.kl = kl;
    c.G = G, c.nu = nu, c.n = n, c.max_n = max_n;
    c.variant = parse_variant(variant);
    c.nodes = parse_nodes(nodes);
    if (tol) {
        require_in_range("tol", *tol, 1e-15, 1.0);
        c.tol = *tol;
    }
    if (contact != "full" && contact != "unilateral") invalid("contact", contact, "full or unilateral");
    c.unilateral = contact == "unilateral";
    if (!x.is_none()) {
        auto xs = real_array(x, "x");
        if (xs.ndim() != 1) invalid("x", std::to_string(xs.ndim()) + "-dimensional array", "a 1-D sequence of x/a");
        c.x_over_a.assign(xs.data(), xs.data() + xs.size());
    }
    require_in_range("points", points, 2, 100000);
    Physical r;
    r.V = V;
    py::gil_scoped_release release;
    r.s = solve_physical_case(c, points);
    return r;
}

// Pure C++ timing of the Python call solve_parabolic(...) (KernelTable + solve_parabolic_punch), for
// scripts/python_bench.py: the same library, compiler flags and thread settings, no Python in the loop.
double cpp_seconds_per_parabolic_solve(double kappa, double eps, double mu, double kl, int n, int repeats) {
    require_in_range("repeats", repeats, 1, 1000000);
    py::gil_scoped_release release;
    const LayerParameters p{kappa, eps, mu, kl};
    double sink = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < repeats; ++i) {
        const KernelTable kernel(p);
        const ParabolicPunchSolution s = solve_parabolic_punch(kernel, {.n = n});
        sink += s.a;
    }
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!(sink > 0)) throw NumericalFailure("benchmark: unexpected result");
    return dt / repeats;
}

// Pure C++ timing of KernelTable::F over `count` points in [-2, 2] (the loop Kernel.F runs).
double cpp_seconds_per_kernel_F_point(const KernelTable& k, std::size_t count, int repeats) {
    require_in_range("repeats", repeats, 1, 1000000);
    py::gil_scoped_release release;
    std::vector<double> w(count), out(count);
    for (std::size_t i = 0; i < count; ++i) w[i] = -2.0 + 4.0 * static_cast<double>(i) / static_cast<double>(std::max<std::size_t>(count - 1, 1));
    const auto t0 = std::chrono::steady_clock::now();
    for (int r = 0; r < repeats; ++r)
        for (std::size_t i = 0; i < count; ++i) out[i] = k.F(w[i]);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    volatile double keep = out[count / 2];
    (void)keep;
    return dt / (static_cast<double>(repeats) * static_cast<double>(count));
}

const char* variant_name(Variant v) { return to_string(v); }

}  // namespace

// ================================================================================================ module
PYBIND11_MODULE(punchkit_core, m) {
    m.doc() = "punchkit.punchkit_core: C++ core of the punchkit Python package (use the package 'punchkit').";
    m.attr("__version__") = version;
    m.attr("version_info") = py::make_tuple(version_major, version_minor, version_patch);
    m.attr("resolved_threshold") = resolved_threshold;

    // Exceptions: punchkit.InvalidParameter is a ValueError, punchkit.NumericalFailure a RuntimeError.
    {
        py::object builtins = py::module_::import("builtins");
        py::dict ns;
        ns["__builtins__"] = builtins;
        py::exec(R"(
class InvalidParameter(ValueError):
    """An argument is outside its documented range (or not a finite number).

    The message names the parameter, the value given and the allowed range (the C++ library's
    punchkit::InvalidParameter); the parameter's name is also in the attribute ``parameter``.
    """
    parameter = None

class NumericalFailure(RuntimeError):
    """A computation could not reach a trustworthy result (e.g. a singular system, a root not found)."""
)", ns);
        py::object ip = ns["InvalidParameter"], nf = ns["NumericalFailure"];
        ip.attr("__module__") = "punchkit";
        nf.attr("__module__") = "punchkit";
        m.attr("InvalidParameter") = ip;
        m.attr("NumericalFailure") = nf;
        invalid_parameter_type = ip.release().ptr();
        numerical_failure_type = nf.release().ptr();
    }
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const BindingInvalid& e) {
            raise_invalid(e.parameter, e.what());
        } catch (const InvalidParameter& e) {
            raise_invalid(e.parameter(), e.what());
        } catch (const NumericalFailure& e) {
            PyErr_SetString(numerical_failure_type, e.what());
        }
    });

    // ---------------------------------------------------------------- Kernel
    py::class_<KernelTable>(m, "Kernel", R"(The layer kernel of eq (2.4) for one parameter set (the fast FFT-table path).

Kernel(*, kappa=1.8, eps=0.25, mu=600, kl=1000, spectrum=None)

  spectrum=[(kl_1, mu_1), (kl_2, mu_2), ...]: a retardation spectrum (at most 32 terms) instead of kl, mu:
  F = F1 + sum_i kl_i K2(w; mu_i); F2, F3, F4, K2 are then kl-weighted means (docs/method.md section 7).
  solve_parabolic and solve_rectangular take the same spectrum= argument.

  kappa = 3 - 4 nu in [1, 3] (eq 1.3); eps = h/a in (0, 1e12]; mu = lambda V/a in (0, 1e15];
  kl = k lambda in [0, 1e12] (the paper's example lambda/beta = 1001 gives kl = 1000).

Construction builds (or takes from the thread-safe cache) the FFT tables, ~1-2 ms; evaluation is O(1)
per point. Every function takes an array of any shape (or a number) and returns an array of the same
shape (a float for a number), computed in C++ with the GIL released. A Kernel is immutable: it may be
shared by several Python threads.

Arguments: w = xi - x in [-w_max, w_max] (w_max = 2), t = w/eps, s = w/mu. A NaN, infinite or
out-of-range element raises ValueError (punchkit.InvalidParameter) naming the argument and the index;
the only NaN results are the ones the C++ documents: dFdw(0) when kl > 0 (logarithmic singularity) and,
in all(), F2, F3, K2 when kl = 0 (not computed).)")
        .def(py::init([](double kappa, double eps, double mu, double kl, const Spectrum& spectrum) {
                 LayerParameters p{kappa, eps, mu, kl};
                 apply_spectrum(p, spectrum);
                 py::gil_scoped_release release;
                 return KernelTable(p);
             }),
             py::kw_only(), py::arg("kappa") = 1.8, py::arg("eps") = 0.25, py::arg("mu") = 600.0, py::arg("kl") = 1000.0,
             py::arg("spectrum") = py::none())
        .def_property_readonly("spectrum", [](const KernelTable& k) {
                 std::vector<std::pair<double, double>> out;
                 for (const ViscousTerm& t : k.parameters().terms()) out.push_back({t.kl, t.mu});
                 return out;
             }, "the viscous terms [(kl_i, mu_i), ...] (one term: [(kl, mu)]; none when kl = 0)")
        .def_property_readonly("kappa", [](const KernelTable& k) { return k.parameters().kappa; })
        .def_property_readonly("eps", [](const KernelTable& k) { return k.parameters().eps; })
        .def_property_readonly("mu", [](const KernelTable& k) { return k.parameters().mu; })
        .def_property_readonly("kl", [](const KernelTable& k) { return k.parameters().kl; })
        .def_property_readonly("w_max", &KernelTable::w_max)
        .def_property_readonly("viscous", [](const KernelTable& k) { return k.has_viscous_table(); },
                               "True when kl > 0 (the viscous part K2 enters the kernel)")
        .def("__repr__", [](const KernelTable& k) {
            return "punchkit.Kernel(" + k.parameters().describe() + ")";
        })
        .def(
            "F", on_arrays<&KernelTable::F>("w"),
            py::arg("w"), "F(w) = F1(w/eps) + kl K2(w), the regular part of the kernel (eq 2.4).")
        .def(
            "dFdw", on_arrays<&KernelTable::dFdw>("w"),
            py::arg("w"),
            "dF/dw = F1'(t)/eps + (kl/mu)(F2 + F3 + F4 + ln|w/mu|) (eq 2.4 differentiated; NaN at w = 0 when kl > 0).")
        .def(
            "G", on_arrays<&KernelTable::G>("w"),
            py::arg("w"), "G(w) = -F1'(t)/eps - (kl/mu)(F2 + F3 + F4(w/mu)) = -dF/dw + (kl/mu) ln|w/mu| (section 4, continuous).")
        .def(
            "K2", on_arrays<&KernelTable::K2>("w"),
            py::arg("w"), "K2(w) = int_0^inf e^{-y} K1(w/eps + (mu/eps) y) dy, the viscous kernel (eq 2.3); needs kl > 0.")
        .def(
            "F1", on_arrays<&KernelTable::F1>("t"),
            py::arg("t"), "F1(t) = K1(t) + ln|t|, the elastic kernel's regular part (eq 2.2), any finite t = w/eps.")
        .def(
            "F2", on_arrays<&KernelTable::F2>("t"),
            py::arg("t"), "F2(t), the even part of the viscous kernel's regular part (eq 2.5), |t| <= w_max/eps; needs kl > 0.")
        .def(
            "F3", on_arrays<&KernelTable::F3>("t"),
            py::arg("t"), "F3(t), the odd part of the viscous kernel's regular part (eq 2.5), |t| <= w_max/eps; needs kl > 0.")
        .def_static(
            "F4", [](py::handle s) { return map_array(s, "s", [](double x) { return KernelTable::F4(x); }); },
            py::arg("s"), "F4(s) = e^s (gamma - Ein(s)) + (e^s - 1) ln|s| (eq 2.5, closed form), any finite s = w/mu.")
        .def(
            "all",
            [](const KernelTable& k, py::handle w) {
                auto in = real_array(w, "w");
                const std::vector<py::ssize_t> shape(in.shape(), in.shape() + in.ndim());
                const char* names[] = {"w", "F1", "F2", "F3", "F4", "K2", "F", "dFdw", "G"};
                std::vector<py::array_t<double>> outs;
                for (int c = 0; c < 9; ++c) outs.emplace_back(shape);
                std::vector<double*> dst;
                for (auto& o : outs) dst.push_back(o.mutable_data());
                const double* src = in.data();
                const std::size_t count = static_cast<std::size_t>(in.size());
                std::size_t i = 0;
                std::exception_ptr error;
                {
                    py::gil_scoped_release release;
                    try {
                        for (; i < count; ++i) {
                            const KernelValues v = k.all(src[i]);
                            const double vals[] = {v.w, v.F1, v.F2, v.F3, v.F4, v.K2, v.F, v.dFdw, v.G};
                            for (int c = 0; c < 9; ++c) dst[c][i] = vals[c];
                        }
                    } catch (...) {
                        error = std::current_exception();
                    }
                }
                if (error) {
                    try {
                        std::rethrow_exception(error);
                    } catch (const InvalidParameter& e) {
                        throw BindingInvalid(e.parameter(), e.what() + index_text(i, shape));
                    }
                }
                py::dict d;
                for (int c = 0; c < 9; ++c)
                    d[names[c]] = in.ndim() == 0 ? py::object(py::float_(dst[c][0])) : py::object(outs[c]);
                return d;
            },
            py::arg("w"),
            "Every kernel function at w (as the CLI's 'punchkit kernel'): a dict w, F1, F2, F3, F4, K2, F, dFdw, G\n"
            "(F1, F2, F3 at t = w/eps, F4 at s = w/mu; F2, F3, K2 are NaN when kl = 0).");

    // ---------------------------------------------------------------- parabolic punch
    py::class_<Series>(m, "Series", R"(A function on [-1, 1] as a Chebyshev series c_0/2 + sum c_m T_m(v) in the variable v = x
(basis "chebyshev") or v = c(x), x = sin(pi h(c)/2), h(c) = tanh(beta c)/tanh(beta) (basis "mapped_chebyshev",
the sine-mapped schemes' edge-clustered variable). Both solutions return Phi = p sqrt(1 - x^2) in it.)")
        .def_property_readonly("basis", [](const Series& f) {
            return std::string(f.basis == Series::Basis::chebyshev ? "chebyshev" : "mapped_chebyshev");
        })
        .def_property_readonly("beta", [](const Series& f) { return f.beta; })
        .def_property_readonly("coefficients", [](const Series& f) { return to_numpy(f.coefficients); })
        .def(
            "__call__", [](const Series& f, py::handle x) { return map_array(x, "x", [&f](double v) { return f(v); }); },
            py::arg("x"), "The series at x, |x| <= 1; arrays of any shape.");

    py::class_<Parabolic>(m, "ParabolicSolution", R"(The parabolic punch of section 4 (the orthogonal-polynomial method (4.10)-(4.14)).

In the paper's normalization (the table of section 5, not multiplied by 100):
  a     = a sqrt(Theta_f/(P R)) = 1/sqrt(P_hat)       contact half-width
  gamma = gamma sqrt(Theta_f R/P)                      rotation (solvability, eq 4.5)
  e     = e sqrt(Theta_f/(P R))                        eccentricity of the resultant (eq 4.8)
  g     = g0 sqrt(Theta_f R/P)                         indentation (eq 4.7; NaN if not computed)
  P_hat = P/(Theta_f a) at rho = R/a = 1 (eq 4.5)
  friction = gamma - e: the horizontal force T/P sqrt(Theta_f R/P), T = P (gamma - e/R) (docs/physics.md)
error_estimate: the largest relative change of a, gamma, e, g from n/2 or, above 1e-12, the lesser of it and 3 x the
change from 7n/8 (spectral variant; docs/method.md section 6), at least the rounding floor; resolved: the
estimate is <= 1e-6 (and a tolerance given was met); scheme: which discretization ran
("separable", "windowed", "sine-mapped", "paper", "elastic").)")
        .def_property_readonly("a", [](const Parabolic& r) { return r.s.a; })
        .def_property_readonly("gamma", [](const Parabolic& r) { return r.s.gamma; })
        .def_property_readonly("e", [](const Parabolic& r) { return r.s.e; })
        .def_property_readonly("g", [](const Parabolic& r) { return r.s.g; })
        .def_property_readonly("P_hat", [](const Parabolic& r) { return r.s.P_hat; })
        .def_property_readonly("friction", [](const Parabolic& r) { return r.s.friction(); })
        .def_property_readonly("rho_gamma", [](const Parabolic& r) { return r.s.rho_gamma; }, "rho gamma: the rotation at rho = R/a = 1")
        .def_property_readonly("e_over_a", [](const Parabolic& r) { return r.s.e_over_a; }, "e/a (independent of rho)")
        .def_property_readonly("rho_g0", [](const Parabolic& r) { return r.s.rho_g0; }, "rho g0: the indentation at rho = 1")
        .def_property_readonly("error_estimate", [](const Parabolic& r) { return r.s.error_estimate; })
        .def_property_readonly("n", [](const Parabolic& r) { return r.s.n; }, "the number of modes used")
        .def_property_readonly("scheme", [](const Parabolic& r) { return std::string(r.s.scheme); })
        .def_property_readonly("variant", [](const Parabolic& r) { return std::string(variant_name(r.s.variant)); })
        .def_property_readonly("kappa", [](const Parabolic& r) { return r.s.parameters.kappa; })
        .def_property_readonly("eps", [](const Parabolic& r) { return r.s.parameters.eps; })
        .def_property_readonly("mu", [](const Parabolic& r) { return r.s.parameters.mu; })
        .def_property_readonly("kl", [](const Parabolic& r) { return r.s.parameters.kl; })
        .def_property_readonly("resolved", &Parabolic::resolved,
                               "error_estimate <= 1e-6 and, with tol, error_estimate <= tol (the CLI's \"resolved\")")
        .def_property_readonly("tolerance_met", [](const Parabolic& r) { return r.tolerance_met; })
        .def("is_resolved", [](const Parabolic& r, double tol) { return r.s.resolved(tol); }, py::arg("tolerance") = resolved_threshold,
             "error_estimate <= tolerance (False when no estimate was computed)")
        .def_property_readonly("Phi_series", [](const Parabolic& r) { return r.s.Phi_series; },
                               "Phi(x) = p(x) sqrt(1 - x^2) as a punchkit.Series (Chebyshev in x or in the mapped variable)")
        .def(
            "pressure",
            [](const Parabolic& r, py::handle x) {
                return map_array(x, "x", [&r](double v) { return r.s.pressure(v); });
            },
            py::arg("x"), "p(x) = q(x) a/P, |x| <= 1 (phi = omega sqrt(1 - x^2), eq 4.9); arrays of any shape.")
        .def("__repr__", [](const Parabolic& r) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "<punchkit.ParabolicSolution a=%.12g gamma=%.12g e=%.12g n=%d scheme=%s resolved=%s>",
                          r.s.a, r.s.gamma, r.s.e, r.s.n, r.s.scheme, r.resolved() ? "True" : "False");
            return std::string(buf);
        });

    m.def("solve_parabolic", &solve_parabolic, py::kw_only(), py::arg("kappa") = 1.8, py::arg("eps") = 0.25,
          py::arg("mu") = 600.0, py::arg("kl") = 1000.0, py::arg("n") = 64, py::arg("tol") = py::none(),
          py::arg("max_n") = punchkit::largest_n, py::arg("variant") = "spectral", py::arg("nodes") = "auto",
          py::arg("error_estimate") = true, py::arg("indentation") = true, py::arg("spectrum") = py::none(),
          R"(The parabolic punch g(x) = g0 + gamma x - x^2/(2 rho) with smooth edges (section 4, eqs 4.5-4.14).

kappa, eps, mu, kl: the layer (see Kernel). n: modes phi_1..phi_n, 2 <= n <= 4096.
tol: double n from n until error_estimate <= tol (n <= max_n); the solution's n says which n was used.
variant: "spectral" (default; the w ln|w| part of the kernel exactly, geometric convergence) or "paper"
(eq 4.14 as written). nodes: "auto", "chebyshev" or "sine-mapped" (the edge-layer scheme for large kl/mu).
error_estimate: also solve with n/2 modes (and 7n/8, 3n/4 where that is not tight); indentation: compute g0 (eq 4.7).
Returns a ParabolicSolution. Runs with the GIL released (several Python threads may solve at once).
Raises ValueError (punchkit.InvalidParameter) naming an invalid argument, punchkit.NumericalFailure
(a RuntimeError) when the system cannot be solved.)");

    // ---------------------------------------------------------------- flat punch
    py::class_<Rectangular>(m, "RectangularSolution", R"(The rectangular (flat) punch of section 3 (Multhopp-Kalandiya collocation (3.7)).

  P_per_g  = P/(Theta_f a g) = int phi dxi / g (eq 4.6)
  e_over_a = eccentricity of the resultant / a
  sif_left, sif_right = Phi(-1), Phi(+1): the edge stress-intensity factors normalized by P/(Theta_f a)
  min_Phi  = min over [-1, 1] of the normalized Phi (< 0: the linear solution has tension, lift-off)
  error_estimate = max(error_P_per_g, error_e_over_a, error_Phi): the change from n/2, or above 1e-12 the lesser of it and 3 x the change from 7n/8
  pressure(x) = q(x) a/P (|x| < 1, singular at the edges), Phi(x) = p(x) sqrt(1 - x^2) (eq 3.1).)")
        .def_property_readonly("P_per_g", [](const Rectangular& r) { return r.s.P_per_g; })
        .def_property_readonly("e_over_a", [](const Rectangular& r) { return r.s.e_over_a; })
        .def_property_readonly("sif_left", [](const Rectangular& r) { return r.s.sif_left; })
        .def_property_readonly("sif_right", [](const Rectangular& r) { return r.s.sif_right; })
        .def_property_readonly("min_Phi", [](const Rectangular& r) { return r.s.min_Phi; })
        .def_property_readonly("error_estimate", [](const Rectangular& r) { return r.s.error_estimate; })
        .def_property_readonly("error_P_per_g", [](const Rectangular& r) { return r.s.error_P; })
        .def_property_readonly("error_e_over_a", [](const Rectangular& r) { return r.s.error_e; })
        .def_property_readonly("error_Phi", [](const Rectangular& r) { return r.s.error_Phi; })
        .def_property_readonly("condition_estimate", [](const Rectangular& r) { return r.s.condition_estimate; })
        .def_property_readonly("n", [](const Rectangular& r) { return r.s.n; })
        .def_property_readonly("scheme", [](const Rectangular& r) { return std::string(r.s.scheme); })
        .def_property_readonly("variant", [](const Rectangular& r) { return std::string(variant_name(r.s.variant)); })
        .def_property_readonly("contact", [](const Rectangular&) { return py::make_tuple(-1.0, 1.0); })
        .def_property_readonly("kappa", [](const Rectangular& r) { return r.s.parameters.kappa; })
        .def_property_readonly("eps", [](const Rectangular& r) { return r.s.parameters.eps; })
        .def_property_readonly("mu", [](const Rectangular& r) { return r.s.parameters.mu; })
        .def_property_readonly("kl", [](const Rectangular& r) { return r.s.parameters.kl; })
        .def_property_readonly("Phi_series", [](const Rectangular& r) { return r.s.Phi_series; },
                               "the normalized Phi(x) as a punchkit.Series (Chebyshev in x or in the mapped variable)")
        .def_property_readonly("resolved", &Rectangular::resolved,
                               "error_estimate <= 1e-6 and, with tol, max(error_P_per_g, error_e_over_a) <= tol")
        .def_property_readonly("tolerance_met", [](const Rectangular& r) { return r.tolerance_met; })
        .def("is_resolved", [](const Rectangular& r, double tol) { return r.s.resolved(tol); }, py::arg("tolerance") = resolved_threshold)
        .def(
            "pressure", [](const Rectangular& r, py::handle x) { return map_array(x, "x", [&r](double v) { return r.s.pressure(v); }); },
            py::arg("x"), "p(x) = q(x) a/P for |x| < 1 (eq 3.1; singular at the edges: |x| = 1 raises ValueError).")
        .def(
            "Phi", [](const Rectangular& r, py::handle x) { return map_array(x, "x", [&r](double v) { return r.s.Phi(v); }); },
            py::arg("x"), "Phi(x) = p(x) sqrt(1 - x^2), |x| <= 1 (eq 3.1).")
        .def("__repr__", [](const Rectangular& r) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "<punchkit.RectangularSolution P_per_g=%.12g e_over_a=%.12g n=%d scheme=%s resolved=%s>",
                          r.s.P_per_g, r.s.e_over_a, r.s.n, r.s.scheme, r.resolved() ? "True" : "False");
            return std::string(buf);
        });

    py::class_<Unilateral>(m, "UnilateralSolution", R"(The flat punch with partial separation (contact='unilateral').

The base [-1, 1] touches the layer only on contact = (c1, c2), where the pressure is >= 0; the
separation point is fixed by the boundedness condition Phi(end) = 0 (unilateral_flat_punch.hpp).
  P_per_g, e_over_a (about the base centre), sif_left / sif_right (0 at a separated end),
  min_Phi (of the zone's solution), error_estimate, full_contact, pressure(x), Phi(x) = p sqrt((x-c1)(c2-x)).)")
        .def_property_readonly("P_per_g", [](const Unilateral& r) { return r.u.P_per_g; })
        .def_property_readonly("e_over_a", [](const Unilateral& r) { return r.u.e_over_a; })
        .def_property_readonly("sif_left", &Unilateral::sif_left)
        .def_property_readonly("sif_right", &Unilateral::sif_right)
        .def_property_readonly("min_Phi", [](const Unilateral& r) { return r.u.zone.min_Phi; })
        .def_property_readonly("error_estimate", [](const Unilateral& r) { return r.u.error_estimate; })
        .def_property_readonly("contact", [](const Unilateral& r) { return py::make_tuple(r.u.c1, r.u.c2); })
        .def_property_readonly("full_contact", [](const Unilateral& r) { return r.u.full_contact; })
        .def_property_readonly("n", [](const Unilateral& r) { return r.n; })
        .def_property_readonly("kappa", [](const Unilateral& r) { return r.u.zone.parameters.kappa; })
        .def_property_readonly("eps", [](const Unilateral& r) { return r.u.zone.parameters.eps; })
        .def_property_readonly("mu", [](const Unilateral& r) { return r.u.zone.parameters.mu; })
        .def_property_readonly("kl", [](const Unilateral& r) { return r.u.zone.parameters.kl; })
        .def_property_readonly("resolved", &Unilateral::resolved)
        .def("is_resolved", [](const Unilateral& r, double tol) { return r.u.resolved(tol); }, py::arg("tolerance") = resolved_threshold)
        .def(
            "pressure", [](const Unilateral& r, py::handle x) { return map_array(x, "x", [&r](double v) { return r.u.pressure(v); }); },
            py::arg("x"), "q a/P on the base (0 off the contact zone; a corner in contact raises ValueError), x in [-1, 1].")
        .def(
            "Phi", [](const Unilateral& r, py::handle x) { return map_array(x, "x", [&r](double v) { return r.u.Phi(v); }); },
            py::arg("x"), "p(x) sqrt((x - c1)(c2 - x)), x in [-1, 1].")
        .def("__repr__", [](const Unilateral& r) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "<punchkit.UnilateralSolution P_per_g=%.12g contact=(%.12g, %.12g) resolved=%s>",
                          r.u.P_per_g, r.u.c1, r.u.c2, r.resolved() ? "True" : "False");
            return std::string(buf);
        });

    m.def("solve_rectangular", &solve_rectangular, py::kw_only(), py::arg("kappa") = 1.8, py::arg("eps") = 0.25,
          py::arg("mu") = 600.0, py::arg("kl") = 1000.0, py::arg("n") = 64, py::arg("tol") = py::none(),
          py::arg("max_n") = punchkit::largest_n, py::arg("variant") = "spectral", py::arg("nodes") = "auto",
          py::arg("contact") = "full", py::arg("error_estimate") = true, py::arg("spectrum") = py::none(),
          R"(The rectangular (flat, sharp-edged) punch of section 3: eq (2.4) with g constant, phi = Phi/sqrt(1 - x^2)
(eq 3.1), Multhopp-Kalandiya collocation (3.7) on the n zeros of T_n (or sine-mapped nodes for large kl/mu).

contact: "full" (the paper's linear solution; returns a RectangularSolution) or "unilateral" (the contact
zone [c1, c2] with p >= 0 is found; returns a UnilateralSolution; tol must be None).
tol: double n until max(error_P_per_g, error_e_over_a) <= tol (n <= max_n). Other arguments as
solve_parabolic. Runs with the GIL released. Raises ValueError (punchkit.InvalidParameter),
punchkit.NumericalFailure.)");

    // ---------------------------------------------------------------- physical case
    py::class_<Physical>(m, "PhysicalSolution", R"(An engineer's case in SI units (physical_case.hpp; the CLI's 'punchkit solve').

  a [m] contact half-width (parabolic: found from P), eps = h/a, mu = lambda V/a, kl, kappa = 3 - 4 nu
  gamma [rad], e [m], delta [m] indentation, P [N/m]
  T [N/m] horizontal force against the motion = P (gamma - e/R) (parabolic; 0 for the level flat punch)
  friction_coefficient = T/P, dissipation = T V [W/m], moment = P e [N m/m]
  error_estimate, n, tolerance_met, resolved, contact [m] (c1, c2), x [m] and q [Pa]: the pressure profile.)")
        .def_property_readonly("punch", [](const Physical& r) { return r.s.punch; })
        .def_property_readonly("V", [](const Physical& r) { return r.V; })
        .def_property_readonly("P", [](const Physical& r) { return r.s.P; })
        .def_property_readonly("a", [](const Physical& r) { return r.s.a; })
        .def_property_readonly("eps", [](const Physical& r) { return r.s.eps; })
        .def_property_readonly("mu", [](const Physical& r) { return r.s.mu; })
        .def_property_readonly("kl", [](const Physical& r) { return r.s.kl; })
        .def_property_readonly("kappa", [](const Physical& r) { return r.s.kappa; })
        .def_property_readonly("gamma", [](const Physical& r) { return r.s.gamma; })
        .def_property_readonly("e", [](const Physical& r) { return r.s.e; })
        .def_property_readonly("delta", [](const Physical& r) { return r.s.delta; })
        .def_property_readonly("T", [](const Physical& r) { return r.s.T; })
        .def_property_readonly("friction_coefficient", [](const Physical& r) { return r.s.friction_coefficient; })
        .def_property_readonly("dissipation", [](const Physical& r) { return r.s.dissipation; })
        .def_property_readonly("moment", [](const Physical& r) { return r.s.moment; })
        .def_property_readonly("error_estimate", [](const Physical& r) { return r.s.error_estimate; })
        .def_property_readonly("n", [](const Physical& r) { return r.s.n; })
        .def_property_readonly("tolerance_met", [](const Physical& r) { return r.s.tolerance_met; })
        .def_property_readonly("resolved", &Physical::resolved)
        .def_property_readonly("contact", [](const Physical& r) { return to_numpy(r.s.contact); })
        .def_property_readonly("x", [](const Physical& r) { return to_numpy(r.s.x); })
        .def_property_readonly("q", [](const Physical& r) { return to_numpy(r.s.q); })
        .def("__repr__", [](const Physical& r) {
            char buf[256];
            std::snprintf(buf, sizeof buf, "<punchkit.PhysicalSolution punch=%s a=%.12g T=%.12g n=%d resolved=%s>", r.s.punch.c_str(),
                          r.s.a, r.s.T, r.s.n, r.resolved() ? "True" : "False");
            return std::string(buf);
        });

    m.def("solve", &solve_physical, py::kw_only(), py::arg("punch") = "parabolic", py::arg("P") = 0.0, py::arg("R") = 0.0,
          py::arg("a") = 0.0, py::arg("delta") = 0.0, py::arg("h") = 0.0, py::arg("V") = 0.0, py::arg("lambda_") = 0.0,
          py::arg("beta") = 0.0, py::arg("kl") = py::none(), py::arg("G") = 0.0, py::arg("nu") = 0.3, py::arg("n") = 64,
          py::arg("variant") = "spectral", py::arg("tol") = py::none(), py::arg("max_n") = punchkit::largest_n, py::arg("nodes") = "auto",
          py::arg("contact") = "full", py::arg("x") = py::none(), py::arg("points") = 21,
          R"(An engineer's case in SI units (section 2): kappa = 3 - 4 nu, Theta_f = G/(1 - nu) (eq 1.4), eps = h/a,
mu = lambda V/a, kl = lambda/beta - 1 (the paper's k = (1/beta)(1 - beta/lambda)) unless kl is given.

punch="parabolic": P [N/m], R [m]; the contact half-width a solves a^2 P_hat(h/a, lambda V/a) = P R/Theta_f.
punch="rectangular": a [m] (half-width of the base), delta [m] (indentation); contact="unilateral" finds the
contact zone. h [m], V [m/s], lambda_ [s] (lambda is a Python keyword), beta [s], G [Pa], nu.
x: pressure samples at these x/a in [-1, 1] (default: `points` uniform ones). n, tol, max_n, variant, nodes
as solve_parabolic. Returns a PhysicalSolution; raises ValueError naming the input (P, h, V, ...) when a
derived eps or mu is out of range, punchkit.NumericalFailure when no root is found.)");

    // ---------------------------------------------------------------- sweep (the Python layer calls these)
    m.def("_sweep_grid", &sweep_grid, py::arg("kappa"), py::arg("eps"), py::arg("mu"), py::arg("kl"),
          "The sweep's cases in order (kappa x eps x mu x kl, kl fastest), validated: a dict of four 1-D arrays.");
    m.def("_sweep_cases", &sweep_cases, py::arg("punch"), py::arg("kappa"), py::arg("eps"), py::arg("mu"), py::arg("kl"),
          py::arg("outputs") = py::none(), py::arg("n") = 64, py::arg("variant") = "spectral", py::arg("nodes") = "auto",
          py::arg("estimate") = true, py::arg("threads") = py::none(),
          "Solves the listed cases (four 1-D arrays of one element per case) on C++ threads with the GIL released.");
    m.def("_sweep_check", [](const std::string& punch, const std::optional<std::vector<std::string>>& outputs, int n,
                             const std::string& variant, const std::string& nodes, bool estimate, std::optional<int> threads) {
              const SweepSpec s = sweep_spec(punch, outputs, n, variant, nodes, estimate);
              if (threads) require_in_range("threads", *threads, 1, 256);
              return s.want;
          },
          py::arg("punch"), py::arg("outputs") = py::none(), py::arg("n") = 64, py::arg("variant") = "spectral",
          py::arg("nodes") = "auto", py::arg("estimate") = true, py::arg("threads") = py::none(),
          "Validates the sweep's options; returns the output names.");
    m.attr("_parabolic_outputs") = parabolic_outputs;
    m.attr("_rectangular_outputs") = flat_outputs;

    // ---------------------------------------------------------------- benchmarks (scripts/python_bench.py)
    m.def("_cpp_seconds_per_parabolic_solve", &cpp_seconds_per_parabolic_solve, py::kw_only(), py::arg("kappa") = 1.8,
          py::arg("eps") = 0.25, py::arg("mu") = 600.0, py::arg("kl") = 1000.0, py::arg("n") = 64, py::arg("repeats") = 100);
    m.def("_cpp_seconds_per_kernel_F_point", &cpp_seconds_per_kernel_F_point, py::arg("kernel"), py::arg("count"),
          py::arg("repeats") = 1);
}
