/* columns.c - the output columns of every result struct, as tables
 * {name, unit, help, kind, offset}: one table drives a program's header,
 * its row writer, JSON keys, the OUTPUT list of --help and the man-page
 * check (libwhisker(3), "Output column tables"). */
#include "whisker.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

static const void *at(const void *rec, size_t off)
{
	return (const char *)rec + off;
}

static int valid(const whisker_column *c, const void *rec)
{
	return !c->when || *(const int *)at(rec, c->when - 1);
}

double whisker_column_value(const whisker_column *c, const void *rec)
{
	if (!valid(c, rec))
		return NAN;
	switch (c->kind) {
	case WHISKER_COL_NUM:
		return *(const double *)at(rec, c->offset);
	case WHISKER_COL_COUNT:
		return (double)*(const size_t *)at(rec, c->offset);
	case WHISKER_COL_INT:
		return (double)*(const int *)at(rec, c->offset);
	default:
		return NAN;
	}
}

void whisker_writer_column(whisker_writer *w, const whisker_column *c,
                           const void *rec)
{
	char codes[256];

	if (!valid(c, rec)) {
		whisker_writer_null(w);
		return;
	}
	switch (c->kind) {
	case WHISKER_COL_TEXT:
		whisker_writer_str(w, (const char *)at(rec, c->offset));
		return;
	case WHISKER_COL_STRP: {
		const char *s = *(const char *const *)at(rec, c->offset);
		whisker_writer_str(w, s ? s : "");
		return;
	}
	case WHISKER_COL_ENUM:
		whisker_writer_str(w, c->names[*(const int *)at(rec, c->offset)]);
		return;
	case WHISKER_COL_WARN:
		whisker_warnings_codes((const whisker_warnings *)at(rec, c->offset), codes, sizeof codes);
		whisker_writer_str(w, codes);
		return;
	default:
		whisker_writer_num(w, whisker_column_value(c, rec));
	}
}

void whisker_column_header(const whisker_column *c, int units, char *buf,
                           size_t size)
{
	if (units && c->unit && strcmp(c->unit, "1"))
		snprintf(buf, size, "%s[%s]", c->name, c->unit);
	else
		snprintf(buf, size, "%s", c->name);
}

#define TABLE(fn, tab) \
	const whisker_column *fn(size_t *n) \
	{ \
		*n = sizeof tab / sizeof tab[0]; \
		return tab; \
	}
#define NUM WHISKER_COLUMN_NUM
#define NUM_IF WHISKER_COLUMN_NUM_IF

/* ------------------------------------------------------------------ */
/* Ring-down fit                                                       */

static const char *const rd_models[] = { "oscillating", "exponential" };
#define R(name, unit, help, field) NUM(name, unit, help, whisker_rd_fit, field)
static const whisker_column rd_cols[] = {
	{ "model", NULL, "oscillating, or exponential (no oscillation in the record)",
	  WHISKER_COL_ENUM, offsetof(whisker_rd_fit, model), 0, rd_models },
	R("sigma", "1/s", "decay rate", sigma),
	R("u_sigma", "1/s", "standard uncertainty of sigma", u_sigma),
	R("fd", "Hz", "damped (ring-down) frequency", fd),
	R("u_fd", "Hz", "standard uncertainty of fd", u_fd),
	R("fn", "Hz", "undamped natural frequency sqrt(fd^2 + (sigma/2 pi)^2)", fn),
	R("u_fn", "Hz", "standard uncertainty of fn", u_fn),
	R("zeta", "1", "damping ratio sigma/wn", zeta),
	R("u_zeta", "1", "standard uncertainty of zeta", u_zeta),
	R("Q", "1", "quality factor 1/(2 zeta)", Q),
	R("u_Q", "1", "standard uncertainty of Q", u_Q),
	R("logdec", "1", "logarithmic decrement 2 pi sigma/wd", logdec),
	R("u_logdec", "1", "standard uncertainty of logdec", u_logdec),
	R("ts", "s", "settling time by eq 8, 4/sigma", ts),
	R("u_ts", "s", "standard uncertainty of ts", u_ts),
	R("ts_eps", "s", "settling time to the settling fraction of the envelope", ts_eps),
	R("cycles", "1", "cycles above the noise (3 x residual rms)", cycles),
	{ "peaks", "1", "extrema above the noise", WHISKER_COL_INT, offsetof(whisker_rd_fit, peaks), 0, NULL },
	R("rms", NULL, "residual RMS, in the signal's unit", rms),
	R("r2", "1", "coefficient of determination", r2),
	R("t_release", "s", "detected release: the first free sample after the last contact (empty with --from)", t_release),
	R("t_from", "s", "start of the fitted window (the free decay)", t0),
	R("t_to", "s", "end of the fitted window", t1),
	{ "samples", "1", "samples fitted", WHISKER_COL_COUNT, offsetof(whisker_rd_fit, n_used), 0, NULL },
	{ "clipped", "1", "samples excluded as clipped", WHISKER_COL_COUNT, offsetof(whisker_rd_fit, n_clipped), 0, NULL },
	R("J", "kg m2", "inertia used for B and K_dyn", J),
	R("B", "N m s/rad", "total damping 2 J sigma", B),
	R("u_B", "N m s/rad", "standard uncertainty of B", u_B),
	R("b1", "N m s/rad", "membrane damping B - b2 l^2", b1),
	R("u_b1", "N m s/rad", "standard uncertainty of b1", u_b1),
	R("K_dyn", "N m/rad", "dynamic stiffness J (wd^2 + sigma^2)", K_dyn),
	R("u_K_dyn", "N m/rad", "standard uncertainty of K_dyn", u_K_dyn),
	R("J_eff", "kg m2", "effective inertia K/(wd^2 + sigma^2), with a stiffness", J_eff),
	R("u_J_eff", "kg m2", "standard uncertainty of J_eff", u_J_eff),
	{ "warnings", NULL, "warning codes W01..W16, \":severe\" where it applies",
	  WHISKER_COL_WARN, offsetof(whisker_rd_fit, warn), 0, NULL },
};
#undef R
TABLE(whisker_rd_columns, rd_cols)

/* ------------------------------------------------------------------ */
/* Scale fit                                                           */

#define S(name, unit, help, field) NUM(name, unit, help, whisker_scale_fit, field)
#define SB(name, unit, help, field) NUM_IF(name, unit, help, whisker_scale_fit, field, has_branches)
static const whisker_column scale_cols[] = {
	S("K", "N m/rad", "stiffness: slope of torque against angle", K),
	S("u_K", "N m/rad", "standard uncertainty of K", u_K),
	S("k1", "N m/rad", "membrane stiffness K - k2 l^2", k1),
	S("u_k1", "N m/rad", "standard uncertainty of k1", u_k1),
	S("T0", "N m", "torque intercept", T0),
	S("u_T0", "N m", "standard uncertainty of T0", u_T0),
	S("t_T0", "1", "t statistic of the intercept", t_T0),
	S("r2", "1", "coefficient of determination", r2),
	SB("K_load", "N m/rad", "stiffness of the loading branch", K_load),
	SB("u_K_load", "N m/rad", "standard uncertainty of K_load", u_K_load),
	SB("K_unload", "N m/rad", "stiffness of the unloading branch", K_unload),
	SB("u_K_unload", "N m/rad", "standard uncertainty of K_unload", u_K_unload),
	S("hysteresis", "%", "loading/unloading hysteresis, % of full scale", hyst_pct),
	S("linearity", "%", "largest residual, % of full scale", lin_pct),
	S("angle_min", "rad", "smallest angle of the log", angle_min),
	S("angle_max", "rad", "largest angle of the log", angle_max),
	S("n", "1", "boundary constant implied by k1 and the modulus (eq 5)", n),
	S("u_n", "1", "standard uncertainty of n", u_n),
	{ "warnings", NULL, "warning codes W01..W16, \":severe\" where it applies",
	  WHISKER_COL_WARN, offsetof(whisker_scale_fit, warn), 0, NULL },
};
#undef S
#undef SB
TABLE(whisker_scale_columns, scale_cols)

/* ------------------------------------------------------------------ */
/* Module fit (scale + ring-down)                                      */

#define M(name, unit, help, field) NUM(name, unit, help, whisker_module_fit, field)
static const whisker_column module_cols[] = {
	M("K", "N m/rad", "static stiffness from the scale log", K),
	M("u_K", "N m/rad", "standard uncertainty of K", u_K),
	M("k1", "N m/rad", "membrane stiffness K - k2 l^2", k1),
	M("u_k1", "N m/rad", "standard uncertainty of k1", u_k1),
	M("sigma", "1/s", "decay rate of the ring-down", sigma),
	M("u_sigma", "1/s", "standard uncertainty of sigma", u_sigma),
	M("fd", "Hz", "damped frequency of the ring-down", fd),
	M("u_fd", "Hz", "standard uncertainty of fd", u_fd),
	M("zeta", "1", "damping ratio", zeta),
	M("u_zeta", "1", "standard uncertainty of zeta", u_zeta),
	M("J_eff", "kg m2", "effective inertia K/(wd^2 + sigma^2)", J_eff),
	M("u_J_eff", "kg m2", "standard uncertainty of J_eff", u_J_eff),
	M("B", "N m s/rad", "total damping 2 J_eff sigma", B),
	M("u_B", "N m s/rad", "standard uncertainty of B", u_B),
	M("b1", "N m s/rad", "membrane damping B - b2 l^2", b1),
	M("u_b1", "N m s/rad", "standard uncertainty of b1", u_b1),
	M("J", "kg m2", "inertia from the geometry", J_geom),
	M("J_ratio", "1", "J_eff/J", ratio),
	M("u_J_ratio", "1", "standard uncertainty of J_ratio", u_ratio),
	M("K_dyn", "N m/rad", "dynamic stiffness J (wd^2 + sigma^2)", K_dyn),
	M("u_K_dyn", "N m/rad", "standard uncertainty of K_dyn", u_K_dyn),
	M("z_K", "1", "(K_dyn - K)/combined uncertainty", z_K),
	M("fr", "Hz", "amplitude-peak frequency predicted with K, B, J_eff", fr),
	M("n", "1", "boundary constant implied by k1 and the modulus (eq 5)", n),
	M("u_n", "1", "standard uncertainty of n", u_n),
	{ "warnings", NULL, "warning codes W01..W16, \":severe\" where it applies",
	  WHISKER_COL_WARN, offsetof(whisker_module_fit, warn), 0, NULL },
};
#undef M
TABLE(whisker_module_columns, module_cols)
