#pragma once
// Phase handling. Time is double [s] on the CPU; the phase omega t [rad] is
// reduced modulo 2 pi in double before it is narrowed to float, so float
// shaders see a small, exact-to-1e-7 angle even at t = 1e7 s.

namespace snell::water {

// omega t reduced to [-pi, pi) [rad]. The product's rounding error is
// recovered with fma and 2 pi is split in two doubles (Cody-Waite), so the
// result is accurate to ~1e-15 rad absolute for |omega t| up to ~1e12.
double reduce_phase(double omega, double t);

// reduce_phase narrowed to float [rad].
float phase_f32(double omega, double t);

// Loop quantisation: omega_q = floor(omega / omega0) omega0 with
// omega0 = 2 pi / period, so every component has an integer number of cycles
// in `period` [s] and the field repeats exactly. period <= 0: omega unchanged.
// Components with omega < omega0 become 0 (standing, frozen).
double quantise_omega(double omega, double period);

// t mod period in [0, period) [s] (period <= 0: t unchanged). For a grid built
// with loop_period_s = T the field at t equals the field at wrap_time(t, T), so
// a GPU can take float(wrap_time(t, T)) and still get phases accurate to
// ~omega T 6e-8 rad instead of ~omega t 6e-8.
double wrap_time(double t, double period);

} // namespace snell::water
