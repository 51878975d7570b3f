/* whisker-fit - identify the follicle from lab logs (SPEC.md, MODEL.md
 * sections 2, 4, 7, 9): `scale` (k1 from torque vs angle), `impulse`
 * (sigma, fd, zeta, B, K_dyn / J_eff from a ring-down), `module` (both),
 * `n` (boundary constant across modules).  Thin front end: columns are
 * read with whisker_csv_*, the fits are libwhisker's. */
#include "whisker.h"
#include "common.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <sysexits.h>
#include <unistd.h>

enum { OPT_ARM = CLI_OPT_PROG, OPT_FROM, OPT_TO, OPT_STIFF, OPT_UJ, OPT_UK, OPT_NODRIFT,
       OPT_NOINT, OPT_SIGNAL, OPT_ANGLE, OPT_SCALEF, OPT_IMPULSEF, OPT_PLOT };

static const struct option prog_opts[] = {
	{ "arm", required_argument, NULL, OPT_ARM },
	{ "from", required_argument, NULL, OPT_FROM },
	{ "to", required_argument, NULL, OPT_TO },
	{ "stiffness", required_argument, NULL, OPT_STIFF },
	{ "u-inertia", required_argument, NULL, OPT_UJ },
	{ "u-stiffness", required_argument, NULL, OPT_UK },
	{ "no-drift", no_argument, NULL, OPT_NODRIFT },
	{ "no-intercept", no_argument, NULL, OPT_NOINT },
	{ "signal", required_argument, NULL, OPT_SIGNAL },
	{ "angle-column", required_argument, NULL, OPT_ANGLE },
	{ "scale", required_argument, NULL, OPT_SCALEF },
	{ "impulse", required_argument, NULL, OPT_IMPULSEF },
	{ "plot", required_argument, NULL, OPT_PLOT },
	{ 0, 0, 0, 0 }
};

typedef struct {
	cli c;
	const char *cmd;
	double arm, from, to, K, uK, uJ;
	int drift, intercept;
	const char *signal, *angle_col, *scale_file, *impulse_file, *plot;
	int plot_svg;
	char **files;
	int nfiles;
} options;

static void help(void)
{
	printf("Usage: whisker-fit scale   [OPTIONS] [FILE...]   stiffness from scale logs\n"
	       "       whisker-fit impulse [OPTIONS] [FILE...]   damping, frequency, inertia from ring-downs\n"
	       "       whisker-fit module  --scale S.csv --impulse I.csv [OPTIONS]   both, one module\n"
	       "       whisker-fit n       [OPTIONS] [FILE...]   boundary constant n across modules\n"
	       "FILE is a CSV log; none or - reads standard input.\n\n"
	       "Fit options:\n"
	       "      --arm LENGTH       moment arm of the scale reading (m; default 0.17)\n"
	       "      --from TIME, --to TIME   ring-down window (s; default: the free decay\n"
	       "                         after the largest excursion, to the end)\n"
	       "      --stiffness K      static stiffness for J_eff = K/(wd^2+sigma^2) (N m/rad)\n"
	       "      --u-stiffness U, --u-inertia U   their standard uncertainties\n"
	       "      --no-drift         do not fit a linear drift\n"
	       "      --no-intercept     scale: report K of T = K theta (default T = K theta + T0)\n"
	       "      --signal COL       ring-down signal column (default theta, x or v)\n"
	       "      --angle-column COL scale angle column (default angle)\n"
	       "      --scale FILE, --impulse FILE   inputs of `module`\n"
	       "      --plot FILE        draw data, fit and residuals with gnuplot into FILE\n"
	       "                         (.png or .svg; scale, impulse or module, one input)\n\n");
	cli_help_params(stdout);
	putchar('\n');
	cli_help_common(stdout);
	printf("\nExit status: 0 ok, 1 no solution / fit did not converge / warning under\n"
	       "--strict, 64 usage, 65 bad data, 66 cannot open input, 69 gnuplot (--plot)\n"
	       "not found, 70 gnuplot failed, 73 cannot create output, 74 I/O error.\n"
	       "See whisker-fit(1).\n");
}

static void parse_options(int argc, char **argv, options *o)
{
	const struct option *opts = cli_options(prog_opts, 1);
	int opt;

	cli_init(&o->c, "whisker-fit");
	o->arm = 0.17; o->from = o->to = o->K = o->uK = o->uJ = NAN;
	o->drift = 1; o->intercept = 1;
	opterr = 0;
	while ((opt = getopt_long(argc, argv, ":o:", opts, NULL)) != -1) {
		if (opt == CLI_OPT_HELP) {
			help();
			exit(cli_exit_stdout(&o->c));
		}
		if (opt == '?')
			cli_usage(&o->c, "unknown option %s", argv[optind - 1]);
		if (opt == ':')
			cli_usage(&o->c, "option %s needs a value", argv[optind - 1]);
		switch (opt) {
		case OPT_ARM: o->arm = cli_quantity(&o->c, "arm", optarg, "m"); break;
		case OPT_FROM: o->from = cli_quantity(&o->c, "from", optarg, "s"); break;
		case OPT_TO: o->to = cli_quantity(&o->c, "to", optarg, "s"); break;
		case OPT_STIFF: o->K = cli_quantity(&o->c, "stiffness", optarg, "N m/rad"); break;
		case OPT_UK: o->uK = cli_quantity(&o->c, "u-stiffness", optarg, "N m/rad"); break;
		case OPT_UJ: o->uJ = cli_quantity(&o->c, "u-inertia", optarg, "kg m2"); break;
		case OPT_NODRIFT: o->drift = 0; break;
		case OPT_NOINT: o->intercept = 0; break;
		case OPT_SIGNAL: o->signal = optarg; break;
		case OPT_ANGLE: o->angle_col = optarg; break;
		case OPT_SCALEF: o->scale_file = optarg; break;
		case OPT_IMPULSEF: o->impulse_file = optarg; break;
		case OPT_PLOT: o->plot = optarg; break;
		default:
			if (!cli_option(&o->c, opt, optarg))
				cli_usage(&o->c, "unhandled option %s", argv[optind - 1]);
		}
	}
	/* getopt_long permutes: options may come before or after the subcommand */
	if (optind >= argc)
		cli_usage(&o->c, "missing subcommand: scale, impulse, module or n");
	o->cmd = argv[optind++];
	if (strcmp(o->cmd, "scale") && strcmp(o->cmd, "impulse") && strcmp(o->cmd, "module") &&
	    strcmp(o->cmd, "n"))
		cli_usage(&o->c, "unknown subcommand \"%s\": expected scale, impulse, module or n", o->cmd);
	o->files = argv + optind;
	o->nfiles = argc - optind;
	if (o->plot) {
		const char *dot = strrchr(o->plot, '.');
		if (strpbrk(o->plot, "'\n\r"))
			cli_usage(&o->c, "--plot: the file name may not contain a single quote or a line break");
		if (!dot || (strcasecmp(dot, ".png") && strcasecmp(dot, ".svg")) || dot == o->plot ||
		    dot[-1] == '/')
			cli_usage(&o->c, "--plot: \"%s\": the name must end in .png or .svg", o->plot);
		o->plot_svg = !strcasecmp(dot, ".svg");
		if (!strcmp(o->cmd, "n"))
			cli_usage(&o->c, "--plot works with scale, impulse and module, not n");
		if (o->nfiles > 1)
			cli_usage(&o->c, "--plot draws one input: give one FILE");
	}
	if (!strcmp(o->cmd, "module") && (!o->scale_file || !o->impulse_file || o->nfiles))
		cli_usage(&o->c, "module needs --scale FILE and --impulse FILE and no other FILE");
	if (!(o->arm > 0))
		cli_usage(&o->c, "--arm must be positive");
}

/* ------------------------------------------------------------------ */
/* Reading columns                                                     */
/* ------------------------------------------------------------------ */

/* Two columns of one log, the phase of each row and its file line. */
typedef struct {
	double *v[2];
	int *ph;
	long *line;
	size_t n, cap;
	long hdr;          /* line of the header */
	char path[256];    /* as whisker_csv_path gives it */
} cols;

static void cols_free(cols *k)
{
	for (int i = 0; i < 2; i++)
		free(k->v[i]);
	free(k->ph);
	free(k->line);
	memset(k, 0, sizeof *k);
}

static whisker_status push(cols *k, const double *x, int ph, long line, whisker_error *err)
{
	if (k->n == k->cap) {
		size_t cap = k->cap ? 2 * k->cap : 1024;
		for (int i = 0; i < 2; i++) {
			double *p = realloc(k->v[i], cap * sizeof *p);
			if (!p)
				return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
			k->v[i] = p;
		}
		int *q = realloc(k->ph, cap * sizeof *q);
		if (q)
			k->ph = q;
		long *l = realloc(k->line, cap * sizeof *l);
		if (l)
			k->line = l;
		if (!q || !l)
			return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		k->cap = cap;
	}
	k->v[0][k->n] = x[0];
	k->v[1][k->n] = x[1];
	k->ph[k->n] = ph;
	k->line[k->n] = line;
	k->n++;
	return WHISKER_OK;
}

static long header_line(const whisker_csv *csv)
{
	long l = whisker_csv_line(csv);
	return l > 0 ? l : 1;
}

/* A library error names a sample (err->line = 1-based index) or the
 * whole record (0): give it the file and the line. */
static whisker_status locate(const cols *k, whisker_status st, whisker_error *err)
{
	if (st && !err->file[0]) {
		snprintf(err->file, sizeof err->file, "%s", k->path);
		err->line = err->line > 0 && (size_t)err->line <= k->n ? k->line[err->line - 1] : k->hdr;
	}
	return st;
}

/* A bad used cell: an error, or with --skip-bad-rows a skipped row. */
static int skip_row(options *o, whisker_status *st)
{
	if (*st == WHISKER_EDATA && o->c.skip_bad) {
		o->c.skipped++;
		*st = WHISKER_OK;
		return 1;
	}
	return 0;
}

static whisker_status no_rows(const cols *k, whisker_error *err)
{
	return whisker_fail(err, WHISKER_EDATA, k->path, k->hdr, NULL, "no data rows");
}

static const char *const t_alias[] = { "time", NULL };
static const char *const load_alias[] = { "mass", "weight", NULL };

/* Ring-down: t and the signal. */
static whisker_status read_impulse(options *o, const char *path, cols *k, whisker_error *err)
{
	whisker_csv *csv;
	whisker_status st = whisker_csv_open(&csv, path, err);
	long ct = -1, cy = -1;
	if (st)
		return st;
	snprintf(k->path, sizeof k->path, "%s", whisker_csv_path(csv));
	k->hdr = header_line(csv);
	st = whisker_csv_find(csv, "t", t_alias, 1, &ct, err);
	if (!st && o->signal)
		st = whisker_csv_find(csv, o->signal, NULL, 1, &cy, err);
	if (!st && !o->signal) {
		static const char *const names[] = { "theta", "x", "v" };
		static const char *const units[] = { "rad", "m", "V" };
		static const char *const v_alias[] = { "voltage", NULL };
		static const char *const x_alias[] = { "displacement", NULL };
		for (int i = 0; i < 3 && !st; i++) {
			long c2 = -1;
			st = whisker_csv_find(csv, names[i], i == 2 ? v_alias : i == 1 ? x_alias : NULL, 0, &c2, err);
			if (!st && c2 >= 0) {
				if (cy >= 0)
					st = whisker_fail(err, WHISKER_EDATA, k->path, k->hdr, NULL,
					                  "two signal columns (\"%s\" and \"%s\"): choose one with --signal",
					                  whisker_csv_colname(csv, (size_t)cy), whisker_csv_colname(csv, (size_t)c2));
				cy = c2;
				if (!st)
					st = whisker_csv_set_unit(csv, (size_t)c2, units[i], err);
			}
		}
		if (!st && cy < 0)
			st = whisker_fail(err, WHISKER_EDATA, k->path, k->hdr, NULL,
			                  "no signal column: expected theta, x or v (or --signal)");
	}
	if (!st)
		st = whisker_csv_set_unit(csv, (size_t)ct, "s", err);
	while (!st) {
		int got;
		double x[2];
		if ((st = whisker_csv_next(csv, &got, err)) || !got)
			break;
		if ((st = whisker_csv_number(csv, (size_t)ct, &x[0], err)) ||
		    (st = whisker_csv_number(csv, (size_t)cy, &x[1], err))) {
			if (skip_row(o, &st))
				continue;
			break;
		}
		st = push(k, x, 0, whisker_csv_line(csv), err);
	}
	whisker_csv_close(csv);
	if (!st && !k->n)
		st = no_rows(k, err);
	return st;
}

/* Scale log: angle (rad), torque (N m) from load/force/torque; phase. */
static whisker_status read_scale(options *o, const char *path, cols *k, int *has_phase,
                                 whisker_error *err)
{
	whisker_csv *csv;
	whisker_status st = whisker_csv_open(&csv, path, err);
	long ca = -1, cl = -1, cf = -1, cq = -1, cp = -1;
	if (st)
		return st;
	snprintf(k->path, sizeof k->path, "%s", whisker_csv_path(csv));
	k->hdr = header_line(csv);
	st = whisker_csv_find(csv, o->angle_col ? o->angle_col : "angle", NULL, 1, &ca, err);
	if (!st) st = whisker_csv_set_unit(csv, (size_t)ca, "rad", err);
	if (!st) st = whisker_csv_find(csv, "load", load_alias, 0, &cl, err);
	if (!st) st = whisker_csv_find(csv, "force", NULL, 0, &cf, err);
	if (!st) st = whisker_csv_find(csv, "torque", NULL, 0, &cq, err);
	if (!st) st = whisker_csv_find(csv, "phase", NULL, 0, &cp, err);
	int nk = (cl >= 0) + (cf >= 0) + (cq >= 0);
	if (!st && nk != 1)
		st = whisker_fail(err, WHISKER_EDATA, k->path, k->hdr, NULL, nk ?
		                  "several reading columns (load, force, torque): keep one" :
		                  "no column \"load\" (nor \"force\" or \"torque\")");
	whisker_scale_kind kind = cl >= 0 ? WHISKER_SCALE_LOAD : cf >= 0 ? WHISKER_SCALE_FORCE : WHISKER_SCALE_TORQUE;
	long cr = cl >= 0 ? cl : cf >= 0 ? cf : cq;
	if (!st)
		st = whisker_csv_set_unit(csv, (size_t)cr, kind == WHISKER_SCALE_LOAD ? "kg" :
		                          kind == WHISKER_SCALE_FORCE ? "N" : "N m", err);
	*has_phase = cp >= 0;
	while (!st) {
		int got, ph = 0;
		double x[2], rd;
		if ((st = whisker_csv_next(csv, &got, err)) || !got)
			break;
		if ((st = whisker_csv_number(csv, (size_t)ca, &x[0], err)) ||
		    (st = whisker_csv_number(csv, (size_t)cr, &rd, err))) {
			if (skip_row(o, &st))
				continue;
			break;
		}
		if (cp >= 0) {
			const char *f = whisker_csv_field(csv, (size_t)cp);
			if (!strcasecmp(f, "load") || !strcasecmp(f, "loading"))
				ph = WHISKER_PHASE_LOAD;
			else if (!strcasecmp(f, "unload") || !strcasecmp(f, "unloading"))
				ph = WHISKER_PHASE_UNLOAD;
			else {
				st = whisker_fail(err, WHISKER_EDATA, k->path, whisker_csv_line(csv),
				                  whisker_csv_colname(csv, (size_t)cp),
				                  *f ? "expected load or unload: \"%s\"" : "empty cell", f);
				if (skip_row(o, &st))
					continue;
				break;
			}
		}
		x[1] = whisker_scale_torque(kind, rd, o->arm);
		st = push(k, x, ph, whisker_csv_line(csv), err);
	}
	whisker_csv_close(csv);
	if (!st && !k->n)
		st = no_rows(k, err);
	return st;
}

/* ------------------------------------------------------------------ */
/* --plot: gnuplot, started with fork + execvp, script on its stdin    */
/* ------------------------------------------------------------------ */

/* At most this many points of a record go into a plot (evenly strided). */
#define PLOT_MAXPTS 20000

/* A gnuplot single-quoted string: '' stands for ', control characters
 * become '?'. */
static void gp_str(FILE *f, const char *s)
{
	fputc('\'', f);
	for (; *s; s++) {
		if (*s == '\'')
			fputs("''", f);
		else
			fputc((unsigned char)*s < 0x20 ? '?' : *s, f);
	}
	fputc('\'', f);
}

static void gp_num(FILE *f, double x)
{
	char b[WHISKER_NUMBUF];
	if (!isfinite(x)) {
		fputs("NaN", f);
		return;
	}
	whisker_format_double(x, 10, b);
	fputs(b, f);
}

static void plot_scale(FILE *f, const cols *k, const whisker_scale_fit *s, int intercept)
{
	double K = s->K, T0 = intercept ? s->T0 : 0;
	size_t q = k->n > PLOT_MAXPTS ? (k->n + PLOT_MAXPTS - 1) / PLOT_MAXPTS : 1;
	fputs("$sdata << EOD\n", f);
	for (size_t i = 0; i < k->n; i += q) {
		double th = k->v[0][i], T = k->v[1][i];
		gp_num(f, th); fputc(' ', f); gp_num(f, T); fputc(' ', f);
		gp_num(f, T - (K * th + T0)); fputc(' ', f);
		fprintf(f, "%d\n", k->ph[i] == WHISKER_PHASE_UNLOAD ? 2 : 1);
	}
	fputs("EOD\n$sfit << EOD\n", f);
	gp_num(f, s->angle_min); fputc(' ', f); gp_num(f, K * s->angle_min + T0); fputc('\n', f);
	gp_num(f, s->angle_max); fputc(' ', f); gp_num(f, K * s->angle_max + T0); fputs("\nEOD\n", f);
}

static void plot_scale_cmds(FILE *f, const whisker_scale_fit *s)
{
	char b[WHISKER_NUMBUF];
	whisker_format_double(s->K, 6, b);
	fputs("set xlabel 'angle (rad)'\nset ylabel 'torque (N m)'\nset key top left\n"
	      "plot $sdata using 1:2:4 with points pt 7 ps 0.7 lc variable title 'scale log (loading, unloading)', \\\n"
	      "     $sfit using 1:2 with lines lw 2 lc rgb '#d62728' title ", f);
	fprintf(f, "'fit: K = %s N m/rad'\n", b);
	fputs("set ylabel 'residual (N m)'\nunset key\n"
	      "plot $sdata using 1:3:4 with points pt 7 ps 0.7 lc variable, 0 with lines lc rgb 'gray'\n", f);
}

static void plot_rd(FILE *f, const cols *k, const whisker_rd_fit *r)
{
	size_t q = k->n > PLOT_MAXPTS ? (k->n + PLOT_MAXPTS - 1) / PLOT_MAXPTS : 1;
	fputs("$rdata << EOD\n", f);
	for (size_t i = 0; i < k->n; i += q) {
		gp_num(f, k->v[0][i]); fputc(' ', f); gp_num(f, k->v[1][i]); fputc('\n', f);
	}
	fputs("EOD\n$rfit << EOD\n", f);
	size_t m = r->i1 - r->i0;
	q = m > PLOT_MAXPTS ? (m + PLOT_MAXPTS - 1) / PLOT_MAXPTS : 1;
	for (size_t i = r->i0; i < r->i1 && i < k->n; i += q) {
		double t = k->v[0][i], mv = whisker_rd_eval(r, t);
		gp_num(f, t); fputc(' ', f); gp_num(f, mv); fputc(' ', f);
		gp_num(f, k->v[1][i] - mv); fputc('\n', f);
	}
	fputs("EOD\n", f);
}

static void plot_rd_cmds(FILE *f, const whisker_rd_fit *r)
{
	char b1[WHISKER_NUMBUF], b2[WHISKER_NUMBUF], b3[WHISKER_NUMBUF];
	whisker_format_double(r->sigma, 5, b1);
	whisker_format_double(r->fd, 6, b2);
	whisker_format_double(r->zeta, 4, b3);
	fputs("set xlabel 't (s)'\nset ylabel 'signal'\nset key top right\n"
	      "plot $rdata using 1:2 with lines lc rgb 'gray40' title 'ring-down', \\\n"
	      "     $rfit using 1:2 with lines lw 1.5 lc rgb '#d62728' title ", f);
	if (r->model == WHISKER_RD_OSCILLATING)
		fprintf(f, "'fit: sigma = %s 1/s, fd = %s Hz, zeta = %s'\n", b1, b2, b3);
	else
		fprintf(f, "'exponential fit: sigma = %s 1/s'\n", b1);
	fputs("set ylabel 'residual'\nunset key\n"
	      "plot $rfit using 1:3 with lines lc rgb 'gray40', 0 with lines lc rgb 'black'\n", f);
}

/* A temporary name beside path, created (0600, then the mode of a new
 * file); NULL and errno on failure. */
static char *plot_temp(const char *path)
{
	const char *slash = strrchr(path, '/');
	size_t dlen = slash ? (size_t)(slash - path) + 1 : 0;
	size_t len = strlen(path) + 16;
	char *t = malloc(len);
	if (!t)
		return NULL;
	snprintf(t, len, "%.*s.%s.XXXXXX", (int)dlen, path, path + dlen);
	int fd = whisker_temp_create(t); /* removed by a fatal signal */
	if (fd < 0) {
		int e = errno;
		free(t);
		errno = e;
		return NULL;
	}
	mode_t mask = umask(0);
	umask(mask);
	if (fchmod(fd, 0666 & ~mask) != 0) { /* best effort */ }
	close(fd);
	return t;
}

/* Run gnuplot on script (which writes tmp); rename tmp over o->plot on
 * success.  Returns 0, or an exit code after printing one line. */
static int gnuplot_run(options *o, const char *tmp, const char *script, size_t len)
{
	int in[2], ex[2], e = 0;
	FILE *errf = tmpfile();
	if (!errf || pipe(in) || pipe(ex)) {
		cli_errorf(&o->c, "--plot: cannot start gnuplot: %s", strerror(errno));
		if (errf)
			fclose(errf);
		return EX_OSERR;
	}
	fcntl(in[1], F_SETFD, FD_CLOEXEC);
	fcntl(ex[0], F_SETFD, FD_CLOEXEC);
	fcntl(ex[1], F_SETFD, FD_CLOEXEC);
	fflush(stderr);
	pid_t pid = fork();
	if (pid < 0) {
		cli_errorf(&o->c, "--plot: cannot start gnuplot: %s", strerror(errno));
		close(in[0]); close(in[1]); close(ex[0]); close(ex[1]);
		fclose(errf);
		return EX_OSERR;
	}
	if (pid == 0) {
		/* gnuplot's own output and messages never reach our stdout */
		char *const argv[] = { "gnuplot", "-d", NULL };
		dup2(in[0], 0);
		dup2(fileno(errf), 1);
		dup2(fileno(errf), 2);
		execvp("gnuplot", argv);
		e = errno;
		if (write(ex[1], &e, sizeof e) < 0) { /* nothing more to do */ }
		_exit(127);
	}
	close(in[0]);
	close(ex[1]);
	ssize_t got;
	while ((got = read(ex[0], &e, sizeof e)) < 0 && errno == EINTR)
		;
	close(ex[0]);
	int status = 0, rc = 0;
	if (got == (ssize_t)sizeof e) {
		close(in[1]);
		waitpid(pid, &status, 0);
		if (e == ENOENT)
			cli_errorf(&o->c, "--plot needs gnuplot, which is not on PATH (Debian: apt-get install gnuplot-nox)");
		else
			cli_errorf(&o->c, "--plot: cannot run gnuplot: %s", strerror(e));
		fclose(errf);
		return EX_UNAVAILABLE;
	}
	/* gnuplot may stop reading (an error in the script): no SIGPIPE */
	struct sigaction ign, old;
	memset(&ign, 0, sizeof ign);
	ign.sa_handler = SIG_IGN;
	sigaction(SIGPIPE, &ign, &old);
	for (size_t off = 0; off < len;) {
		ssize_t w = write(in[1], script + off, len - off);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			break;
		off += (size_t)w;
	}
	close(in[1]);
	sigaction(SIGPIPE, &old, NULL);
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	struct stat sb;
	if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || stat(tmp, &sb) || sb.st_size == 0) {
		char line[300] = "";
		rewind(errf);
		while (fgets(line, sizeof line, errf) && strspn(line, " \t\n^") == strlen(line))
			;
		line[strcspn(line, "\n")] = '\0';
		if (WIFEXITED(status))
			cli_errorf(&o->c, "--plot: gnuplot failed (exit %d)%s%s", WEXITSTATUS(status),
			           line[0] ? ": " : "", line);
		else
			cli_errorf(&o->c, "--plot: gnuplot killed by signal %d", WTERMSIG(status));
		rc = EX_SOFTWARE;
	} else if (whisker_temp_commit(tmp, o->plot) != 0) {
		cli_errorf(&o->c, "cannot create %s: %s", o->plot, strerror(errno));
		rc = EX_CANTCREAT;
	}
	fclose(errf);
	return rc;
}

/* Draw the scale fit (s, ks), the ring-down fit (r, kr) or both. */
static int make_plot(options *o, const char *title, const cols *ks, const whisker_scale_fit *s,
                     const cols *kr, const whisker_rd_fit *r)
{
	char *tmp = plot_temp(o->plot);
	if (!tmp) {
		cli_errorf(&o->c, "cannot create %s: %s", o->plot, strerror(errno));
		return EX_CANTCREAT;
	}
	char *script = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&script, &len);
	if (!f) {
		whisker_temp_discard(tmp);
		free(tmp);
		cli_errorf(&o->c, "--plot: out of memory");
		return EX_OSERR;
	}
	int two = s && r;
	fprintf(f, "set terminal %s size %d,%d noenhanced font ',10'\nset output ",
	        o->plot_svg ? "svg dynamic" : "pngcairo", two ? 1200 : 900, two ? 800 : 720);
	gp_str(f, tmp);
	fputs("\nset encoding utf8\nset grid\n", f);
	if (s)
		plot_scale(f, ks, s, o->intercept);
	if (r)
		plot_rd(f, kr, r);
	fprintf(f, "set multiplot layout 2,%d columnsfirst title ", two ? 2 : 1);
	gp_str(f, title);
	fputc('\n', f);
	if (s)
		plot_scale_cmds(f, s);
	if (r)
		plot_rd_cmds(f, r);
	fputs("unset multiplot\nunset output\n", f);
	int bad = ferror(f);
	fclose(f);
	int rc = bad ? (cli_errorf(&o->c, "--plot: out of memory"), EX_OSERR) :
	         gnuplot_run(o, tmp, script, len);
	if (rc)
		whisker_temp_discard(tmp);
	free(script);
	free(tmp);
	return rc;
}

/* ------------------------------------------------------------------ */
/* Subcommands                                                         */
/* ------------------------------------------------------------------ */

static int strict_check(options *o, const whisker_warnings *w, const char *where)
{
	if (!w->mask)
		return 0;
	if (o->c.strict) {
		whisker_error e;
		int code = 1;
		while (!(w->mask & (1u << code)))
			code++;
		whisker_fail(&e, WHISKER_ENOSOLUTION, NULL, 0, NULL, "%s: --strict: warning W%02d: %s",
		             where, code, w->text[code]);
		return cli_fail(&o->c, WHISKER_ENOSOLUTION, &e);
	}
	cli_warnings(&o->c, w, where);
	return 0;
}

/* A failed --plot: discard the pending output, return the code. */
static int plot_failed(options *o, int rc)
{
	if (o->c.w) {
		whisker_writer_close(o->c.w, 0, NULL);
		o->c.w = NULL;
	}
	return rc;
}

static void num(whisker_writer *w, double x)
{
	if (isfinite(x))
		whisker_writer_num(w, x);
	else
		whisker_writer_null(w);
}

static whisker_status design(options *o, whisker_design *d, whisker_error *err)
{
	whisker_design_defaults(d);
	return cli_apply_design(&o->c, d, NULL, err);
}

static int given(const cli *c, const char *name)
{
	long id = whisker_param_lookup(name);
	for (size_t k = 0; k < c->nset; k++)
		if ((long)c->set_id[k] == id)
			return 1;
	return 0;
}

static const char *const scale_cols[] = {
	"file", "K", "u_K", "k1", "u_k1", "T0", "u_T0", "t_T0", "r2", "K_load", "u_K_load",
	"K_unload", "u_K_unload", "hysteresis", "linearity", "angle_min", "angle_max", "n", "u_n",
	"warnings"
};

static void scale_opts(const whisker_design *d, const options *o, whisker_scale_opts *so)
{
	whisker_scale_defaults(so);
	so->intercept = o->intercept;
	so->k2ell2 = d->sens.k2 * d->geom.ell * d->geom.ell;
	so->E1 = d->memb.E1;
	so->D = d->geom.D;
	so->h = d->geom.h;
}

static void write_scale(whisker_writer *w, const char *path, const whisker_scale_fit *s)
{
	char codes[256];
	whisker_writer_str(w, path);
	num(w, s->K); num(w, s->u_K); num(w, s->k1); num(w, s->u_k1);
	num(w, s->T0); num(w, s->u_T0); num(w, s->t_T0); num(w, s->r2);
	num(w, s->has_branches ? s->load.K : NAN); num(w, s->has_branches ? s->load.u_K : NAN);
	num(w, s->has_branches ? s->unload.K : NAN); num(w, s->has_branches ? s->unload.u_K : NAN);
	num(w, s->hyst_pct); num(w, s->lin_pct); num(w, s->angle_min); num(w, s->angle_max);
	num(w, s->n); num(w, s->u_n);
	whisker_warnings_codes(&s->warn, codes, sizeof codes);
	whisker_writer_str(w, codes);
}

/* Read and fit one scale log; k keeps the data (caller frees). */
static whisker_status fit_scale_file(options *o, const whisker_design *d, const char *path,
                                     cols *k, whisker_scale_fit *s, whisker_error *err)
{
	int has_phase = 0;
	whisker_scale_opts so;
	whisker_status st = read_scale(o, path, k, &has_phase, err);
	scale_opts(d, o, &so);
	if (!st) {
		st = whisker_fit_scale(k->v[0], k->v[1], has_phase ? k->ph : NULL, k->n, &so, s, err);
		st = locate(k, st, err);
	}
	return st;
}

static int run_scale(options *o)
{
	whisker_design d;
	whisker_error err;
	whisker_status st = design(o, &d, &err);
	const char *stdin_only[] = { "-" };
	char **files = o->nfiles ? o->files : (char **)stdin_only;
	int nf = o->nfiles ? o->nfiles : 1;
	if (st)
		return cli_fail(&o->c, st, &err);
	if (!given(&o->c, "modulus") && !o->c.preset)
		d.memb.E1 = NAN;
	st = cli_open_output(&o->c, sizeof scale_cols / sizeof *scale_cols, scale_cols, &err);
	for (int i = 0; i < nf && !st; i++) {
		whisker_scale_fit s;
		cols k = { 0 };
		whisker_error_clear(&err);
		st = fit_scale_file(o, &d, files[i], &k, &s, &err);
		int rc = st ? 0 : strict_check(o, &s.warn, k.path);
		if (!st && !rc && o->plot && (rc = make_plot(o, k.path, &k, &s, NULL, NULL)))
			rc = plot_failed(o, rc);
		cols_free(&k);
		if (st)
			break;
		if (rc)
			return rc;
		write_scale(o->c.w, files[i], &s);
		st = whisker_writer_endrow(o->c.w, &err);
	}
	return cli_finish(&o->c, st, &err);
}

static const char *const rd_cols[] = {
	"file", "model", "sigma", "u_sigma", "fd", "u_fd", "fn", "u_fn", "zeta", "u_zeta", "Q", "u_Q",
	"logdec", "u_logdec", "ts", "u_ts", "ts_eps", "cycles", "peaks", "rms", "r2", "t_from", "t_to",
	"samples", "clipped", "J", "B", "u_B", "b1", "u_b1", "K_dyn", "u_K_dyn", "J_eff", "u_J_eff",
	"warnings"
};

static void rd_opts(options *o, const whisker_design *d, whisker_rd_opts *ro)
{
	whisker_rd_defaults(ro);
	ro->t_from = o->from;
	ro->t_to = o->to;
	ro->drift = o->drift;
	ro->settle = d->settle;
	ro->b2ell2 = d->sens.b2 * d->geom.ell * d->geom.ell;
	ro->K = o->K;
	ro->u_K = o->uK;
	if (given(&o->c, "inertia")) {
		ro->J = d->J;
	} else {
		ro->J = whisker_inertia_geometry(d);
		/* geometry from a preset or options counts as given; W12 otherwise */
		ro->J_from_geometry = !o->c.preset && !given(&o->c, "whisker-diameter") &&
		                      !given(&o->c, "length");
	}
	ro->u_J = o->uJ;
	ro->medium_known = o->c.medium >= 0 || given(&o->c, "inertia");
}

/* Read and fit one ring-down; k keeps the data (caller frees). */
static whisker_status fit_rd_file(options *o, const whisker_rd_opts *ro, const char *path,
                                  cols *k, whisker_rd_fit *r, whisker_error *err)
{
	whisker_status st = read_impulse(o, path, k, err);
	if (!st) {
		st = whisker_fit_ringdown(k->v[0], k->v[1], k->n, ro, r, err);
		st = locate(k, st, err);
	}
	return st;
}

static void write_rd(whisker_writer *w, const char *path, const whisker_rd_fit *r)
{
	char codes[256];
	whisker_writer_str(w, path);
	whisker_writer_str(w, r->model == WHISKER_RD_OSCILLATING ? "oscillating" : "exponential");
	num(w, r->sigma); num(w, r->u_sigma); num(w, r->fd); num(w, r->u_fd);
	num(w, r->fn); num(w, r->u_fn); num(w, r->zeta); num(w, r->u_zeta);
	num(w, r->Q); num(w, r->u_Q); num(w, r->logdec); num(w, r->u_logdec);
	num(w, r->ts); num(w, r->u_ts); num(w, r->ts_eps); num(w, r->cycles);
	num(w, r->peaks); num(w, r->rms); num(w, r->r2); num(w, r->t0); num(w, r->t1);
	num(w, (double)r->n_used); num(w, (double)r->n_clipped);
	num(w, r->J); num(w, r->B); num(w, r->u_B); num(w, r->b1); num(w, r->u_b1);
	num(w, r->K_dyn); num(w, r->u_K_dyn); num(w, r->J_eff); num(w, r->u_J_eff);
	whisker_warnings_codes(&r->warn, codes, sizeof codes);
	whisker_writer_str(w, codes);
}

static int run_impulse(options *o)
{
	whisker_design d;
	whisker_error err;
	whisker_rd_opts ro;
	whisker_status st = design(o, &d, &err);
	const char *stdin_only[] = { "-" };
	char **files = o->nfiles ? o->files : (char **)stdin_only;
	int nf = o->nfiles ? o->nfiles : 1;
	if (st)
		return cli_fail(&o->c, st, &err);
	rd_opts(o, &d, &ro);
	st = cli_open_output(&o->c, sizeof rd_cols / sizeof *rd_cols, rd_cols, &err);
	for (int i = 0; i < nf && !st; i++) {
		whisker_rd_fit r;
		cols k = { 0 };
		whisker_error_clear(&err);
		st = fit_rd_file(o, &ro, files[i], &k, &r, &err);
		int rc = st ? 0 : strict_check(o, &r.warn, k.path);
		if (!st && !rc && o->plot && (rc = make_plot(o, k.path, NULL, NULL, &k, &r)))
			rc = plot_failed(o, rc);
		cols_free(&k);
		if (st)
			break;
		if (rc)
			return rc;
		write_rd(o->c.w, files[i], &r);
		st = whisker_writer_endrow(o->c.w, &err);
	}
	return cli_finish(&o->c, st, &err);
}

static const char *const mod_cols[] = {
	"K", "u_K", "k1", "u_k1", "sigma", "u_sigma", "fd", "u_fd", "zeta", "u_zeta", "J_eff",
	"u_J_eff", "B", "u_B", "b1", "u_b1", "J", "J_ratio", "u_J_ratio", "K_dyn", "u_K_dyn",
	"z_K", "fr", "n", "u_n", "warnings"
};

static int run_module(options *o)
{
	whisker_design d;
	whisker_error err;
	whisker_rd_opts ro;
	whisker_scale_fit s;
	whisker_rd_fit r;
	whisker_module_fit m;
	cols ks = { 0 }, kr = { 0 };
	int rc = 0;
	whisker_status st = design(o, &d, &err);
	if (st)
		return cli_fail(&o->c, st, &err);
	if (!given(&o->c, "modulus") && !o->c.preset)
		d.memb.E1 = NAN;
	whisker_error_clear(&err);
	st = fit_scale_file(o, &d, o->scale_file, &ks, &s, &err);
	if (!st) {
		rd_opts(o, &d, &ro);
		ro.K = s.K;
		ro.u_K = s.u_K;
		st = fit_rd_file(o, &ro, o->impulse_file, &kr, &r, &err);
	}
	if (!st) {
		st = whisker_fit_module(&s, &r, ro.J, isfinite(o->uJ) ? o->uJ : 0, ro.b2ell2, &m, &err);
		st = locate(&kr, st, &err);
	}
	if (st) {
		rc = cli_fail(&o->c, st, &err);
		goto out;
	}
	whisker_warnings all = m.warn;
	for (int c = 1; c < WHISKER_NWARN; c++) {
		const whisker_warnings *src[2] = { &s.warn, &r.warn };
		for (int j = 0; j < 2; j++)
			if ((src[j]->mask & (1u << c)) && !(all.mask & (1u << c)))
				whisker_warn(&all, c, (src[j]->severe >> c) & 1, "%s: %s",
				             j ? "impulse" : "scale", src[j]->text[c]);
	}
	if ((rc = strict_check(o, &all, "module")))
		goto out;
	if (o->plot) {
		char title[600];
		snprintf(title, sizeof title, "%s + %s", ks.path, kr.path);
		if ((rc = make_plot(o, title, &ks, &s, &kr, &r)))
			goto out;
	}
	st = cli_open_output(&o->c, sizeof mod_cols / sizeof *mod_cols, mod_cols, &err);
	if (!st) {
		whisker_writer *w = o->c.w;
		char codes[256];
		num(w, m.K); num(w, m.u_K); num(w, m.k1); num(w, m.u_k1);
		num(w, m.sigma); num(w, m.u_sigma); num(w, m.fd); num(w, m.u_fd);
		num(w, m.zeta); num(w, m.u_zeta); num(w, m.J_eff); num(w, m.u_J_eff);
		num(w, m.B); num(w, m.u_B); num(w, m.b1); num(w, m.u_b1);
		num(w, m.J_geom); num(w, m.ratio); num(w, m.u_ratio); num(w, m.K_dyn); num(w, m.u_K_dyn);
		num(w, m.z_K); num(w, m.fr); num(w, m.n); num(w, m.u_n);
		whisker_warnings_codes(&all, codes, sizeof codes);
		whisker_writer_str(w, codes);
		st = whisker_writer_endrow(w, &err);
	}
	rc = cli_finish(&o->c, st, &err);
out:
	cols_free(&ks);
	cols_free(&kr);
	return rc;
}

/* n: rows of (module), modulus, k1[, u_k1], viscosity, b1[, u_b1],
 * optional membrane_diameter, membrane_thickness (else the options). */
typedef struct {
	char name[64];
	char file[256];
	long line;
} n_src;

static int run_n(options *o)
{
	whisker_design d;
	whisker_error err;
	whisker_status st = design(o, &d, &err);
	const char *stdin_only[] = { "-" };
	char **files = o->nfiles ? o->files : (char **)stdin_only;
	int nf = o->nfiles ? o->nfiles : 1;
	whisker_n_row *rows = NULL;
	n_src *src = NULL;
	size_t m = 0, cap = 0;
	if (st)
		return cli_fail(&o->c, st, &err);
	for (int i = 0; i < nf && !st; i++) {
		whisker_csv *csv;
		long cm, ce, cv, ck, cb, cuk, cub, cd, ch;
		size_t m0 = m;
		static const char *const mod_alias[] = { "preset", "name", NULL };
		static const char *const e_alias[] = { "E1", NULL };
		static const char *const v_alias[] = { "mu1", NULL };
		if ((st = whisker_csv_open(&csv, files[i], &err)))
			break;
		const char *spec[] = { "module", "modulus", "viscosity", "k1", "b1", "u_k1", "u_b1",
		                       "membrane_diameter", "membrane_thickness" };
		const char *unit[] = { NULL, "Pa", "Pa s", "N m/rad", "N m s/rad", "N m/rad", "N m s/rad", "m", "m" };
		const char *const *al[] = { mod_alias, e_alias, v_alias, NULL, NULL, NULL, NULL, NULL, NULL };
		long *cc[] = { &cm, &ce, &cv, &ck, &cb, &cuk, &cub, &cd, &ch };
		long hdr = header_line(csv);
		for (int j = 0; j < 9 && !st; j++) {
			st = whisker_csv_find(csv, spec[j], al[j], 0, cc[j], &err);
			if (!st && *cc[j] >= 0 && unit[j])
				st = whisker_csv_set_unit(csv, (size_t)*cc[j], unit[j], &err);
		}
		if (!st && (ck < 0 || ce < 0) && (cb < 0 || cv < 0))
			st = whisker_fail(&err, WHISKER_EDATA, whisker_csv_path(csv), hdr, NULL,
			                  "need columns modulus and k1, or viscosity and b1");
		while (!st) {
			int got;
			if ((st = whisker_csv_next(csv, &got, &err)) || !got)
				break;
			if (m == cap) {
				cap = cap ? 2 * cap : 16;
				whisker_n_row *nr = realloc(rows, cap * sizeof *rows);
				if (nr)
					rows = nr;
				n_src *ns = realloc(src, cap * sizeof *src);
				if (ns)
					src = ns;
				if (!nr || !ns) {
					st = whisker_fail(&err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
					break;
				}
			}
			whisker_n_row *r = &rows[m];
			double *dst[] = { NULL, &r->E1, &r->mu1, &r->k1, &r->b1, &r->u_k1, &r->u_b1, &r->D, &r->h };
			r->D = d.geom.D; r->h = d.geom.h;
			r->E1 = r->mu1 = r->k1 = r->b1 = r->u_k1 = r->u_b1 = NAN;
			for (int j = 1; j < 9 && !st; j++)
				if (*cc[j] >= 0 && whisker_csv_field_len(csv, (size_t)*cc[j]))
					st = whisker_csv_number(csv, (size_t)*cc[j], dst[j], &err);
			if (st) {
				if (skip_row(o, &st))
					continue;
				break;
			}
			n_src *q = &src[m];
			snprintf(q->file, sizeof q->file, "%s", whisker_csv_path(csv));
			q->line = whisker_csv_line(csv);
			if (cm >= 0)
				snprintf(q->name, sizeof q->name, "%s", whisker_csv_field(csv, (size_t)cm));
			else
				snprintf(q->name, sizeof q->name, "%.40s:%ld", whisker_csv_path(csv), q->line);
			m++;
		}
		if (!st && m == m0)
			st = whisker_fail(&err, WHISKER_EDATA, whisker_csv_path(csv), hdr, NULL, "no data rows");
		whisker_csv_close(csv);
	}
	double *nk = NULL, *nb = NULL, *kv = NULL;
	whisker_n_fit f;
	if (!st) {
		nk = calloc(m + 1, sizeof *nk); nb = calloc(m + 1, sizeof *nb); kv = calloc(m + 1, sizeof *kv);
		if (!nk || !nb || !kv) {
			st = whisker_fail(&err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		} else {
			f.n_k = nk; f.n_b = nb; f.kv_ratio = kv;
			st = whisker_fit_n(rows, m, &f, &err);
			/* a row's error: its file and line */
			if (st && !err.file[0] && err.line > 0 && (size_t)err.line <= m) {
				const n_src *q = &src[err.line - 1];
				snprintf(err.file, sizeof err.file, "%s", q->file);
				err.line = q->line;
			}
		}
	}
	int rc = 0;
	if (!st && (rc = strict_check(o, &f.warn, "n")))
		goto out;
	static const char *const cols_n[] = { "module", "n_k", "u_n_k", "n_b", "u_n_b", "kv_ratio", "warnings" };
	if (!st)
		st = cli_open_output(&o->c, 7, cols_n, &err);
	for (size_t i = 0; !st && i <= m; i++) {
		whisker_writer *w = o->c.w;
		char codes[256];
		if (i < m) {
			whisker_writer_str(w, src[i].name);
			num(w, nk[i]); whisker_writer_null(w); num(w, nb[i]); whisker_writer_null(w);
			num(w, kv[i]);
			/* this row's share of the pooled W08 */
			whisker_writer_str(w, fabs(kv[i] - 1) > WHISKER_KV_TOL ? "W08" : "");
		} else {
			whisker_writer_str(w, "pooled");
			num(w, f.n_k_pooled); num(w, f.u_n_k); num(w, f.n_b_pooled); num(w, f.u_n_b);
			whisker_writer_null(w);
			whisker_warnings_codes(&f.warn, codes, sizeof codes);
			whisker_writer_str(w, codes);
		}
		st = whisker_writer_endrow(w, &err);
	}
	rc = cli_finish(&o->c, st, &err);
out:
	free(rows); free(src); free(nk); free(nb); free(kv);
	return rc;
}

int main(int argc, char **argv)
{
	options o;

	memset(&o, 0, sizeof o);
	parse_options(argc, argv, &o);
	if (!strcmp(o.cmd, "scale"))
		return run_scale(&o);
	if (!strcmp(o.cmd, "impulse"))
		return run_impulse(&o);
	if (!strcmp(o.cmd, "module"))
		return run_module(&o);
	return run_n(&o);
}
