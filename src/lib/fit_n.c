/* fit_n.c - the boundary constant n of eq 5 across modules, the
 * Kelvin-Voigt check b1/k1 = mu1/E1 (whisker(7), eq 5, MODULE FIT, W07,
 * W08), and one module's scale and ring-down fits combined (eq 24 and
 * MODULE FIT: J_eff = K/(wd^2 + sigma^2), B = 2 J_eff sigma). */
#include "whisker.h"
#include "warnings_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Row i as a point of y = n x, x = material I/h (eq 5); 0 if unusable. */
static int row_point(const whisker_n_row *r, int damping, double *x, double *y,
                     double *uy)
{
	double mat = damping ? r->mu1 : r->E1;
	*y = damping ? r->b1 : r->k1;
	*uy = damping ? r->u_b1 : r->u_k1;
	if (!isfinite(*y) || !isfinite(mat))
		return 0;
	*x = whisker_eq5(1, mat, r->D, r->h);
	return 1;
}

/* Weighted least squares through the origin of y = n x. */
static void origin_fit(const whisker_n_row *rows, size_t m, int damping,
                       double *n, double *u, double *chi2, size_t *used)
{
	int weighted = 1;
	size_t k = 0;
	for (size_t i = 0; i < m; i++) {
		double x, y, uy;
		if (!row_point(&rows[i], damping, &x, &y, &uy))
			continue;
		k++;
		if (!(uy > 0))
			weighted = 0;
	}
	*used = k;
	*n = *u = *chi2 = NAN;
	if (!k)
		return;
	double swxx = 0, swxy = 0;
	for (size_t i = 0; i < m; i++) {
		double x, y, uy;
		if (!row_point(&rows[i], damping, &x, &y, &uy))
			continue;
		double w = weighted ? 1 / (uy * uy) : 1;
		swxx += w * x * x;
		swxy += w * x * y;
	}
	*n = swxy / swxx;
	double ss = 0;
	for (size_t i = 0; i < m; i++) {
		double x, y, uy;
		if (!row_point(&rows[i], damping, &x, &y, &uy))
			continue;
		double w = weighted ? 1 / (uy * uy) : 1;
		ss += w * (y - *n * x) * (y - *n * x);
	}
	if (weighted) {
		*chi2 = ss;
		double birge = k > 1 ? sqrt(ss / (double)(k - 1)) : 1;
		*u = sqrt(1 / swxx) * (birge > 1 ? birge : 1);
	} else if (k > 1) {
		*u = sqrt(ss / (double)(k - 1) / swxx);
	}
}

whisker_status whisker_fit_n(const whisker_n_row *rows, size_t m,
                             whisker_n_fit *r, whisker_error *err)
{
	double *nk = r->n_k, *nb = r->n_b, *kv = r->kv_ratio;
	memset(r, 0, sizeof *r);
	r->n_k = nk; r->n_b = nb; r->kv_ratio = kv;
	char kvbuf[80];
	size_t kvlen = 0, nkv = 0;
	int kvtrunc = 0;
	kvbuf[0] = '\0';
	if (!m)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL, "no modules given");
	for (size_t i = 0; i < m; i++) {
		const whisker_n_row *w = &rows[i];
		if (!(w->D > 0) || !(w->h > 0))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "membrane diameter and thickness must be positive");
		if ((isfinite(w->E1) && !(w->E1 > 0)) || (isfinite(w->mu1) && !(w->mu1 > 0)))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "modulus and viscosity must be positive");
		double a = isfinite(w->k1) && isfinite(w->E1) ? whisker_implied_n(w->k1, w->E1, w->D, w->h) : NAN;
		double b = isfinite(w->b1) && isfinite(w->mu1) ? whisker_implied_n(w->b1, w->mu1, w->D, w->h) : NAN;
		/* Kelvin-Voigt: b1/k1 = mu1/E1 for any n (eq 5) */
		double q = (isfinite(w->b1) && isfinite(w->k1) && isfinite(w->E1) && isfinite(w->mu1)) ?
		           (w->b1 / w->k1) / (w->mu1 / w->E1) : NAN;
		if (nk) nk[i] = a;
		if (nb) nb[i] = b;
		if (kv) kv[i] = q;
		/* W08: every offending row is listed, not only the last */
		if (fabs(q - 1) > WHISKER_KV_TOL && !kvtrunc) {
			int w_ = snprintf(kvbuf + kvlen, sizeof kvbuf - kvlen, "%s%zu (%+.0f %%)",
			                  nkv ? ", " : "", i + 1, 100 * (q - 1));
			if (w_ > 0 && (size_t)w_ < sizeof kvbuf - kvlen)
				kvlen += (size_t)w_;
			else {
				kvbuf[kvlen] = '\0';
				kvtrunc = 1;
			}
		}
		nkv += fabs(q - 1) > WHISKER_KV_TOL;
	}
	if (nkv)
		whisker_warn_kv_rows_(&r->warn, nkv, m, kvbuf, kvtrunc);
	origin_fit(rows, m, 0, &r->n_k_pooled, &r->u_n_k, &r->chi2_k, &r->m_k);
	origin_fit(rows, m, 1, &r->n_b_pooled, &r->u_n_b, &r->chi2_b, &r->m_b);
	if (!r->m_k && !r->m_b)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "no row has both modulus and k1, or viscosity and b1");
	whisker_warn_n_(&r->warn, "n", r->m_k ? r->n_k_pooled : r->n_b_pooled);
	return WHISKER_OK;
}

whisker_status whisker_fit_module(const whisker_scale_fit *s,
                                  const whisker_rd_fit *rd, double J_geom,
                                  double u_J_geom, double b2ell2,
                                  whisker_module_fit *m, whisker_error *err)
{
	memset(m, 0, sizeof *m);
	if (rd->model != WHISKER_RD_OSCILLATING)
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "the ring-down does not oscillate: J_eff and B need sigma and wd");
	const double *C = rd->cov_sw;
	double K = s->K, uK = s->u_K, sg = rd->sigma, wd = rd->wd;
	double wn2 = sg * sg + wd * wd, w4 = wn2 * wn2;
	m->K = K; m->u_K = uK; m->k1 = s->k1; m->u_k1 = s->u_k1;
	m->n = s->n; m->u_n = s->u_n;
	m->sigma = sg; m->u_sigma = rd->u_sigma;
	m->fd = rd->fd; m->u_fd = rd->u_fd; m->zeta = rd->zeta; m->u_zeta = rd->u_zeta;
#define VAR2(gs, gw) ((gs) * (gs) * C[0] + 2 * (gs) * (gw) * C[1] + (gw) * (gw) * C[2])
	/* eq 24: J_eff = K/(wd^2 + sigma^2), B = 2 J_eff sigma */
	m->J_eff = K / wn2;
	m->u_J_eff = sqrt(VAR2(-2 * K * sg / w4, -2 * K * wd / w4) + uK * uK / w4);
	m->B = 2 * K * sg / wn2;
	m->u_B = sqrt(VAR2(2 * K * (wd * wd - sg * sg) / w4, -4 * K * sg * wd / w4) +
	              4 * sg * sg / w4 * uK * uK);
	m->b1 = m->B - b2ell2;
	m->u_b1 = m->u_B;
	m->J_geom = J_geom;
	m->ratio = m->u_ratio = m->K_dyn = m->u_K_dyn = m->z_K = NAN;
	m->stiffness_agree = 1;
	if (isfinite(J_geom) && J_geom > 0) {
		double uJ = isfinite(u_J_geom) ? u_J_geom : 0;
		m->ratio = m->J_eff / J_geom;
		m->u_ratio = m->ratio * hypot(m->u_J_eff / m->J_eff, uJ / J_geom);
		m->K_dyn = J_geom * wn2;
		m->u_K_dyn = sqrt(VAR2(2 * J_geom * sg, 2 * J_geom * wd) + w4 * uJ * uJ);
		double uc = hypot(m->u_K_dyn, uK);
		m->z_K = uc > 0 ? (m->K_dyn - K) / uc : (m->K_dyn == K ? 0 : INFINITY);
		m->stiffness_agree = fabs(m->z_K) <= WHISKER_W10_Z;
		if (!m->stiffness_agree)
			whisker_warn_stiffness_(&m->warn, K, m->K_dyn, m->z_K, m->ratio);
	}
#undef VAR2
	whisker_freqs f;
	whisker_frequencies(K, m->B, m->J_eff, &f);
	m->fr = f.has_fr ? f.fr : NAN;
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* The table of modules a fit of n reads                               */

void whisker_n_table_free(whisker_n_table *t)
{
	free(t->rows);
	free(t->src);
	memset(t, 0, sizeof *t);
}

static whisker_status n_push(whisker_n_table *t, whisker_error *err)
{
	if (t->m < t->cap)
		return WHISKER_OK;
	size_t cap = t->cap ? 2 * t->cap : 16;
	whisker_n_row *nr = realloc(t->rows, cap * sizeof *nr);
	if (nr)
		t->rows = nr;
	whisker_n_src *ns = realloc(t->src, cap * sizeof *ns);
	if (ns)
		t->src = ns;
	if (!nr || !ns)
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	t->cap = cap;
	return WHISKER_OK;
}

whisker_status whisker_n_table_read(whisker_n_table *t, const char *path, double D, double h,
                                    int skip_bad, whisker_error *err)
{
	static const char *const mod_alias[] = { "preset", "name", NULL };
	static const char *const e_alias[] = { "E1", NULL };
	static const char *const mu_alias[] = { "mu1", NULL };
	enum { opt = WHISKER_LOG_EMPTY_NAN }; /* an empty cell: not given */
	static const whisker_log_col spec[9] = {
		{ .name = "module", .aliases = mod_alias, .flags = WHISKER_LOG_TEXT },
		{ .name = "modulus", .aliases = e_alias, .si_unit = "Pa", .flags = opt },
		{ .name = "viscosity", .aliases = mu_alias, .si_unit = "Pa s", .flags = opt },
		{ .name = "k1", .si_unit = "N m/rad", .flags = opt },
		{ .name = "b1", .si_unit = "N m s/rad", .flags = opt },
		{ .name = "u_k1", .si_unit = "N m/rad", .flags = opt },
		{ .name = "u_b1", .si_unit = "N m s/rad", .flags = opt },
		{ .name = "membrane_diameter", .si_unit = "m", .flags = opt },
		{ .name = "membrane_thickness", .si_unit = "m", .flags = opt },
	};
	whisker_log_opts lo;
	whisker_log_stream *ls;
	whisker_status st;
	double v[9];

	whisker_log_defaults(&lo);
	lo.skip_bad_rows = skip_bad;
	if ((st = whisker_log_open(&ls, path, spec, 9, &lo, err)))
		return st;
	const whisker_log *li = whisker_log_info(ls);
	if ((li->column[3] < 0 || li->column[1] < 0) && (li->column[4] < 0 || li->column[2] < 0))
		st = whisker_fail(err, WHISKER_EDATA, li->path, li->header_line, NULL,
		                  "need columns modulus and k1, or viscosity and b1");
	while (!st) {
		int got;
		if ((st = whisker_log_next(ls, &got, v, err)) || !got || (st = n_push(t, err)))
			break;
		whisker_n_row *r = &t->rows[t->m];
		whisker_n_src *q = &t->src[t->m];
		r->E1 = v[1]; r->mu1 = v[2]; r->k1 = v[3]; r->b1 = v[4];
		r->u_k1 = v[5]; r->u_b1 = v[6];
		r->D = isnan(v[7]) ? D : v[7];
		r->h = isnan(v[8]) ? h : v[8];
		snprintf(q->file, sizeof q->file, "%s", li->path);
		q->line = whisker_log_line(ls);
		if (li->column[0] >= 0)
			snprintf(q->name, sizeof q->name, "%s", whisker_log_text(ls, 0));
		else
			snprintf(q->name, sizeof q->name, "%.40s:%ld", li->path, q->line);
		t->m++;
	}
	t->skipped += li->skipped;
	_Static_assert(sizeof t->skipped_line == sizeof li->skipped_line, "skipped_line sizes");
	memcpy(t->skipped_line, li->skipped_line, sizeof t->skipped_line);
	whisker_log_close(ls);
	return st;
}

whisker_status whisker_n_table_locate(const whisker_n_table *t, whisker_status st,
                                      whisker_error *err)
{
	if (st && !err->file[0] && err->line > 0 && (size_t)err->line <= t->m) {
		const whisker_n_src *q = &t->src[err->line - 1];
		snprintf(err->file, sizeof err->file, "%s", q->file);
		err->line = q->line;
	}
	return st;
}
