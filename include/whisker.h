/*
 * whisker.h - libwhisker: lumped model of a pinniped-whisker flow sensor
 * (J theta'' + B theta' + K theta = M(t)), its I/O and its identification.
 *
 * The library never prints and never exits.  Every function that can fail
 * returns a whisker_status and, where a caller passes one, fills a
 * whisker_error with the place (file, line, column) and a message.
 * Physics follows whisker(7), the model document (cited by section and eq in the
 * sources); all quantities are SI, angles in rad, frequencies f in Hz.
 */
#ifndef WHISKER_H
#define WHISKER_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define WHISKER_VERSION "0.1.0"

/* ------------------------------------------------------------------ */
/* Status and errors                                                   */
/* ------------------------------------------------------------------ */

typedef enum {
	WHISKER_OK = 0,
	WHISKER_ENOSOLUTION, /* no solution, fit did not converge (exit 1)  */
	WHISKER_EUSAGE,      /* bad option or option value (exit 64)        */
	WHISKER_EDATA,       /* bad input data (exit 65)                    */
	WHISKER_ENOINPUT,    /* cannot open input (exit 66)                 */
	WHISKER_ECANTCREAT,  /* cannot create output (exit 73)              */
	WHISKER_EIO,         /* read or write error (exit 74)               */
	WHISKER_ENOMEM,      /* out of memory (exit 71)                     */
	WHISKER_EINTERNAL,   /* bug or library failure (exit 70)            */
	WHISKER_EUNAVAILABLE /* a needed program is missing, e.g. gnuplot (69) */
} whisker_status;

/* Where and what.  Empty strings / 0 mean "not applicable". */
typedef struct whisker_error {
	char file[256];
	long line;
	char column[128];
	char msg[768];
	/* 1: the message is about a parameter, and column holds its name in
	 * option spelling ("boundary-constant", "u-modulus", "target-fr"),
	 * not a file's column; the caller adds "--" or the batch column.
	 * Set by whisker_fail_param. */
	int param;
} whisker_error;

const char *whisker_strerror(whisker_status st);
/* sysexits.h code for a status (0, 1, 64, 65, 66, 69, 70, 71, 73, 74). */
int whisker_exit_code(whisker_status st);
/* Clear an error record. */
void whisker_error_clear(whisker_error *err);
/* Fill err: file may be NULL, line 0, column NULL; printf-style message.
 * Returns st so that callers can write `return whisker_fail(...)`. */
whisker_status whisker_fail(whisker_error *err, whisker_status st,
                            const char *file, long line, const char *column,
                            const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 6, 7)))
#endif
	;
/* The same about parameter name (option spelling): err->column = name,
 * err->param = 1, no file or line.  The message says what is wrong with
 * the value, without the name: "must be positive, got -1". */
whisker_status whisker_fail_param(whisker_error *err, whisker_status st,
                                  const char *name, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 4, 5)))
#endif
	;
/* "file:line: column "c": message" (only the parts that are set).  For a
 * parameter message (err->param): "name: message" without a file, and
 * column "name" with the batch spelling (- as _) with one. */
void whisker_error_format(const whisker_error *err, char *buf, size_t size);

/* ------------------------------------------------------------------ */
/* Numbers: strict parsing and shortest round-trip formatting          */
/* ------------------------------------------------------------------ */

/* Parse the whole of s (surrounding ASCII spaces allowed) as a finite
 * decimal double.  Rejects empty, hex, inf, nan, trailing garbage and
 * overflow.  Returns 0 on success, -1 otherwise (out untouched; errno
 * ERANGE when the number is well formed but too large for a double). */
int whisker_parse_double(const char *s, double *out);
int whisker_parse_double_n(const char *s, size_t len, double *out);

/* Format x into buf (at least WHISKER_NUMBUF bytes).  precision <= 0: the
 * shortest decimal that reads back to the same double (Python repr
 * style: 0.1 -> "0.1", 1e-05, 1e+16, integers without ".0");
 * precision N > 0: N significant digits (%.Ng), more when N would round
 * past the largest double (the text always reads back finite).
 * Non-finite values give "nan", "inf", "-inf".  Returns the length
 * written (no NUL counted). */
#define WHISKER_NUMBUF 40
int whisker_format_double(double x, int precision, char *buf);

/* ------------------------------------------------------------------ */
/* Units (udunits2, loaded only when a unit is present)                */
/* ------------------------------------------------------------------ */

/* Convert "3psi", "6.7in", "170 mm", "12Hz", "20e3" (no unit = SI) to the
 * SI unit si_unit ("Pa", "m", "Hz", "Pa s", "rad", "1" ...).  A unit of the
 * wrong dimension is WHISKER_EUSAGE with a message naming the expected
 * dimension, e.g. "3m: expected a pressure (Pa), got a length". */
whisker_status whisker_parse_quantity(const char *text, const char *si_unit,
                                      double *out, whisker_error *err);
/* Factor and offset such that si = value*scale + offset. */
whisker_status whisker_unit_factor(const char *unit, const char *si_unit,
                                   double *scale, double *offset,
                                   whisker_error *err);
/* Human name of the dimension of an SI unit string ("pressure"). */
const char *whisker_dimension_name(const char *si_unit);
/* Release the unit database (optional; for leak checkers). */
void whisker_units_free(void);

/* ------------------------------------------------------------------ */
/* CSV reading (libcsv), streamed row by row                           */
/* ------------------------------------------------------------------ */

typedef struct whisker_csv whisker_csv;

/* Open path (NULL or "-" = standard input) and read its header: comment
 * lines (#...), blank lines, a UTF-8 BOM and CRLF are accepted anywhere a
 * line may start.  Header cells are split into a name and a unit:
 * "t[s]" and "angle (deg)" give names "t", "angle" and units "s", "deg". */
whisker_status whisker_csv_open(whisker_csv **out, const char *path,
                                whisker_error *err);
void whisker_csv_close(whisker_csv *csv);
const char *whisker_csv_path(const whisker_csv *csv); /* "<stdin>" for - */
size_t whisker_csv_ncols(const whisker_csv *csv);
const char *whisker_csv_colname(const whisker_csv *csv, size_t col);
const char *whisker_csv_colunit(const whisker_csv *csv, size_t col);
const char *whisker_csv_colraw(const whisker_csv *csv, size_t col);

/* Find a column.  spec: a name (case-insensitive, unit stripped) or a
 * 1-based index ("3").  aliases: NULL-terminated list of other accepted
 * names tried when spec is a name and matches nothing exactly (e.g. "time"
 * for "t").  *col = -1 when not found and required == 0; not found with
 * required != 0, or two candidate columns, is WHISKER_EDATA/EUSAGE with a
 * message naming them. */
whisker_status whisker_csv_find(const whisker_csv *csv, const char *spec,
                                const char *const *aliases, int required,
                                long *col, whisker_error *err);

/* Declare the SI unit of a column; the header's unit (if any) is converted
 * to it by whisker_csv_number.  A header unit of the wrong dimension is an
 * error naming the column. */
whisker_status whisker_csv_set_unit(whisker_csv *csv, size_t col,
                                    const char *si_unit, whisker_error *err);

/* Advance to the next data row: *got = 1 and WHISKER_OK, or *got = 0 at end
 * of input.  Ragged rows, unterminated quotes, NUL bytes and over-long lines
 * are WHISKER_EDATA with file:line. */
whisker_status whisker_csv_next(whisker_csv *csv, int *got,
                                whisker_error *err);
size_t whisker_csv_nfields(const whisker_csv *csv);
const char *whisker_csv_field(const whisker_csv *csv, size_t col);
size_t whisker_csv_field_len(const whisker_csv *csv, size_t col);
long whisker_csv_line(const whisker_csv *csv); /* line of current row */
/* Strict number from the current row, converted to the column's SI unit.
 * Empty or non-numeric: WHISKER_EDATA, message like
 * column "load": not a number: "12,5g". */
whisker_status whisker_csv_number(whisker_csv *csv, size_t col, double *out,
                                  whisker_error *err);

/* ------------------------------------------------------------------ */
/* Output writers: csv, tsv, json lines; atomic -o                     */
/* ------------------------------------------------------------------ */

typedef enum {
	WHISKER_FMT_CSV = 0,
	WHISKER_FMT_TSV,
	WHISKER_FMT_JSON
} whisker_format;

typedef struct whisker_writer whisker_writer;

/* path NULL or "-": standard output; else a temporary file beside path,
 * renamed over it by whisker_writer_close(w, 1, ...).  Symbolic links are
 * followed: the temporary file goes beside the final target, which is
 * replaced and keeps its mode (and, where permitted, owner and group); an
 * existing target that is not a regular file (device, FIFO, socket, or
 * standard output under another name) is written in place.  precision as
 * in whisker_format_double. */
whisker_status whisker_writer_open(whisker_writer **out, const char *path,
                                   whisker_format fmt, int precision,
                                   whisker_error *err);
/* Column names; csv/tsv print the header line, json keeps the keys. */
whisker_status whisker_writer_header(whisker_writer *w, size_t n,
                                     const char *const *names,
                                     whisker_error *err);
void whisker_writer_num(whisker_writer *w, double x); /* non-finite: empty/null */
/* n numbers as n fields: the same output as n whisker_writer_num calls,
 * with one buffer reservation (the hot path of sweeps). */
void whisker_writer_nums(whisker_writer *w, const double *x, size_t n);
void whisker_writer_str(whisker_writer *w, const char *s);  /* text field */
/* echoed input cell: json number if numeric; in json, bytes that are not
 * UTF-8 become U+FFFD (as in every json string) */
void whisker_writer_raw(whisker_writer *w, const char *s, size_t len);
void whisker_writer_null(whisker_writer *w); /* empty cell / null */
whisker_status whisker_writer_endrow(whisker_writer *w, whisker_error *err);
/* Pass the rows written so far on to the file or pipe (fflush). */
whisker_status whisker_writer_flush(whisker_writer *w, whisker_error *err);
/* csv/tsv: take the column names of the next whisker_writer_header but
 * print no header line (the later parts of a sharded output). */
void whisker_writer_hide_header(whisker_writer *w);
/* A writer into memory (no header line printed), for rows formatted in
 * worker threads: whisker_writer_mem gives the bytes so far, _mem_reset
 * empties it; whisker_writer_bytes appends such bytes to another writer.
 * Close a memory writer with whisker_writer_close(w, 0, NULL). */
whisker_status whisker_writer_open_mem(whisker_writer **out, whisker_format fmt,
                                       int precision, whisker_error *err);
const char *whisker_writer_mem(whisker_writer *w, size_t *len);
void whisker_writer_mem_reset(whisker_writer *w);
void whisker_writer_bytes(whisker_writer *w, const char *s, size_t len);
/* commit != 0: flush, check errors, rename the temporary file into place;
 * commit == 0: discard (unlink the temporary file).  Frees w. */
whisker_status whisker_writer_close(whisker_writer *w, int commit,
                                    whisker_error *err);

/* ------------------------------------------------------------------ */
/* Output column tables                                                */
/* ------------------------------------------------------------------ */

/* One output column of a result struct: its name (header, JSON key), SI
 * unit ("1" dimensionless, NULL for text), help line, and where its value
 * lies in the struct.  A table of these drives a program's header, its
 * row writer, the OUTPUT list of --help and the man-page check. */
typedef enum {
	WHISKER_COL_NUM = 0, /* double; non-finite: empty cell / null        */
	WHISKER_COL_COUNT,   /* size_t                                       */
	WHISKER_COL_INT,     /* int                                          */
	WHISKER_COL_TEXT,    /* char array in the struct                     */
	WHISKER_COL_STRP,    /* const char * (NULL: empty)                   */
	WHISKER_COL_ENUM,    /* int index into names[]                       */
	WHISKER_COL_WARN     /* whisker_warnings: "W01:severe;W07"            */
} whisker_col_kind;

typedef struct {
	const char *name;
	const char *unit;
	const char *help;
	whisker_col_kind kind;
	size_t offset;
	size_t when;               /* 1 + offset of an int flag that must be
	                            * nonzero for a value (else empty); 0: always */
	const char *const *names;  /* WHISKER_COL_ENUM: the value names       */
} whisker_column;

/* A table row for a double field of struct type, and one whose cell is
 * empty unless the int field flag is nonzero. */
#define WHISKER_COLUMN_NUM(name, unit, help, type, field) \
	{ name, unit, help, WHISKER_COL_NUM, offsetof(type, field), 0, NULL }
#define WHISKER_COLUMN_NUM_IF(name, unit, help, type, field, flag) \
	{ name, unit, help, WHISKER_COL_NUM, offsetof(type, field), 1 + offsetof(type, flag), NULL }

/* Write the cell of column c for the struct at rec. */
void whisker_writer_column(whisker_writer *w, const whisker_column *c,
                           const void *rec);
/* The value of a numeric column (NUM, COUNT, INT; NAN otherwise or when
 * its flag is off). */
double whisker_column_value(const whisker_column *c, const void *rec);
/* Header text of a column: "fn", or with units != 0 "fn[Hz]" (no unit
 * for text and dimensionless columns; the CSV reader reads it back). */
void whisker_column_header(const whisker_column *c, int units, char *buf,
                           size_t size);

/* ------------------------------------------------------------------ */
/* Design parameters (whisker(7), DESCRIPTION, eq 9, ASSUMPTIONS)     */
/* ------------------------------------------------------------------ */

typedef enum { WHISKER_WATER = 0, WHISKER_AIR = 1 } whisker_medium;

typedef struct {
	double L;       /* wetted shaft length from the pivot, m            */
	double ell;     /* capsule length (lever arm of the sensors), m      */
	double D;       /* membrane diameter, m                              */
	double h;       /* membrane thickness, m                             */
	double d;       /* whisker (root) diameter, m                        */
	double d_tip;   /* tip diameter for a linear taper, m (NAN: uniform) */
	double L_wet;   /* submerged length for added mass, m (NAN: L)       */
	double rho_w;   /* shaft density, kg/m^3                             */
	double E_w;     /* shaft Young's modulus, Pa                         */
} whisker_geometry;

typedef struct {
	double rho;     /* fluid density, kg/m^3        */
	double nu;      /* kinematic viscosity, m^2/s    */
	double Ca;      /* added-mass coefficient        */
	double cd;      /* drag coefficient based on A   */
	double St;      /* Strouhal number               */
	whisker_medium medium;
} whisker_fluid;

typedef struct {
	double E1;      /* membrane Young's modulus, Pa (NAN: unknown)      */
	double mu1;     /* membrane viscosity, Pa s (NAN: unknown)           */
	double n;       /* boundary constant of eq 5 (NAN: unknown)          */
	double k1;      /* rotational stiffness, N m/rad (NAN: from eq 5)    */
	double b1;      /* rotational damping, N m s/rad (NAN: from eq 5)    */
} whisker_membrane;

typedef struct {
	double k2;        /* flex-sensor stiffness, N/m            */
	double b2;        /* flex-sensor damping, N s/m            */
	double C;         /* calibration constant, V/m             */
	double theta_max; /* linear-range / saturation angle, rad  */
	double dv;        /* voltage resolution, V (NAN: none)     */
	double v_sat;     /* electronics saturation voltage, V (NAN: none) */
} whisker_sensors;

/* Where a parameter's value came from; later sources override earlier. */
enum {
	WHISKER_SRC_DEFAULT = 0, /* whisker(7) default        */
	WHISKER_SRC_PRESET = 1,  /* --preset or a preset column */
	WHISKER_SRC_USER = 2,    /* command-line option        */
	WHISKER_SRC_ROW = 3      /* batch input column         */
};

typedef struct whisker_design {
	whisker_geometry geom;
	whisker_fluid fluid;
	whisker_membrane memb;
	whisker_sensors sens;
	double J;           /* given inertia, kg m^2 (NAN: from geometry)  */
	double J_extra;     /* membrane, potting, tabs, kg m^2             */
	double c_w;         /* shaft stiffness coefficient of eq 7         */
	double U;           /* operating speed, m/s (NAN: none)            */
	double U_lo, U_hi;  /* tested speed range, m/s (W05, W14)          */
	double freq;        /* forcing frequency, Hz (NAN: none)           */
	double F0;          /* forcing amplitude, N                        */
	double settle;      /* settling fraction for ts_eps                */
	unsigned char src[64]; /* source of each vocabulary entry (by id)  */
} whisker_design;

/* Domain of a vocabulary parameter, checked by whisker_param_check. */
typedef enum {
	WHISKER_DOM_FINITE = 0, /* any finite value (speed: a sign is a direction) */
	WHISKER_DOM_POSITIVE,   /* > 0                                          */
	WHISKER_DOM_NONNEG,     /* >= 0                                         */
	WHISKER_DOM_FRACTION    /* strictly between 0 and 1                     */
} whisker_domain;

/* Parameter vocabulary: one table drives options, batch columns, JSON keys,
 * --help and the man page (whisker-design(1)).  Ids are the
 * WHISKER_P_* constants. */
typedef struct {
	const char *name;    /* option name: "membrane-thickness"          */
	const char *column;  /* batch column / JSON key: "membrane_thickness" */
	const char *si_unit; /* "m", "Pa", "1" (dimensionless, no angle) ... */
	const char *help;    /* one line                                    */
	size_t offset;       /* offset of the double in whisker_design      */
	whisker_domain domain;
	int optional;        /* NAN means "not given" (e.g. tip-diameter)   */
	int at_most;         /* id of a parameter it must not exceed, or -1 */
} whisker_param_info;

size_t whisker_param_count(void);
const whisker_param_info *whisker_param_get(size_t id);
/* By option or column name (either spelling, case-insensitive);
 * -1 if unknown. */
long whisker_param_lookup(const char *name);
/* Set parameter id to v with source src (WHISKER_SRC_*). */
void whisker_param_set(whisker_design *dsg, size_t id, double v, int src);
double whisker_param_value(const whisker_design *dsg, size_t id);

/* whisker(7) defaults (ASSUMPTIONS), no membrane. */
void whisker_design_defaults(whisker_design *dsg);
/* Set the medium: water or air (air: fluid density 1.204 kg/m3, nu
 * 1.516e-5 m2/s unless given by the user, no added mass). */
void whisker_medium_apply(whisker_design *dsg, whisker_medium m, int src);
/* Apply a named preset (EF10, EF30, MM30 and the -milli variants) on top
 * of dsg with source WHISKER_SRC_PRESET.  Unknown name: WHISKER_EUSAGE. */
whisker_status whisker_preset_apply(whisker_design *dsg, const char *name,
                                    whisker_error *err);
size_t whisker_preset_count(void);
const char *whisker_preset_name(size_t i);
const char *whisker_preset_help(size_t i);
/* The default whisker diameter of whisker(7), TABLE I "Whisker diameter". */
double whisker_default_diameter(void);

/* Design rows of a CSV file (batch input): columns named by parameter
 * (units in headers converted), u_NAME uncertainty columns, preset and
 * medium columns. */
#define WHISKER_MAX_PARAMS 64
typedef struct {
	long param_col[WHISKER_MAX_PARAMS]; /* column of parameter id, -1    */
	long u_col[WHISKER_MAX_PARAMS];     /* column of u_NAME, -1          */
	double u_scale[WHISKER_MAX_PARAMS]; /* a u_NAME column without a unit
	                                     * takes NAME's column unit: its
	                                     * factor to SI (1 otherwise)    */
	long preset_col, medium_col;
	long solved_col, solved_value_col; /* an inversion's output read back:
	                        * the solved parameter takes solved_value  */
	size_t known;           /* parameter, preset and medium columns found */
	int has_u;
	whisker_design base;    /* a row's design without a preset cell       */
	const double *u_base;   /* uncertainties without a u_ cell (NULL: 0)  */
	/* the design of a row whose preset cell says preset (the caller's
	 * options applied on top); remembered for the next rows */
	whisker_status (*preset_base)(void *ctx, const char *preset,
	                              whisker_design *d, whisker_error *err);
	void *ctx;
	whisker_design row_base;
	char row_preset[64];
	/* the row's u_NAME cells written "P%" (relative): P/100, their u[]
	 * left 0 for the caller to make absolute on the row's final design
	 * (whisker_uncertainty_relative); NAN for absolute cells */
	double u_rel[WHISKER_MAX_PARAMS];
} whisker_design_map;
/* Map the columns of csv's header (the callbacks and base stay). */
whisker_status whisker_design_map_header(whisker_design_map *m, whisker_csv *csv,
                                         whisker_error *err);
/* The design (and, when u != NULL, the uncertainties by parameter id) of
 * the current row.  Bad cells: WHISKER_EDATA with file, line, column. */
whisker_status whisker_design_map_row(whisker_design_map *m, whisker_csv *csv,
                                      whisker_design *d, double *u,
                                      whisker_error *err);
/* What a header cell that is a computed column's name but a user may mean
 * as an input stands for (exact case): the column that sets it, as text
 * ("boundary_constant" for n, "inertia" for J, "k1 (K = k1 + k2 l^2)" for
 * K); NULL when the name means nothing as an input. */
const char *whisker_design_input_meaning(const char *name);

/* ------------------------------------------------------------------ */
/* Predictions (whisker(7), EQUATIONS and WARNINGS)                   */
/* ------------------------------------------------------------------ */

/* Warning codes W01..W16 (whisker(7), WARNINGS; W16: plausible values). */
enum {
	WHISKER_W01 = 1, WHISKER_W02, WHISKER_W03, WHISKER_W04, WHISKER_W05,
	WHISKER_W06, WHISKER_W07, WHISKER_W08, WHISKER_W09, WHISKER_W10,
	WHISKER_W11, WHISKER_W12, WHISKER_W13, WHISKER_W14, WHISKER_W15,
	WHISKER_W16, /* a given value outside its plausible range (whisker_warn_plausible) */
	WHISKER_NWARN = 17
};

typedef struct {
	unsigned mask;          /* bit (1u << code) set when code applies */
	unsigned severe;        /* bit set when the severe level applies  */
	int notext;             /* codes only: text[] is not filled       */
	char text[WHISKER_NWARN][200]; /* message of each set code        */
} whisker_warnings;

void whisker_warn(whisker_warnings *w, int code, int severe,
                  const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 4, 5)))
#endif
	;
/* "W01:severe;W02;..." (empty string when none). */
void whisker_warnings_codes(const whisker_warnings *w, char *buf, size_t size);

typedef struct {
	/* lumped parameters */
	double k1, b1, n;       /* membrane values used (n may be NAN)      */
	double K, B, J;         /* totals, whisker(7) eq 1                   */
	double J_geom;          /* J from geometry (NAN if not computable)   */
	double tau;             /* mu1/E1, s (NAN if unknown)                */
	/* dynamics */
	double wn, fn, zeta, sigma;
	double fd;              /* NAN when zeta >= 1 (has_fd = 0)           */
	double fr;              /* NAN when zeta >= 1/sqrt 2 (has_fr = 0)    */
	int has_fd, has_fr;
	double ts;              /* eq 8 convention: 8J/B                      */
	double ts_eps;          /* ln(1/settle)/sigma                         */
	double peak_gain;       /* |H(wr)|/|H(0)| (NAN when no peak)          */
	/* statics and ratios */
	double A;               /* projected area, m^2                       */
	double z_cp;            /* centre of pressure, m                     */
	double kstar;           /* c_w Ew Iw/(L K)                           */
	double kstar_paper;     /* eq 7 as printed (NAN without E1)          */
	double f_bend;          /* clamped-free shaft bending mode, Hz       */
	double a;               /* v = a U^2, V s^2/m^2                      */
	double umin, umax;      /* speed limits (umin NAN without dv)        */
	double u_cf, u_il;      /* VIV lock-in centre speeds for fn, m/s     */
	double B_f;             /* hydrodynamic damping at U or U_lo         */
	double self_weight;     /* self-weight offset angle, rad             */
	/* at the operating point (NAN when U or freq is not given) */
	double theta_dc, v_dc;  /* DC deflection and voltage at U            */
	double theta_ac, v_ac, phase; /* amplitude per F0 and lag at freq    */
	whisker_warnings warn;
} whisker_prediction;

/* Lumped K, B, J (whisker(7), eq 1, 5 and 9).  Needs k1 (or E1 and n)
 * and b1 (or mu1 and n); else WHISKER_EUSAGE naming what is missing.  A
 * parameter out of its domain (whisker_design_check) or a result out of
 * the double range is WHISKER_EUSAGE with a parameter message
 * (whisker_fail_param) naming the input. */
whisker_status whisker_lumped(const whisker_design *dsg, double *K, double *B,
                              double *J, whisker_error *err);
/* J from geometry (whisker(7), eq 9), ignoring dsg->J. */
double whisker_inertia_geometry(const whisker_design *dsg);
/* Full prediction with warnings; refuses like whisker_lumped, and when
 * any output defined for the design is not finite.  k1 and b1 are
 * reported as used (a given k1 exactly as given). */
whisker_status whisker_predict(const whisker_design *dsg,
                               whisker_prediction *p, whisker_error *err);
/* The same with warning codes only (p->warn.text left unset): for batches,
 * where formatting a message per row would cost more than the model. */
whisker_status whisker_predict_codes(const whisker_design *dsg,
                                     whisker_prediction *p, whisker_error *err);

/* Frequency set of J s^2 + B s + K (whisker(7), eq 4 and 10). */
typedef struct {
	double wn, zeta, sigma, fn, fd, fr;
	int has_fd, has_fr;
} whisker_freqs;
void whisker_frequencies(double K, double B, double J, whisker_freqs *f);
/* Steady-state response theta/M to a moment of unit amplitude at w (rad/s):
 * gain |H| in rad/(N m), lag psi = atan2(Bw, K - Jw^2) in [0, pi). */
void whisker_response(double K, double B, double J, double w, double *gain,
                      double *lag);
/* Settling time to fraction eps of the initial envelope: ln(1/eps)/sigma. */
double whisker_settling_time(double B, double J, double eps);
/* First clamped-free bending frequency of the shaft in the fluid (eq 7 check). */
double whisker_bending_frequency(const whisker_design *dsg);

/* One output column of a prediction. */
typedef struct {
	const char *name;   /* "fr" */
	const char *unit;   /* "Hz" */
	const char *help;
	int needs;          /* 0 always; 1 with a speed; 2 with a frequency */
} whisker_output_info;
size_t whisker_output_count(void);
const whisker_output_info *whisker_output_get(size_t i);
/* Value of output column i for p (NAN when not applicable, e.g. no peak). */
double whisker_output_value(const whisker_prediction *p, size_t i);

/* ------------------------------------------------------------------ */
/* Design inversions, materials, uncertainty (whisker(7))             */
/* ------------------------------------------------------------------ */

/* Design inversions (whisker(7)), the materials library and its
 * ranking, and uncertainty propagation (GUM and Monte Carlo). */


/* ------------------------------------------------------------------ */
/* Design inversions (whisker(7), DESIGN INVERSIONS, eq 15-21)        */
/* ------------------------------------------------------------------ */

typedef enum {
	WHISKER_TARGET_FR = 0, /* amplitude-peak frequency f_r, Hz          */
	WHISKER_TARGET_FN,     /* undamped natural frequency f_n, Hz        */
	WHISKER_TARGET_FD,     /* damped (ring-down) frequency f_d, Hz      */
	WHISKER_TARGET_SENS,   /* DC sensitivity S = dv/dU at U_ref, V/(m/s) */
	WHISKER_TARGET_UMAX,   /* speed at max-angle (or v_sat), m/s        */
	WHISKER_TARGET_RANGE   /* joint speed range umin:umax, m/s (eq 21)   */
} whisker_target_kind;

typedef enum {
	WHISKER_SOLVE_MODULUS = 0, /* membrane modulus E1 (needs n)          */
	WHISKER_SOLVE_LENGTH,      /* wetted shaft length L (d fixed)        */
	WHISKER_SOLVE_THICKNESS    /* membrane thickness h (E1, n fixed)     */
} whisker_solve_for;

typedef enum {
	/* modulus: FIXED; thickness: KV when mu1/E1 (or b1/k1) is known,
	 * else FIXED; length: FIXED (K and B do not depend on L; KV sets
	 * b1 = tau k1 first) */
	WHISKER_DAMP_AUTO = 0,
	WHISKER_DAMP_FIXED,  /* B held at the base design's value (eq 15)      */
	WHISKER_DAMP_KV      /* Kelvin-Voigt family b1 = tau k1, tau = mu1/E1 (eq 16) */
} whisker_damping_model;

typedef enum {
	WHISKER_ROOT_LOW = 0, /* zeta < 1/2 branch (the default of eq 16, 18)   */
	WHISKER_ROOT_HIGH     /* the other root, 1/2 < zeta < 1/sqrt 2         */
} whisker_root;

typedef struct {
	whisker_target_kind kind;
	double value;   /* fr/fn/fd in Hz; S in V/(m/s); umax in m/s;
	                   RANGE: umin in m/s                                 */
	double value2;  /* SENS: reference speed U_ref (m/s, > 0);
	                   RANGE: umax in m/s; otherwise unused               */
	whisker_solve_for solve;
	whisker_damping_model damping;
	whisker_root root;
} whisker_target;

/* Set t to a target with defaults (AUTO damping, LOW root, value2 NAN). */
void whisker_target_init(whisker_target *t, whisker_target_kind kind,
                         double value, whisker_solve_for solve);

typedef struct {
	whisker_design design;   /* the solved design (root chosen by target) */
	double value;            /* the solved parameter (E1 Pa, L m, or h m) */
	double K, B, J;          /* lumped values of the solved design        */
	int has_alt;             /* 1 when the other root is also a solution  */
	whisker_design alt;      /* that alternative design                   */
	double alt_value;        /* its solved parameter (NAN if none)        */
	whisker_damping_model damping; /* the model used (AUTO resolved)      */
	double tau;              /* Kelvin-Voigt time constant used (NAN)     */
	double limit;            /* the existence bound met or missed: f_max
	                            (Hz) for frequency targets, the achievable
	                            umax/umin ratio for RANGE; NAN otherwise  */
	whisker_warnings warn;   /* W13 with the failed condition on failure;
	                            W03 when the solution is the high root,
	                            past the turning point of the target     */
} whisker_solution;

/* Solve base for target.  The solved parameter gets WHISKER_SRC_USER; k1
 * and b1 are set so that whisker_predict(&sol->design) reproduces the
 * target (modulus: k1 from eq 5; Kelvin-Voigt: viscosity = tau E1 so b1
 * follows; fixed damping: b1 pinned at the base value).
 * WHISKER_ENOSOLUTION: err->msg names the existence condition that failed
 * and sol->warn carries W13; WHISKER_EUSAGE: a needed input is missing
 * (e.g. n for a modulus solution, resolution for a speed range). */
whisker_status whisker_solve(const whisker_design *base,
                             const whisker_target *t, whisker_solution *sol,
                             whisker_error *err);

/* The value of the target quantity for a prediction (fr, fn, fd, S at
 * U_ref = value2, umax; RANGE: umax).  NAN when undefined (no peak). */
double whisker_target_value(const whisker_target *t,
                            const whisker_prediction *p);

/* Target vocabulary (options --NAME, batch columns, JSON keys), in the
 * style of whisker_param_info: target-fr, target-fn, target-fd,
 * target-sensitivity, reference-speed (U_ref of the sensitivity; value2),
 * target-umax, target-range ("umin:umax", two values).  kind is the
 * target it sets; reference-speed has kind WHISKER_TARGET_SENS too, with
 * is_value2 = 1. */
typedef struct {
	const char *name;    /* "target-fr"                    */
	const char *column;  /* "target_fr"                    */
	const char *si_unit; /* "Hz", "V s/m", "m/s"           */
	const char *help;
	whisker_target_kind kind;
	int is_value2;       /* sets value2 instead of value   */
} whisker_target_info;
size_t whisker_target_count(void);
const whisker_target_info *whisker_target_get(size_t i);
/* By option or column name (case-insensitive); -1 if unknown. */
long whisker_target_lookup(const char *name);

/* Names for options and messages: "fr", "fn", "fd", "sensitivity",
 * "umax", "range"; "modulus", "length", "thickness";
 * "auto", "fixed", "kelvin-voigt"; "low", "high".  Parse: 0 ok, -1 unknown. */
const char *whisker_target_kind_name(whisker_target_kind k);
const char *whisker_solve_name(whisker_solve_for s);
const char *whisker_damping_name(whisker_damping_model m);
int whisker_solve_parse(const char *s, whisker_solve_for *out);
int whisker_damping_parse(const char *s, whisker_damping_model *out);
int whisker_root_parse(const char *s, whisker_root *out);

/* ------------------------------------------------------------------ */
/* Materials library (data/materials.csv) and ranking                  */
/* ------------------------------------------------------------------ */

typedef struct {
	char name[96];
	double E1;          /* modulus used by the model, Pa (NAN: none)       */
	char modulus_kind[200]; /* what E1 is ("Young's modulus, tension, ...") */
	double modulus_100; /* datasheet 100 % modulus, Pa (NAN), not used      */
	double mu1;         /* Kelvin-Voigt viscosity, Pa s (NAN: unknown)     */
	double loss_tangent;/* tan delta (NAN: unknown), informative only      */
	double density;     /* kg/m^3 (NAN)                                    */
	char shore[24];     /* hardness as printed ("00-30", "10A")            */
	char notes[320];
	long line;          /* line in the materials file                      */
} whisker_material;

/* Read a materials CSV (path NULL or "-": standard input).  Columns by
 * name (units in the header converted to SI): material (required),
 * modulus, modulus_kind, modulus_100, viscosity, loss_tangent, density,
 * shore, notes; source_* and unknown columns are ignored.  Empty numeric
 * cells are unknown (NAN).  *out is malloc'ed; free with
 * whisker_materials_free. */
whisker_status whisker_materials_read(const char *path, whisker_material **out,
                                      size_t *n, whisker_error *err);
void whisker_materials_free(whisker_material *m);

/* Default location of the shipped library: $WHISKER_MATERIALS if set, else
 * the compiled-in data directory (WHISKER_DATADIR "/materials.csv"). */
const char *whisker_materials_default_path(void);
/* The library a program should read: $WHISKER_MATERIALS, the installed
 * file, or data/materials.csv beside a program run from the build tree
 * (buf holds that path). */
const char *whisker_materials_locate(char *buf, size_t size);

typedef enum {
	WHISKER_RANK_OK = 0,      /* ranked                                   */
	WHISKER_RANK_NO_MODULUS,  /* no usable modulus: listed, not ranked    */
	WHISKER_RANK_FAILED       /* prediction failed (reason in note)       */
} whisker_rank_status;

typedef struct {
	const whisker_material *mat;
	whisker_rank_status status;
	int damping_from_base;    /* viscosity unknown: the base b1 was used */
	whisker_prediction pred;  /* forward prediction with this material   */
	double value;             /* predicted target quantity (NAN: none)   */
	double distance;          /* (value - target)/target                 */
	char note[256];           /* why not ranked, or what was assumed     */
} whisker_rank_row;

/* For each material: base design with modulus = E1 and (when known)
 * viscosity = mu1, predicted; distance of the target quantity from
 * t->value (RANGE: from umax = t->value2).  rows (n entries, caller's) are
 * sorted: ranked rows by |distance| (ties: file order), then unranked ones
 * in file order.  Needs the base's boundary constant n (WHISKER_EUSAGE
 * otherwise).  *nranked = number of ranked rows (the first *nranked). */
whisker_status whisker_materials_rank(const whisker_design *base,
                                      const whisker_target *t,
                                      const whisker_material *mats, size_t n,
                                      whisker_rank_row *rows, size_t *nranked,
                                      whisker_error *err);

/* ------------------------------------------------------------------ */
/* Uncertainty: first-order GUM propagation and Monte Carlo             */
/* ------------------------------------------------------------------ */

/* Inputs: u[id] = standard uncertainty of vocabulary parameter id
 * (whisker_param_count() entries; 0 or NAN: exact).  Inputs uncorrelated.
 * Outputs: whisker_output_count() entries, in whisker_output_get order. */

/* GUM (JCGM 100, first order): u_y^2 = sum (dy/dx_i)^2 u_i^2 with
 * central differences, step h_i = step_rel * max(|x_i|, u_i) (one-sided
 * when x_i - h_i leaves the valid domain); step_rel <= 0 selects the
 * default 1e-5.  p (may be NULL) receives the central prediction;
 * u_out[j] is NAN where output j is undefined at x or at a perturbed
 * point.  unused (may be NULL, param_count entries) is set to 1 for an
 * input with u > 0 that changed no output (e.g. k1 while modulus rules).
 * WHISKER_EUSAGE with a parameter message on "u-NAME" when u is negative,
 * when the step reaches beyond a non-zero value (u > |x|/step_rel: too
 * large for a first-order result) or when a variance overflows. */
whisker_status whisker_gum(const whisker_design *dsg, const double *u,
                           double step_rel, whisker_prediction *p,
                           double *u_out, unsigned char *unused,
                           whisker_error *err);

/* Monte Carlo: N samples, each input with u > 0 drawn from a normal
 * N(x, u^2), seeded (deterministic for a seed).  Samples for which the
 * model rejects the inputs (e.g. negative modulus) are skipped and counted
 * in *rejected.  mean, sd, count (may be NULL): per output, over the
 * samples where it is defined. */
whisker_status whisker_monte_carlo(const whisker_design *dsg, const double *u,
                                   size_t N, uint64_t seed, double *mean,
                                   double *sd, size_t *count, size_t *rejected,
                                   whisker_error *err);

/* The PRNG: xoshiro256** seeded by splitmix64; normals by Marsaglia's
 * polar method.  Deterministic, platform-independent sequence. */
typedef struct {
	uint64_t s[4];
	double spare;
	int has_spare;
} whisker_rng;
void whisker_rng_seed(whisker_rng *r, uint64_t seed);
uint64_t whisker_rng_next(whisker_rng *r);
double whisker_rng_uniform(whisker_rng *r); /* in [0, 1), 53 bits */
double whisker_rng_normal(whisker_rng *r);  /* standard normal    */


/* ------------------------------------------------------------------ */
/* Identification from lab logs (whisker-fit)                       */
/* ------------------------------------------------------------------ */

/*
 * Identification of the follicle from lab logs (whisker-fit): stiffness
 * from a scale log, damping, frequency and inertia from an impulse
 * ring-down, both for one module, and the boundary constant n of eq 5
 * across modules (whisker(7), SCALE FIT, RING-DOWN FIT, MODULE FIT).
 *
 * Fits work on plain arrays; the caller reads the CSV.
 * The library knows no file names or lines: an error about one sample
 * (row of the arrays) sets err->line to its 1-based index, for the caller
 * to map to a file line; an error about the whole record leaves it 0.
 */


/* Standard gravity, used to turn a scale reading in kg into a force. */
#define WHISKER_G0 9.80665

/* ------------------------------------------------------------------ */
/* Ring-down (impulse log) -> sigma, omega_d, B, K_dyn or J_eff        */
/* ------------------------------------------------------------------ */

/* Fitted model: theta(t) = A e^(-sigma tau) cos(wd tau + phi) + c + d tau,
 * tau = t - t0 (t0 the first sample of the free decay); or, for a record
 * that does not oscillate, theta = A e^(-sigma tau) + c + d tau. */
typedef enum {
	WHISKER_RD_OSCILLATING = 0,
	WHISKER_RD_EXPONENTIAL = 1
} whisker_rd_model;

typedef struct {
	double t_from, t_to; /* window override, s (NAN: automatic free decay) */
	int drift;           /* fit a linear drift (default 1)                */
	int detect_clip;     /* exclude flat tops at the record's extremes (1) */
	int allow_exponential; /* non-oscillating record: fit the exponential
	                        * model (1, default) or fail (0)            */
	double xtol;         /* NLopt stop: step in standard errors (1e-3)   */
	int maxeval;         /* NLopt evaluations per round (500)            */
	double J, u_J;       /* inertia, kg m^2 (NAN: not given)            */
	int J_from_geometry; /* J is a default geometry value (W12)          */
	int medium_known;    /* 0: ring-down medium unknown (W12 with J)      */
	double K, u_K;       /* static stiffness, N m/rad (NAN: not given)   */
	double b2ell2;       /* b2 l^2, N m s/rad (for b1 = B - b2 l^2)       */
	double settle;       /* settling fraction for ts_eps (0.02)          */
} whisker_rd_opts;

void whisker_rd_defaults(whisker_rd_opts *o);

typedef struct {
	whisker_rd_model model;
	/* data used */
	size_t i0, i1;       /* window [i0, i1) of the input arrays          */
	size_t n_used;       /* samples fitted (clipped ones excluded)        */
	size_t n_clipped;    /* samples excluded as clipped                    */
	double t0, t1;       /* window start and end, s                        */
	double t_release;    /* detected release: first sample after the last
	                      * contact, s (<= t0; NAN with opts.t_from)      */
	int uniform;         /* timestamps uniform (fast recurrence used)      */
	double fs;           /* mean sampling rate, Hz                          */
	/* fitted parameters and standard errors */
	double amp, u_amp, phase, u_phase, sigma, u_sigma, wd, u_wd;
	double offset, u_offset, drift, u_drift;
	/* derived (NAN where they do not apply, e.g. exponential model) */
	double fd, u_fd, wn, fn, u_fn, zeta, u_zeta, Q, u_Q, logdec, u_logdec;
	double ts, u_ts;     /* eq 8 convention, 4/sigma = 8J/B               */
	double ts_eps;       /* ln(1/settle)/sigma (2 % by default)            */
	double cycles;       /* cycles above the noise (3 x rms)              */
	int peaks;           /* extrema above the noise used                   */
	double rms, r2;      /* residual RMS, coefficient of determination     */
	double sigma_change; /* relative sigma change first -> second half     */
	/* with J (opts.J): B = 2 J sigma, b1 = B - b2 l^2, K_dyn = J wn^2 */
	double J, u_J, B, u_B, b1, u_b1, K_dyn, u_K_dyn;
	/* with K (opts.K): J_eff = K/wn^2, B_K = 2 J_eff sigma */
	double J_eff, u_J_eff, B_K, u_B_K;
	/* full covariance of (sigma, wd) for later propagation */
	double cov_sw[3];    /* var sigma, cov, var wd                         */
	int nlopt_code, nevals, rounds;
	whisker_warnings warn;
} whisker_rd_fit;

/* Fit a ring-down.  t strictly increasing, y the signal (theta, x or v:
 * any unit; B, K_dyn and J_eff do not depend on it).  Statuses:
 * WHISKER_EDATA (too few samples, times not increasing, window empty),
 * WHISKER_ENOSOLUTION (no decay, NLopt failure with NLopt's reason,
 * non-oscillating with allow_exponential == 0), WHISKER_ENOMEM. */
whisker_status whisker_fit_ringdown(const double *t, const double *y,
                                    size_t n, const whisker_rd_opts *o,
                                    whisker_rd_fit *r, whisker_error *err);
/* The fitted model at time t (for plots and residuals). */
double whisker_rd_eval(const whisker_rd_fit *r, double t);

/* ------------------------------------------------------------------ */
/* Scale log -> K, k1                                                  */
/* ------------------------------------------------------------------ */

typedef enum {
	WHISKER_SCALE_LOAD = 0,   /* reading in kg (header unit g is converted) */
	WHISKER_SCALE_FORCE = 1,  /* N */
	WHISKER_SCALE_TORQUE = 2  /* N m */
} whisker_scale_kind;

/* Torque from a reading: load * g0 * arm, force * arm, or torque. */
double whisker_scale_torque(whisker_scale_kind kind, double value, double arm);

/* phase of each sample: +1 loading, -1 unloading, 0 unknown. */
enum { WHISKER_PHASE_UNKNOWN = 0, WHISKER_PHASE_LOAD = 1, WHISKER_PHASE_UNLOAD = -1 };

typedef struct {
	int intercept;       /* report K of T = K theta + T0 (1) or T = K theta (0) */
	double k2ell2;       /* k2 l^2, N m/rad                                */
	double E1, D, h;     /* for the implied n of eq 5 (NAN: not reported)  */
	double t_signif;     /* |t| of T0 above which the intercept is significant (3) */
} whisker_scale_opts;

void whisker_scale_defaults(whisker_scale_opts *o);

typedef struct {
	size_t n;
	double K0, u_K0;       /* T = K theta (through the origin)            */
	double K, u_K, T0, u_T0, t_T0; /* T = K theta + T0                     */
	double r2, r2_0;       /* R^2 of the two fits                          */
	double lin_pct;        /* max |residual| of the chosen fit, % of FS   */
} whisker_line_fit;

typedef struct {
	whisker_line_fit pooled, load, unload;
	int has_branches;      /* both branches have >= 3 points              */
	double K, u_K;         /* the reported K (pooled, opts.intercept)      */
	double k1, u_k1;       /* K - k2 l^2                                   */
	double T0, u_T0, t_T0; /* intercept and its t statistic (pooled); with
	                        * opts.intercept 0: T0 = 0, u_T0 = t_T0 = NAN */
	double K_load, u_K_load, K_unload, u_K_unload; /* branch K of the model fitted */
	double r2, lin_pct, hyst_pct; /* R^2, linearity and hysteresis, % FS */
	double fs_torque;      /* full scale: max |T|                          */
	double angle_min, angle_max;
	double n, u_n;         /* implied n = k1 h/(E1 I) (NAN without E1)    */
	whisker_warnings warn;
} whisker_scale_fit;

/* theta (rad), T (N m), phase (NULL: detected from the angle sequence). */
whisker_status whisker_fit_scale(const double *theta, const double *T,
                                 const int *phase, size_t n,
                                 const whisker_scale_opts *o,
                                 whisker_scale_fit *r, whisker_error *err);

/* ------------------------------------------------------------------ */
/* n across modules (eq 5), Kelvin-Voigt check                         */
/* ------------------------------------------------------------------ */

typedef struct {
	double E1, mu1;      /* membrane modulus and viscosity (NAN: absent)  */
	double k1, u_k1;     /* stiffness and its uncertainty (NAN: absent)   */
	double b1, u_b1;     /* damping and its uncertainty (NAN: absent)     */
	double D, h;         /* membrane diameter and thickness, m            */
} whisker_n_row;

typedef struct {
	/* per row (arrays of the input length, owned by the caller, may be NULL) */
	double *n_k, *n_b, *kv_ratio; /* k1 h/(E1 I), b1 h/(mu1 I), (b1/k1)/(mu1/E1) */
	/* pooled, weighted least squares through the origin */
	double n_k_pooled, u_n_k, chi2_k; size_t m_k;
	double n_b_pooled, u_n_b, chi2_b; size_t m_b;
	whisker_warnings warn;
} whisker_n_fit;

/* Implied n of eq 5 for one membrane: value*h/(material*pi D^4/64). */
double whisker_implied_n(double value, double material, double D, double h);

/* Rows with k1 and E1 enter n_k; rows with b1 and mu1 enter n_b.  Weights
 * 1/u^2 when every row of a fit has u > 0 (u_n from the weights, scaled by
 * sqrt(chi2/dof) when that exceeds 1), else equal weights with u_n from the
 * residual scatter.  W07 when n is outside [0.1, 10]; W08 when b1/k1 and
 * mu1/E1 differ by more than WHISKER_KV_TOL in any row (one message that
 * lists every such row). */
#define WHISKER_KV_TOL 0.2
whisker_status whisker_fit_n(const whisker_n_row *rows, size_t m,
                             whisker_n_fit *r, whisker_error *err);

/* The modules of a fit of n from CSV tables: columns module (or preset,
 * name), modulus (E1) and k1, and/or viscosity (mu1) and b1, optional
 * u_k1, u_b1, membrane_diameter, membrane_thickness (else D and h given);
 * an empty cell is "not given".  Each read appends to t (zero it first). */
typedef struct {
	char name[64];          /* module cell, or file:line             */
	char file[256];
	long line;
} whisker_n_src;
typedef struct {
	whisker_n_row *rows;
	whisker_n_src *src;     /* where each row came from              */
	size_t m, cap;
	size_t skipped;         /* rows skipped (skip_bad)               */
	long skipped_line[3];   /* WHISKER_LOG_SKIPPED_LINES: of the last
	                         * file read, the lines of its first
	                         * skipped rows                            */
} whisker_n_table;
whisker_status whisker_n_table_read(whisker_n_table *t, const char *path,
                                    double D, double h, int skip_bad,
                                    whisker_error *err);
/* An error of whisker_fit_n about row i: give it that row's file and line. */
whisker_status whisker_n_table_locate(const whisker_n_table *t, whisker_status st,
                                      whisker_error *err);
void whisker_n_table_free(whisker_n_table *t);

/* ------------------------------------------------------------------ */
/* One module: scale + ring-down                                       */
/* ------------------------------------------------------------------ */

typedef struct {
	double K, u_K, k1, u_k1;         /* static, from the scale fit        */
	double sigma, u_sigma, fd, u_fd, zeta, u_zeta;
	double J_eff, u_J_eff;           /* K/(wd^2 + sigma^2)                */
	double B, u_B, b1, u_b1;         /* 2 J_eff sigma, B - b2 l^2          */
	double J_geom, ratio, u_ratio;   /* J_eff/J_geom                       */
	double K_dyn, u_K_dyn;           /* J_geom (wd^2 + sigma^2)            */
	double z_K;                      /* (K_dyn - K)/combined uncertainty   */
	int stiffness_agree;             /* |z_K| <= 3                         */
	double fr;                       /* predicted f_r with K, B, J_eff     */
	double n, u_n;                   /* from the scale fit                 */
	whisker_warnings warn;
} whisker_module_fit;

/* J_geom, u_J_geom: inertia from geometry (NAN: not compared). */
whisker_status whisker_fit_module(const whisker_scale_fit *s,
                                  const whisker_rd_fit *rd, double J_geom,
                                  double u_J_geom, double b2ell2,
                                  whisker_module_fit *m, whisker_error *err);

/* ------------------------------------------------------------------ */
/* Output columns of the results (see "Output column tables" above)    */
/* ------------------------------------------------------------------ */

/* The columns of whisker_rd_fit, whisker_scale_fit and
 * whisker_module_fit, in output order; *n is set to the count. */
const whisker_column *whisker_rd_columns(size_t *n);
const whisker_column *whisker_scale_columns(size_t *n);
const whisker_column *whisker_module_columns(size_t *n);
/* The columns of whisker_prediction (the whisker_output_* table). */
const whisker_column *whisker_prediction_columns(size_t *n);

/* ------------------------------------------------------------------ */
/* Lab-log reader: named columns in SI, with file lines               */
/* ------------------------------------------------------------------ */

/*
 * A lab log (flow, force, scale, bench, tow, ring-down, voltage record) is
 * a CSV file read with whisker_csv_*: columns are chosen by name, aliases
 * or a 1-based index, header units are converted to SI, and every sample
 * keeps its file line for messages.  Whole logs come as arrays
 * (whisker_log_read); records too large to hold are streamed row by row in
 * flat memory (whisker_log_open / whisker_log_next).
 */

/* whisker_log_col.flags */
#define WHISKER_LOG_TEXT      1u /* keep the cell as text (or give it to parse) */
#define WHISKER_LOG_EMPTY_NAN 2u /* an empty cell is NAN (absent), not an error */

/* One wanted column. */
typedef struct {
	const char *name;            /* "t", "U", "load" (case-insensitive)      */
	const char *const *aliases;  /* NULL-terminated other names: "time"; NULL */
	const char *si_unit;         /* "s", "m/s", "V": header units converted;
	                              * NULL: numbers as written (any unit)      */
	int required;                /* 0: optional (column -1 when absent)      */
	const char *override;        /* the user's choice, a name or a 1-based
	                              * index ("3"), replacing name and aliases;
	                              * NULL: none                               */
	int group;                   /* 1-based index into opts->groups: at most
	                              * one (or exactly one) column of a group  */
	unsigned flags;              /* WHISKER_LOG_*                             */
	/* A text cell to a value (e.g. "load" -> +1); NULL: plain text.  Fail
	 * with whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL, "msg"): the
	 * reader adds file, line and column.  Not called for empty cells. */
	whisker_status (*parse)(const char *cell, double *value, whisker_error *err);
	/* A sanity bound in SI: a cell with |value| > max_abs is refused at
	 * its file:line and column (no such quantity is measured; a slip of
	 * a digit or a unit); 0: no bound.  Not applied to text cells. */
	double max_abs;
} whisker_log_col;

/* Columns that stand for one quantity (scale log: load, force or torque;
 * ring-down: theta, x or v).  Two present is an error, none present is an
 * error when required.  Messages: none (whole text) and many (text in
 * which "%s", at most twice, stands for the two header names); NULL gives
 * "two NAME columns ("a" and "b"): keep one" and "no NAME column:
 * expected a, b or c". */
typedef struct {
	const char *name;
	int required;
	const char *none, *many;
} whisker_log_group;

/* Time-axis checks on the time column (opts.time). */
typedef enum {
	WHISKER_LOG_TIME_NONE = 0,
	WHISKER_LOG_TIME_INCREASING,    /* strictly: a repeated timestamp fails */
	WHISKER_LOG_TIME_NONDECREASING  /* repeats allowed, never backwards     */
} whisker_log_time;

typedef struct {
	int skip_bad_rows;     /* an empty, non-numeric or unparsable used cell
	                        * skips its row (counted in skipped) instead of
	                        * failing; ragged rows and time-axis faults fail */
	int allow_empty;       /* 0: no data row is an error "no data rows"      */
	long time;             /* spec index of the time column, -1: none        */
	whisker_log_time time_check;
	const whisker_log_group *groups;
	size_t ngroups;
} whisker_log_opts;

/* skip_bad_rows 0, allow_empty 0, time -1, no groups. */
void whisker_log_defaults(whisker_log_opts *o);

/* A log read whole (or, from a stream, its header and counts). */
#define WHISKER_LOG_SKIPPED_LINES 3 /* skipped rows located in a log */
typedef struct whisker_log {
	size_t n;              /* samples (rows kept)                              */
	size_t ncols;          /* = the number of specs                            */
	double **col;          /* col[j][i]: spec j, sample i, SI; NULL for an
	                        * absent column or a text column without parse    */
	char ***text;          /* text[j][i]: WHISKER_LOG_TEXT columns, else NULL */
	long *line;            /* file line of each sample                         */
	long *column;          /* 0-based file column of spec j, -1: absent        */
	char **header;         /* header name of spec j's column, NULL: absent     */
	size_t skipped;        /* rows skipped (skip_bad_rows)                     */
	long header_line;
	char path[256];        /* as given, "<stdin>" for NULL or "-"              */
	unsigned long unit_given; /* bit j: spec j's header named a unit (t[ms]) */
	long skipped_line[WHISKER_LOG_SKIPPED_LINES]; /* file lines of the first
	                        * skipped rows (min(skipped, 3) of them)         */
} whisker_log;

/* Read path (NULL or "-": standard input) into out (zeroed first, freed on
 * failure).  Statuses: WHISKER_ENOINPUT, WHISKER_EDATA (file:line, column:
 * missing or ambiguous column, wrong unit, bad cell, time axis, no data
 * rows), WHISKER_EIO, WHISKER_ENOMEM; WHISKER_EUSAGE for a bad override. */
whisker_status whisker_log_read(const char *path, const whisker_log_col *cols,
                                size_t ncols, const whisker_log_opts *o,
                                whisker_log *out, whisker_error *err);
void whisker_log_free(whisker_log *log);

/* A library error about sample i (err->line = i, 1-based) or about the
 * whole record (err->line = 0), with no file set: give it the log's path
 * and the sample's file line (or the header line).  Returns st. */
whisker_status whisker_log_locate(const whisker_log *log, whisker_status st,
                                  whisker_error *err);

/* Streaming: one row at a time, memory independent of the length. */
typedef struct whisker_log_stream whisker_log_stream;
whisker_status whisker_log_open(whisker_log_stream **s, const char *path,
                                const whisker_log_col *cols, size_t ncols,
                                const whisker_log_opts *o, whisker_error *err);
/* *got = 1 and values[j] for every spec j (SI; NAN for an absent column,
 * an empty WHISKER_LOG_EMPTY_NAN cell, or plain text), or *got = 0 at the
 * end.  Skipped rows are not returned. */
whisker_status whisker_log_next(whisker_log_stream *s, int *got,
                                double *values, whisker_error *err);
/* The current row's text of spec j ("" when absent), valid until the
 * next whisker_log_next. */
const char *whisker_log_text(const whisker_log_stream *s, size_t j);
/* File line of the current row. */
long whisker_log_line(const whisker_log_stream *s);
/* Header facts (n counts the rows returned so far; no arrays). */
const whisker_log *whisker_log_info(const whisker_log_stream *s);
void whisker_log_close(whisker_log_stream *s);

/* ------------------------------------------------------------------ */
/* Parameter ids and domains; the membrane formulas of eq 5            */
/* ------------------------------------------------------------------ */

/* Vocabulary ids, in the order of the table: whisker_param_get(id),
 * whisker_param_set(dsg, id, ...) and dsg->src[id] take them. */
enum {
	WHISKER_P_LENGTH = 0,
	WHISKER_P_FOLLICLE_LENGTH,
	WHISKER_P_MEMBRANE_DIAMETER,
	WHISKER_P_MEMBRANE_THICKNESS,
	WHISKER_P_WHISKER_DIAMETER,
	WHISKER_P_TIP_DIAMETER,
	WHISKER_P_WETTED_LENGTH,
	WHISKER_P_WHISKER_DENSITY,
	WHISKER_P_WHISKER_MODULUS,
	WHISKER_P_FLUID_DENSITY,
	WHISKER_P_KINEMATIC_VISCOSITY,
	WHISKER_P_ADDED_MASS,
	WHISKER_P_DRAG_COEFFICIENT,
	WHISKER_P_STROUHAL,
	WHISKER_P_MODULUS,
	WHISKER_P_VISCOSITY,
	WHISKER_P_BOUNDARY_CONSTANT,
	WHISKER_P_K1,
	WHISKER_P_B1,
	WHISKER_P_SENSOR_STIFFNESS,
	WHISKER_P_SENSOR_DAMPING,
	WHISKER_P_CALIBRATION,
	WHISKER_P_MAX_ANGLE,
	WHISKER_P_RESOLUTION,
	WHISKER_P_SATURATION_VOLTAGE,
	WHISKER_P_INERTIA,
	WHISKER_P_INERTIA_EXTRA,
	WHISKER_P_SHAFT_COEFFICIENT,
	WHISKER_P_SPEED,
	WHISKER_P_SPEED_MIN,
	WHISKER_P_SPEED_MAX,
	WHISKER_P_FREQUENCY,
	WHISKER_P_FORCE_AMPLITUDE,
	WHISKER_P_SETTLING_FRACTION,
	WHISKER_NPARAM
};

/* value in the domain of parameter id?  WHISKER_OK, or WHISKER_EUSAGE with
 * a parameter message (whisker_fail_param: err->column = the name), e.g.
 * "must be positive, got -1".  NAN passes for an optional parameter
 * (meaning "not given"); infinities never pass.  The limits between
 * parameters (at_most) are checked by whisker_design_check. */
whisker_status whisker_param_check(size_t id, double value, whisker_error *err);
/* Every parameter of dsg in its domain, then the limits between them:
 * wetted-length <= length, speed-min <= speed-max (1e-9 relative slack).
 * whisker_lumped and whisker_predict call it, so a design out of its
 * domain is refused by the library itself. */
whisker_status whisker_design_check(const whisker_design *dsg,
                                    whisker_error *err);

/* Second moment of area of a circular section of diameter d, pi d^4/64:
 * the membrane's I of eq 5 and the shaft's I_w of eq 7. */
double whisker_disc_moment(double d);
/* eq 5: k1 = n E1 I/h (material E1), or b1 = n mu1 I/h (material mu1). */
double whisker_eq5(double n, double material, double D, double h);
/* eq 5 solved for the material: E1 = k1 h/(n I) (or mu1 = b1 h/(n I)). */
double whisker_eq5_material(double value, double n, double D, double h);
/* eq 5 solved for the thickness: h = n E1 I/k1 (whisker(7), eq 17). */
double whisker_eq5_thickness(double value, double n, double material,
                             double D);
/* (eq 5 solved for n is whisker_implied_n.) */

/* ------------------------------------------------------------------ */
/* Temporary files: removed when a fatal signal ends the program       */
/* ------------------------------------------------------------------ */

/* The library keeps a small table (8 entries) of the temporary files in
 * use: the -o writers' and any a program registers (a plot being drawn).
 * Each call below blocks SIGHUP, SIGINT, SIGPIPE and SIGTERM in the calling
 * thread while it runs, so that no signal falls between creating a file
 * and registering it.  Relative names stay relative: do not chdir while a
 * temporary file is registered. */

/* mkstemp(tmpl) and register the file; the descriptor, or -1 and errno
 * (EMFILE: the table is full). */
int whisker_temp_create(char *tmpl);
/* Register a file made otherwise; 0, or -1 and errno. */
int whisker_temp_register(const char *path);
/* rename(tmp, path) and forget tmp; on failure tmp is unlinked: 0, or -1
 * and the errno of rename. */
int whisker_temp_commit(const char *tmp, const char *path);
/* unlink(tmp) and forget it. */
void whisker_temp_discard(const char *tmp);
/* Forget path without touching the file. */
void whisker_temp_forget(const char *path);
/* Unlink every registered file this process made.  Async-signal-safe
 * (atomic loads, getpid, unlink): for a fatal-signal handler, which then
 * re-raises the signal. */
void whisker_temp_cleanup(void);

/* ------------------------------------------------------------------ */
/* Calibration (whisker-calib): bench, tow tank, inverse, datasheet     */
/* ------------------------------------------------------------------ */

/*
 * Flex-sensor and tow-tank calibration (whisker(7), eq 2, 12, 21 and
 * CALIBRATION): the bench fit v = v0 + C l theta gives C; the
 * tow fit v = v0 + a U|U| gives a; the inverse turns a voltage into theta
 * and U with an inverse-prediction uncertainty; a Butterworth low-pass for
 * streams; the datasheet figures (ANSI/ISA-S37.1 terms: sensitivity,
 * threshold, resolution, range, span, linearity and hysteresis in % of
 * full-scale output).  Standard uncertainties u (GUM); k95 is the Student
 * t factor of a 95 % interval at the fit's degrees of freedom.
 * As for the other fits, err->line is a 1-based sample index.
 */

/* Two-sided Student t factor: P(|T_dof| <= k) = p (dof > 0; dof = inf:
 * the normal quantile).  p in (0, 1).  NAN for bad arguments. */
double whisker_t_quantile(double p, double dof);

/* DC sensitivity dv/dU = 2 a |U| of v = v0 + a U|U| (whisker(7) eq 12, 19); the
 * one home (whisker_target_value and the calibration report use it). */
double whisker_sensitivity(double a, double U);
/* whisker(7), eq 12: U_min = sqrt(dv/|a|) (dv the resolution, NAN: none) and
 * U_max = min(sqrt(theta_max stiff/load), sqrt((v_sat - v0)/a)), where
 * theta = load U^2/stiff (the model: load = moment per U^2, stiff = K;
 * a calibration: load = |a|, stiff = |C l|; NAN: no angle limit) and v_sat
 * the saturation voltage (NAN: none).  The one home of the speed limits
 * (whisker_predict calls it with v0 = 0).  NAN where nothing limits. */
void whisker_speed_limits(double a, double v0, double load, double stiff,
                          double theta_max, double v_sat, double dv,
                          double *umin, double *umax);

/* --- bench: angle against voltage, v = v0 + C l theta ---------------- */

typedef struct {
	double ell;          /* follicle length l, m (> 0, required)           */
	size_t min_points;   /* fewest rows accepted (default 5)               */
	double min_t;        /* |slope|/u_slope below this: no solution (3)    */
} whisker_bench_opts;
void whisker_bench_defaults(whisker_bench_opts *o);

typedef struct {
	size_t n, n_load, n_unload, nsweeps;
	double slope, u_slope;   /* dv/dtheta, V/rad                         */
	double C, u_C;           /* slope/l, V/m                              */
	double v0, u_v0, cov_C_v0; /* offset, V; covariance of C and v0       */
	double s, r2;            /* residual SD (V), coefficient of determination */
	double dof, k95;         /* n - 2 and its 95 % t factor              */
	double fso;              /* full-scale output |slope| (angle span), V */
	double lin_pct;          /* max |residual| of the line, % FSO         */
	double hyst_pct;         /* max unload - load at one angle, % FSO (NAN) */
	double rep_pct;          /* spread of the sweeps' lines, % FSO (NAN)  */
	double C_sweep_sd;       /* SD of the sweeps' own C, V/m (NAN)        */
	double angle_min, angle_max;
	whisker_warnings warn;   /* W10: R^2, hysteresis, linearity           */
} whisker_bench_fit;

/* theta (rad), v (V); phase (WHISKER_PHASE_*, NULL: from the angle
 * sequence, loading while |theta| grows); sweep ids (NULL: a new sweep
 * where loading follows unloading).  WHISKER_EDATA: too few rows, a
 * non-finite value, a constant angle; WHISKER_EUSAGE: no follicle length;
 * WHISKER_ENOSOLUTION: the voltage does not follow the angle. */
whisker_status whisker_fit_bench(const double *theta, const double *v,
                                 const int *phase, const long *sweep,
                                 size_t n, const whisker_bench_opts *o,
                                 whisker_bench_fit *r, whisker_error *err);

/* A phase cell of a bench or scale log ("load", "loading", "unload",
 * "unloading", any case) as WHISKER_PHASE_LOAD/UNLOAD; a whisker_log_col
 * parse function (WHISKER_EDATA for anything else). */
whisker_status whisker_phase_cell(const char *cell, double *value,
                                  whisker_error *err);

/* Ids 0..k-1 for text labels (sweep or run names), in order of first
 * appearance, equal labels equal ids; returns k ((size_t)-1: no memory). */
size_t whisker_calib_text_ids(const char *const *text, size_t n, long *ids);

/* --- tow: steady runs, v = v0 + a U|U| --------------------------------- */

typedef struct {
	double group_abs;    /* runs within max(group_abs, group_rel |U|) are  */
	double group_rel;    /* one set point (1e-3 m/s, 0.01)                 */
	int weighted;        /* weight by the repeatability model (1): the
	                        scatter of repeated speeds fitted by
	                        s^2(U) = s0^2 + k^2 U^4 when the trend k is
	                        significant (t >= 2), weights 1/s^2(U); else
	                        equal weights (constant scatter)           */
	double min_spread;   /* SD of U|U| below min_spread max|U|U|: speeds
	                        too close to separate a and v0 (1e-3)          */
	double min_t;        /* |a|/u_a below this: no solution (3)            */
} whisker_tow_opts;
void whisker_tow_defaults(whisker_tow_opts *o);

typedef struct {
	size_t n_rows, n_runs, n_speeds, n_repeated; /* repeated: speeds with >= 2 runs */
	int weighted;            /* 1: repeatability weights were used         */
	double a, u_a;           /* V s^2/m^2                                  */
	double v0, u_v0, cov_a_v0;
	double s, r2, chi2;      /* residual SD (V, of a run), R^2, weighted SSR */
	double dof, k95;         /* runs - 2 and its 95 % t factor             */
	/* effective degrees of freedom and 95 % factors of a and v0: dof and
	 * k95 unweighted; weighted, the covariance comes from each speed's own
	 * scatter (sandwich) with Welch-Satterthwaite degrees of freedom */
	double dof_a, k95_a, dof_v0, k95_v0;
	double U_lo, U_hi;       /* speeds covered, m/s                        */
	double repeat_sd;        /* pooled within-speed SD of v, V (NAN)       */
	double repeat_s0, repeat_k; /* repeatability model s^2 = s0^2 + k^2 U^4 (V, V s2/m2) */
	double max_resid;        /* largest |residual| of a run, V             */
	double lof_p;            /* lack-of-fit F test against the repeats' pure
	                          * error: p value (NAN without repeats); W10
	                          * below 1e-3                                 */
	whisker_warnings warn;   /* W10: R^2 < 0.99, lack of fit             */
} whisker_tow_fit;

/* U (m/s), v (V), run ids (NULL: each row is one run; rows sharing an id
 * are averaged into one run).  resid (n, may be NULL): each row's residual
 * v - v0 - a U|U|.  WHISKER_ENOSOLUTION with the reason: a single speed,
 * speeds too close (ill-conditioned), no degrees of freedom left, a not
 * significant. */
whisker_status whisker_fit_tow(const double *U, const double *v,
                               const long *run, size_t n,
                               const whisker_tow_opts *o, whisker_tow_fit *r,
                               double *resid, whisker_error *err);

/* The effective drag coefficient of eq 2 from a fitted a: the design
 * (with its calibration C, follicle length, geometry, K) predicts a for
 * cd = 1 (whisker_predict: projected area and centre of pressure of the
 * geometry), so cd_eff = a/a_pred(cd = 1) = 4 K a/(C l L rho A) for a
 * uniform shaft; ratio = cd_eff/cd of the design (the eq 2 prediction);
 * u_cd_eff from u_a and u_C (u_C NAN or 0: C exact). */
typedef struct {
	double cd_eff, u_cd_eff, ratio, a_pred; /* a_pred: eq 2 with the design's cd */
	double K, A, z_cp;       /* the design's stiffness, area, centre of pressure */
} whisker_cd_eff;
whisker_status whisker_tow_cd_eff(const whisker_design *dsg, double a,
                                  double u_a, double C, double u_C,
                                  whisker_cd_eff *r, whisker_error *err);

/* --- raw tow record t, U, v -> steady runs ------------------------------ */

/* The rule: sample i is steady when the least-squares slope of U over the
 * samples within +-window/2 of t_i is at most accel_max; a run is a
 * maximal stretch of steady samples lasting at least min_duration; its
 * first and last trim fraction are dropped (settling of the sensor and the
 * wake) and the rest averaged. */
typedef struct {
	double window;       /* s (0.5)                      */
	double accel_max;    /* m/s^2 (0.02)                 */
	double min_duration; /* s (2)                        */
	double trim;         /* fraction at each end (0.2)   */
} whisker_split_opts;
void whisker_split_defaults(whisker_split_opts *o);

typedef struct {
	size_t i0, i1;           /* averaged samples [i0, i1)           */
	double t0, t1;           /* their first and last time, s        */
	double U, v, sd_U, sd_v; /* means and sample SDs                */
} whisker_tow_run;

/* t strictly increasing.  *runs is malloc'ed (free()); *nruns may be 0
 * only with WHISKER_ENOSOLUTION ("no steady run").  noise (may be NULL):
 * pooled within-run SD of v, the reading noise of one sample. */
whisker_status whisker_tow_split(const double *t, const double *U,
                                 const double *v, size_t n,
                                 const whisker_split_opts *o,
                                 whisker_tow_run **runs, size_t *nruns,
                                 double *noise, whisker_error *err);

/* A raw record fitted: split into steady runs (whisker_tow_split), then
 * whisker_fit_tow on the runs.  *runs (malloc'ed, may be NULL) keeps the
 * runs and resid (nruns values, malloc'ed, may be NULL) their residuals;
 * noise: the pooled within-run SD.  An error about a run has err->line 0. */
whisker_status whisker_fit_tow_raw(const double *t, const double *U,
                                   const double *v, size_t n,
                                   const whisker_split_opts *so,
                                   const whisker_tow_opts *to,
                                   whisker_tow_fit *r, whisker_tow_run **runs,
                                   size_t *nruns, double **resid,
                                   double *noise, whisker_error *err);

/* --- inverse: voltage -> theta, U, u_U ----------------------------------- */

typedef struct {
	double a, v0, var_a, var_v0, cov_a_v0; /* the tow fit                 */
	double Cl;           /* C l, V/rad (NAN: theta not computed)           */
	double noise;        /* reading noise SD of one value, V (0: none)     */
	double m;            /* readings averaged into one value (1)           */
	double U_min;        /* threshold speed, m/s (NAN: no flag)            */
} whisker_inverse;

/* theta = (v - v0)/(C l); U = sign(x) sqrt(|x|), x = (v - v0)/a (both
 * flow directions); u_U: the inverse-prediction uncertainty (chemCal
 * style: u_x^2 = (noise^2/m + var_v0 + x^2 var_a + 2 x cov)/a^2) mapped
 * through g = sign sqrt so that U +- 2 u_U covers g(x +- 2 u_x): u_U =
 * max(g(x + 2u_x) - U, U - g(x - 2u_x))/2, the first-order u_x/(2|U|)
 * when |U| >> u_U, finite at U = 0.
 * Returns 1 when |U| < U_min (below threshold), else 0. */
int whisker_calib_invert(const whisker_inverse *c, double v, double *theta,
                         double *U, double *u_U);

/* --- Butterworth low-pass ---------------------------------------------- */

/* Order 1..WHISKER_LP_MAXORDER, designed by the bilinear transform with a
 * pre-warped cut-off (|H| = 1/sqrt 2 at fc exactly), second-order sections
 * in double precision (transposed direct form II), unit DC gain. */
#define WHISKER_LP_MAXORDER 16
typedef struct {
	int order, nsec;
	double fc, fs;
	double b[WHISKER_LP_MAXORDER / 2 + 1][3], a[WHISKER_LP_MAXORDER / 2 + 1][3];
	double z[WHISKER_LP_MAXORDER / 2 + 1][2];
	int primed;
} whisker_lowpass;

/* WHISKER_EUSAGE: order out of range, fs not positive, fc not in
 * (0, fs/2). */
whisker_status whisker_lowpass_design(whisker_lowpass *lp, int order,
                                      double fc, double fs, whisker_error *err);
/* Rate of a uniformly sampled record, (n - 1)/(t[n-1] - t[0]) Hz; a step
 * that differs from 1/fs by more than tol (relative; 0.01 when <= 0) is
 * WHISKER_EDATA naming its sample (err->line).  n >= 2. */
whisker_status whisker_sample_rate(const double *t, size_t n, double tol,
                                   double *fs, whisker_error *err);
/* Causal filtering of a stream, one sample at a time; the first sample
 * sets the state to steady state at that value (no start-up step). */
double whisker_lowpass_step(whisker_lowpass *lp, double x);
void whisker_lowpass_reset(whisker_lowpass *lp);
/* A causal low-pass on a timed stream: the rate is fs when given (> 0),
 * else that of the first step, and every later step must then match it
 * within 1 % (WHISKER_EDATA otherwise); the first sample passes unchanged
 * (the filter starts in steady state there). */
typedef struct {
	whisker_lowpass lp;
	int order, fixed;
	double fc, fs, tp, xp;
	size_t n;
} whisker_lowpass_stream;
whisker_status whisker_lowpass_stream_init(whisker_lowpass_stream *s, int order,
                                           double fc, double fs,
                                           whisker_error *err);
whisker_status whisker_lowpass_feed(whisker_lowpass_stream *s, double t,
                                    double x, double *y, whisker_error *err);
/* Zero-phase (forward-backward) filtering of a whole record: |H|^2, no
 * lag; the ends are padded by odd reflection and start in steady state.
 * x and y may be the same array.  WHISKER_ENOMEM. */
whisker_status whisker_lowpass_filtfilt(const whisker_lowpass *lp,
                                        const double *x, double *y, size_t n,
                                        whisker_error *err);
/* A whole timed record low-passed with zero phase: the rate fs, or (fs
 * NAN or <= 0) whisker_sample_rate of t (t NULL: WHISKER_EDATA), then
 * whisker_lowpass_design and whisker_lowpass_filtfilt. */
whisker_status whisker_lowpass_record(int order, double fc, double fs,
                                      const double *t, const double *x,
                                      double *y, size_t n, whisker_error *err);
/* Magnitude and phase (rad) of one causal pass at frequency f, Hz. */
void whisker_lowpass_response(const whisker_lowpass *lp, double f,
                              double *mag, double *phase);

/* --- the calibration record ---------------------------------------------- */

/* Every fitted value with its u_ column and the settings it came from
 * (NAN: not fitted), written and read through one column table. */
typedef struct {
	/* bench */
	double C, u_C, v0_bench, u_v0_bench, follicle_length;
	double r2_bench, s_bench, linearity, hysteresis, repeatability;
	double angle_min, angle_max, n_bench, sweeps;
	/* tow */
	double a, u_a, v0, u_v0, cov_a_v0, r2_tow, s_tow, dof_tow, dof_a, dof_v0;
	double runs, speeds, speed_lo, speed_hi, weighted, repeat_sd, noise;
	double cd_eff, u_cd_eff, cd_ratio, a_pred;
	/* settings */
	double window, accel_max, min_duration, trim;
	whisker_warnings warn;   /* of the fits (column "warnings")        */
} whisker_calibration;

void whisker_calibration_init(whisker_calibration *c); /* all NAN, no warnings */
void whisker_calibration_from_bench(whisker_calibration *c,
                                    const whisker_bench_fit *b, double ell);
void whisker_calibration_from_tow(whisker_calibration *c,
                                  const whisker_tow_fit *t);

/* The bench part of src (C, follicle_length, ...) into dst. */
void whisker_calibration_copy_bench(whisker_calibration *dst,
                                    const whisker_calibration *src);
/* The steady-run rule and the reading noise of a raw record. */
void whisker_calibration_from_split(whisker_calibration *c,
                                    const whisker_split_opts *o, double noise);
/* cd_eff, its uncertainty, ratio and a_pred. */
void whisker_calibration_from_cd(whisker_calibration *c, const whisker_cd_eff *cd);

/* The record's columns (numbers, then "warnings"); the bench table is its
 * bench part and "warnings" (what whisker-calib bench writes). */
const whisker_column *whisker_calib_columns(size_t *n);
const whisker_column *whisker_calib_bench_columns(size_t *n);
/* A numeric column of the record by name (case-insensitive); -1: none. */
long whisker_calib_column_lookup(const char *name);

/* Read the first row of a calibration file (CSV/TSV with a header, or one
 * JSON object per line as the writers make; NULL or "-": standard input).
 * Known columns are converted from their header units; others ignored;
 * empty or null cells are NAN.  WHISKER_EDATA when neither a nor C is
 * present. */
whisker_status whisker_calibration_read(const char *path,
                                        whisker_calibration *c,
                                        whisker_error *err);
/* The reading noise SD of one value for u_U: noise when given (finite,
 * >= 0), else the record's noise (a raw tow record's pooled within-run
 * SD), else s_tow (the tow readings' scatter about the fit), else 0. */
double whisker_calibration_noise(const whisker_calibration *c, double noise);
/* The inverse of a calibration: needs a, v0 (and C, follicle_length for
 * theta); noise: SD of one reading (NAN: whisker_calibration_noise). */
whisker_status whisker_calibration_inverse(const whisker_calibration *c,
                                           double noise, double U_min,
                                           whisker_inverse *inv,
                                           whisker_error *err);

/* Where an applied reading v (and the U read from it) lies against the
 * calibration (whisker(7), W05): WHISKER_CALIB_BELOW_V0 when every tow
 * speed has one sign and v lies on the other side of v0 by more than
 * WHISKER_CALIB_K_NOISE standard deviations (reading noise and u_v0);
 * WHISKER_CALIB_BEYOND when |U| passes the largest tow speed by more than
 * WHISKER_CALIB_MARGIN of it; WHISKER_CALIB_INSIDE otherwise (and when
 * the calibration has no speed range). */
#define WHISKER_CALIB_K_NOISE 3.0
#define WHISKER_CALIB_MARGIN 0.5
enum { WHISKER_CALIB_INSIDE = 0, WHISKER_CALIB_BEYOND = 1, WHISKER_CALIB_BELOW_V0 = 2 };
int whisker_calib_outside(const whisker_calibration *c, const whisker_inverse *inv,
                          double v, double U);

/* --- datasheet figures ------------------------------------------------- */

typedef struct {
	double dv;           /* resolution, V (NAN: from noise)                */
	double noise;        /* noise SD of a still-water record, V (NAN)      */
	double k_noise;      /* dv = k_noise noise when dv is not given (2)    */
	double theta_max;    /* max-angle, rad (NAN: no angle limit)           */
	double v_sat;        /* saturation voltage, V (NAN: none)              */
	double u_noise;      /* standard uncertainty of noise, V (NAN: not
	                      * known; whisker_noise_sd_u for a record)      */
} whisker_report_opts;
void whisker_report_defaults(whisker_report_opts *o);

enum { WHISKER_UMAX_NONE = 0, WHISKER_UMAX_ANGLE = 1, WHISKER_UMAX_VOLTAGE = 2 };

typedef struct {
	double dv;               /* resolution used, V                        */
	double noise;            /* reading noise used for u_U, V             */
	double umin, u_umin;     /* threshold speed sqrt(dv/|a|), m/s; u from
	                          * u_a and, when dv = k_noise noise, u_noise */
	double umax;             /* saturation speed, m/s (NAN: no limit)     */
	int umax_by;             /* WHISKER_UMAX_*                            */
	double range, span;      /* umax/umin, umax - umin                    */
	double range_check;      /* sqrt(C l theta_max/dv) (eq 21) when theta_max sets umax */
	whisker_inverse inv;     /* the inverse behind u_U                    */
	double u_a;
	/* the bench fit's, from the record (NAN without a bench part):
	 * % of the full-scale output (ANSI/ISA-S37.1) */
	double linearity, hysteresis, repeatability;
	double u_noise;          /* u of noise (o->u_noise; NAN: not known)  */
} whisker_report;

/* The figures at one speed U. */
typedef struct {
	double speed;            /* m/s                                      */
	double S, u_S;           /* sensitivity dv/dU = 2 a |U|, V s/m        */
	double dU;               /* resolution dv/(2 |a| |U|), m/s            */
	double u_U;              /* inverse-prediction uncertainty of U, m/s  */
	double theta, v;         /* deflection and voltage at U               */
} whisker_report_speed;

/* WHISKER_EUSAGE: no tow coefficient a, no resolution and no noise.  The
 * reading noise for u_U: whisker_calibration_noise(c, o->noise), else
 * dv/k_noise. */
whisker_status whisker_calib_report(const whisker_calibration *c,
                                    const whisker_report_opts *o,
                                    whisker_report *r, whisker_error *err);
void whisker_calib_report_at(const whisker_report *r, double U,
                             whisker_report_speed *out);
const whisker_column *whisker_report_columns(size_t *n);
const whisker_column *whisker_report_speed_columns(size_t *n);

/* One sample of a calibrated stream (whisker-calib apply). */
typedef struct {
	double t, v, v_filtered, theta, U, u_U;
	int below;               /* |U| < U_min                               */
	int has_flag;            /* a threshold is known                      */
	int has_filter;          /* v_filtered holds the low-pass output      */
} whisker_apply_row;
const whisker_column *whisker_apply_columns(size_t *n);

/* Noise of a still-water record: mean and SD about it (n >= 2). */
whisker_status whisker_noise_sd(const double *v, size_t n, double *mean,
                                double *sd, whisker_error *err);

/* ------------------------------------------------------------------ */
/* Simulation (whisker-sim): the forced oscillator of eq 1, CVODE      */
/* ------------------------------------------------------------------ */

/*
 * J theta'' + B theta' + K theta = M(t), v = C l theta (whisker(7)
 * "Simulation"), integrated with SUNDIALS CVODE (Adams or BDF) or by the
 * exact discretisation of the linear 2x2 system (matrix exponential,
 * exact for piecewise-polynomial and sinusoidal forcing).  Output is
 * streamed sample by sample to a caller's sink: memory stays flat.
 * Records (force, moment or flow) are the caller's arrays, linear between
 * samples (non-uniform times allowed); the integrator stops at every
 * sample and re-initialises at every discontinuity (pulse edges), so
 * nothing between samples is stepped over.
 */

/* The simulated sensor: everything the right-hand side needs. */
typedef struct {
	double K, B, J;      /* N m/rad, N m s/rad, kg m^2 (eq 1)              */
	double C, ell;       /* v = C ell theta: V/m, m                        */
	double A, z_cp;      /* projected area m^2, centre of pressure m:
	                        M = z_cp F, drag M = 0.5 rho cd U|U| A z_cp    */
	double rho, cd, St;  /* fluid density, drag coefficient, Strouhal      */
	double d, d_tip;     /* root and tip diameter, m (d_tip NAN: uniform)  */
	double L, L_wet;     /* shaft and wetted length, m (strip theory)      */
	double theta_max;    /* follicle-wall contact angle, rad               */
} whisker_sim_model;

/* K, B, J from whisker_lumped() and A, z_cp from whisker_predict() of
 * dsg: the same sensor as whisker-design describes.  K, B, J may then be
 * overwritten (e.g. from a fit row). */
whisker_status whisker_sim_model_design(const whisker_design *dsg,
                                        whisker_sim_model *m,
                                        whisker_error *err);

typedef enum {
	WHISKER_FORCE_NONE = 0,  /* free response from theta0, omega0          */
	WHISKER_FORCE_STEP,      /* F = F0 for t >= start                       */
	WHISKER_FORCE_IMPULSE,   /* angular impulse P (N m s): omega += P/J at t0 */
	WHISKER_FORCE_PULSE,     /* F = F0 on [start, start + width)            */
	WHISKER_FORCE_SINE,      /* F = F0 sin(2 pi f0 (t - t0))                */
	WHISKER_FORCE_CHIRP,     /* F = F0 sin(phase), f0 -> f1 over the run    */
	WHISKER_FORCE_FORCE_REC, /* recorded F(t), N: M = z_cp F                */
	WHISKER_FORCE_MOMENT_REC,/* recorded M(t), N m                          */
	WHISKER_FORCE_FLOW_REC   /* recorded U(t), m/s: drag at z_cp            */
} whisker_force_kind;

typedef struct {
	whisker_force_kind kind;
	double F0;           /* N: step, pulse, sine, chirp amplitude          */
	double P;            /* impulse, N m s                                 */
	double start, width; /* step and pulse start (NAN: t0) and width, s    */
	double f0, f1;       /* sine frequency; chirp start and stop, Hz       */
	int chirp_log;       /* chirp: logarithmic sweep (else linear)         */
	const double *t, *x; /* record times (strictly increasing) and values  */
	size_t n;            /* record samples (>= 2)                          */
} whisker_forcing;

void whisker_forcing_init(whisker_forcing *f, whisker_force_kind kind);

typedef enum {
	WHISKER_SIM_ADAMS = 0, /* CVODE Adams-Moulton (fixed point or Newton) */
	WHISKER_SIM_BDF,       /* CVODE BDF, dense Newton                     */
	WHISKER_SIM_EXACT      /* matrix exponential of the linear system     */
} whisker_sim_method;

/* Default tolerances: 100 periods of impulse, step, pulse and sine from
 * rest (three presets, water and air) stay within 1e-8 of the closed
 * form relative to the largest |theta| (6e-9 measured, tests/unit). */
#define WHISKER_SIM_RTOL 1e-11
#define WHISKER_SIM_MAX_STEPS 500000L

typedef struct {
	whisker_sim_method method;
	int fixed_point;     /* Adams: fixed-point iteration instead of Newton
	                        with a dense solver (Newton, the default, is
	                        faster at equal error: see make bench)        */
	double rtol;         /* relative tolerance (WHISKER_SIM_RTOL)          */
	double atol;         /* absolute tolerance on theta, rad (NAN: 0.1 rtol
	                        times the response scale: the largest of
	                        |theta0|, |omega0|/omega_n and the static
	                        deflection of the forcing; on omega: atol
	                        times omega_n)                                 */
	double t0;           /* start time, s (NAN: 0, or a record's first)    */
	double duration;     /* s (NAN: a record's span from t0, else 10
	                        settling times of eq 8, 80 J/B)                */
	double theta0, omega0; /* initial state, rad and rad/s                 */
	double rate;         /* output rate, Hz (NAN: a record's own times, else
	                        20 samples per period of fd, or of fn)          */
	int every_step;      /* a sample at each CVODE step instead of a rate   */
	double max_step;     /* s (NAN: 1/(20 max(fn, forcing f)), SIMULATION;
	                        0: unlimited)                                  */
	long max_steps;      /* steps allowed between two outputs             */
	/* optional physics, off by default (whisker(7) "Simulation") */
	int rel_drag;        /* strip-theory drag of the relative velocity
	                        U - z omega (replaces the rigid drag)           */
	int contact;         /* follicle-wall contact at |theta| = theta_max    */
	double contact_stiffness; /* N m/rad (NAN: 1e6 K)                      */
	double contact_damping;   /* damping ratio of the contact (NAN: 1)     */
	double lift;         /* vortex-shedding lift coefficient C_L (0: off)  */
} whisker_sim_opts;

void whisker_sim_defaults(whisker_sim_opts *o);

/* One output sample.  U is NAN without a flow record; contact is 0 or 1. */
typedef struct {
	double t, F, M, theta, omega, v, U;
	int contact;
} whisker_sim_sample;

/* Called per sample; a status other than WHISKER_OK stops the run and is
 * returned as is (the sink fills err itself). */
typedef whisker_status (*whisker_sim_sink)(void *ctx,
                                           const whisker_sim_sample *s,
                                           whisker_error *err);

typedef struct {
	long steps, rhs_evals, jac_evals, err_test_fails, conv_fails;
	long nonlin_iters, reinits, roots, stops;
	size_t samples;
	double t_reached;    /* time integrated to (the failure time)          */
	double h_last;       /* last step size, s                              */
	double rtol, atol;   /* tolerances used (atol on theta)                */
	double t0, t_end;    /* the run's span                                 */
} whisker_sim_stats;

/* Integrate; every sample goes to sink (may be NULL).  Statuses:
 * WHISKER_EUSAGE (bad model, forcing or options, exact method with
 * chirp or nonlinear physics), WHISKER_EDATA (record not increasing, NaN),
 * WHISKER_ENOSOLUTION (CVODE failed: err names CVODE's flag and the time
 * reached, stats->t_reached holds it), WHISKER_ENOMEM, or the sink's. */
whisker_status whisker_simulate(const whisker_sim_model *m,
                                const whisker_forcing *f,
                                const whisker_sim_opts *o,
                                whisker_sim_sink sink, void *ctx,
                                whisker_sim_stats *stats,
                                whisker_error *err);

/* The run whisker_simulate would do, checked but not integrated: *rows
 * output samples (0: every step, not known ahead), stats->t0, t_end,
 * rtol and atol as they would be used. */
whisker_status whisker_sim_plan(const whisker_sim_model *m,
                                const whisker_forcing *f,
                                const whisker_sim_opts *o, size_t *rows,
                                whisker_sim_stats *stats, whisker_error *err);

/* Closed form of the linear model at time t (none, impulse, step, pulse,
 * sine from rest plus the free response of theta0, omega0 at t0; any
 * damping ratio).  WHISKER_EUSAGE for forcings without one. */
int whisker_sim_has_closed_form(const whisker_forcing *f);
whisker_status whisker_sim_closed_form(const whisker_sim_model *m,
                                       const whisker_forcing *f, double t0,
                                       double theta0, double omega0, double t,
                                       double *theta, double *omega,
                                       whisker_error *err);

/* Steady-state response to F = F0 sin(2 pi f t). */
typedef struct {
	double f;            /* Hz                                            */
	double theta_amp;    /* rad                                           */
	double v_amp;        /* V                                             */
	double lag;          /* phase lag of theta behind F, rad, [0, pi)      */
	double gain;         /* theta_amp / (z_cp F0), rad/(N m)               */
	double gain_dc;      /* gain over the DC gain 1/K                      */
	int simulated;       /* 1: from a simulated steady state               */
} whisker_freq_point;

/* Linear model (no optional physics in o, or o NULL): eq 3 corrected via
 * whisker_response().  Otherwise simulated from rest until the transient
 * has decayed below o->rtol, then the fundamental is measured by a
 * Fourier projection over whole periods. */
whisker_status whisker_sim_steady(const whisker_sim_model *m,
                                  const whisker_sim_opts *o, double F0,
                                  double f, whisker_freq_point *pt,
                                  whisker_error *err);
/* The amplitude peak in [f_lo, f_hi]: linear, f_r of eq 4 (the band edge
 * when f_r is outside or absent); nonlinear, golden-section search on the
 * simulated amplitude in log f.  pt->gain over the DC gain in *peak_gain. */
whisker_status whisker_sim_peak(const whisker_sim_model *m,
                                const whisker_sim_opts *o, double F0,
                                double f_lo, double f_hi,
                                whisker_freq_point *pt, double *peak_gain,
                                whisker_error *err);
/* 1 when any optional physics is on (the closed forms do not apply). */
int whisker_sim_nonlinear(const whisker_sim_opts *o);

/* Output columns of a sample (t, F, M, theta, omega, v, U, contact: U and
 * contact last, for a flow record and with contact only) and of a
 * frequency-response point. */
const whisker_column *whisker_sim_columns(size_t *n);
const whisker_column *whisker_freq_columns(size_t *n);

/* ------------------------------------------------------------------ */
/* Rows already streamed                                               */
/* ------------------------------------------------------------------ */

/* Rows a writer has handed to an output that a failed run cannot take
 * back (standard output, a device, a FIFO): only whole rows ever go out.
 * 0 for a temporary file (-o FILE: discarded whole) and a memory writer.
 * target (may be NULL) receives the output's name ("standard output" or
 * the path). */
size_t whisker_writer_rows_out(const whisker_writer *w, const char **target);

/* For a file made by another program (a plot drawn by gnuplot): the
 * temporary file that replaces path as whisker_writer_open's does:
 * symbolic links followed, *target the final target, *tmp beside it
 * (created and registered, a long name cut) with the mode and, where
 * permitted, the owner and group of the file it replaces (a new file's
 * mode otherwise).  0: rename it with whisker_temp_commit(*tmp, *target)
 * (free both); 1: path exists and is no regular file (a device, a FIFO,
 * /proc/self/fd/N): write it in place, *tmp and *target NULL; -1 and
 * errno: cannot (a directory, a file the user may not write). */
int whisker_temp_replacing(const char *path, char **tmp, char **target);

/* ------------------------------------------------------------------ */
/* Plausible values and angle checks (whisker(7), WARNINGS: W04, W16)  */
/* ------------------------------------------------------------------ */

/* The plausible range of vocabulary parameter id for a whisker flow
 * sensor, SI: *lo..*hi (a value of 0 is always plausible where the
 * domain allows it).  0 when the parameter has a range; -1 when it has
 * none (boundary-constant: W07 checks n). */
int whisker_param_range(size_t id, double *lo, double *hi);
/* W16 for every parameter of d given by the user (source
 * WHISKER_SRC_USER or later: options, batch rows, sweeps) whose value
 * lies outside its range, with the unit slip that would put it inside:
 * "length 150 m: outside 1 mm..2 m; did you mean 150mm?".  Call it on
 * the input design (before a solve: a solved value is no slip). */
void whisker_warn_plausible(const whisker_design *d, whisker_warnings *w);
/* W04 for an angle: |theta| above theta_max (severe: saturation) or
 * above the tested linear range 0.27 rad.  name and context make the
 * text: "theta_ac = 413 rad (F0 = 1 N at 2 Hz) exceeds max-angle ...". */
void whisker_warn_angle(whisker_warnings *w, const char *name, double theta,
                        const char *context, double theta_max);
/* W05 of a stream applied through calibration c with offset v0
 * (whisker(7), W05), from the counts of whisker_calib_outside over n_all
 * readings: n_below below v0 (U_below the U farthest out), n_beyond past
 * the tow range (U_beyond); severe when |U| leaves 1 +
 * WHISKER_CALIB_MARGIN times the tow range.  Nothing when both are 0. */
void whisker_warn_calib_outside(whisker_warnings *w, const whisker_calibration *c,
                                double v0, unsigned long long n_all,
                                unsigned long long n_below, double U_below,
                                unsigned long long n_beyond, double U_beyond);
/* W16 (severe) on a fitted or applied result outside the plausible range
 * of its kind for a whisker sensor, naming the likely unit slip of the
 * input column: "fd 0.065 Hz is implausible for a whisker sensor
 * (plausible 500 mHz..5 kHz): is the time column in ms? write t[ms]". */
enum {
	WHISKER_FITTED_FD, WHISKER_FITTED_FN, WHISKER_FITTED_K,
	WHISKER_FITTED_K1, WHISKER_FITTED_CD, WHISKER_FITTED_C
};
void whisker_warn_fitted(whisker_warnings *w, int what, double value);
/* The plausible range of a program option with a physical unit that is
 * not a design parameter ("arm", "window", "noise", "step", ...), SI: 0
 * and *lo..*hi, or -1 for an option without one. */
int whisker_option_range(const char *name, double *lo, double *hi);
/* W16 for such an option's value outside its range, with the unit slip:
 * "--arm 17 m: outside 1 mm..2 m; did you mean 17mm?" (nothing for a
 * name without a range, or a value of 0). */
void whisker_warn_option(whisker_warnings *w, const char *name, double v);
/* Merge the codes (and texts, where dst has none for a code) of src. */
void whisker_warnings_merge(whisker_warnings *dst, const whisker_warnings *src);

/* ------------------------------------------------------------------ */
/* Uncertainty inputs without propagation                              */
/* ------------------------------------------------------------------ */

/* The checks whisker_gum and whisker_monte_carlo make of u before they
 * propagate (finite, >= 0, given only for parameters with a value), for a
 * caller that was asked for no uncertainty output and skips them. */
whisker_status whisker_uncertainty_check(const whisker_design *dsg, const double *u,
                                         whisker_error *err);
/* Relative uncertainties made absolute on a design: for each id with a
 * finite rel[id] (a fraction: 0.1 for "10%"), u[id] = rel[id] |x_id| with
 * x_id dsg's value wherever it came from (preset, option, row); other u
 * stay.  rel may be NULL.  WHISKER_EUSAGE on "u-NAME" when rel is
 * negative or the parameter has no value. */
whisker_status whisker_uncertainty_relative(const whisker_design *dsg, const double *rel,
                                            double *u, whisker_error *err);


/* ------------------------------------------------------------------ */
/* Checking only what changes (sweeps: each row changes a few values)   */

/* The mask of the parameters whose at_most bound involves one of ids
 * (bit id: 1 << id; ids themselves included). */
uint64_t whisker_design_bounds_of(uint64_t ids);

/* The part of whisker_design_check for the domains of the ids in dom
 * and the at_most bounds of the ids in rel (bit masks), in id order,
 * with its messages.  When a design passes the part for ~ids and
 * ~whisker_design_bounds_of(ids), changing only the ids and checking
 * the part for ids and whisker_design_bounds_of(ids) is the whole
 * check, with the same first failure. */
whisker_status whisker_design_check_some(const whisker_design *dsg, uint64_t dom,
                                         uint64_t rel, whisker_error *err);

/* 1 when a given value (source WHISKER_SRC_USER or later) among ids
 * (bit id) is outside its plausible range (W16 of
 * whisker_warn_plausible). */
int whisker_plausible_some(const whisker_design *d, uint64_t ids);
/* W16 as whisker_warn_plausible sets it, for the values among ids only,
 * without its text: for codes-only warnings (w->notext). */
void whisker_warn_plausible_codes(const whisker_design *d, uint64_t ids, whisker_warnings *w);

/* whisker_predict_codes for a design that has passed
 * whisker_design_check (or its parts, as above): not checked again. */
whisker_status whisker_predict_codes_checked(const whisker_design *dsg,
                                             whisker_prediction *p, whisker_error *err);

/* ------------------------------------------------------------------ */
/* Record time-axis plausibility                                       */
/* ------------------------------------------------------------------ */

/* W16 when a forcing or flow record's mean sample step exceeds
 * WHISKER_REC_STEP_PERIODS natural periods (1/fn), or its span
 * WHISKER_REC_SPAN_PERIODS: a time column in ms read as seconds.
 * unit_given: the header named the time unit (t[s]); 0: the text
 * suggests t[ms]. */
#define WHISKER_REC_STEP_PERIODS 10.0
#define WHISKER_REC_SPAN_PERIODS 1e6
void whisker_warn_record_time(whisker_warnings *w, const double *t, size_t n,
                              double fn, int unit_given);

/* ------------------------------------------------------------------ */
/* Uncertainty of a noise estimate                                     */
/* ------------------------------------------------------------------ */

/* The standard uncertainty of an SD sd estimated from n samples of
 * normal noise (whisker_noise_sd): sd/sqrt(2 (n - 1)); NAN for n < 2. */
double whisker_noise_sd_u(double sd, size_t n);

/* ------------------------------------------------------------------ */
/* Voltage column plausibility                                         */
/* ------------------------------------------------------------------ */

/* W16 (severe) when a log's voltage column (v, n samples, SI) reaches
 * beyond WHISKER_V_PLAUSIBLE_MAX: no flex-sensor bridge gives that, a
 * log in mV read as volts does.  name: the column's header name;
 * unit_given: the header named the unit (v[V]); 0: the text suggests
 * v[mV]. */
#define WHISKER_V_PLAUSIBLE_MAX 50.0
void whisker_warn_log_voltage(whisker_warnings *w, const char *name, const double *v,
                              size_t n, int unit_given);

/* The angles of a log (theta, n samples, rad): W16 (severe) beyond
 * WHISKER_ANGLE_PLAUSIBLE_MAX, no whisker in a membrane turns that far
 * and a log in degrees or mrad read as radians does (the unit to write
 * named when unit_given is 0); else W04 (whisker_warn_angle) where they
 * reach beyond theta_max or the tested linear range.  name: the column's
 * header name; context: where (may be NULL). */
#define WHISKER_ANGLE_PLAUSIBLE_MAX 1.5707963267948966
void whisker_warn_log_angle(whisker_warnings *w, const char *name, const double *theta,
                            size_t n, int unit_given, const char *context, double theta_max);

#ifdef __cplusplus
}
#endif
#endif /* WHISKER_H */
