/* warnings.c - the validity checks of whisker(7), WARNINGS (with "Warnings of
 * the paper's modules"): each warning's condition and text, written once.  The
 * thresholds are named in warnings_internal.h. */
#include "whisker.h"
#include "warnings_internal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define below whisker_below_
#define above whisker_above_

void whisker_warn_zeta_(whisker_warnings *w, double zeta, double ts)
{
	if (!below(zeta, WHISKER_W03_OVERDAMPED))
		whisker_warn(w, WHISKER_W03, 0, "zeta = %.4g >= 1: overdamped, no resonance peak and no ring-down frequency; eq 8 and the log decrement do not apply", zeta);
	else if (!below(zeta, WHISKER_W03_NO_PEAK))
		whisker_warn(w, WHISKER_W03, 0, "zeta = %.4g >= 1/sqrt(2): no resonance peak (fr undefined); use fn and fd", zeta);
	else if (zeta == 0)
		whisker_warn(w, WHISKER_W03, 0, "zeta = 0: undamped, the free response never settles");
	else if (below(zeta, WHISKER_W03_LIGHT))
		whisker_warn(w, WHISKER_W03, 0, "zeta = %.3g < 1e-3: settling takes very long (ts = %.4g s)", zeta, ts);
}

void whisker_warn_n_(whisker_warnings *w, const char *what, double n)
{
	if (isfinite(n) && (below(n, WHISKER_W07_N_LO) || above(n, WHISKER_W07_N_HI)))
		whisker_warn(w, WHISKER_W07, 0, "%s = %.4g outside [0.1, 10]: check units (Table I has a 10^3 ambiguity)", what, n);
}

void whisker_warn_kv_(whisker_warnings *w, double b1, double k1, double tau)
{
	double r = b1 / k1, dev = (r - tau) / tau;

	if (above(fabs(dev), WHISKER_KV_TOL))
		whisker_warn(w, WHISKER_W08, 0, "b1/k1 = %.4g s differs from mu1/E1 = %.4g s by %+.0f %%: inconsistent data or transposed values", r, tau, 100 * dev);
}

void whisker_warn_kv_rows_(whisker_warnings *w, size_t nkv, size_t m,
                           const char *rows, int truncated)
{
	whisker_warn(w, WHISKER_W08, 0,
	             "b1/k1 differs from mu1/E1 by more than %.0f %% in %zu of %zu rows (data inconsistency or transposition): row%s %s%s",
	             100 * WHISKER_KV_TOL, nkv, m, nkv > 1 ? "s" : "", rows, truncated ? ", ..." : "");
}

void whisker_warn_stiffness_(whisker_warnings *w, double K, double K_dyn,
                             double z, double ratio)
{
	whisker_warn(w, WHISKER_W10, 0,
	             "static K = %.4g and dynamic K_dyn = J_geom wn^2 = %.4g N m/rad disagree by %.3g standard uncertainties (J_eff/J_geom = %.3g)",
	             K, K_dyn, z, ratio);
}

void whisker_warn_branch_(whisker_warnings *w, double zeta, const char *sym)
{
	whisker_warn(w, WHISKER_W03, 0, "zeta = %.4g: the design lies on the non-monotone branch of %s (the high root, past the turning point; zeta >= 1/2 for f_r), where %s moves against the solved parameter", zeta, sym, sym);
}

void whisker_warn_no_root_(whisker_warnings *w, const char *why)
{
	whisker_warn(w, WHISKER_W13, 0, "%s", why);
}

/* W06: the reduced velocity U/(f d) in a lock-in band, for fn, then f_b1 */
static void viv(whisker_warnings *w, double u, double d, double fn, double fb)
{
	double fs[2] = { fn, fb };
	const char *nm[2] = { "fn", "f_b1" };

	for (int i = 0; i < 2; i++) {
		double ur = u / (fs[i] * d);
		if (!below(ur, WHISKER_W06_IL_HI) && !above(ur, WHISKER_W06_CF_HI)) {
			whisker_warn(w, WHISKER_W06, 0, "U_r = U/(%s d) = %.3g in the cross-flow lock-in band 4-12 (%s = %.4g Hz)", nm[i], ur, nm[i], fs[i]);
			return;
		}
		if (!below(ur, WHISKER_W06_IL_LO) && !above(ur, WHISKER_W06_IL_HI)) {
			whisker_warn(w, WHISKER_W06, 0, "U_r = U/(%s d) = %.3g in the in-line lock-in band 1.5-4 (%s = %.4g Hz)", nm[i], ur, nm[i], fs[i]);
			return;
		}
	}
}

void whisker_warn_prediction_(const whisker_design *dsg, whisker_prediction *p)
{
	const whisker_geometry *g = &dsg->geom;
	const whisker_fluid *fl = &dsg->fluid;
	whisker_warnings *w = &p->warn;
	double fb = p->f_bend, tmax = dsg->sens.theta_max;

	if (below(p->kstar, WHISKER_W01_KSTAR)) {
		int severe = !above(p->kstar, WHISKER_W01_KSTAR_SEVERE);
		whisker_warn(w, WHISKER_W01, severe,
		             "k* = %.3g %s: rigid-shaft assumption %s (c_w = %g, n = %.4g)",
		             p->kstar, severe ? "<= 1" : "< 10",
		             severe ? "invalid" : "doubtful", dsg->c_w, p->n);
	}
	if (above(p->fn, WHISKER_W02_FRACTION * fb))
		whisker_warn(w, WHISKER_W02, !below(p->fn, fb),
		             "fn = %.4g Hz %s: the lumped mode is not separated from shaft bending (f_b1 = %.4g Hz, clamped-free bound)",
		             p->fn, below(p->fn, fb) ? "> f_b1/3" : ">= f_b1", fb);
	whisker_warn_zeta_(w, p->zeta, p->ts);
	{
		/* W04 on every predicted angle: the DC deflection, the AC
		 * amplitude, and with both their sum, the peak */
		char ctx[96];
		int dc = isfinite(p->theta_dc), ac = isfinite(p->theta_ac);
		if (dc && ac) {
			snprintf(ctx, sizeof ctx, "at U = %g m/s with F0 = %g N at %g Hz", dsg->U, dsg->F0, dsg->freq);
			whisker_warn_angle(w, "peak |theta_dc| + theta_ac", fabs(p->theta_dc) + fabs(p->theta_ac), ctx, tmax);
		} else if (dc) {
			snprintf(ctx, sizeof ctx, "at U = %g m/s", dsg->U);
			whisker_warn_angle(w, "theta", p->theta_dc, ctx, tmax);
		} else if (ac) {
			snprintf(ctx, sizeof ctx, "(F0 = %g N at %g Hz)", dsg->F0, dsg->freq);
			whisker_warn_angle(w, "theta_ac", p->theta_ac, ctx, tmax);
		}
	}
	if (isfinite(dsg->U)) {
		double u = fabs(dsg->U), re = u * g->d / fl->nu;
		if (below(u, dsg->U_lo) || above(u, dsg->U_hi))
			whisker_warn(w, WHISKER_W05, 0, "U = %g m/s outside the operating range %g-%g m/s: extrapolation", dsg->U, dsg->U_lo, dsg->U_hi);
		else if (re <= WHISKER_W05_RE_LO || re >= WHISKER_W05_RE_HI)
			whisker_warn(w, WHISKER_W05, 0, "Re = %.4g outside the cd-model range 1-2e5", re);
		/* eq 13: reduced velocity bands, for fn and for f_b1 */
		viv(w, u, g->d, p->fn, fb);
	}
	whisker_warn_n_(w, "implied n", p->n);
	if (isfinite(p->tau) && p->tau > 0 && p->k1 > 0)
		whisker_warn_kv_(w, p->b1, p->k1, p->tau);
	{
		double kl2 = dsg->sens.k2 * g->ell * g->ell;
		if (above(kl2, WHISKER_W09_FRACTION * p->k1))
			whisker_warn(w, WHISKER_W09, 0, "k2 l^2 = %.4g N m/rad > 0.1 k1: sensor stiffness not negligible (eqs 6, 7 neglect it)", kl2);
	}
	{
		double fa = isfinite(dsg->freq) ? dsg->freq : (p->has_fr ? p->fr : p->fn);
		if (above(fa, WHISKER_W11_FRACTION * fb))
			whisker_warn(w, WHISKER_W11, 0, "%s = %.4g Hz > 0.3 f_b1: higher shaft modes, AC predictions invalid above %.3g Hz",
			             isfinite(dsg->freq) ? "forcing" : (p->has_fr ? "fr" : "fn"), fa, WHISKER_W11_FRACTION * fb);
	}
	if (!isfinite(dsg->J) && dsg->src[WHISKER_P_WHISKER_DIAMETER] < WHISKER_SRC_USER)
		whisker_warn(w, WHISKER_W12, 0, "J = %.4g kg m^2 from the default shaft geometry (d = %.4g mm): B, K_dyn and every frequency are only as good as J",
		             p->J, 1e3 * g->d);
	if (above(p->B_f, WHISKER_W14_FRACTION * p->B)) {
		double u = isfinite(dsg->U) ? fabs(dsg->U) : dsg->U_lo;
		if (p->B > 0)
			whisker_warn(w, WHISKER_W14, 0, "hydrodynamic damping B_f = %.3g N m s/rad is %.3g B at U = %g m/s: the resonance is overstated",
			             p->B_f, p->B_f / p->B, u);
		else
			whisker_warn(w, WHISKER_W14, 0, "hydrodynamic damping B_f = %.3g N m s/rad at U = %g m/s against no structural damping (B = 0): the resonance is overstated",
			             p->B_f, u);
	}
	if (above(fabs(p->self_weight), WHISKER_W15_FRACTION * tmax))
		whisker_warn(w, WHISKER_W15, 0, "self-weight offset %.3g rad > %.3g rad (%.0f %% of max-angle %.3g rad): orientation matters",
		             p->self_weight, WHISKER_W15_FRACTION * tmax, 100 * WHISKER_W15_FRACTION, tmax);
}

/* ------------------------------------------------------------------ */
/* W04 for any angle; W16: values outside their plausible range         */

void whisker_warn_angle(whisker_warnings *w, const char *name, double theta,
                        const char *context, double theta_max)
{
	double th = fabs(theta);
	const char *sp = context && *context ? " " : "";

	if (isnan(th))
		return;
	if (above(th, theta_max))
		whisker_warn(w, WHISKER_W04, 1, "%s = %.4g rad%s%s exceeds max-angle %.4g rad (saturation)",
		             name, th, sp, sp[0] ? context : "", theta_max);
	else if (above(th, WHISKER_W04_LINEAR))
		whisker_warn(w, WHISKER_W04, 0, "%s = %.4g rad%s%s beyond the tested linear range 0.27 rad (geometric error ~theta^2 = %.2g %%, whisker(7) W04)",
		             name, th, sp, sp[0] ? context : "", 100 * th * th);
}

void whisker_warn_calib_outside(whisker_warnings *w, const whisker_calibration *c,
                                double v0, unsigned long long n_all,
                                unsigned long long n_below, double U_below,
                                unsigned long long n_beyond, double U_beyond)
{
	/* U read outside the calibration is extrapolated: past the tow speeds,
	 * or (below v0 of a one-sided tow) a reverse flow it never measured */
	char b1[400] = "", b2[200] = "";
	double top = fmax(fabs(c->speed_lo), fabs(c->speed_hi));
	int far_below = fabs(U_below) > top * (1 + WHISKER_CALIB_MARGIN);

	if (!n_below && !n_beyond)
		return;
	if (n_below)
		snprintf(b1, sizeof b1, "%llu of %llu readings below v0 = %.4g V by > %g noise SD, U to %.4g m/s: a reverse flow the tow (%.4g..%.4g m/s) never had%s",
		         n_below, n_all, v0, WHISKER_CALIB_K_NOISE, U_below, c->speed_lo, c->speed_hi,
		         far_below ? "; is the stream in the calibration's voltage unit (mV, V)?" : "");
	if (n_beyond)
		snprintf(b2, sizeof b2, "%llu of %llu readings give |U| up to %.4g m/s, > %g x the top tow speed %.4g m/s: extrapolated",
		         n_beyond, n_all, fabs(U_beyond), 1 + WHISKER_CALIB_MARGIN, top);
	/* severe when |U| leaves the tow range; a reverse flow within it
	 * rests on the symmetry of eq 2 only */
	whisker_warn(w, WHISKER_W05, n_beyond || far_below, "%s%s%s", b1, *b1 && *b2 ? "; " : "", b2);
}

void whisker_warnings_merge(whisker_warnings *dst, const whisker_warnings *src)
{
	for (int c = 1; c < WHISKER_NWARN; c++) {
		unsigned bit = 1u << c;
		if (!(src->mask & bit))
			continue;
		if (!dst->notext && !(dst->mask & bit))
			snprintf(dst->text[c], sizeof dst->text[c], "%s", src->notext ? "" : src->text[c]);
		else if (!dst->notext && !src->notext && strcmp(dst->text[c], src->text[c])) {
			/* both say something: the second after the first */
			size_t n = strlen(dst->text[c]);
			snprintf(dst->text[c] + n, sizeof dst->text[c] - n, "; %s", src->text[c]);
		}
		dst->mask |= bit;
		dst->severe |= src->severe & bit;
	}
}

/* The plausible range of every vocabulary parameter for a whisker flow
 * sensor of this kind (millimetre to metre shafts, soft membranes, water
 * or air), SI, and the units whose reading of the same number is the
 * likely slip (tried in order; the first that lands inside is suggested).
 * A value of 0 (where the domain allows it) is a deliberate choice and
 * always plausible; lo = 0: no lower bound.  NAN: no range (n has W07). */
typedef struct {
	double lo, hi;
	const char *slips;  /* "unit=factor ..." (SI value per unit) */
} plausible;

#define M_SLIPS "mm=1e-3 cm=1e-2 um=1e-6"
#define PA_SLIPS "kPa=1e3 MPa=1e6 GPa=1e9"
#define KG_M2 "g*m2=1e-3 kg*cm2=1e-4 g*cm2=1e-7 g*mm2=1e-9"
#define ROWP(id) [WHISKER_P_##id] =
static const plausible ranges[] = {
	ROWP(LENGTH) { 1e-3, 2, M_SLIPS },
	ROWP(FOLLICLE_LENGTH) { 1e-4, 0.5, M_SLIPS },
	ROWP(MEMBRANE_DIAMETER) { 5e-4, 0.5, M_SLIPS },
	ROWP(MEMBRANE_THICKNESS) { 1e-6, 0.1, M_SLIPS },
	ROWP(WHISKER_DIAMETER) { 1e-5, 0.1, M_SLIPS },
	ROWP(TIP_DIAMETER) { 1e-6, 0.1, M_SLIPS },
	ROWP(WETTED_LENGTH) { 1e-3, 2, M_SLIPS },
	ROWP(WHISKER_DENSITY) { 10, 25e3, "g/cm3=1e3" },
	ROWP(WHISKER_MODULUS) { 1e5, 1.2e12, PA_SLIPS },
	ROWP(FLUID_DENSITY) { 0.05, 15e3, "g/cm3=1e3" },
	ROWP(KINEMATIC_VISCOSITY) { 1e-7, 1e-2, "mm2/s=1e-6 cm2/s=1e-4" },
	ROWP(ADDED_MASS) { 0, 10, "" },
	ROWP(DRAG_COEFFICIENT) { 0.01, 10, "" },
	ROWP(STROUHAL) { 0.05, 1, "" },
	ROWP(MODULUS) { 100, 1e11, PA_SLIPS },
	ROWP(VISCOSITY) { 1e-4, 1e7, "mPa*s=1e-3 kPa*s=1e3" },
	ROWP(BOUNDARY_CONSTANT) { NAN, NAN, "" },
	ROWP(K1) { 1e-7, 1e4, "mN*m/rad=1e-3 uN*m/rad=1e-6" },
	ROWP(B1) { 1e-10, 10, "mN*m*s/rad=1e-3 uN*m*s/rad=1e-6" },
	ROWP(SENSOR_STIFFNESS) { 1e-4, 1e5, "mN/m=1e-3 kN/m=1e3" },
	ROWP(SENSOR_DAMPING) { 1e-8, 100, "mN*s/m=1e-3" },
	ROWP(CALIBRATION) { 1e-4, 1e8, "mV/m=1e-3 V/mm=1e3" },
	ROWP(MAX_ANGLE) { 1e-4, 1.6, "deg=0.017453292519943295 mrad=1e-3" },
	ROWP(RESOLUTION) { 1e-10, 10, "mV=1e-3 uV=1e-6" },
	ROWP(SATURATION_VOLTAGE) { 1e-3, 1e3, "mV=1e-3 kV=1e3" },
	ROWP(INERTIA) { 1e-13, 1, KG_M2 },
	ROWP(INERTIA_EXTRA) { 1e-14, 1, KG_M2 },
	ROWP(SHAFT_COEFFICIENT) { 0.1, 10, "" },
	ROWP(SPEED) { 0, 50, "mm/s=1e-3 cm/s=1e-2 km/h=0.2777777777777778" },
	ROWP(SPEED_MIN) { 0, 50, "mm/s=1e-3 cm/s=1e-2 km/h=0.2777777777777778" },
	ROWP(SPEED_MAX) { 0, 50, "mm/s=1e-3 cm/s=1e-2 km/h=0.2777777777777778" },
	ROWP(FREQUENCY) { 1e-3, 1e5, "kHz=1e3" },
	ROWP(FORCE_AMPLITUDE) { 0, 100, "mN=1e-3 uN=1e-6" },
	ROWP(SETTLING_FRACTION) { 1e-9, 0.5, "%=1e-2" },
};
#undef ROWP
_Static_assert(sizeof ranges / sizeof ranges[0] == WHISKER_NPARAM, "one plausible range per parameter");

int whisker_param_range(size_t id, double *lo, double *hi)
{
	if (id >= WHISKER_NPARAM || isnan(ranges[id].lo))
		return -1;
	*lo = ranges[id].lo;
	*hi = ranges[id].hi;
	return 0;
}

/* "1 mm", "2 m", "100 Pa", "1e-07 N m/rad": a prefix for the simple SI
 * units, else the number in the unit */
static void show_si(double v, const char *unit, char *buf, size_t size)
{
	static const struct { const char *p; double f; } pre[] = {
		{ "G", 1e9 }, { "M", 1e6 }, { "k", 1e3 }, { "", 1 }, { "m", 1e-3 }, { "u", 1e-6 }, { "n", 1e-9 }
	};
	int simple = !strcmp(unit, "m") || !strcmp(unit, "Pa") || !strcmp(unit, "Hz") ||
	             !strcmp(unit, "V") || !strcmp(unit, "s") || !strcmp(unit, "N");
	int dimless = !strcmp(unit, "1");

	if (simple && v != 0) {
		for (size_t i = 0; i < sizeof pre / sizeof pre[0]; i++)
			if (fabs(v) >= pre[i].f * (1 - 1e-12) || i + 1 == sizeof pre / sizeof pre[0]) {
				snprintf(buf, size, "%.4g %s%s", v / pre[i].f, pre[i].p, unit);
				return;
			}
	}
	snprintf(buf, size, "%.4g%s%s", v, dimless ? "" : " ", dimless ? "" : unit);
}

/* The first slip unit whose reading of the number v (as typed in SI)
 * lands in [lo, hi]; "150mm" into buf, or 0. */
static int slip(double v, const plausible *r, char *buf, size_t size)
{
	const char *s = r->slips;

	while (s && *s) {
		char unit[32];
		double f;
		int n = 0;
		if (sscanf(s, "%31[^=]=%lf%n", unit, &f, &n) != 2)
			return 0;
		s += n;
		while (*s == ' ')
			s++;
		double x = fabs(v) * f;
		if (x >= r->lo * (1 - 1e-12) && x <= r->hi * (1 + 1e-12)) {
			char num[WHISKER_NUMBUF];
			for (char *p = unit; *p; p++)
				if (*p == '*')
					*p = ' ';
			whisker_format_double(v, 0, num);
			snprintf(buf, size, "%s%s", num, unit);
			return 1;
		}
	}
	return 0;
}

/* 1 when a given value among ids (bit id) is outside its plausible range. */
static int implausible(const whisker_design *d, uint64_t ids)
{
	for (; ids; ids &= ids - 1) {
		size_t id = (size_t)__builtin_ctzll(ids);
		const plausible *r = &ranges[id];
		double v, a;

		if (id >= WHISKER_NPARAM)
			break;
		if (d->src[id] < WHISKER_SRC_USER || isnan(r->lo))
			continue;
		v = whisker_param_value(d, id);
		a = fabs(v);
		if (!isfinite(v) || v == 0)
			continue;
		if (!(a >= r->lo * (1 - 1e-12) && a <= r->hi * (1 + 1e-12)))
			return 1;
	}
	return 0;
}

int whisker_plausible_some(const whisker_design *d, uint64_t ids)
{
	return implausible(d, ids);
}

void whisker_warn_plausible_codes(const whisker_design *d, uint64_t ids, whisker_warnings *w)
{
	if (implausible(d, ids))
		whisker_warn(w, WHISKER_W16, 0, "%s", "");
}

void whisker_warn_plausible(const whisker_design *d, whisker_warnings *w)
{
	char text[sizeof w->text[0]];
	size_t len = 0, more = 0;

	text[0] = '\0';
	for (size_t id = 0; id < WHISKER_NPARAM; id++) {
		const whisker_param_info *p;
		const plausible *r = &ranges[id];
		double v, a;
		char one[200], lo[48], hi[48], val[48], fix[96];
		int n, has_fix;

		/* only the values given (most of a design is defaults) */
		if (d->src[id] < WHISKER_SRC_USER || isnan(r->lo))
			continue;
		p = whisker_param_get(id);
		v = whisker_param_value(d, id);
		a = fabs(v);
		if (!isfinite(v) || v == 0)
			continue;
		if (a >= r->lo * (1 - 1e-12) && a <= r->hi * (1 + 1e-12))
			continue;
		show_si(v, p->si_unit, val, sizeof val);
		show_si(r->hi, p->si_unit, hi, sizeof hi);
		if (r->lo > 0)
			show_si(r->lo, p->si_unit, lo, sizeof lo);
		has_fix = slip(v, r, fix, sizeof fix);
		n = snprintf(one, sizeof one, "%s %s: %s%s%s%s%s%s%s", p->name, val,
		             r->lo > 0 ? "outside " : "above ", r->lo > 0 ? lo : "", r->lo > 0 ? ".." : "", hi,
		             has_fix ? "; did you mean " : "", has_fix ? fix : "", has_fix ? "?" : "");
		if (w->notext) {
			whisker_warn(w, WHISKER_W16, 0, "%s", "");
			return;
		}
		if (len == 0 && n > 0 && (size_t)n < sizeof text) {
			len = (size_t)snprintf(text, sizeof text, "%s", one);
		} else if (len > 0 && len + 2 + (size_t)n + 16 < sizeof text) {
			len += (size_t)snprintf(text + len, sizeof text - len, "; %s", one);
		} else {
			more++;
		}
	}
	if (!len && !more)
		return;
	if (more)
		snprintf(text + len, sizeof text - len, "; and %zu more", more);
	whisker_warn(w, WHISKER_W16, 0, "%s", text);
}

/* W16 on a fitted or applied result: the plausible range of each kind of
 * result for a whisker flow sensor (whisker(7), WARNINGS, W16), and the
 * slips of an input column that would explain a value outside it: the
 * factor that puts the value back in range and what to write then. */
typedef struct {
	const char *name, *unit;
	double lo, hi;
	struct { double f; const char *hint; } slip[3];
} fitted_range;

static const fitted_range fitted[] = {
	[WHISKER_FITTED_FD] = { "fd", "Hz", 0.5, 5e3,
		{ { 1e3, "is the time column in ms? write t[ms] (or is it a sample number?)" },
		  { 1e-3, "is the time column in s but headed t[ms]?" } } },
	[WHISKER_FITTED_FN] = { "fn", "Hz", 0.5, 5e3,
		{ { 1e3, "is the time column in ms? write t[ms] (or is it a sample number?)" },
		  { 1e-3, "is the time column in s but headed t[ms]?" } } },
	[WHISKER_FITTED_K] = { "K", "N m/rad", 1e-7, 100,
		{ { 1e-3, "is the load column in g, or the arm in mm? write load[g], or the arm with its unit (--arm 17mm)" },
		  { 1e3, "is the load column in kg but headed load[g]?" } } },
	[WHISKER_FITTED_K1] = { "k1", "N m/rad", 1e-7, 100,
		{ { 1e-3, "is the load column in g, or the arm in mm? write load[g], or the arm with its unit (--arm 17mm)" },
		  { 1e3, "is the load column in kg but headed load[g]?" } } },
	[WHISKER_FITTED_CD] = { "cd_eff", "", 0.1, 10,
		{ { 1e4, "is the speed column in cm/s? write U[cm/s]" },
		  { 1e6, "is the speed column in mm/s? write U[mm/s]" },
		  { 1e-3, "is the voltage column in mV? write v[mV]" } } },
	[WHISKER_FITTED_C] = { "C", "V/(m rad)", 1e-4, 1e8,
		{ { 57.29577951308232, "is the angle column in degrees? write angle[deg]" },
		  { 1e-3, "is the voltage column in mV? write v[mV]" } } },
};

/* One more W16 finding, one: appended to a W16 already given (its text
 * kept to 99 characters, one's to width; the W16 severe where it was or
 * where severe says so), else the W16 itself, severe as severe says. */
static void w16_add(whisker_warnings *w, int severe, int width, const char *one)
{
	if (!w->notext && (w->mask & (1u << WHISKER_W16)) && w->text[WHISKER_W16][0]) {
		char prev[sizeof w->text[0]];
		snprintf(prev, sizeof prev, "%s", w->text[WHISKER_W16]);
		whisker_warn(w, WHISKER_W16, severe || ((w->severe >> WHISKER_W16) & 1),
		             "%.99s; %.*s", prev, width, one);
	} else {
		whisker_warn(w, WHISKER_W16, severe, "%s", one);
	}
}

/* "0.065 Hz", "5 kHz", "3602 N m/rad", "1.2e-04" */
static void show_fitted(double v, const char *unit, char *buf, size_t size)
{
	if (!strcmp(unit, "Hz") && fabs(v) >= 1e3)
		snprintf(buf, size, "%.4g kHz", v / 1e3);
	else
		snprintf(buf, size, "%.4g%s%s", v, *unit ? " " : "", unit);
}

void whisker_warn_fitted(whisker_warnings *w, int what, double value)
{
	const fitted_range *r;
	char val[48], lo[48], hi[48], one[200];
	const char *hint = NULL;
	double a = fabs(value);

	if (what < 0 || (size_t)what >= sizeof fitted / sizeof fitted[0] || !isfinite(value) || value == 0)
		return;
	r = &fitted[what];
	if (a >= r->lo * (1 - 1e-12) && a <= r->hi * (1 + 1e-12))
		return;
	for (int i = 0; i < 3 && r->slip[i].hint && !hint; i++) {
		double x = a * r->slip[i].f;
		if (x >= r->lo && x <= r->hi)
			hint = r->slip[i].hint;
	}
	show_fitted(value, r->unit, val, sizeof val);
	show_fitted(r->lo, r->unit, lo, sizeof lo);
	show_fitted(r->hi, r->unit, hi, sizeof hi);
	snprintf(one, sizeof one, "%s %s is implausible for a whisker sensor (plausible %s..%s)%s%s",
	         r->name, val, lo, hi, hint ? ": " : "", hint ? hint : "");
	w16_add(w, 1, 99, one);
}

/* W16 on a program option with a physical unit that is not a design
 * parameter (whisker(7), WARNINGS, W16): its plausible range and slips,
 * as for the parameters above.  lo = 0: no lower bound. */
typedef struct {
	const char *name, *si_unit;
	plausible r;
} option_range;

#define S_SLIPS "ms=1e-3 us=1e-6"
#define U_SLIPS "mm/s=1e-3 cm/s=1e-2 km/h=0.2777777777777778"
static const option_range options[] = {
	{ "arm", "m", { 1e-3, 2, M_SLIPS } },
	{ "stiffness", "N m/rad", { 1e-7, 1e4, "mN*m/rad=1e-3 uN*m/rad=1e-6" } },
	{ "contact-stiffness", "N m/rad", { 1e-7, 1e8, "mN*m/rad=1e-3 uN*m/rad=1e-6" } },
	{ "window", "s", { 1e-3, 1e3, S_SLIPS } },
	{ "min-duration", "s", { 1e-3, 1e4, S_SLIPS } },
	{ "accel-max", "m/s2", { 1e-6, 100, "mm/s2=1e-3 cm/s2=1e-2" } },
	{ "noise", "V", { 0, 10, "mV=1e-3 uV=1e-6" } },
	{ "threshold", "m/s", { 0, 50, U_SLIPS } },
	{ "at", "m/s", { 0, 50, U_SLIPS } },
	{ "lowpass", "Hz", { 1e-3, 1e6, "kHz=1e3" } },
	{ "sample-rate", "Hz", { 0.1, 1e7, "kHz=1e3" } },
	{ "step", "N", { 0, 100, "mN=1e-3 uN=1e-6" } },
	{ "impulse", "N m s", { 0, 10, "mN*m*s=1e-3 uN*m*s=1e-6" } },
	{ "theta0", "rad", { 0, 1.6, "deg=0.017453292519943295 mrad=1e-3" } },
	{ "omega0", "rad/s", { 0, 1e4, "deg/s=0.017453292519943295" } },
	{ "duration", "s", { 1e-6, 1e5, S_SLIPS } },
	{ "max-step", "s", { 1e-9, 10, S_SLIPS } },
};

int whisker_option_range(const char *name, double *lo, double *hi)
{
	for (size_t i = 0; i < sizeof options / sizeof options[0]; i++)
		if (!strcmp(name, options[i].name)) {
			*lo = options[i].r.lo;
			*hi = options[i].r.hi;
			return 0;
		}
	return -1;
}

void whisker_warn_option(whisker_warnings *w, const char *name, double v)
{
	const option_range *o = NULL;
	char one[400], lo[48], hi[48], val[48], fix[96];
	double a = fabs(v);
	int has_fix;

	for (size_t i = 0; i < sizeof options / sizeof options[0] && !o; i++)
		if (!strcmp(name, options[i].name))
			o = &options[i];
	if (!o || !isfinite(v) || v == 0)
		return;
	if (a >= o->r.lo * (1 - 1e-12) && a <= o->r.hi * (1 + 1e-12))
		return;
	show_si(v, o->si_unit, val, sizeof val);
	show_si(o->r.hi, o->si_unit, hi, sizeof hi);
	if (o->r.lo > 0)
		show_si(o->r.lo, o->si_unit, lo, sizeof lo);
	has_fix = slip(v, &o->r, fix, sizeof fix);
	snprintf(one, sizeof one, "--%s %s: %s%s%s%s%s%s%s", name, val,
	         o->r.lo > 0 ? "outside " : "above ", o->r.lo > 0 ? lo : "", o->r.lo > 0 ? ".." : "", hi,
	         has_fix ? "; did you mean " : "", has_fix ? fix : "", has_fix ? "?" : "");
	w16_add(w, 0, 99, one);
}

/* W16 for the time axis of a record: a sample step of many natural
 * periods, or a span of a million, is no record of a whisker sensor
 * but a time column in ms (or us) read as seconds; the run would take
 * span fn 20 steps (whisker(7), SIMULATION). */
void whisker_warn_record_time(whisker_warnings *w, const double *t, size_t n,
                              double fn, int unit_given)
{
	char one[400];
	double span, step;

	if (!t || n < 2 || !(fn > 0) || !isfinite(fn))
		return;
	span = t[n - 1] - t[0];
	step = span / (double)(n - 1);
	if (!(step * fn > WHISKER_REC_STEP_PERIODS) && !(span * fn > WHISKER_REC_SPAN_PERIODS))
		return;
	snprintf(one, sizeof one, "record time step %.4g s = %.4g periods of fn = %.4g Hz, span %.4g s: %s",
	         step, step * fn, fn, span,
	         unit_given ? "check the time column's unit" :
	         "time read as s (no unit in its header); if ms, write t[ms]");
	w16_add(w, 0, 199, one);
}

/* The largest |v[i]| of the finite samples (0: none). */
static double max_abs_finite(const double *v, size_t n)
{
	double top = 0;
	for (size_t i = 0; i < n; i++)
		if (isfinite(v[i]) && fabs(v[i]) > top)
			top = fabs(v[i]);
	return top;
}

/* W16 for an angle column beyond a quarter turn: degrees or mrad read as
 * radians (the first of the two that brings the angles within range is
 * suggested); W04 otherwise (whisker_warn_angle). */
void whisker_warn_log_angle(whisker_warnings *w, const char *name, const double *theta,
                            size_t n, int unit_given, const char *context, double theta_max)
{
	char one[300];

	if (!theta)
		return;
	double top = max_abs_finite(theta, n);
	if (!name || !*name)
		name = "angle";
	if (!(top > WHISKER_ANGLE_PLAUSIBLE_MAX)) {
		whisker_warn_angle(w, name, top, context, theta_max);
		return;
	}
	const char *unit = top * M_PI / 180 <= WHISKER_ANGLE_PLAUSIBLE_MAX ? "deg" :
	                   top * 1e-3 <= WHISKER_ANGLE_PLAUSIBLE_MAX ? "mrad" : NULL;
	if (unit_given || !unit)
		snprintf(one, sizeof one, "%.40s up to %.4g rad is implausible for a whisker in a membrane "
		         "(plausible up to %.4g rad, a quarter turn): check the angle column's unit", name, top,
		         WHISKER_ANGLE_PLAUSIBLE_MAX);
	else
		snprintf(one, sizeof one, "%.40s up to %.4g rad is implausible for a whisker in a membrane "
		         "(plausible up to %.4g rad, a quarter turn): is the angle column in %s? write %.40s[%s]",
		         name, top, WHISKER_ANGLE_PLAUSIBLE_MAX, unit, name, unit);
	w16_add(w, 1, 199, one);
}

/* W16 for a voltage column: flex-sensor bridges and their amplifiers
 * give volts to some tens of volts; a log beyond WHISKER_V_PLAUSIBLE_MAX
 * is one in mV read as volts (C or a 1000 times too large, inside their
 * wide plausible ranges). */
void whisker_warn_log_voltage(whisker_warnings *w, const char *name, const double *v,
                              size_t n, int unit_given)
{
	char one[300];

	if (!v)
		return;
	double top = max_abs_finite(v, n);
	if (!(top > WHISKER_V_PLAUSIBLE_MAX))
		return;
	if (!name || !*name)
		name = "v";
	if (unit_given)
		snprintf(one, sizeof one, "%.40s up to %.4g V is implausible for a flex-sensor output "
		         "(plausible up to %g V): check the voltage column's unit", name, top, WHISKER_V_PLAUSIBLE_MAX);
	else
		snprintf(one, sizeof one, "%.40s up to %.4g V is implausible for a flex-sensor output "
		         "(plausible up to %g V): is the voltage column in mV? write %.40s[mV]", name, top,
		         WHISKER_V_PLAUSIBLE_MAX, name);
	w16_add(w, 1, 199, one);
}
