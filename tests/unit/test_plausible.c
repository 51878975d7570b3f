/* test_plausible.c - W16 (a given value outside its plausible range, with
 * the unit slip that would put it inside), W04 on any angle, and the merge
 * of two warning sets.  The suggested slip is read back through the unit
 * parser (udunits), independently of the factors of the range table. */
#include "whisker.h"
#include "tap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int in_range(size_t id, double v)
{
	double lo, hi;
	if (whisker_param_range(id, &lo, &hi) != 0)
		return 1;
	v = fabs(v);
	return v == 0 || (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12));
}

static int has(const whisker_warnings *w, int code)
{
	return (w->mask >> code) & 1;
}

/* The W16 range table of whisker(7): every parameter with a range has a
 * line ".It NAME[, NAME...] Ta LO .. HI unit" (or "at most HI") whose
 * numbers are the library's.  Returns the number of parameters checked. */
static size_t check_manual(void)
{
	const char *t = getenv("WHISKER_TOP");
	char path[4096], line[512];
	size_t checked = 0;
	int in = 0;
	FILE *f;

	snprintf(path, sizeof path, "%s/man/whisker.7", t && *t ? t : ".");
	if (!(f = fopen(path, "r"))) {
		ok(0, "open %s", path);
		return 0;
	}
	while (fgets(line, sizeof line, f)) {
		char *ta, *names, *tok, *save = NULL;
		double lo = 0, hi = NAN;
		if (!strncmp(line, ".It Sy W16", 10))
			in = 1;
		else if (in && !strncmp(line, ".It Sy ", 7))
			in = 0;
		if (!in || strncmp(line, ".It ", 4) || !(ta = strstr(line, " Ta ")))
			continue;
		*ta = '\0';
		ta += 4;
		if (sscanf(ta, "%lf .. %lf", &lo, &hi) != 2) {
			const char *m = strstr(ta, "at most ");
			lo = 0;
			if (!m || sscanf(m + 8, "%lf", &hi) != 1)
				continue;
		}
		names = line + 4;
		for (tok = strtok_r(names, ", ", &save); tok; tok = strtok_r(NULL, ", ", &save)) {
			long id = whisker_param_lookup(tok);
			double l2, h2;
			if (!strncmp(tok, "--", 2)) {
				/* a program option that is not a parameter */
				int r = whisker_option_range(tok + 2, &l2, &h2);
				ok(r == 0 && l2 == lo && h2 == hi, "whisker(7) W16: %s %g..%g (library %g..%g)",
				   tok, lo, hi, r == 0 ? l2 : NAN, r == 0 ? h2 : NAN);
				continue;
			}
			if (id < 0 || whisker_param_range((size_t)id, &l2, &h2) != 0) {
				ok(0, "whisker(7) W16 names %s, a parameter with a range", tok);
				continue;
			}
			ok(l2 == lo && h2 == hi, "whisker(7) W16: %s %g..%g (library %g..%g)", tok, lo, hi, l2, h2);
			checked++;
		}
	}
	fclose(f);
	return checked;
}

int main(void)
{
	size_t np = whisker_param_count();
	whisker_design d;
	whisker_warnings w;

	/* every parameter has a range (n: W07 instead), and it is a range */
	for (size_t id = 0; id < np; id++) {
		const whisker_param_info *p = whisker_param_get(id);
		double lo = NAN, hi = NAN;
		int r = whisker_param_range(id, &lo, &hi);
		if (id == WHISKER_P_BOUNDARY_CONSTANT)
			ok(r == -1, "%s has no range (W07 checks n)", p->name);
		else
			ok(r == 0 && lo >= 0 && hi > lo && isfinite(hi), "%s: range %g..%g", p->name, lo, hi);
	}
	ok(whisker_param_range(np, &(double){ 0 }, &(double){ 0 }) == -1, "no range past the last id");

	/* the defaults and every preset's values lie inside */
	whisker_design_defaults(&d);
	for (size_t id = 0; id < np; id++)
		ok(in_range(id, whisker_param_value(&d, id)) || isnan(whisker_param_value(&d, id)),
		   "default %s inside its range", whisker_param_get(id)->name);
	whisker_medium_apply(&d, WHISKER_AIR, WHISKER_SRC_USER);
	ok(in_range(WHISKER_P_FLUID_DENSITY, d.fluid.rho) && in_range(WHISKER_P_KINEMATIC_VISCOSITY, d.fluid.nu),
	   "air's density and viscosity inside");
	for (size_t i = 0; i < whisker_preset_count(); i++) {
		int all = 1;
		whisker_design_defaults(&d);
		whisker_preset_apply(&d, whisker_preset_name(i), NULL);
		for (size_t id = 0; id < np; id++) {
			double v = whisker_param_value(&d, id);
			all &= isnan(v) || in_range(id, v);
		}
		ok(all, "preset %s: every value inside", whisker_preset_name(i));
		/* a preset's values are not the user's: no W16 even if given so */
		memset(&w, 0, sizeof w);
		whisker_warn_plausible(&d, &w);
		ok(!has(&w, WHISKER_W16), "preset %s alone raises no W16", whisker_preset_name(i));
	}

	/* each parameter, given far outside: W16 naming it; inside: none;
	 * the suggested reading, parsed back, lies inside */
	for (size_t id = 0; id < np; id++) {
		const whisker_param_info *p = whisker_param_get(id);
		double lo, hi, v;
		char want[80];
		if (whisker_param_range(id, &lo, &hi) != 0)
			continue;
		whisker_design_defaults(&d);
		v = hi * 1000;
		whisker_param_set(&d, id, v, WHISKER_SRC_USER);
		memset(&w, 0, sizeof w);
		whisker_warn_plausible(&d, &w);
		snprintf(want, sizeof want, "%s ", p->name);
		ok(has(&w, WHISKER_W16) && !(w.severe >> WHISKER_W16 & 1) && !strncmp(w.text[WHISKER_W16], want, strlen(want)),
		   "%s = 1000 x its upper end: W16 \"%s\"", p->name, w.text[WHISKER_W16]);
		{
			const char *s = strstr(w.text[WHISKER_W16], "did you mean ");
			if (s) {
				char q[64];
				double x;
				snprintf(q, sizeof q, "%s", s + 13);
				q[strcspn(q, "?")] = '\0';
				int parsed = whisker_parse_quantity(q, p->si_unit, &x, NULL) == WHISKER_OK;
				ok(parsed && x != 0 && in_range(id, x),
				   "%s: the slip \"%s\" reads back inside (%g)", p->name, q, parsed ? x : NAN);
			}
		}
		/* the same value from a preset or default is not checked */
		whisker_param_set(&d, id, v, WHISKER_SRC_PRESET);
		memset(&w, 0, sizeof w);
		whisker_warn_plausible(&d, &w);
		ok(!has(&w, WHISKER_W16), "%s from a preset: no W16", p->name);
		/* inside, as a row: none */
		whisker_param_set(&d, id, lo > 0 ? sqrt(lo * hi) : hi / 2, WHISKER_SRC_ROW);
		memset(&w, 0, sizeof w);
		whisker_warn_plausible(&d, &w);
		ok(!has(&w, WHISKER_W16), "%s inside, from a row: no W16", p->name);
		/* below the lower end, where there is one */
		if (lo > 0 && p->domain != WHISKER_DOM_FRACTION) {
			whisker_param_set(&d, id, lo / 1000, WHISKER_SRC_USER);
			memset(&w, 0, sizeof w);
			whisker_warn_plausible(&d, &w);
			const char *t = w.text[WHISKER_W16], *s = strstr(t, "did you mean ");
			ok(has(&w, WHISKER_W16), "%s below its lower end: W16", p->name);
			if (s) {
				char q[64];
				double x;
				snprintf(q, sizeof q, "%s", s + 13);
				q[strcspn(q, "?")] = '\0';
				int parsed = whisker_parse_quantity(q, p->si_unit, &x, NULL) == WHISKER_OK;
				ok(parsed && x != 0 && in_range(id, x),
				   "%s: the slip \"%s\" reads back inside (%g)", p->name, q, parsed ? x : NAN);
			}
		}
	}

	/* the examples of the issue, exactly */
	whisker_design_defaults(&d);
	whisker_param_set(&d, WHISKER_P_LENGTH, 150, WHISKER_SRC_USER);
	memset(&w, 0, sizeof w);
	whisker_warn_plausible(&d, &w);
	ok(!strcmp(w.text[WHISKER_W16], "length 150 m: outside 1 mm..2 m; did you mean 150mm?"),
	   "length 150: \"%s\"", w.text[WHISKER_W16]);
	whisker_param_set(&d, WHISKER_P_MODULUS, 20, WHISKER_SRC_ROW);
	memset(&w, 0, sizeof w);
	whisker_warn_plausible(&d, &w);
	ok(strstr(w.text[WHISKER_W16], "; modulus 20 Pa: outside 100 Pa..100 GPa; did you mean 20kPa?") != NULL,
	   "a second value follows the first: \"%s\"", w.text[WHISKER_W16]);
	whisker_design_defaults(&d);
	whisker_param_set(&d, WHISKER_P_MAX_ANGLE, 15, WHISKER_SRC_USER);
	memset(&w, 0, sizeof w);
	whisker_warn_plausible(&d, &w);
	ok(strstr(w.text[WHISKER_W16], "did you mean 15deg?") != NULL, "max-angle 15: \"%s\"", w.text[WHISKER_W16]);
	/* codes only: the mask without texts */
	whisker_design_defaults(&d);
	whisker_param_set(&d, WHISKER_P_SPEED, -150, WHISKER_SRC_USER);
	memset(&w, 0, sizeof w);
	w.notext = 1;
	whisker_warn_plausible(&d, &w);
	ok(has(&w, WHISKER_W16), "a reversed 150 m/s flow: W16 (codes only)");
	whisker_param_set(&d, WHISKER_P_SPEED, 0, WHISKER_SRC_USER);
	whisker_param_set(&d, WHISKER_P_SENSOR_STIFFNESS, 0, WHISKER_SRC_USER);
	memset(&w, 0, sizeof w);
	whisker_warn_plausible(&d, &w);
	ok(!has(&w, WHISKER_W16), "zero (still water, no sensor stiffness) is a choice, not a slip");

	/* W04: saturation (severe) above max-angle, the linear range above
	 * 0.27 rad, none below; a NAN angle is no angle */
	memset(&w, 0, sizeof w);
	whisker_warn_angle(&w, "theta_ac", 413.46, "(F0 = 1 N at 2 Hz)", 0.27);
	ok(has(&w, WHISKER_W04) && (w.severe >> WHISKER_W04 & 1) &&
	   !strcmp(w.text[WHISKER_W04], "theta_ac = 413.5 rad (F0 = 1 N at 2 Hz) exceeds max-angle 0.27 rad (saturation)"),
	   "W04 severe: \"%s\"", w.text[WHISKER_W04]);
	memset(&w, 0, sizeof w);
	whisker_warn_angle(&w, "theta", -0.5, "", 1.0);
	ok(has(&w, WHISKER_W04) && !(w.severe >> WHISKER_W04 & 1) && strstr(w.text[WHISKER_W04], "linear range"),
	   "W04 beyond the linear range, not severe: \"%s\"", w.text[WHISKER_W04]);
	memset(&w, 0, sizeof w);
	whisker_warn_angle(&w, "theta", 0.2, "", 0.27);
	whisker_warn_angle(&w, "theta", NAN, "", 0.27);
	ok(!w.mask, "no W04 at 0.2 rad nor for NAN");
	memset(&w, 0, sizeof w);
	whisker_warn_angle(&w, "theta", 0.2, "", 0.1);
	ok(has(&w, WHISKER_W04) && (w.severe >> WHISKER_W04 & 1), "0.2 rad against max-angle 0.1: severe");

	/* merge: codes and severity of both; texts of both where both say one */
	{
		whisker_warnings a, b;
		memset(&a, 0, sizeof a);
		memset(&b, 0, sizeof b);
		whisker_warn(&a, WHISKER_W03, 0, "first");
		whisker_warn(&b, WHISKER_W03, 0, "second");
		whisker_warn(&b, WHISKER_W04, 1, "angle");
		whisker_warnings_merge(&a, &b);
		ok(has(&a, WHISKER_W03) && has(&a, WHISKER_W04) && (a.severe >> WHISKER_W04 & 1) &&
		   !strcmp(a.text[WHISKER_W03], "first; second") && !strcmp(a.text[WHISKER_W04], "angle"),
		   "merge: \"%s\", \"%s\"", a.text[WHISKER_W03], a.text[WHISKER_W04]);
	}
	/* fitted results: W16 severe outside the range of their kind, with
	 * the slip of the input column; inside, nothing */
	{
		static const struct { int what; double v; const char *want; } fc[] = {
			{ WHISKER_FITTED_FD, 0.0647, "fd 0.0647 Hz is implausible for a whisker sensor (plausible 0.5 Hz..5 kHz): is the time column in ms? write t[ms]" },
			{ WHISKER_FITTED_FD, 64700, "fd 64.7 kHz is implausible for a whisker sensor (plausible 0.5 Hz..5 kHz): is the time column in s but headed t[ms]?" },
			{ WHISKER_FITTED_K, 3602, "K 3602 N m/rad is implausible for a whisker sensor (plausible 1e-07 N m/rad..100 N m/rad): is the load column in g" },
			{ WHISKER_FITTED_CD, 1.2e-4, "cd_eff 0.00012 is implausible for a whisker sensor (plausible 0.1..10): is the speed column in cm/s? write U[cm/s]" },
			{ WHISKER_FITTED_CD, 1.2e-6, "cd_eff 1.2e-06 is implausible for a whisker sensor (plausible 0.1..10): is the speed column in mm/s? write U[mm/s]" },
			{ WHISKER_FITTED_CD, 1200, "cd_eff 1200 is implausible for a whisker sensor (plausible 0.1..10): is the voltage column in mV? write v[mV]" },
			{ WHISKER_FITTED_C, 1e9, "C 1e+09 V/(m rad) is implausible for a whisker sensor (plausible 0.0001 V/(m rad)..1e+08 V/(m rad)): is the voltage column in mV? write v[mV]" },
			{ WHISKER_FITTED_FN, 1e-6, "fn 1e-06 Hz is implausible for a whisker sensor (plausible 0.5 Hz..5 kHz)" },
		};
		for (size_t i = 0; i < sizeof fc / sizeof fc[0]; i++) {
			memset(&w, 0, sizeof w);
			whisker_warn_fitted(&w, fc[i].what, fc[i].v);
			ok(has(&w, WHISKER_W16) && (w.severe >> WHISKER_W16 & 1) &&
			   !strncmp(w.text[WHISKER_W16], fc[i].want, strlen(fc[i].want)),
			   "fitted: \"%s\"", w.text[WHISKER_W16]);
		}
		static const struct { int what; double v; } in[] = {
			{ WHISKER_FITTED_FD, 0.5 }, { WHISKER_FITTED_FD, 5e3 }, { WHISKER_FITTED_FN, 64.8 },
			{ WHISKER_FITTED_K, 3.6 }, { WHISKER_FITTED_K1, 100 }, { WHISKER_FITTED_CD, 0.1 },
			{ WHISKER_FITTED_CD, 10 }, { WHISKER_FITTED_C, 25 }, { WHISKER_FITTED_FD, NAN },
		};
		for (size_t i = 0; i < sizeof in / sizeof in[0]; i++) {
			memset(&w, 0, sizeof w);
			whisker_warn_fitted(&w, in[i].what, in[i].v);
			ok(!has(&w, WHISKER_W16), "fitted kind %d = %g: no W16", in[i].what, in[i].v);
		}
		memset(&w, 0, sizeof w);
		whisker_warn(&w, WHISKER_W16, 0, "length 150 m");
		whisker_warn_fitted(&w, WHISKER_FITTED_FD, 0.0647);
		ok(!strncmp(w.text[WHISKER_W16], "length 150 m; fd 0.0647 Hz", 26) && (w.severe >> WHISKER_W16 & 1),
		   "a fitted W16 follows a given one, severe: \"%s\"", w.text[WHISKER_W16]);
	}
	/* options that are not parameters */
	{
		double lo, hi;
		memset(&w, 0, sizeof w);
		whisker_warn_option(&w, "arm", 17);
		ok(!strcmp(w.text[WHISKER_W16], "--arm 17 m: outside 1 mm..2 m; did you mean 17mm?"), "--arm 17: \"%s\"", w.text[WHISKER_W16]);
		memset(&w, 0, sizeof w);
		whisker_warn_option(&w, "arm", 0.17);
		whisker_warn_option(&w, "length", 150); /* a parameter: not an option's range */
		whisker_warn_option(&w, "noise", 0);
		ok(!has(&w, WHISKER_W16), "--arm 0.17, a parameter name, --noise 0: no W16");
		ok(whisker_option_range("from", &lo, &hi) == -1, "--from has no range (a time in the log)");
		ok(whisker_option_range("window", &lo, &hi) == 0 && lo == 1e-3 && hi == 1e3, "--window 1e-3..1e3 s");
	}
	/* applied readings against the calibration */
	{
		whisker_calibration c;
		whisker_inverse inv = { .a = 3e-3, .v0 = 0.05, .var_v0 = 0, .noise = 2e-5, .m = 1 };
		whisker_calibration_init(&c);
		c.speed_lo = 0.1;
		c.speed_hi = 1.0;
		ok(whisker_calib_outside(&c, &inv, 0.05 + 3e-3 * 0.25, 0.5) == WHISKER_CALIB_INSIDE, "0.5 m/s of a 0.1..1 tow: inside");
		ok(whisker_calib_outside(&c, &inv, 0.05 - 5e-5, -0.13) == WHISKER_CALIB_INSIDE, "2.5 noise SD below v0: inside");
		ok(whisker_calib_outside(&c, &inv, 0.05 - 7e-5, -0.15) == WHISKER_CALIB_BELOW_V0, "3.5 noise SD below v0, one-sided tow: below v0");
		ok(whisker_calib_outside(&c, &inv, 0.05 + 3e-3 * 2.25, 1.5) == WHISKER_CALIB_INSIDE, "1.5 x the top speed: inside (margin)");
		ok(whisker_calib_outside(&c, &inv, 0.05 + 3e-3 * 2.3, 1.52) == WHISKER_CALIB_BEYOND, "1.52 x the top speed: beyond");
		c.speed_lo = -1.0;
		ok(whisker_calib_outside(&c, &inv, 0.05 - 3e-3 * 0.25, -0.5) == WHISKER_CALIB_INSIDE, "two-sided tow: reverse flow inside");
		c.speed_lo = NAN;
		ok(whisker_calib_outside(&c, &inv, 50, 100) == WHISKER_CALIB_INSIDE, "no speed range: not checked");
	}
	/* W16 for a voltage column beyond WHISKER_V_PLAUSIBLE_MAX (a log in
	 * mV read as volts): severe, naming the column and the unit to write;
	 * a 12 V bridge, NAN samples and no column raise none */
	{
		double v[4] = { 0.5, 12, NAN, -3 };
		memset(&w, 0, sizeof w);
		whisker_warn_log_voltage(&w, "v", v, 4, 0);
		ok(!has(&w, WHISKER_W16), "voltage up to 12 V: no W16");
		v[3] = -50;
		whisker_warn_log_voltage(&w, "v", v, 4, 0);
		ok(!has(&w, WHISKER_W16), "voltage at -50 V (the limit): no W16");
		v[3] = -812;
		whisker_warn_log_voltage(&w, "v_out", v, 4, 0);
		ok(has(&w, WHISKER_W16) && (w.severe >> WHISKER_W16 & 1) && strstr(w.text[WHISKER_W16], "v_out up to 812 V") &&
		   strstr(w.text[WHISKER_W16], "write v_out[mV]"), "voltage 812 V, no unit: severe W16 \"%s\"", w.text[WHISKER_W16]);
		memset(&w, 0, sizeof w);
		whisker_warn_log_voltage(&w, NULL, v, 4, 1);
		ok(has(&w, WHISKER_W16) && (w.severe >> WHISKER_W16 & 1) && strstr(w.text[WHISKER_W16], "check the voltage column's unit") &&
		   !strstr(w.text[WHISKER_W16], "[mV]"), "voltage 812 V with a unit given: check the unit \"%s\"", w.text[WHISKER_W16]);
		memset(&w, 0, sizeof w);
		whisker_warn_log_voltage(&w, "v", NULL, 4, 0);
		ok(!has(&w, WHISKER_W16), "no voltage column: no W16");
	}
	/* angles beyond a quarter turn: W16 (severe) naming deg or mrad;
	 * below it W04 past max-angle (severe) or 0.27 rad */
	{
		double th[3] = { 0, 0.1, 0.25 };
		memset(&w, 0, sizeof w);
		whisker_warn_log_angle(&w, "angle", th, 3, 0, "in the scale log", 0.27);
		ok(!w.mask, "angles to 0.25 rad, max-angle 0.27: no warning");
		th[2] = 0.3;
		whisker_warn_log_angle(&w, "angle", th, 3, 0, "in the scale log", 0.5);
		ok(has(&w, WHISKER_W04) && !(w.severe >> WHISKER_W04 & 1) && !has(&w, WHISKER_W16),
		   "0.3 rad, max-angle 0.5: W04 beyond the linear range \"%s\"", w.text[WHISKER_W04]);
		memset(&w, 0, sizeof w);
		whisker_warn_log_angle(&w, "angle", th, 3, 0, NULL, 0.27);
		ok(has(&w, WHISKER_W04) && (w.severe >> WHISKER_W04 & 1), "0.3 rad, max-angle 0.27: W04 severe");
		th[2] = -15.47;
		memset(&w, 0, sizeof w);
		whisker_warn_log_angle(&w, "theta", th, 3, 0, NULL, 0.27);
		ok(has(&w, WHISKER_W16) && (w.severe >> WHISKER_W16 & 1) && !has(&w, WHISKER_W04) &&
		   strstr(w.text[WHISKER_W16], "theta up to 15.47 rad") && strstr(w.text[WHISKER_W16], "write theta[deg]"),
		   "15.47 rad, no unit: W16 names deg \"%s\"", w.text[WHISKER_W16]);
		th[2] = 270;
		memset(&w, 0, sizeof w);
		whisker_warn_log_angle(&w, "angle", th, 3, 0, NULL, 0.27);
		ok(strstr(w.text[WHISKER_W16], "write angle[mrad]") != NULL, "270 rad, no unit: names mrad");
		memset(&w, 0, sizeof w);
		whisker_warn_log_angle(&w, "angle", th, 3, 1, NULL, 0.27);
		ok(strstr(w.text[WHISKER_W16], "check the angle column's unit") && !strstr(w.text[WHISKER_W16], "write"),
		   "270 rad with its unit given: check the unit");
		th[2] = 1e6;
		memset(&w, 0, sizeof w);
		whisker_warn_log_angle(&w, "angle", th, 3, 0, NULL, 0.27);
		ok(strstr(w.text[WHISKER_W16], "check the angle column's unit") != NULL, "1e6 rad: neither deg nor mrad fits");
		th[2] = NAN;
		memset(&w, 0, sizeof w);
		whisker_warn_log_angle(&w, "angle", th, 3, 0, NULL, 0.27);
		ok(!w.mask, "NAN samples are skipped");
	}
	{
		size_t nr = 0, nm = check_manual();
		double lo, hi;
		for (size_t id = 0; id < np; id++)
			nr += whisker_param_range(id, &lo, &hi) == 0;
		ok(nm == nr, "whisker(7) states the range of every parameter that has one (%zu of %zu)", nm, nr);
	}
	whisker_units_free();
	return tap_done();
}
