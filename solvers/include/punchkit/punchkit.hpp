#pragma once
/// \file punchkit.hpp
/// punchkit's public API in one include: rigid punches moving at constant speed over a viscoelastic layer,
/// after "The uniform motion of rectangular and parabolic punches in a viscoelastic layer" (the paper).
///
/// The data flow: LayerParameters (section 2) -> KernelTable (eq 2.4; the GSL ReferenceKernel checks it)
/// -> solve_flat_punch / solve_unilateral_flat_punch (section 3) or solve_parabolic_punch (section 4)
/// -> a solution with its error estimate and resolved(); solve_physical_case maps SI units onto them.
/// Errors: InvalidParameter (names the parameter, its value and the allowed range), NumericalFailure.
/// Thread safety: every function may be called from several threads at once; objects are immutable
/// after construction; caches are locked. Process-wide state shared with a host: threading.hpp.
///
/// Building blocks (Chebyshev and mapped bases, assembly of the matrices) are documented in the source
/// tree (spectral/bases, spectral/assembly); they are not installed and may change between versions.
#include "punchkit/errors.hpp"
#include "punchkit/flat_punch.hpp"
#include "punchkit/kernel.hpp"
#include "punchkit/layer_symbol.hpp"
#include "punchkit/memory.hpp"
#include "punchkit/parabolic_punch.hpp"
#include "punchkit/parameters.hpp"
#include "punchkit/physical_case.hpp"
#include "punchkit/reference_kernel.hpp"
#include "punchkit/schemes.hpp"
#include "punchkit/series.hpp"
#include "punchkit/supported_range.hpp"
#include "punchkit/threading.hpp"
#include "punchkit/unilateral_flat_punch.hpp"
#include "punchkit/version.hpp"
