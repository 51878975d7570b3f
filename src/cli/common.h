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
	CLI_OPT_PROG = 1100,
	CLI_OPT_PARAM = 2000
};

typedef struct cli {
	const char *prog;
	const char *out_path;   /* -o FILE, NULL: standard output */
	whisker_format format;
	int precision;          /* 0: shortest round trip */
	int strict;             /* warnings are fatal */
	int skip_bad;           /* --skip-bad-rows */
	long skipped;           /* rows skipped */
	int hide_header;        /* csv/tsv: no header line (later shards) */
	whisker_writer *w;
	/* design parameters given as options, replayed onto each batch row */
	const char *preset;
	int medium;             /* -1: not given */
	size_t nset;
	size_t set_id[128];
	double set_val[128];
} cli;

void cli_init(cli *c, const char *prog);

/* getopt_long table: the common options, prog's own (terminated by a zero
 * entry) and, when with_params, one option per vocabulary parameter.
 * Returns a static array. */
const struct option *cli_options(const struct option *prog, int with_params);

/* Handle a common or parameter option; returns 1 if handled, 0 if opt is
 * not one of them.  Bad values end the program with exit 64. */
int cli_option(cli *c, int opt, const char *arg);

/* Apply the preset, medium and parameter options to dsg (source USER). */
whisker_status cli_apply_design(const cli *c, whisker_design *dsg,
                                const char *row_preset, whisker_error *err);

/* Parse an option value with a unit into SI; exit 64 with a message on error. */
double cli_quantity(const cli *c, const char *optname, const char *arg,
                    const char *si_unit);

/* Help text pieces. */
void cli_help_common(FILE *f);
void cli_help_params(FILE *f);
void cli_version(const cli *c);
/* Flush standard output and check it: 0, or 74 after one message line
 * (the exit code of --help and --version: /dev/full is an error). */
int cli_exit_stdout(const cli *c);

/* "prog: message" on standard error, then exit(64) with a --help hint. */
void cli_usage(const cli *c, const char *fmt, ...)
	__attribute__((format(printf, 2, 3), noreturn));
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
/* Close the output, committing it when st is WHISKER_OK; returns the exit
 * code (printing any error). */
int cli_finish(cli *c, whisker_status st, const whisker_error *err);

#endif
