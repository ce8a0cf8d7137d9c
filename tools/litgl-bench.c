/* litgl-bench: how fast litgl lights, against Mesa, and what each precision
 * costs in accuracy.  Prints the tables, writes bench.csv, the gnuplot data
 * and script, and litgl-bench.png (gnuplot) into --out.
 *
 * Sections (tools/bench/): kernel throughput of lgl_light_batch per
 * precision, light configuration and instruction set; frame times of the
 * same scenes lit by litgl, lit by Mesa llvmpipe (litgl bypassed), unlit
 * (the floor) and unlit through litgl (pass-through); the trade of time
 * against the error per vertex (double reference) and per image (Phong
 * oracle); the overlap prototype.  Timings are medians; ratios are taken
 * within the one run.  The figures are measurements, never assertions.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "bench/bench.h"
#include "bench/trade.h"
#include "common/util.h"

static const char *const precision_names[3] = {"fast", "float", "double"};
static bool trade_only; /* --trade */

void bench_csv_row(bench_csv *csv, const char *section, const char *subject, const char *mode,
                   const char *precision, const char *isa, const char *metric, double value)
{
    fprintf(csv->f, "%s,\"%s\",%s,%s,%s,%s,%.6g\n", section, subject, mode, precision, isa, metric, value);
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: litgl-bench [--quick] [--kernel] [--reps N] [--size WxH] [--out DIR] [--data DIR]\n"
            "                   [--shading vertex|adaptive] [--tolerance L] [--refine-budget M]\n"
            "Measure litgl's lighting against Mesa's; print tables; write DIR/bench.csv and\n"
            "DIR/litgl-bench.png (gnuplot).\n"
            "  --quick      tiny sizes and few repetitions (the smoke test)\n"
            "  --kernel     the light core's throughput and error only (no frames, no plot)\n"
            "  --trade      the adaptive-shading trade only (tools/bench/trade.c: DIR/litgl-trade.png)\n"
            "  --small      the small-draw scene only (--objects N, default 5000; --vertices V, default 36)\n"
            "  --reps N     repetitions per timing, the median is kept (default 15)\n"
            "  --size WxH   frame size (default 512x512)\n"
            "  --out DIR    output directory (default .)\n"
            "  --data DIR   reference data directory (default $LITGL_DATA, else %s)\n"
            "  --shading S, --tolerance L, --refine-budget M\n"
            "               litgl's shading for its frames (LITGL_SHADING, LITGL_TOLERANCE,\n"
            "               LITGL_REFINE_BUDGET)\n",
            tc_default_data_dir());
}

static int parse(int argc, char **argv, bench_options *o)
{
    *o = (bench_options){.reps = 15, .width = 512, .height = 512, .out = "."};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--quick") == 0) {
            o->quick = true;
        } else if (strcmp(a, "--kernel") == 0) {
            o->kernel_only = true;
        } else if (strcmp(a, "--trade") == 0) {
            trade_only = true;
        } else if (strcmp(a, "--small") == 0) {
            o->small_only = true;
        } else if (strcmp(a, "--objects") == 0 && v) {
            o->small_objects = atoi(v), i++;
        } else if (strcmp(a, "--vertices") == 0 && v) {
            o->small_vertices = atoi(v), i++;
        } else if (strcmp(a, "--reps") == 0 && v) {
            o->reps = atoi(v), i++;
        } else if (strcmp(a, "--size") == 0 && v && sscanf(v, "%dx%d", &o->width, &o->height) == 2) {
            i++;
        } else if (strcmp(a, "--out") == 0 && v) {
            o->out = v, i++;
        } else if (strcmp(a, "--data") == 0 && v) {
            o->data = v, i++;
        } else if ((strcmp(a, "--shading") == 0 && v && (strcmp(v, "vertex") == 0 || strcmp(v, "adaptive") == 0)) ||
                   ((strcmp(a, "--tolerance") == 0 || strcmp(a, "--refine-budget") == 0) && v && atof(v) >= 0)) {
            /* read by litgl when it makes each frame's context */
            setenv(strcmp(a, "--shading") == 0     ? "LITGL_SHADING"
                   : strcmp(a, "--tolerance") == 0 ? "LITGL_TOLERANCE"
                                                   : "LITGL_REFINE_BUDGET",
                   v, 1);
            i++;
        } else if (strcmp(a, "--help") == 0) {
            usage(stdout);
            exit(0);
        } else {
            usage(stderr);
            return 2;
        }
    }
    if (o->quick && o->reps == 15)
        o->reps = 3;
    if (o->reps < 1 || o->width < 16 || o->height < 16 || o->width > 8192 || o->height > 8192) {
        usage(stderr);
        return 2;
    }
    return -1;
}

static void print_kernel_tables(const bench_options *o, const bench_results *r)
{
    printf("\nKernel throughput, G vertex.lights/s on one core (%s kernels; median of %d)\n",
           lgl_isa_name(lgl_isa_selected()), o->reps);
    printf("| light configuration | fast | float | double |\n| --- | --- | --- | --- |\n");
    for (int c = 0; c < CONFIG_COUNT; c++)
        printf("| %s | %.3f | %.3f | %.3f |\n", bench_config_names[c], r->kernel[c][0], r->kernel[c][1],
               r->kernel[c][2]);
    printf("\n8 positional specular lights, per instruction set (G vertex.lights/s)\n");
    printf("| instruction set | fast | float | double |\n| --- | --- | --- | --- |\n");
    for (int isa = LGL_ISA_SSE2; isa < LGL_ISA_COUNT; isa++)
        if (r->kernel_isa[isa][1] > 0)
            printf("| %s | %.3f | %.3f | %.3f |\n", lgl_isa_name((enum lgl_isa)isa), r->kernel_isa[isa][0],
                   r->kernel_isa[isa][1], r->kernel_isa[isa][2]);
    printf("\nPer-vertex error against the double reference (8 lights), levels max / mean: "
           "fast %.4f / %.5f, float %.4f / %.5f, double %.4f / %.5f\n",
           r->vertex_error_max[0], r->vertex_error_mean[0], r->vertex_error_max[1], r->vertex_error_mean[1],
           r->vertex_error_max[2], r->vertex_error_mean[2]);
}

static void print_tables(const bench_options *o, const bench_results *r)
{
    print_kernel_tables(o, r);
    printf("\nFrames, ms (%dx%d, median of %d, modes interleaved in one run)\n", o->width, o->height, o->reps);
    printf("| scene | vertices | Mesa unlit | Mesa lit | litgl fast | litgl float | litgl double |"
           " litgl float / Mesa lit | litgl unlit | pass-through |\n"
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for (int s = 0; s < SCENE_COUNT; s++) {
        const double *f = r->frame_ms[s];
        printf("| %s | %ld | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %+.1f%% |\n", bench_scene_names[s],
               r->scene_vertices[s], f[MODE_MESA_UNLIT], f[MODE_MESA_LIT], f[MODE_LITGL_FAST],
               f[MODE_LITGL_FLOAT], f[MODE_LITGL_DOUBLE], f[MODE_LITGL_FLOAT] / f[MODE_MESA_LIT],
               f[MODE_LITGL_UNLIT], 100.0 * (f[MODE_LITGL_UNLIT] / f[MODE_MESA_UNLIT] - 1));
    }

    printf("\nThe trade (8-light sphere): time against error, in 8-bit levels\n");
    printf("| lighting | kernel ns per vertex.light | frame ms | per-vertex error vs double reference, "
           "max / mean | per-image error vs per-pixel (Phong) oracle, mean / max |\n"
           "| --- | --- | --- | --- | --- |\n");
    for (int p = 0; p < 3; p++)
        printf("| litgl %s | %.3f | %.2f | %.4f / %.5f | %.3f / %.0f |\n", precision_names[p],
               r->ns_per_vertex_light[p], r->frame_ms[SCENE_SPHERE8][p], r->vertex_error_max[p],
               r->vertex_error_mean[p], r->image_error_mean[p], r->image_error_max[p]);
    printf("| Mesa llvmpipe | - | %.2f | - | %.3f / %.0f |\n", r->frame_ms[SCENE_SPHERE8][MODE_MESA_LIT],
           r->image_error_mean[MODE_MESA_LIT], r->image_error_max[MODE_MESA_LIT]);

    printf("\nOverlap prototype (8-light sphere, lgl_light_batch + Mesa unlit draws in chunks):\n"
           "  serial %.2f ms, next chunk lit on a second thread %.2f ms: ratio %.3f\n",
           r->overlap_serial_ms, r->overlap_threaded_ms, r->overlap_threaded_ms / r->overlap_serial_ms);

    const double *f = r->frame_ms[SCENE_SPHERE8];
    printf("\nTargets (figures, not assertions):\n");
    printf("  8-light frame, litgl float / Mesa lit: %.3f (goal <= 0.6): %s\n", f[MODE_LITGL_FLOAT] / f[MODE_MESA_LIT],
           f[MODE_LITGL_FLOAT] / f[MODE_MESA_LIT] <= 0.6 ? "met" : "missed");
    printf("  kernel, float, 8 positional specular lights: %.3f G vertex.lights/s (goal >= 1): %s\n",
           r->kernel[CONFIG_EIGHT][1], r->kernel[CONFIG_EIGHT][1] >= 1 ? "met" : "missed");
    double worst = 0;
    for (int s = 0; s < SCENE_COUNT; s++)
        worst = r->frame_ms[s][MODE_LITGL_UNLIT] / r->frame_ms[s][MODE_MESA_UNLIT] - 1 > worst
                    ? r->frame_ms[s][MODE_LITGL_UNLIT] / r->frame_ms[s][MODE_MESA_UNLIT] - 1
                    : worst;
    printf("  pass-through overhead (litgl forwarding unlit vs litgl bypassed), worst scene: %+.1f%% "
           "(goal <= 2%%): %s\n", 100 * worst, worst <= 0.02 ? "met" : "missed");
    printf("  fast: per-vertex max error %.4f levels (goal <= 1), kernel %.2fx float: %s\n",
           r->vertex_error_max[0], r->kernel[CONFIG_EIGHT][0] / r->kernel[CONFIG_EIGHT][1],
           r->vertex_error_max[0] <= 1 && r->kernel[CONFIG_EIGHT][0] > r->kernel[CONFIG_EIGHT][1] ? "met" : "missed");
}

/* The gnuplot data and script; then gnuplot itself. */
static int plot(const bench_options *o, const bench_results *r, const bench_small_results *small)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/bench-plot.dat", o->out);
    FILE *d = fopen(path, "w");
    if (!d)
        return -1;
    fprintf(d, "# kernel: configuration fast float double (G vertex.lights/s)\n");
    static const char *const short_config[CONFIG_COUNT] = {"1 dir. diffuse", "1 pos. specular", "8 pos. spec+att+spot"};
    for (int c = 0; c < CONFIG_COUNT; c++)
        fprintf(d, "\"%s\" %g %g %g\n", short_config[c], r->kernel[c][0], r->kernel[c][1], r->kernel[c][2]);
    fprintf(d, "\n\n# frames: scene MesaUnlit MesaLit fast float double (ms)\n");
    for (int s = 0; s < SCENE_COUNT; s++)
        fprintf(d, "\"%s\" %g %g %g %g %g\n", bench_scene_names[s], r->frame_ms[s][MODE_MESA_UNLIT],
                r->frame_ms[s][MODE_MESA_LIT], r->frame_ms[s][MODE_LITGL_FAST], r->frame_ms[s][MODE_LITGL_FLOAT],
                r->frame_ms[s][MODE_LITGL_DOUBLE]);
    fprintf(d, "\n\n# trade: name frame_ms vertex_error_max image_error_mean (levels)\n");
    for (int p = 0; p < 3; p++)
        fprintf(d, "\"litgl %s\" %g %g %g\n", precision_names[p], r->frame_ms[SCENE_SPHERE8][p],
                r->vertex_error_max[p] > 1e-6 ? r->vertex_error_max[p] : 1e-6, r->image_error_mean[p]);
    fprintf(d, "\"Mesa\" %g NaN %g\n", r->frame_ms[SCENE_SPHERE8][MODE_MESA_LIT], r->image_error_mean[MODE_MESA_LIT]);
    fprintf(d, "\n\n# small draws: path MesaUnlit MesaLit litglLit (CPU ms per frame)\n");
    for (int p = 0; p < SMALL_PATH_COUNT; p++)
        fprintf(d, "\"%s\" %g %g %g\n", bench_small_path_names[p], small->ms[p][SMALL_MESA_UNLIT],
                small->ms[p][SMALL_MESA_LIT], small->ms[p][SMALL_LITGL]);
    fclose(d);

    snprintf(path, sizeof path, "%s/bench.gp", o->out);
    FILE *g = fopen(path, "w");
    if (!g)
        return -1;
    fprintf(g,
            "set terminal pngcairo size 2000,480 font 'sans,10'\n"
            "set output '%s/litgl-bench.png'\n"
            "set multiplot layout 1,4\n"
            "set style data histograms\nset style histogram clustered gap 1\n"
            "set style fill solid 0.8 border -1\nset grid ytics\nset key top left\n"
            "set title 'kernel throughput, one core (%s)'\nset ylabel 'G vertex.lights / s'\nset yrange [0:*]\n"
            "set xtics rotate by -15\n"
            "plot '%s/bench-plot.dat' index 0 using 2:xtic(1) title 'fast', '' index 0 using 3 title 'float',"
            " '' index 0 using 4 title 'double'\n"
            "set title 'frame time (%dx%d)'\nset ylabel 'ms'\nset yrange [*:*]\nset logscale y\n"
            "plot '%s/bench-plot.dat' index 1 using 2:xtic(1) title 'Mesa unlit', '' index 1 using 3 title 'Mesa lit',"
            " '' index 1 using 4 title 'litgl fast', '' index 1 using 5 title 'litgl float',"
            " '' index 1 using 6 title 'litgl double'\n"
            "unset logscale y\nset style data points\nset xtics norotate\n"
            "set title 'the trade: 8-light sphere'\nset xlabel 'frame ms'\nset ylabel 'error, 8-bit levels'\n"
            "set logscale y\nset key bottom right\n"
            "plot '%s/bench-plot.dat' index 2 using 2:3 with points pt 7 ps 1.5 title 'per vertex, max vs double reference',"
            " '' index 2 using 2:4 with points pt 5 ps 1.5 title 'per image, mean vs Phong oracle',"
            " '' index 2 using 2:4:1 with labels offset 0,1 notitle\n"
            "unset logscale y\nunset xlabel\nset style data histograms\nset key top left\n"
            "set title 'small draws: %d objects of %d vertices, one core'\nset ylabel 'CPU ms per frame'\n"
            "set yrange [0:*]\n"
            "plot '%s/bench-plot.dat' index 3 using 2:xtic(1) title 'Mesa unlit', '' index 3 using 3 title 'Mesa lit',"
            " '' index 3 using 4 title 'litgl lit'\n"
            "unset multiplot\n",
            o->out, lgl_isa_name(lgl_isa_selected()), o->out, o->width, o->height, o->out, o->out, small->objects,
            small->vertices, o->out);
    fclose(g);
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "gnuplot '%s'", path);
    int rc = system(cmd);
    if (rc != 0) {
        fprintf(stderr, "litgl-bench: gnuplot failed (%d): is it installed? (debian-packages.txt: gnuplot-nox)\n", rc);
        return -1;
    }
    printf("\nwrote %s/bench.csv, %s/litgl-bench.png (gnuplot: %s)\n", o->out, o->out, path);
    return 0;
}

int main(int argc, char **argv)
{
    bench_options o;
    int rc = parse(argc, argv, &o);
    if (rc >= 0)
        return rc;
    if (mkdir(o.out, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "litgl-bench: cannot create %s\n", o.out);
        return 1;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/bench.csv", o.out);
    bench_csv csv = {fopen(path, "w")};
    if (!csv.f) {
        fprintf(stderr, "litgl-bench: cannot write %s\n", path);
        return 1;
    }
    fprintf(csv.f, "section,subject,mode,precision,isa,metric,value\n");
    printf("litgl-bench: kernels for %s (supported:%s%s%s), %d repetitions%s\n", lgl_isa_name(lgl_isa_selected()),
           lgl_isa_supported(LGL_ISA_SSE2) ? " sse2" : "", lgl_isa_supported(LGL_ISA_AVX2) ? " avx2" : "",
           lgl_isa_supported(LGL_ISA_AVX512) ? " avx512" : "", o.reps, o.quick ? ", quick sizes" : "");
    static bench_results r;
    static trade_results tr;
    static bench_small_results small;
    fflush(stdout);
    if (trade_only) {
        rc = bench_trade(&o, &csv, &tr);
        fclose(csv.f);
        if (rc)
            return 1;
        bench_trade_print(&o, &tr);
        return bench_trade_plot(&o, &tr) ? 1 : 0;
    }
    if (!o.kernel_only && bench_small_section(&o, &csv, &small)) {
        fclose(csv.f);
        return 1;
    }
    if (o.small_only) {
        fclose(csv.f);
        bench_small_print(&o, &small);
        return 0;
    }
    if (bench_kernels(&o, &csv, &r) || (!o.kernel_only && (bench_frames(&o, &csv, &r) || bench_trade(&o, &csv, &tr)))) {
        fclose(csv.f);
        return 1;
    }
    fclose(csv.f);
    if (o.kernel_only) {
        print_kernel_tables(&o, &r);
        return 0;
    }
    print_tables(&o, &r);
    bench_small_print(&o, &small);
    bench_trade_print(&o, &tr);
    return plot(&o, &r, &small) || bench_trade_plot(&o, &tr) ? 1 : 0;
}
