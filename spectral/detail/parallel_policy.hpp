#pragma once
// Private: from which size each kind of OpenMP loop runs on more than one thread (issue 18, item 1).
// Below these sizes the loops run on the calling thread alone (`if` clauses), so small solves start no
// parallel region: no wake-ups, no barrier waits, no idle workers spinning or competing with other
// processes. Measured with bench/bench_parallel (BM_*Loop/N/T, T = 0 the default 2 threads, T = 1 one
// thread; min of 5 interleaved repetitions, OMP_WAIT_POLICY=passive), 2-core VM shared with two other
// builds (load average 5.9-6.3), microseconds, default / one thread:
//   lookup loop (flat_punch_matrix)       N = 64: 711/306, 128: 1272/813, 256: 10079/4122, 512: 28166/12513, 1024: 63599/57348
//   element loop (log_operator_matrix)    N = 128: 71/109, 256: 10707/185, 1024: 2071/2123, 2048: 10612/7051
//   fine-grid rows (eps = 0.05)           N = 64: 15093/4320, 256: 26760/15200, 512: 87903/62325
//   coefficient matrix (G_mn, q ~ 1.25N)  N = 128: 5784/2278, 256: 39155/7639, 1024: 143264/105845
//   sine-mapped assembly (kl/mu = 1e4)    N = 128: 18616/1651, 256: 8804/4347, 1024: 79473/60762
// Under that load two threads lost at every size: a parallel region waits at its barrier for a worker
// the scheduler has not run yet. On a machine with a free core they win once a region holds a few ms
// of work (README "Performance"); the thresholds keep the loops of a solve at N <= 256 on one thread
// (the target: at N <= 256 the default never slower than one thread, with and without load) but for the
// work-sized regions below (tens of ms each, round 9), and parallelize the large systems, where a region's work
// (>= 10 ms) dwarfs a wake-up.
namespace punchkit::detail {

// n^2 (or n x rows) kernel-table lookups: collocation matrices, sine-mapped matrices, G_mn samples (q).
inline constexpr int parallel_min_lookup_n = 512;
// n^2 entries of a few flops each: the log-operator matrix, the G_mn transpose (q).
inline constexpr int parallel_min_element_n = 1024;
// Fine-grid rows (M lookups and two FFTs per row) and the G_mn FFT batches (q).
inline constexpr int parallel_min_row_n = 512;
// Loops sized by their work rather than n: rows that each sample the kernel at hundreds to thousands of fine points
// (the sine-mapped windowed rows: 383 rows x 4800 samples at N = 256, mu = 0.03; x 16384 at kl/mu = 1e5) and their
// products. From parallel_min_samples samples (~30 ms of one thread) or parallel_min_multiply_adds in a region, two
// threads: a region that long outweighs a wake-up and a descheduled worker's wait at the barrier (a time slice, a few
// ms, under load). Measured (bench_parallel BM_SolveHardThreads/C/T, min of 5 interleaved, ms, T = 1 / default): idle
// 109 / 75, 318 / 188, 138 / 89; beside one busy process 109 / 89, 318 / 255, 137 / 107; beside two 157 / 119, 514 / 340,
// 201 / 147. parallel_min_multiply_adds was 1e9 until round 18: the N = 256 derivative rows' product at mu = 0.01
// (319 rows x 16384 x 128 folded, 6.7e8, ~20 ms of one thread in a profile) ran alone; at 3e8 a cold `parabolic --tol
// 1e-12` at eps = 10, mu = 0.01, kl = 1e3 takes 0.44 s against 0.46 (best of three, interleaved, load ~1).
inline constexpr double parallel_min_samples = 1048576.0, parallel_min_multiply_adds = 3e8;
// Parameter-free sine-map builds (Legendre moments, extended-precision corrections; O(n^2)-O(n^3),
// built once per (n, beta) and cached): 30 ms at n = 128 already, far above a wake-up.
inline constexpr int parallel_min_build_n = 128;

}  // namespace punchkit::detail
