/* rd_kernel.h - one evaluation pass of the ring-down model over a
 * stretch of samples: residual sum, gradient and Gauss-Newton matrix
 * (internal; not installed).  The model and the fit: fit_ringdown.c. */
#ifndef WHISKER_RD_KERNEL_H
#define WHISKER_RD_KERNEL_H

#include <stddef.h>

/* library-internal: not exported from the shared library */
#ifndef WHISKER_INTERNAL
#if defined(__GNUC__)
#define WHISKER_INTERNAL __attribute__((visibility("hidden")))
#else
#define WHISKER_INTERNAL
#endif
#endif

#define RD_ANCHOR 2048       /* recurrence re-anchoring interval, samples  */
#define RD_UNDERFLOW 600.0   /* sigma tau beyond which e^(-sigma tau) = 0  */
#define RD_UNIFORM_TOL 1e-6  /* uniform: |t_k - t_0 - k dt| <= 1e-6 dt    */

/* Parameter layout: osc [a, b, sigma, w, c, (d)], exp [A, sigma, c, (d)]. */
enum { PA = 0, PB = 1, PS = 2, PW = 3, PC = 4, PD = 5 };
enum { EA = 0, ES = 1, EC = 2, ED = 3 };

/* Samples i0, i0 + q, ... < i1 of (t, y), clip[i] != 0 excluded (clip
 * NULL: none), tau = t - t0.  uniform: t[i0 + k] = t0 + k dt (to
 * RD_UNIFORM_TOL), so that tau = k q dt is used. */
typedef struct {
	const double *t, *y;
	const unsigned char *clip;
	size_t i0, i1, q;
	double t0, dt;
	int uniform;
	int expo;                  /* exponential model                  */
	int drift;                 /* drift term d tau                   */
	int np;                    /* number of parameters               */
} rd_span;

/* The mean step of t[i0..i1) (i1 > i0 + 1): from its ends. */
static inline double whisker_rd_grid_step_(const double *t, size_t i0, size_t i1)
{
	return (t[i1 - 1] - t[i0]) / (double)(i1 - i0 - 1);
}

/* Is t[i0..i1) a uniform grid?  *dt: its mean step.  1 or 0. */
WHISKER_INTERNAL int whisker_rd_uniform_grid_(const double *t, size_t i0, size_t i1, double *dt);

/* Is t[i0..i1) uniform with a margin that makes every stretch of it
 * uniform (whisker_rd_uniform_grid_ says 1 for each, without looking)?
 * Its samples within tol/8 of the straight line through its ends (tol =
 * RD_UNIFORM_TOL steps), and the rounding of t0 + k dt within as much.
 * A stretch's line through its own ends then lies within tol/8 of the
 * whole's, so its samples, rounding included, within 5/8 tol of their
 * own line: uniform.  1 or 0. */
WHISKER_INTERNAL int whisker_rd_uniform_margin_(const double *t, size_t i0, size_t i1);

/* F = 1/2 sum r^2, r = y - m, at parameters p.  g = dF/dp (may be NULL),
 * H = J^T J (may be NULL; full symmetric on return).  Uniform spans use
 * the recurrence, others exp/cos/sin per sample.  Returns HUGE_VAL on
 * overflow. */
WHISKER_INTERNAL double whisker_rd_pass_(const rd_span *S, const double *p, double *g, double *H);

/* The same pass, always per sample with exp/cos/sin and tau = t - t0
 * (the reference the recurrence is tested against). */
WHISKER_INTERNAL double whisker_rd_pass_direct_(const rd_span *S, const double *p, double *g,
                                                double *H);

#endif
