/* errors.c - statuses, their exit codes and the error record. */
#include "whisker.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sysexits.h>

const char *whisker_strerror(whisker_status st)
{
	switch (st) {
	case WHISKER_OK: return "success";
	case WHISKER_ENOSOLUTION: return "no solution";
	case WHISKER_EUSAGE: return "usage error";
	case WHISKER_EDATA: return "data error";
	case WHISKER_ENOINPUT: return "cannot open input";
	case WHISKER_ECANTCREAT: return "cannot create output";
	case WHISKER_EIO: return "input/output error";
	case WHISKER_ENOMEM: return "out of memory";
	case WHISKER_EINTERNAL: return "internal error";
	case WHISKER_EUNAVAILABLE: return "service unavailable";
	}
	return "unknown status";
}

int whisker_exit_code(whisker_status st)
{
	switch (st) {
	case WHISKER_OK: return 0;
	case WHISKER_ENOSOLUTION: return 1;
	case WHISKER_EUSAGE: return EX_USAGE;
	case WHISKER_EDATA: return EX_DATAERR;
	case WHISKER_ENOINPUT: return EX_NOINPUT;
	case WHISKER_ECANTCREAT: return EX_CANTCREAT;
	case WHISKER_EIO: return EX_IOERR;
	case WHISKER_ENOMEM: return EX_OSERR;
	case WHISKER_EINTERNAL: return EX_SOFTWARE;
	case WHISKER_EUNAVAILABLE: return EX_UNAVAILABLE;
	}
	return EX_SOFTWARE;
}

void whisker_error_clear(whisker_error *err)
{
	if (err)
		memset(err, 0, sizeof *err);
}

whisker_status whisker_fail(whisker_error *err, whisker_status st,
                            const char *file, long line, const char *column,
                            const char *fmt, ...)
{
	va_list ap;

	if (!err)
		return st;
	whisker_error_clear(err);
	if (file)
		snprintf(err->file, sizeof err->file, "%s", file);
	err->line = line;
	if (column)
		snprintf(err->column, sizeof err->column, "%s", column);
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return st;
}

whisker_status whisker_fail_param(whisker_error *err, whisker_status st,
                                  const char *name, const char *fmt, ...)
{
	va_list ap;

	if (!err)
		return st;
	whisker_error_clear(err);
	snprintf(err->column, sizeof err->column, "%s", name ? name : "");
	err->param = 1;
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return st;
}

void whisker_error_format(const whisker_error *err, char *buf, size_t size)
{
	size_t n = 0;

	if (size == 0)
		return;
	buf[0] = '\0';
#define ADD(...) do { if (n < size) { int k_ = snprintf(buf + n, size - n, __VA_ARGS__); if (k_ > 0) n += (size_t)k_; } } while (0)
	if (err->file[0]) {
		ADD("%s:", err->file);
		if (err->line > 0)
			ADD("%ld:", err->line);
		ADD(" ");
	}
	if (err->column[0] && err->param && !err->file[0]) {
		ADD("%s: ", err->column);   /* "boundary-constant: must be ..." */
	} else if (err->column[0] && err->param) {
		/* the batch spelling of a parameter: - as _ */
		char col[sizeof err->column];
		size_t i;
		for (i = 0; err->column[i] && i + 1 < sizeof col; i++)
			col[i] = err->column[i] == '-' ? '_' : err->column[i];
		col[i] = '\0';
		ADD("column \"%s\": ", col);
	} else if (err->column[0]) {
		ADD("column \"%s\": ", err->column);
	}
	ADD("%s", err->msg[0] ? err->msg : "error");
#undef ADD
}
