/* units_internal.h - test hooks of units.c (not installed). */
#ifndef WHISKER_UNITS_INTERNAL_H
#define WHISKER_UNITS_INTERNAL_H

/* How many times the udunits2 database has been read by this process;
 * lets a test check that a bare number never loads it. */
#if defined(__GNUC__)
__attribute__((visibility("hidden")))
#endif
unsigned long whisker_units_load_count_(void);

#endif
