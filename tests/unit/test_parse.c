/*
 * test_parse.c - the number reader's exact paths (Clinger, Eisel-Lemire)
 * against glibc's strtod, which is correctly rounded: millions of random
 * decimal strings, bit for bit, overflow refused (errno ERANGE) where
 * strtod says ERANGE.
 *
 * Families: short decimals (1-19 digits, any point, exponents near 0 and
 * across the whole range), long mantissas (20-40 digits: the strtod
 * fallback), random doubles of every binade (subnormals included) printed
 * with 15, 16 and 17 digits and shortest, exact halfway cases (integers
 * just above 2^53 and their halves, quarters, eighths: round half to even),
 * and a table of edges.  WHISKER_TEST_QUICK=1 divides the counts by 20.
 */
#include "whisker.h"
#include "tap.h"

#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint64_t rs = UINT64_C(0x243f6a8885a308d3);

/* splitmix64: fixed seed, reproducible, independent of libwhisker */
static uint64_t rnd(void)
{
	uint64_t z = (rs += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

static uint64_t bits(double x)
{
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	return b;
}

static long n_checked, n_bad;

/* s against strtod: both APIs (the _n one on a field followed by junk). */
static void check(const char *s)
{
	char field[128];
	size_t len = strlen(s);
	double want, v = 0, w = 0;
	int over, r, rn, e1, e2;

	errno = 0;
	want = strtod(s, NULL);
	over = errno == ERANGE && fabs(want) == HUGE_VAL;
	errno = 0;
	r = whisker_parse_double(s, &v);
	e1 = errno;
	memcpy(field, s, len);
	memcpy(field + len, "9,x", 4); /* the _n variant must stop at len */
	errno = 0;
	rn = whisker_parse_double_n(field, len, &w);
	e2 = errno;
	n_checked++;
	if (over ? (r != -1 || rn != -1 || e1 != ERANGE || e2 != ERANGE) :
	    (r != 0 || rn != 0 || bits(v) != bits(want) || bits(w) != bits(want))) {
		if (n_bad++ < 8)
			printf("# \"%s\": got %d %.17g / %d %.17g, strtod %.17g%s\n", s, r, v,
			       rn, w, want, over ? " (overflow)" : "");
	}
}

/* A decimal of nd random digits (first nonzero when lead), the point at
 * pt (nd: none), then e<ex> when has_e. */
static void decimal(char *s, int nd, int pt, int has_e, int ex, int lead)
{
	int k = 0;

	if (rnd() & 1)
		s[k++] = '-';
	else if ((rnd() & 15) == 0)
		s[k++] = '+';
	for (int j = 0; j < nd; j++) {
		if (j == pt)
			s[k++] = '.';
		s[k++] = (char)('0' + (j == 0 && lead ? 1 + rnd() % 9 : rnd() % 10));
	}
	if (has_e)
		k += sprintf(s + k, "%c%d", rnd() & 1 ? 'e' : 'E', ex);
	s[k] = '\0';
}

static void family(const char *what, long n, void (*gen)(char *))
{
	char s[200];
	long b0 = n_bad, c0 = n_checked;

	for (long i = 0; i < n; i++) {
		gen(s);
		check(s);
	}
	ok(n_bad == b0, "%s: %ld strings bit-exact with strtod (%ld differ)", what,
	   n_checked - c0, n_bad - b0);
}

/* 1-19 digits, exponents within +-30: Clinger and short Eisel-Lemire */
static void g_short(char *s)
{
	int nd = 1 + (int)(rnd() % 19);
	decimal(s, nd, (int)(rnd() % (unsigned)(nd + 1)), rnd() & 1,
	        (int)(rnd() % 61) - 30, rnd() & 1);
}

/* 1-19 digits, exponents across the whole range and beyond */
static void g_wide(char *s)
{
	int nd = 1 + (int)(rnd() % 19);
	decimal(s, nd, (int)(rnd() % (unsigned)(nd + 1)), 1,
	        (int)(rnd() % 720) - 365, 1);
}

/* 15-19 digits near the ends: subnormals, the least normal, overflow */
static void g_edge(char *s)
{
	int nd = 15 + (int)(rnd() % 5), e;
	switch (rnd() % 3) {
	case 0: e = -345 + (int)(rnd() % 30); break;  /* subnormal and below */
	case 1: e = -325 + (int)(rnd() % 30); break;  /* around 2.2e-308 */
	default: e = 290 + (int)(rnd() % 30); break;  /* around 1.8e308 */
	}
	decimal(s, nd, 1, 1, e, 1);
}

/* 20-40 digits: beyond 19, strtod decides */
static void g_long(char *s)
{
	int nd = 20 + (int)(rnd() % 21);
	decimal(s, nd, (int)(rnd() % (unsigned)(nd + 1)), rnd() & 1,
	        (int)(rnd() % 700) - 350, rnd() & 1);
}

/* a random double of any binade printed with 15, 16, 17 digits or shortest */
static void g_double(char *s)
{
	uint64_t b;
	double x;
	do {
		b = rnd();
		memcpy(&x, &b, sizeof x);
	} while (!isfinite(x));
	switch (rnd() % 4) {
	case 0: sprintf(s, "%.14e", x); break;
	case 1: sprintf(s, "%.15e", x); break;
	case 2: sprintf(s, "%.16e", x); break;
	default: whisker_format_double(x, 0, s); break;
	}
}

/* a double that is not a float's neighbour: with its 17 digits perturbed in
 * the last place, the nearest double is often the hard one to find */
static void g_near(char *s)
{
	uint64_t b;
	double x;
	char *e;
	do {
		b = rnd();
		memcpy(&x, &b, sizeof x);
	} while (!isfinite(x) || x == 0);
	sprintf(s, "%.16e", x);
	e = strchr(s, 'e');
	if (e) {
		char *d = e - 1;
		int up = rnd() & 1;
		if (up && *d < '9')
			++*d;
		else if (!up && *d > '0')
			--*d;
	}
}

/* exact halfway cases: k > 2^53 with one bit below the last place set,
 * as an integer or divided by 2, 4, 8 (exact decimals of <= 19 digits) */
static void g_half(char *s)
{
	int sh = (int)(rnd() % 10); /* k in [2^53, 2^63): ulp 2^(sh+1) */
	uint64_t k = (UINT64_C(1) << (53 + sh)) | ((rnd() >> 11) << (sh + 1) &
	                                             ((UINT64_C(1) << (53 + sh)) - 1));
	int j = (int)(rnd() % 4);
	k |= UINT64_C(1) << sh; /* exactly halfway between two doubles */
	if (rnd() & 1)
		k += (rnd() & 1) ? 1 : (uint64_t)-1; /* or just off it */
	uint64_t p5 = j == 1 ? 5 : j == 2 ? 25 : 125;
	if (j == 0 || k >= UINT64_C(10000000000000000000) / p5) {
		sprintf(s, "%" PRIu64, k);
		return;
	}
	{
		/* k / 2^j = k 5^j / 10^j */
		uint64_t m = k;
		for (int i = 0; i < j; i++)
			m *= 5;
		sprintf(s, "%" PRIu64 "e-%d", m, j);
	}
}

/* small halfway cases through the decimal point: (2^53 + 1) 5^j e-j etc.,
 * and a halfway integer times 10^q for small q */
static void g_half10(char *s)
{
	uint64_t k = (UINT64_C(1) << 53) + (rnd() % (UINT64_C(1) << 40)) * 2 + 1;
	int q = (int)(rnd() % 4);
	sprintf(s, "%" PRIu64 "e%d", k, q);
}

static void table(void)
{
	static const char *const t[] = {
		"0", "-0", "0.0", "0e-999", "0e999", "1e308", "-1e308", "1.7976931348623157e308",
		"1.7976931348623158e308", "1.7976931348623159e308", "1.8e308", "1e309", "1e400",
		"1e-320", "1e-323", "4.9406564584124654e-324", "5e-324", "3e-324",
		"2.4703282292062328e-324", "2.4703282292062327e-324", "2.4703282292062327208e-324",
		"2e-324", "1e-324", "1e-400", "2.2250738585072011e-308", "2.2250738585072012e-308",
		"2.2250738585072014e-308", "2.225073858507201e-308", "0.1", "0.2", "0.3", "-0.1",
		"1.1", "123.456", "9007199254740992", "9007199254740993", "9007199254740994",
		"9007199254740995", "18014398509481993", "4503599627370496.5", "4503599627370497.5",
		"1e22", "1e23", "1e-22", "1e-23", "8.98846567431158e307", "12345678901234567",
		"1234567890123456789", "12345678901234567890", "0.1234567890123456789",
		"7.2057594037927933e16", "1.00000000000000011102230246251565404236316680908203125",
		"1.00000000000000011102230246251565404236316680908203124",
		"1.00000000000000011102230246251565404236316680908203126",
		"1.0000000000000002220446049250313080847263336181640625", "2.5e-324",
		"6.9294956446009195e15", "3.0540412e5", "0.000000000000000000000000000001",
		"100000000000000000000000", "1e-5", "1E+5", "+7.5", ".5", "5.", "-.5e1",
		"1e0000000000000000000000000001", "1.5e-0", "4.35679e-10", "0.0001220703125",
		"2.2250738585072011e-308", "6.631236846766476e-316", "3.2379086165851934e-319",
		"1.9e308", "8.988465674311579e307", "17976931348623157e292", "1797693134862315708e290",
	};
	long b0 = n_bad;
	for (size_t i = 0; i < sizeof t / sizeof *t; i++)
		check(t[i]);
	ok(n_bad == b0, "%zu edge strings (subnormals, 1e308, 1e-320, 0.1, 17 digits, "
	   "halfway) bit-exact with strtod", sizeof t / sizeof *t);
}

int main(void)
{
	long q = getenv("WHISKER_TEST_QUICK") ? 20 : 1;

	table();
	family("short decimals (1-19 digits, |e| <= 30)", 2000000 / q, g_short);
	family("short mantissas across the range (e -365..354)", 1500000 / q, g_wide);
	family("15-19 digits at the ends (subnormal, least normal, overflow)", 500000 / q, g_edge);
	family("long mantissas (20-40 digits)", 250000 / q, g_long);
	family("random doubles of every binade, 15-17 digits and shortest", 1000000 / q, g_double);
	family("17 digits off by one in the last place", 500000 / q, g_near);
	family("exact halfway cases above 2^53, and halves to eighths", 500000 / q, g_half);
	family("halfway integers times 10^0..10^3", 250000 / q, g_half10);
	ok(n_checked >= 6500000 / q, "%ld strings in all", n_checked);
	return tap_done();
}
