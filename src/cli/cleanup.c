/* cleanup.c - fatal signals remove the temporary files, then end the
 * program by the same signal (whisker-design(1), FILES). */
#include "cleanup.h"

#include <errno.h>
#include <signal.h>
#include <string.h>

#include "whisker.h"

static const int fatal[] = { SIGHUP, SIGINT, SIGPIPE, SIGTERM };
#define NFATAL (sizeof fatal / sizeof fatal[0])

static void on_fatal(int sig)
{
	struct sigaction dfl;
	int e = errno;

	/* async-signal-safe only: unlink, sigaction, raise */
	whisker_temp_cleanup();
	memset(&dfl, 0, sizeof dfl);
	dfl.sa_handler = SIG_DFL;
	sigemptyset(&dfl.sa_mask);
	sigaction(sig, &dfl, NULL);
	/* sig is blocked while this handler runs: the raised one is
	 * delivered, with the default action, as the handler returns */
	raise(sig);
	errno = e;
}

void cli_cleanup_init(void)
{
	static int done;
	struct sigaction sa, old;

	if (done)
		return;
	done = 1;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_fatal;
	sigemptyset(&sa.sa_mask);
	for (size_t i = 0; i < NFATAL; i++)
		sigaddset(&sa.sa_mask, fatal[i]);
	for (size_t i = 0; i < NFATAL; i++) {
		if (sigaction(fatal[i], NULL, &old) != 0 || old.sa_handler == SIG_IGN)
			continue;
		sigaction(fatal[i], &sa, NULL);
	}
}
