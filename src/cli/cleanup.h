/* cleanup.h - a program killed by SIGHUP, SIGINT, SIGPIPE or SIGTERM
 * removes its temporary files (the -o output being written, a plot being
 * drawn: see whisker_temp_create in whisker.h) and then dies by the same
 * signal, so that a shell sees 128 + the signal's number.  Not installed;
 * programs only. */
#ifndef WHISKER_CLI_CLEANUP_H
#define WHISKER_CLI_CLEANUP_H

/* Install the handlers (once; later calls do nothing).  A signal that was
 * ignored when the program started (nohup, a background job) stays
 * ignored.  Call it before any worker thread starts, or start the workers
 * with the four signals blocked. */
void cli_cleanup_init(void);

#endif
