/* frame.h - the program frame every whisker program is built on: an
 * option table, output column layouts, the row engine (sweeps, batch
 * files, shards, threads, warning tallies) and gnuplot plots.  A program
 * is a table of options, a layout of output columns and a callback per
 * row; the frame does the rest.  Not installed; programs only. */
#ifndef WHISKER_CLI_FRAME_H
#define WHISKER_CLI_FRAME_H

#include "common.h"

#include <stdint.h>

/* ------------------------------------------------------------------ */
/* Option table                                                        */
/* ------------------------------------------------------------------ */

/* CLI_ARG_DOC: a --help line only (a family such as --u-NAME), no option */
enum { CLI_ARG_NONE = 0, CLI_ARG_REQ = 1, CLI_ARG_OPT = 2, CLI_ARG_DOC = 3 };

/* One row per option.  key is handed to the program's handler: a short
 * option letter or CLI_OPT_PROG + k.  A row with a group starts a new
 * --help section with that heading.  help may hold '\n' (continuation
 * lines); unit (SI, e.g. "s") is shown as [unit] after it; a row with
 * help NULL is an option that --help does not list (one CLI_ARG_DOC row
 * stands for the family). */
typedef struct {
	const char *name;     /* long name without "--"; NULL ends a table */
	int key;
	int arg;              /* CLI_ARG_* */
	const char *metavar;  /* "FILE", "F0:FREQ"; NULL for flags */
	const char *unit;
	const char *help;
	const char *group;
} cli_opt;

/* What the frame adds to the common output options. */
enum {
	CLI_DESIGN = 1u,   /* --preset, --medium, one option per parameter    */
	CLI_SWEEP = 2u,    /* --sweep, --shard, --jobs (the row engine)        */
	CLI_SUBCMD = 4u    /* the first operand is a subcommand                */
};

typedef struct cli_program {
	const char *name;        /* "whisker-sim"                              */
	const char *usage;       /* usage lines and a description paragraph    */
	const cli_opt *opts;     /* the program's own options                   */
	unsigned flags;          /* CLI_DESIGN | CLI_SWEEP | CLI_SUBCMD         */
	const char *const *subcommands; /* with CLI_SUBCMD, NULL-terminated     */
	/* Handle one of the program's own options: WHISKER_OK, or a status
	 * with c->err filled (cli_bad). */
	whisker_status (*option)(cli *c, void *ctx, int key, const char *arg);
	/* A --sweep NAME that is not a design parameter: its id (>= 0, the
	 * program's own numbering), SI unit and output column; -1 unknown. */
	long (*sweep_name)(void *ctx, const char *name, const char **unit,
	                   const char **column);
	/* Printed after the options in --help: output columns and more. */
	void (*help_tail)(FILE *f);
	const char *exit_status; /* extra exit codes line, or NULL          */
	const char *see_also;    /* "whisker-sim(1), whisker(7)"               */
	/* --help text of --medium when the program's use of it differs from
	 * "water (default) or air"; NULL: that text */
	const char *medium_help;
	/* With CLI_DESIGN: per parameter id (WHISKER_NPARAM entries, or NULL),
	 * what the parameter does in this program when that is less than in
	 * whisker-design, appended to its --help line; and the ids that do
	 * nothing here (bit id): not listed, and given as an option or swept,
	 * a usage error with that note as the reason.  A design file's column
	 * of such a parameter is read as whisker-design reads it. */
	const char *const *param_notes;
	uint64_t param_off;
} cli_program;

/* Parse argv into c (files, subcommand, common options) and the program's
 * handler.  Returns -1 to go on, or the exit code to return from main:
 * 0 after --help or --version, 64 after a usage error (message printed). */
int cli_parse(cli *c, const cli_program *p, void *ctx, int argc, char **argv);

/* Fill c->err with a usage message and return WHISKER_EUSAGE. */
whisker_status cli_bad(cli *c, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* An option's value with a unit, in SI (name for the message). */
whisker_status cli_value(cli *c, const char *name, const char *arg,
                         const char *si_unit, double *out);
/* A whole number in [lo, hi] (e-notation of an exact integer allowed). */
whisker_status cli_count(cli *c, const char *name, const char *arg,
                         unsigned long long lo, unsigned long long hi,
                         unsigned long long *out);
/* The nearest of n names to s (edit distance, prefixes), NULL if none is
 * near: for "did you mean" messages. */
const char *cli_nearest(const char *s, const char *const *names, size_t n);
/* Print the --help text of p (also used by tests through --help). */
void cli_help(const cli_program *p, FILE *f);

/* ------------------------------------------------------------------ */
/* Output column layouts                                               */
/* ------------------------------------------------------------------ */

/* Records of a row: a layout entry reads slot s of the array handed to
 * cli_layout_write.  Slot CLI_SLOT_INPUT is the current input CSV row
 * (batch files: the echoed input columns). */
enum { CLI_SLOT_INPUT = 0, CLI_SLOT_MAX = 8 };

typedef struct {
	whisker_column col;
	char name[64];          /* storage for a built name ("u_fr")     */
	char key[64];           /* the name --columns matches (input:
	                         * the header name without its unit)    */
	int slot;
	size_t field;           /* CLI_SLOT_INPUT: the input field        */
	int hidden;             /* input: a computed column has its name  */
} cli_outcol;

/* An echoed input column whose name is that of a computed column: the
 * computed one is written, the input's value compared with it. */
typedef struct {
	size_t col;             /* the computed column (index in cols)   */
	size_t field;           /* the input field of the same name       */
	size_t incol;           /* its (hidden) entry in cols             */
	unsigned long rows;     /* rows where they differ                 */
	int fresh;              /* set by cli_layout_write for this row   */
	char where[300];        /* file:line of the first such row        */
	char in[64];            /* its input text                         */
	double out;             /* and the computed value                 */
	const char *means;      /* what the name means as an input (the
	                         * column that sets it), NULL: nothing; a
	                         * value differing from a computed number
	                         * is then refused (not warned about)     */
	int conflict;           /* set for this row: such a value          */
	char cin[64];           /* its input text                          */
	double cout;            /* and the computed value                  */
} cli_shadow;

typedef struct cli_layout {
	cli_outcol *cols;       /* every column the program can write      */
	size_t n, cap;
	size_t *sel;            /* the written ones, in order (--columns)   */
	size_t nsel;
	char **hdr;             /* header texts of the written columns      */
	cli_shadow *shadow;     /* input columns a computed one replaces    */
	size_t nshadow;
} cli_layout;

void cli_layout_init(cli_layout *L);
void cli_layout_free(cli_layout *L);
/* Append a table's columns (read from slot). */
whisker_status cli_layout_add(cli_layout *L, const whisker_column *t,
                              size_t n, int slot);
/* Append one column; name is copied. */
whisker_status cli_layout_add1(cli_layout *L, const char *name,
                               const char *unit, const char *help,
                               whisker_col_kind kind, size_t offset,
                               int slot);
/* Append the columns of the input file's header (slot CLI_SLOT_INPUT). */
whisker_status cli_layout_add_input(cli_layout *L, const whisker_csv *csv);
/* After the computed columns are added: hide every input column whose
 * name (without unit) is that of a computed column, so that no header
 * has a name twice; the computed value is written, the input one checked
 * against it by cli_layout_write (cli_layout_shadows reports; a name that
 * means an input, such as n or J, and differs is refused by the batch). */
whisker_status cli_layout_hide_inputs(cli_layout *L);
/* Declare the computed columns' units on the hidden input columns of
 * csv (each batch file), so that their values compare in SI; a header
 * unit of another dimension is an error naming the column. */
whisker_status cli_layout_bind_input(const cli_layout *L, whisker_csv *csv,
                                     whisker_error *err);
/* One line per input column that differed from its computed column
 * (first row, count), on stderr. */
void cli_layout_shadows(const cli *c, const cli_layout *L);
/* Choose the written columns (--columns, else all): a usage error for a
 * name that is not a column.  cli_layout_open does it when not done. */
whisker_status cli_layout_select(cli *c, cli_layout *L, whisker_error *err);
/* Choose the written columns (--columns, else all), make the header
 * (--units) and open the output (c->w). */
whisker_status cli_layout_open(cli *c, cli_layout *L, whisker_error *err);
/* Write the selected cells of one row (no end of row). */
void cli_layout_write(const cli_layout *L, whisker_writer *w,
                      const void *const *recs);
/* Index of a column by name among the selected ones; -1 if not written. */
long cli_layout_find(const cli_layout *L, const char *name);
/* "  name  help [unit]" lines of a table, for --help. */
void cli_help_columns(FILE *f, const whisker_column *t, size_t n);

/* ------------------------------------------------------------------ */
/* Warnings                                                            */
/* ------------------------------------------------------------------ */

/* One result's warnings: under --strict the first one fails the run
 * (returns its exit code, 1, with "--strict: warning Wnn: text");
 * otherwise printed per --warnings; returns 0. */
int cli_check_warnings(cli *c, const whisker_warnings *w, const char *where);
/* W16 for the parameter options of d that look like a unit slip
 * (whisker_warn_plausible), through cli_check_warnings: for programs
 * whose results carry no warnings of the design. */
int cli_check_given(cli *c, const whisker_design *d);

/* ------------------------------------------------------------------ */
/* Row engine                                                          */
/* ------------------------------------------------------------------ */

/* A sweep row's callback: write the output of row r (zero or more rows,
 * each ended with whisker_writer_endrow) and set its warning codes in wo.
 * With w == NULL, only fill wo with the warnings' texts (the engine asks
 * for them for the first row of each code).  It may run in several
 * threads at once (--jobs): ctx must be read-only. */
typedef whisker_status (*cli_row_fn)(void *ctx, uint64_t r, whisker_writer *w,
                                     whisker_warnings *wo, whisker_error *err);

/* Rows in the sweep: the product of the --sweep counts (1 without). */
uint64_t cli_sweep_rows(const cli *c);
/* The swept values of row r (the last sweep varies fastest), in the order
 * of the --sweep options; ids[i] is the sweep's id (a parameter id, or the
 * program's own id + CLI_SWEEP_OWN). */
void cli_sweep_point(const cli *c, uint64_t r, double *v);
/* Append one NUM column per sweep, reading a double array at offset in
 * the record of slot. */
whisker_status cli_layout_add_sweeps(cli_layout *L, const cli *c, int slot, size_t offset);
/* Run the sweep's rows of this shard with --jobs threads; the layout's
 * header first; warnings tallied (one line per code) or fatal under
 * --strict; what names a row in messages ("sweep row"). */
int cli_run_sweep(cli *c, cli_layout *L, cli_row_fn row, void *ctx,
                  const char *what);

/* Batch files: header() maps an input file's columns (first != 0 for the
 * first file: add the layout's columns then; the input columns are
 * already in it when echo is set); row() writes the output of the current
 * input row (zero or more rows) and sets wo like a sweep row. */
typedef struct {
	whisker_status (*header)(void *ctx, whisker_csv *csv, int first,
	                         cli_layout *L, whisker_error *err);
	whisker_status (*row)(void *ctx, whisker_csv *csv, whisker_writer *w,
	                      whisker_warnings *wo, whisker_error *err);
	int echo;               /* echo the input columns first            */
	const char *what;       /* "row"                                    */
} cli_batch;
/* Run the files of c (standard input when none) through B, with --shard
 * (files only: they are read twice) and --skip-bad-rows. */
int cli_run_batch(cli *c, cli_layout *L, const cli_batch *B, void *ctx);

/* ------------------------------------------------------------------ */
/* Plots (gnuplot)                                                     */
/* ------------------------------------------------------------------ */

typedef struct {
	const char *path;       /* the requested file (.png or .svg)       */
	int svg;
	char *tmp;              /* temporary beside target; NULL: in place  */
	char *target;           /* path with its symbolic links followed    */
	FILE *f;                /* the script being written                */
	char *script;
	size_t len;
} cli_plot;

/* Check a --plot file name (.png or .svg, no quote or line break). */
whisker_status cli_plot_check(cli *c, const char *path);
/* Start a script drawing into a temporary file beside path: terminal,
 * size, output, encoding and grid are set. */
whisker_status cli_plot_begin(cli_plot *p, const char *path, int width,
                              int height, whisker_error *err);
/* Run gnuplot on the script; on success rename the temporary over the
 * path; statuses: WHISKER_EUNAVAILABLE (no gnuplot, 69), EINTERNAL
 * (gnuplot failed, 70), ECANTCREAT, ENOMEM. */
whisker_status cli_plot_end(cli_plot *p, whisker_error *err);
/* A gnuplot string literal and a number (NaN for non-finite). */
void gp_str(FILE *f, const char *s);
void gp_num(FILE *f, double x);

#endif
