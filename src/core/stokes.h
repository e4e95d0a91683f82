/* Stokes flow in the supernatant, one Fourier mode k > 0 at a time, in closed form.
 *
 * Because Pi = H^2/k_f = 2.5e8, the supernatant is Stokes flow driven by the interface
 * velocity V(z = 1) = q(z = 1) (both components: the tangential part is the
 * diffusio-osmotic slip), with no slip at the lid z = 1 + alpha, and its traction on the gel
 * is negligible (model.md). Per mode, the stream function psi (V_x = dpsi/ds, V_z = -dpsi/dx,
 * s = z - 1) solves (d^2/ds^2 - k^2)^2 psi = 0:
 *     psi = (A + B s) e^{-k s} + (C + D (s - alpha)) e^{k (s - alpha)},
 * written with decaying exponentials only, so that k alpha ~ 250 cannot overflow.
 * Phase convention of gel2d: V_x = i Vt and psi = i Pt, so Vt = Pt' and V_z = k Pt are real
 * relations, applied separately to the real and imaginary parts of a mode. */
#ifndef STOKES_H
#define STOKES_H

typedef struct {
    double k, alpha;
    double A, B, C, D;
} stokes_mode;

/* Coefficients for interface velocities vt0 (V_x = i vt0) and vz0 at s = 0; V = 0 at s = alpha. */
void stokes_mode_solve(stokes_mode *sm, double k, double alpha, double vt0, double vz0);
/* Vt and V_z at height s above the interface. */
void stokes_mode_eval(const stokes_mode *sm, double s, double *vt, double *vz);

#endif
