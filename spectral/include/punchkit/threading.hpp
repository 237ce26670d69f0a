#pragma once
/// \file threading.hpp
/// How punchkit shares process-wide state with a host program. Public API.
///
/// FFTW's planner is not thread-safe (plan execution is): punchkit makes and destroys every plan under
/// one lock. A host program that also plans with FFTW from other threads must use the same lock; it can
/// hand punchkit its own (as FINUFFT's fftw_lock_fun): set it before the first punchkit call, from one
/// thread. By default punchkit uses a private mutex.
///
/// GSL: punchkit calls GSL's *_e functions with GSL's error handler bypassed on the calling thread only
/// (a thread-local flag and a forwarding handler installed at the first call); errors elsewhere in the
/// process still reach the handler the host installed, or GSL's default (print and abort).
namespace punchkit {

/// lock(data) / unlock(data) around every FFTW planner call; pass nullptr, nullptr to restore the
/// default lock.
void set_fftw_planner_lock(void (*lock)(void*), void (*unlock)(void*), void* data);

}  // namespace punchkit
