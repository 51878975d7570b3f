/* report_internal.h - warning texts shared by the library's modules
 * (internal; not installed).  One home for each text: report.c. */
#ifndef WHISKER_REPORT_INTERNAL_H
#define WHISKER_REPORT_INTERNAL_H

#include "whisker.h"

/* W03 (model section 7) for a damping ratio: no resonance peak
 * (zeta >= 1/sqrt 2), or settling very long (zeta < 1e-3; ts in s). */
void whisker_warn_w03_nopeak(whisker_warnings *w, double zeta);
void whisker_warn_w03_slow(whisker_warnings *w, double zeta, double ts);

#endif
