/* test_rd_threads.c - ring-down fits in concurrent threads.  The fit's
 * spectrum takes FFTW plans that the library makes on first use and
 * keeps (one per power-of-two length, under a lock): four threads fit
 * records of 8 lengths at once, so that they make those plans
 * concurrently, and every result must equal, bit for bit, the same
 * record fitted alone afterwards. */
#include "whisker.h"
#include "tap.h"
#include "../gen/synth.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#define NREC 8
#define NTHR 4

typedef struct {
	double *t, *y;
	size_t n;
} rec;

static rec R[NREC];

typedef struct {
	int id;
	int status[NREC];
	double sigma[NREC], fd[NREC], u_sigma[NREC];
} job;

static void fit_one(int k, int *status, double *sigma, double *fd, double *u_sigma)
{
	whisker_rd_opts o;
	whisker_rd_fit r;
	whisker_error e;
	whisker_rd_defaults(&o);
	whisker_error_clear(&e);
	*status = (int)whisker_fit_ringdown(R[k].t, R[k].y, R[k].n, &o, &r, &e);
	*sigma = r.sigma;
	*fd = r.fd;
	*u_sigma = r.u_sigma;
}

static void *worker(void *arg)
{
	job *J = arg;
	/* each thread in its own order, so that first uses collide */
	for (int j = 0; j < NREC; j++) {
		int k = (j + 3 * J->id) % NREC;
		fit_one(k, &J->status[k], &J->sigma[k], &J->fd[k], &J->u_sigma[k]);
	}
	return NULL;
}

int main(void)
{
	/* 300 .. 38400 samples: spectra of 1024 .. 65536 points */
	for (int k = 0; k < NREC; k++) {
		synth_ringdown_p p = { 20000, (size_t)300 << k, 0.002, 0.01, 400, 0.05, 0.002,
		                       0.001, 30, 0, 0, 100 + (uint64_t)k };
		if (p.n > 38400)
			p.n = 38400;
		R[k].n = p.n;
		R[k].t = malloc(p.n * sizeof *R[k].t);
		R[k].y = malloc(p.n * sizeof *R[k].y);
		if (!R[k].t || !R[k].y)
			return 1;
		synth_ringdown(&p, R[k].t, R[k].y);
	}
	job J[NTHR];
	pthread_t th[NTHR];
	int started = 0;
	for (int i = 0; i < NTHR; i++) {
		memset(&J[i], 0, sizeof J[i]);
		J[i].id = i;
		started += pthread_create(&th[i], NULL, worker, &J[i]) == 0;
	}
	ok(started == NTHR, "%d threads started", started);
	for (int i = 0; i < started; i++)
		pthread_join(th[i], NULL);
	int same = 0, fitted = 0;
	for (int k = 0; k < NREC; k++) {
		int st;
		double s, f, u;
		fit_one(k, &st, &s, &f, &u);
		fitted += st == 0;
		for (int i = 0; i < started; i++)
			same += J[i].status[k] == st && memcmp(&J[i].sigma[k], &s, sizeof s) == 0 &&
			        memcmp(&J[i].fd[k], &f, sizeof f) == 0 &&
			        memcmp(&J[i].u_sigma[k], &u, sizeof u) == 0;
	}
	ok(fitted == NREC, "all %d records fit alone (%d did)", NREC, fitted);
	ok(same == NREC * started, "the %d concurrent fits equal the lone ones bit for bit (%d did)",
	   NREC * started, same);
	for (int k = 0; k < NREC; k++) {
		free(R[k].t);
		free(R[k].y);
	}
	return tap_done();
}
