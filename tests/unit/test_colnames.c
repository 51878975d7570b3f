/* test_colnames.c - u_ means only "standard uncertainty of": in every
 * output column table of the library a column whose name starts with u_
 * says so in its help, and a u_X column has its X in the same table (or
 * its help says "uncertainty of X"). */
#include "whisker.h"
#include "tap.h"

#include <stdio.h>
#include <string.h>

static int has_col(const whisker_column *t, size_t n, const char *name)
{
	for (size_t i = 0; i < n; i++)
		if (!strcmp(t[i].name, name))
			return 1;
	return 0;
}

int main(void)
{
	static const struct {
		const char *what;
		const whisker_column *(*table)(size_t *);
	} tabs[] = {
		{ "prediction", whisker_prediction_columns }, { "ring-down", whisker_rd_columns },
		{ "scale", whisker_scale_columns }, { "module", whisker_module_columns },
		{ "calib", whisker_calib_columns }, { "calib bench", whisker_calib_bench_columns },
		{ "report", whisker_report_columns }, { "report speed", whisker_report_speed_columns },
		{ "apply", whisker_apply_columns }, { "sim", whisker_sim_columns },
		{ "freq", whisker_freq_columns },
	};

	for (size_t k = 0; k < sizeof tabs / sizeof tabs[0]; k++) {
		size_t n = 0, nu = 0;
		const whisker_column *t = tabs[k].table(&n);
		int good = n > 0;
		for (size_t i = 0; i < n; i++) {
			if (strncmp(t[i].name, "u_", 2))
				continue;
			nu++;
			char of[80];
			snprintf(of, sizeof of, "uncertainty of %s", t[i].name + 2);
			if (!t[i].help || !strstr(t[i].help, "uncertainty") ||
			    !(has_col(t, n, t[i].name + 2) || strstr(t[i].help, of))) {
				ok(0, "%s table: %s (\"%s\") is not the uncertainty of a column", tabs[k].what,
				   t[i].name, t[i].help ? t[i].help : "");
				good = 0;
			}
		}
		ok(good, "%s table: %zu columns, its %zu u_ columns are uncertainties", tabs[k].what, n, nu);
	}
	for (size_t j = 0; j < whisker_output_count(); j++)
		if (!strncmp(whisker_output_get(j)->name, "u_", 2))
			ok(0, "prediction output %s starts with u_", whisker_output_get(j)->name);
	ok(whisker_output_count() > 20, "prediction outputs: none starts with u_");
	return tap_done();
}
