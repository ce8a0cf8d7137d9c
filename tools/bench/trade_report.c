/* The trade's tables and plot (trade.h): markdown tables on stdout, and
 * DIR/litgl-trade.png through gnuplot (the data in DIR/trade-plot.dat,
 * the script in DIR/trade.gp). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "trade.h"

/* issue 11, "Done when": at the default tolerance 2 against the oracle */
#define DONE_MEAN 0.5
#define DONE_WITHIN2 99.0
#define DONE_MAX 8

static bool within_bounds(const trade_error *e)
{
    return e->covered > 0 && e->mean <= DONE_MEAN && e->within2 >= DONE_WITHIN2 && e->max <= DONE_MAX;
}

static int by_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Over the orbit's frames: min, median and max of the mean error, its
 * standard deviation, the largest max, the smallest within-2 share and
 * the frames within the bounds. */
typedef struct spread {
    double mean_min, mean_median, mean_max, mean_sd, within2_min;
    int max_min, max_max, frames_ok;
} spread;

static spread orbit_spread(const trade_error *e, int n)
{
    spread s = {.mean_min = INFINITY, .within2_min = 100, .max_min = 1 << 30};
    double v[TRADE_ORBIT_MAX], sum = 0, sum2 = 0;
    for (int k = 0; k < n; k++) {
        v[k] = e[k].mean;
        sum += e[k].mean, sum2 += e[k].mean * e[k].mean;
        s.mean_min = fmin(s.mean_min, e[k].mean);
        s.mean_max = fmax(s.mean_max, e[k].mean);
        s.within2_min = fmin(s.within2_min, e[k].within2);
        s.max_min = e[k].max < s.max_min ? e[k].max : s.max_min;
        s.max_max = e[k].max > s.max_max ? e[k].max : s.max_max;
        s.frames_ok += within_bounds(&e[k]);
    }
    qsort(v, (size_t)n, sizeof v[0], by_double);
    s.mean_median = n ? (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2])) : 0;
    double m = n ? sum / n : 0;
    s.mean_sd = n ? sqrt(fmax(sum2 / n - m * m, 0)) : 0;
    return s;
}

void bench_trade_print(const bench_options *o, const trade_results *t)
{
    char name[32];
    printf("\nThe trade: vertex against adaptive shading, per-pixel oracle error in 8-bit levels over covered\n"
           "pixels (median of %d frames, modes interleaved; %s)%s\n", o->reps,
           o->quick ? "quick: 64x64" : "the conformance run's sizes",
           t->adaptive ? "" : " -- this build has no adaptive shading: vertex only");
    printf("| scene | shading | frame ms | x vertex | vertices | refined | oracle mean | max | within 2 |\n"
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (int s = 0; s < TRADE_SCENES; s++)
        for (int m = 0; m < TRADE_MODES; m++) {
            const trade_row *r = &t->row[s][m];
            if (!r->measured)
                continue;
            printf("| %s | %s | %.2f | %.2f | %lld | %lld | ", trade_scene_names[s], trade_mode_name(m, name, sizeof name),
                   r->ms, r->ms / t->row[s][0].ms, r->lit, r->refined);
            if (r->err.covered)
                printf("%.3f | %d | %.2f%% |\n", r->err.mean, r->err.max, r->err.within2);
            else
                printf("- | - | - |\n");
        }
    if (t->orbit_frames) {
        printf("\nWobble: sphere-8, the light orbiting it over %d frames, each frame against the oracle's\n",
               t->orbit_frames);
        printf("| shading | vertices | mean: min / median / max | mean, std dev | max: min / max | "
               "worst within 2 | frames within %g / %g%% / %d |\n| --- | --- | --- | --- | --- | --- | --- |\n",
               DONE_MEAN, DONE_WITHIN2, DONE_MAX);
        for (int a = 0; a < (t->adaptive ? 2 : 1); a++) {
            spread s = orbit_spread(t->orbit[a], t->orbit_frames);
            snprintf(name, sizeof name, "adaptive %g", t->orbit_tolerance);
            printf("| %s | %lld | %.3f / %.3f / %.3f | %.4f | %d / %d | %.2f%% | %d of %d |\n", a ? name : "vertex",
                   t->orbit_lit[a], s.mean_min, s.mean_median, s.mean_max, s.mean_sd, s.max_min, s.max_max,
                   s.within2_min, s.frames_ok, t->orbit_frames);
        }
    }
    if (!t->adaptive)
        return;
    printf("\nIssue 11's bounds at tolerance 2 (figures, not assertions):\n");
    static const int done_scenes[] = {0, 1, 4, 5};
    int m2 = 3; /* trade_tolerances[2] == 2 */
    for (int i = 0; i < 4; i++) {
        const trade_row *r = &t->row[done_scenes[i]][m2];
        if (r->measured && r->err.covered)
            printf("  %s: mean %.3f, within 2 %.2f%%, max %d: %s\n", trade_scene_names[done_scenes[i]], r->err.mean,
                   r->err.within2, r->err.max, within_bounds(&r->err) ? "met" : "missed");
    }
    for (int s = 3; s <= 4; s++) {
        const trade_row *r = &t->row[s][m2];
        double limit = s == 4 ? 2 : 3;
        if (r->measured)
            printf("  %s frame %.2fx vertex shading (goal <= %gx): %s\n", trade_scene_names[s],
                   r->ms / t->row[s][0].ms, limit, r->ms / t->row[s][0].ms <= limit ? "met" : "missed");
    }
    if (t->orbit_frames) {
        spread s = orbit_spread(t->orbit[1], t->orbit_frames);
        printf("  wobble: %d of %d orbit frames within the bounds: %s\n", s.frames_ok, t->orbit_frames,
               s.frames_ok == t->orbit_frames ? "met" : "missed");
    }
}

static bool scene_plotted(const trade_results *t, int s)
{
    return t->row[s][0].measured && t->row[s][0].err.covered;
}

/* One block per measured scene (names: their names, in order), then the
 * orbit; returns the number of scene blocks. */
static int plot_data(FILE *d, const trade_results *t, char *names, size_t size)
{
    char name[32];
    int blocks = 0;
    names[0] = 0;
    for (int s = 0; s < TRADE_SCENES; s++) {
        if (!scene_plotted(t, s))
            continue;
        blocks++;
        snprintf(names + strlen(names), size - strlen(names), "%s%s", blocks > 1 ? " " : "", trade_scene_names[s]);
        fprintf(d, "# %s: mode ms_ratio vertices_drawn oracle_mean oracle_max within2\n", trade_scene_names[s]);
        for (int m = 0; m < TRADE_MODES; m++) {
            const trade_row *r = &t->row[s][m];
            if (r->measured && r->err.covered)
                fprintf(d, "\"%s\" %g %lld %g %d %g\n", m ? trade_mode_name(m, name, sizeof name) + 9 : "vertex",
                        r->ms / t->row[s][0].ms, r->lit + r->refined, fmax(r->err.mean, 1e-3), r->err.max,
                        r->err.within2);
        }
        fprintf(d, "\n\n");
    }
    fprintf(d, "# orbit: frame vertex_mean adaptive_mean vertex_max adaptive_max\n");
    for (int k = 0; k < t->orbit_frames; k++)
        fprintf(d, "%d %g %g %d %d\n", k, t->orbit[0][k].mean, t->adaptive ? t->orbit[1][k].mean : NAN,
                t->orbit[0][k].max, t->adaptive ? t->orbit[1][k].max : 0);
    if (!t->orbit_frames)
        fprintf(d, "0 NaN NaN 0 0\n");
    return blocks;
}

int bench_trade_plot(const bench_options *o, const trade_results *t)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/trade-plot.dat", o->out);
    FILE *d = fopen(path, "w");
    if (!d)
        return -1;
    char names[256];
    int blocks = plot_data(d, t, names, sizeof names);
    fclose(d);
    if (blocks == 0) {
        fprintf(stderr, "litgl-bench: no scene of the trade was compared with the oracle: no plot\n");
        return -1;
    }
    snprintf(path, sizeof path, "%s/trade.gp", o->out);
    FILE *g = fopen(path, "w");
    if (!g)
        return -1;
    fprintf(g,
            "set terminal pngcairo size 1500,480 font 'sans,10'\n"
            "set output '%s/litgl-trade.png'\n"
            "dat = '%s/trade-plot.dat'\nnames = '%s'\n"
            "set multiplot layout 1,3\nset grid\nset key top right\nset logscale y\n"
            "set title 'frame time against oracle error (vertex, then tolerance 8 .. 0.5)'\n"
            "set xlabel 'frame time / vertex shading'\nset ylabel 'mean error vs per-pixel oracle, levels'\n"
            "plot for [i=0:%d] dat index i using 2:4 with linespoints pt 7 title word(names, i + 1)\n"
            "set title 'vertices per frame against oracle error'\nset logscale x\nset xlabel 'vertices lit per frame (drawn + added by refinement)'\n"
            "plot for [i=0:%d] dat index i using 3:4 with linespoints pt 7 title word(names, i + 1)\n"
            "unset logscale x\nset title 'wobble: sphere-8, light orbiting (%d frames)'\n"
            "set xlabel 'frame'\nset ylabel 'error vs oracle, levels'\n"
            "plot dat index %d using 1:2 with lines lw 2 title 'vertex: mean',"
            " '' index %d using 1:3 with lines lw 2 title 'adaptive %g: mean',"
            " '' index %d using 1:4 with lines dt 2 title 'vertex: max',"
            " '' index %d using 1:5 with lines dt 2 title 'adaptive %g: max'\n"
            "unset multiplot\n",
            o->out, o->out, names, blocks - 1, blocks - 1, t->orbit_frames, blocks, blocks, t->orbit_tolerance, blocks,
            blocks, t->orbit_tolerance);
    fclose(g);
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "gnuplot '%s'", path);
    int rc = system(cmd);
    if (rc != 0) {
        fprintf(stderr, "litgl-bench: gnuplot failed on %s (%d)\n", path, rc);
        return -1;
    }
    printf("\nwrote %s/litgl-trade.png (gnuplot: %s)\n", o->out, path);
    return 0;
}
