/* bench_csv.c - CSV read throughput: whisker_csv (open, next, number on
 * every cell) beside raw libcsv tokenizing the same file, which is the
 * limit our reader builds on.
 *
 * usage: bench_csv [FILE [MB]]   (default /tmp/whisker-bench.csv, 100 MB)
 * The file is generated when missing or of another size: three numeric
 * columns t,theta,v of a ring-down log, written as a logger writes them.
 *
 *        bench_csv --log FILE...
 * Lab-log reading as the programs do it: whisker_log_read of the columns
 * t (or time, s), theta (rad) and, when present, v (V) into SI arrays with
 * file lines; best of 3 runs of each file, from the page cache.  One line
 * "log FILE MB ROWS WALL_S MB/s CPU_S MB/s" each (bench/run.sh sets
 * pandas.read_csv beside it). */
#include "whisker.h"

#include <csv.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* CPU seconds of this process: steadier than wall time on a busy host */
static double cpu(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static long max_rss_kb(void)
{
	struct rusage ru;

	getrusage(RUSAGE_SELF, &ru);
	return ru.ru_maxrss;
}

static int generate(const char *path, double mb)
{
	FILE *f = fopen(path, "w");
	double target = mb * 1e6, dt = 1e-5, t;
	long i = 0;
	unsigned s = 12345;

	if (!f)
		return -1;
	fprintf(f, "# synthetic ring-down for bench_csv\nt[s],theta[rad],v[V]\n");
	while (ftell(f) < (long)target) {
		double theta, noise;
		t = i * dt;
		s = s * 1103515245u + 12345u;
		noise = ((s >> 8) / 16777216.0 - 0.5) * 1e-5;
		theta = 0.01 * exp(-3.0 * t) * cos(2 * M_PI * 40 * t) + noise;
		fprintf(f, "%.5f,%.9g,%.6g\n", t, theta, theta * 4.2);
		i++;
	}
	return fclose(f);
}

static size_t nfields_raw;
static void raw_field(void *s, size_t len, void *data)
{
	(void)s; (void)len; (void)data;
	nfields_raw++;
}
static void raw_row(int c, void *data) { (void)c; (void)data; }

static double bench_raw(const char *path, size_t *bytes)
{
	struct csv_parser p;
	static char buf[256 * 1024];
	int fd = open(path, O_RDONLY);
	ssize_t r;
	double t0 = now();

	*bytes = 0;
	csv_init(&p, CSV_STRICT);
	while ((r = read(fd, buf, sizeof buf)) > 0) {
		csv_parse(&p, buf, (size_t)r, raw_field, raw_row, NULL);
		*bytes += (size_t)r;
	}
	csv_fini(&p, raw_field, raw_row, NULL);
	csv_free(&p);
	close(fd);
	return now() - t0;
}

static const char *const t_alias[] = { "time", NULL };

static int bench_log(int argc, char **argv)
{
	whisker_log_col spec[3] = {
		{ .name = "t", .aliases = t_alias, .si_unit = "s", .required = 1 },
		{ .name = "theta", .si_unit = "rad", .required = 1 },
		{ .name = "v", .si_unit = "V" },
	};
	for (int i = 0; i < argc; i++) {
		whisker_log lg;
		whisker_error e;
		size_t bytes, n = 0;
		double best = INFINITY, bcpu = INFINITY, sum = 0;
		struct stat sb;
		char m[1200];

		if (stat(argv[i], &sb) != 0) {
			perror(argv[i]);
			return 1;
		}
		bench_raw(argv[i], &bytes); /* into the page cache */
		for (int k = 0; k < 3; k++) {
			double t0 = now(), c0 = cpu(), t, tc;
			if (whisker_log_read(argv[i], spec, 3, NULL, &lg, &e) != WHISKER_OK) {
				whisker_error_format(&e, m, sizeof m);
				fprintf(stderr, "bench_csv: %s\n", m);
				return 1;
			}
			t = now() - t0;
			tc = cpu() - c0;
			if (t < best)
				best = t;
			if (tc < bcpu)
				bcpu = tc;
			n = lg.n;
			sum = 0;
			for (size_t j = 0; j < n; j++)
				sum += lg.col[1][j];
			whisker_log_free(&lg);
		}
		printf("log %s %.3f %zu %.4f %.1f %.4f %.1f (checksum %.10g)\n", argv[i],
		       sb.st_size / 1e6, n, best, sb.st_size / 1e6 / best, bcpu,
		       sb.st_size / 1e6 / bcpu, sum);
	}
	whisker_units_free();
	return 0;
}

int main(int argc, char **argv)
{
	const char *path = argc > 1 ? argv[1] : "/tmp/whisker-bench.csv";
	double mb = argc > 2 ? atof(argv[2]) : 100, t0, tw, tn, tr, sum = 0, v;
	struct stat sb;
	whisker_csv *c;
	whisker_error e;
	whisker_status st;
	size_t bytes, col, ncols;
	long rows = 0;
	int got;
	char m[1200];

	if (argc > 1 && !strcmp(argv[1], "--log"))
		return bench_log(argc - 2, argv + 2);
	if (stat(path, &sb) != 0 || fabs(sb.st_size - mb * 1e6) > 1e5) {
		fprintf(stderr, "bench_csv: writing %.0f MB to %s\n", mb, path);
		if (generate(path, mb) != 0 || stat(path, &sb) != 0) {
			perror(path);
			return 1;
		}
	}
	/* warm the page cache so both runs read from memory */
	bench_raw(path, &bytes);

	t0 = now();
	st = whisker_csv_open(&c, path, &e);
	if (st == WHISKER_OK) {
		ncols = whisker_csv_ncols(c);
		for (col = 0; col < ncols && st == WHISKER_OK; col++)
			st = whisker_csv_set_unit(c, col, col == 0 ? "s" : col == 1 ?
			                          "rad" : "V", &e);
		while (st == WHISKER_OK &&
		       (st = whisker_csv_next(c, &got, &e)) == WHISKER_OK && got) {
			for (col = 0; col < ncols; col++) {
				if ((st = whisker_csv_number(c, col, &v, &e)) != WHISKER_OK)
					break;
				sum += v;
			}
			rows++;
		}
		whisker_csv_close(c);
	}
	tw = now() - t0;
	if (st != WHISKER_OK) {
		whisker_error_format(&e, m, sizeof m);
		fprintf(stderr, "bench_csv: %s\n", m);
		return 1;
	}
	/* the reader alone: rows and fields, no number parsing */
	t0 = now();
	if ((st = whisker_csv_open(&c, path, &e)) == WHISKER_OK) {
		while ((st = whisker_csv_next(c, &got, &e)) == WHISKER_OK && got)
			sum += (double)whisker_csv_field_len(c, 2);
		whisker_csv_close(c);
	}
	tn = now() - t0;
	tr = bench_raw(path, &bytes);
	printf("csv file: %.1f MB, %ld rows, 3 numeric columns (checksum %.6g)\n",
	       sb.st_size / 1e6, rows, sum);
	printf("csv read whisker_csv (open+next+number): %.1f MB/s (%.3f s)\n",
	       sb.st_size / 1e6 / tw, tw);
	printf("csv read whisker_csv (open+next only):   %.1f MB/s (%.3f s)\n",
	       sb.st_size / 1e6 / tn, tn);
	printf("csv read raw libcsv (tokenize only):     %.1f MB/s (%.3f s)\n",
	       bytes / 1e6 / tr, tr);
	printf("csv read max RSS: %ld KiB\n", max_rss_kb());
	whisker_units_free();
	return 0;
}
