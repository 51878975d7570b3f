/* fuzz_calib.c - libFuzzer harness: any bytes as a calibration record
 * (CSV, TSV or JSON lines) through whisker_calibration_read, and a record
 * it accepts through the inverse of whisker-calib apply.  A status, never
 * a crash, a hang or a leak; an accepted record has a or C; an inverse it
 * accepts has a finite, non-zero slope and maps its own v0 to U = 0.
 * Build and run: make fuzz (clang, -fsanitize=fuzzer). */
#include "whisker.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char path[] = "/tmp/whisker-fuzz-XXXXXX";
	int fd = mkstemp(path);
	whisker_calibration cal;
	whisker_inverse inv;
	whisker_error err;

	if (fd < 0)
		return 0;
	if (write(fd, data, size) != (ssize_t)size) {
		close(fd);
		unlink(path);
		return 0;
	}
	close(fd);
	if (whisker_calibration_read(path, &cal, &err) == WHISKER_OK) {
		if (isnan(cal.a) && isnan(cal.C))
			abort(); /* documented: neither a nor C is EDATA */
		if (whisker_calibration_inverse(&cal, NAN, NAN, &inv, &err) == WHISKER_OK) {
			double theta, U, uU;
			if (!isfinite(inv.a) || inv.a == 0 || !isfinite(inv.v0))
				abort(); /* an inverse it cannot use */
			whisker_calib_invert(&inv, inv.v0, &theta, &U, &uU);
			if (U != 0)
				abort(); /* v = v0 is no flow */
			whisker_calib_invert(&inv, inv.v0 + 1.0, &theta, &U, &uU);
		}
	}
	unlink(path);
	return 0;
}
