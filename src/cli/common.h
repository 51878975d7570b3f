/* common.h - behaviour shared by every whisker program: options, help,
 * units in option values, output (-o, --format, --precision), warnings,
 * error messages and exit codes.  Not installed; programs only. */
#ifndef WHISKER_CLI_COMMON_H
#define WHISKER_CLI_COMMON_H

#include <getopt.h>
#include <stdio.h>

#include "whisker.h"

/* Option codes: common ones, then each program's (from CLI_OPT_PROG),
 * then one per vocabulary parameter (CLI_OPT_PARAM + id). */
enum {
	CLI_OPT_FORMAT = 1000, CLI_OPT_PRECISION, CLI_OPT_STRICT, CLI_OPT_SKIP,
	CLI_OPT_HELP, CLI_OPT_VERSION, CLI_OPT_PRESET, CLI_OPT_MEDIUM,
	CLI_OPT_COLUMNS, CLI_OPT_UNITS, CLI_OPT_WARNINGS, CLI_OPT_SWEEP,
	CLI_OPT_SHARD, CLI_OPT_JOBS, CLI_OPT_OUTPUT,
	CLI_OPT_PROG = 1100,
	CLI_OPT_PARAM = 2000
};

/* --warnings */
enum { CLI_WARN_SUMMARY = 0, CLI_WARN_FULL, CLI_WARN_NONE };

#define CLI_MAX_SWEEPS 16
#define CLI_MAX_JOBS 64
/* a sweep id at or above this is the program's own (id - CLI_SWEEP_OWN) */
#define CLI_SWEEP_OWN 100000L

/* --sweep NAME=[log:]START:STOP:COUNT */
typedef struct {
	long id;                /* parameter id, or CLI_SWEEP_OWN + own id  */
	int log;
	double a, b;
	unsigned long long count;
	const char *column;
	double *grid;           /* the count values, made once by the row
	                           engine for a short sweep; NULL: computed */
} cli_sweep;

struct cli_program;

typedef struct cli {
	const char *prog;
	const struct cli_program *def;
	whisker_error err;      /* a usage message being built             */
	const char *out_path;   /* -o FILE, NULL: standard output */
	whisker_format format;
	int precision;          /* 0: shortest round trip */
	int strict;             /* warnings are fatal */
	int skip_bad;           /* --skip-bad-rows */
	long skipped;           /* rows skipped (cli_skipped) */
	struct {                /* where: the first files, lines          */
		char path[256];
		long n, line[WHISKER_LOG_SKIPPED_LINES];
	} skip[4];
	int nskip;
	int hide_header;        /* csv/tsv: no header line (later shards) */
	int units;              /* --units: headers as fn[Hz] */
	const char *columns;    /* --columns LIST */
	int warn_mode;          /* CLI_WARN_* */
	whisker_writer *w;
	/* operands */
	const char *subcmd;
	char **files;
	int nfiles;
	/* row engine */
	cli_sweep sw[CLI_MAX_SWEEPS];
	int nsweep;
	unsigned long long shard_k, shard_n; /* 0/0: no sharding */
	int jobs;
	/* design parameters given as options, replayed onto each batch row */
	const char *preset;
	int medium;             /* -1: not given */
	size_t nset;
	size_t set_id[128];
	double set_val[128];
	/* W16 of the options that are not design parameters (cli_value) */
	whisker_warnings optwarn;
} cli;

void cli_init(cli *c, const char *prog);

/* Apply the preset, medium and parameter options to dsg (source USER). */
whisker_status cli_apply_design(const cli *c, whisker_design *dsg,
                                const char *row_preset, whisker_error *err);

/* Help text pieces. */
void cli_version(const cli *c);

/* Was parameter NAME given as an option? */
int cli_given(const cli *c, const char *name);
/* Print a usage error "prog: message (try 'prog --help')"; returns 64. */
int cli_usage_fail(const cli *c, const whisker_error *err);
/* Print err as "prog: file:line: column "x": msg" and return the exit code
 * of st; discards a pending -o output. */
int cli_fail(cli *c, whisker_status st, const whisker_error *err);
void cli_errorf(const cli *c, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* Print warnings as "prog: [where: ]warning: W01 (severe): text". */
int cli_warnings(const cli *c, const whisker_warnings *w, const char *where);

/* Open the output (-o or standard output) and write the header. */
whisker_status cli_open_output(cli *c, size_t n, const char *const *names,
                               whisker_error *err);
/* --skip-bad-rows: n rows of path skipped, the first at lines (up to
 * WHISKER_LOG_SKIPPED_LINES of them; NULL: not known); cli_finish names
 * them. */
void cli_skipped(cli *c, const char *path, size_t n, const long *lines);
/* Close the output, committing it when st is WHISKER_OK; returns the exit
 * code (printing any error and the skipped rows). */
int cli_finish(cli *c, whisker_status st, const whisker_error *err);

#endif
