/* test_uncert_source.c - an uncertainty applies to a parameter's value
 * wherever the value came from.  For every parameter each preset fills,
 * whisker_gum with u on that parameter alone must equal a central
 * difference computed here by moving the value (a preset's k1 and b1,
 * given beside the modulus and viscosity, follow eq 5 at the n they
 * imply), times u.
 * Tolerance 1e-4 relative (both are central differences with relative
 * steps 1e-5 and 1e-4; truncation ~1e-8), or 1e-12 of the output's scale
 * where the sensitivity is zero.  Closed form: k1 is proportional to the
 * modulus at fixed n and geometry (eq 5), so u_k1 = k1 u_E / E. */
#include "whisker.h"
#include "tap.h"

#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <string.h>

#define NP 64
#define NO 64

static size_t out(const char *name)
{
	for (size_t j = 0; j < whisker_output_count(); j++)
		if (!strcmp(whisker_output_get(j)->name, name))
			return j;
	return (size_t)-1;
}

/* eq 5 written out: n X pi D^4 / (64 h) */
static double eq5(double n, double X, double D, double h)
{
	return n * X * M_PI * D * D * D * D / (64 * h);
}

/* outputs with parameter id moved to v: a k1 (b1) given beside the
 * modulus (viscosity) keeps the n it implies, so it is rebuilt by eq 5
 * from the moved inputs at that n */
static int moved(const whisker_design *base, size_t id, double v, double *y)
{
	whisker_design d = *base;
	whisker_prediction p;
	whisker_error err;
	size_t ik = (size_t)whisker_param_lookup("k1"), ib = (size_t)whisker_param_lookup("b1");
	size_t iE = (size_t)whisker_param_lookup("modulus"), imu = (size_t)whisker_param_lookup("viscosity");
	size_t in = (size_t)whisker_param_lookup("boundary-constant");
	size_t iD = (size_t)whisker_param_lookup("membrane-diameter");
	size_t ih = (size_t)whisker_param_lookup("membrane-thickness");
	double n0 = whisker_param_value(base, in), D0 = whisker_param_value(base, iD);
	double h0 = whisker_param_value(base, ih);

	whisker_param_set(&d, id, v, base->src[id]);
	if (id == in || id == iD || id == ih || id == iE) {
		double k1 = whisker_param_value(base, ik), E = whisker_param_value(base, iE);
		double nk = k1 / eq5(1, E, D0, h0);
		whisker_param_set(&d, ik, eq5(nk * whisker_param_value(&d, in) / n0, whisker_param_value(&d, iE),
		                              whisker_param_value(&d, iD), whisker_param_value(&d, ih)), base->src[ik]);
	}
	if (id == in || id == iD || id == ih || id == imu) {
		double b1 = whisker_param_value(base, ib), mu = whisker_param_value(base, imu);
		double nb = b1 / eq5(1, mu, D0, h0);
		whisker_param_set(&d, ib, eq5(nb * whisker_param_value(&d, in) / n0, whisker_param_value(&d, imu),
		                              whisker_param_value(&d, iD), whisker_param_value(&d, ih)), base->src[ib]);
	}
	if (whisker_predict(&d, &p, &err) != WHISKER_OK)
		return 0;
	for (size_t j = 0; j < whisker_output_count(); j++)
		y[j] = whisker_output_value(&p, j);
	return 1;
}

int main(void)
{
	size_t np = whisker_param_count(), no = whisker_output_count();
	size_t fn = out("fn"), k1 = out("k1");
	whisker_error err;

	for (size_t ip = 0; ip < whisker_preset_count(); ip++) {
		const char *name = whisker_preset_name(ip);
		whisker_design d;
		size_t checked = 0, bad = 0;
		char names[400] = "";

		whisker_design_defaults(&d);
		if (whisker_preset_apply(&d, name, &err) != WHISKER_OK) {
			ok(0, "%s applies: %s", name, err.msg);
			continue;
		}
		for (size_t id = 0; id < np; id++) {
			double u[NP] = { 0 }, uo[NO], yp[NO], ym[NO], y0[NO];
			double x = whisker_param_value(&d, id), h, uu;
			const char *pn = whisker_param_get(id)->name;
			whisker_prediction p;
			int okp, okm, worst = -1;
			double wdev = 0;

			if (d.src[id] != WHISKER_SRC_PRESET || !isfinite(x) || x == 0)
				continue;
			uu = 1e-3 * fabs(x);
			u[id] = uu;
			if (whisker_gum(&d, u, 0, &p, uo, NULL, &err) != WHISKER_OK) {
				ok(0, "%s: GUM with u on %s: %s", name, pn, err.msg);
				continue;
			}
			h = 1e-4 * fabs(x);
			okp = moved(&d, id, x + h, yp);
			okm = moved(&d, id, x - h, ym);
			moved(&d, id, x, y0);
			if (!okp || !okm) {
				ok(0, "%s: %s +- h rejected by the model", name, pn);
				continue;
			}
			for (size_t j = 0; j < no; j++) {
				double ref = fabs((yp[j] - ym[j]) / (2 * h)) * uu, dev;
				if (!isfinite(ref) || !isfinite(uo[j]) || !isfinite(y0[j]))
					continue;
				dev = fabs(uo[j] - ref);
				if (!(dev <= 1e-4 * ref || dev <= 1e-12 * fabs(y0[j]))) {
					if (dev / fmax(ref, 1e-300) > wdev) {
						wdev = dev / fmax(ref, 1e-300);
						worst = (int)j;
					}
				}
			}
			checked++;
			strncat(names, " ", sizeof names - strlen(names) - 1);
			strncat(names, pn, sizeof names - strlen(names) - 1);
			if (worst >= 0) {
				bad++;
				ok(0, "%s: u on %s, u_%s = %g, moved-value reference %g", name, pn,
				   whisker_output_get((size_t)worst)->name, uo[worst],
				   fabs((yp[worst] - ym[worst]) / (2 * h)) * uu);
			}
		}
		/* a preset gives at least the membrane (D, h, E, mu, n, k1, b1) */
		ok(checked >= 7 && bad == 0, "%s: u on each of its %zu preset parameters propagates as the moved value does:%s",
		   name, checked, names);
		/* the modulus of the preset feeds k1 and fn (eq 5, eq 3) */
		{
			double u[NP] = { 0 }, uo[NO];
			whisker_prediction p;
			size_t im = (size_t)whisker_param_lookup("modulus");
			double E = whisker_param_value(&d, im);
			u[im] = 0.1 * E;
			whisker_gum(&d, u, 0, &p, uo, NULL, &err);
			ok(fabs(uo[k1] - 0.1 * p.k1) <= 1e-6 * 0.1 * p.k1,
			   "%s: u_k1 = %.9g = k1 u_E/E (%.9g) from the preset's modulus", name, uo[k1], 0.1 * p.k1);
			ok(uo[fn] > 0, "%s: u_fn > 0 from the preset's modulus (%g Hz)", name, uo[fn]);
		}
	}
	return tap_done();
}
