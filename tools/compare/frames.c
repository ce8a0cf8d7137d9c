/* litgl-compare-frames: litgl-compare's image half (OpenImageIO, through
 * tools/common/image.h, the image module).
 *
 * Reads one pair a line on stdin, "MESA<TAB>LITGL<TAB>DIFF" (DIFF "-" for
 * no difference image), and answers each on stdout as soon as it is
 * compared, so the caller can show progress:
 *   ok <max> <mean> <pixels> <beyond_one> <beyond_levels> <max_x> <max_y>
 * (beyond_levels: pixels with a colour channel more than --levels apart).
 *   error <message>
 * Levels are 8-bit; the colour channels are compared (the snapshots carry
 * no alpha).  Exit status 0 unless stdin could not be read or an argument
 * is bad.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/image.h"
#include "common/options.h"

static void answer_error(const char *msg)
{
    printf("error %s\n", msg);
    fflush(stdout);
}

/* Pixels of a and b (same size, both top-down RGBA8) with a colour
 * channel more than `levels` apart. */
static size_t count_beyond(const tc_image *a, const tc_image *b, int levels)
{
    size_t n = 0, pixels = (size_t)a->width * (size_t)a->height;
    for (size_t p = 0; p < pixels; p++) {
        const unsigned char *x = a->pixels + 4 * p, *y = b->pixels + 4 * p;
        for (int c = 0; c < 3; c++) {
            if (abs(x[c] - y[c]) > levels) {
                n++;
                break;
            }
        }
    }
    return n;
}

static void compare_pair(const char *a_path, const char *b_path, const char *diff_path, float gain,
                         int levels)
{
    tc_image a = {0}, b = {0};
    tc_err err;
    tc_image_stats st;
    if (tc_image_read_rgba8(a_path, &a, &err) || tc_image_read_rgba8(b_path, &b, &err)) {
        answer_error(err.msg);
    } else if (a.width != b.width || a.height != b.height) {
        char msg[128];
        snprintf(msg, sizeof msg, "sizes differ: %dx%d and %dx%d", a.width, a.height, b.width, b.height);
        answer_error(msg);
    } else if (tc_image_compare(&a, &b, 3, &st, &err)) {
        answer_error(err.msg);
    } else if (strcmp(diff_path, "-") != 0 && tc_image_write_diff(diff_path, &a, &b, 3, gain, &err)) {
        answer_error(err.msg);
    } else {
        printf("ok %d %.6f %zu %zu %zu %d %d\n", st.max_diff, st.mean_diff, st.pixels, st.beyond_one,
               count_beyond(&a, &b, levels), st.max_x, st.max_y);
        fflush(stdout);
    }
    tc_image_free(&a);
    tc_image_free(&b);
}

/* Splits "a\tb\tc\n" in place; false unless it has exactly three fields. */
static bool split_line(char *line, char *field[3])
{
    line[strcspn(line, "\r\n")] = '\0';
    for (int i = 0; i < 3; i++) {
        field[i] = line;
        char *tab = strchr(line, '\t');
        if (i < 2) {
            if (!tab)
                return false;
            *tab = '\0';
            line = tab + 1;
        } else if (tab) {
            return false;
        }
    }
    return true;
}

int main(int argc, char **argv)
{
    static const char *const valued[] = {"--gain", "--levels", NULL};
    tc_args args;
    tc_args_init(&args, "litgl-compare-frames", argc, argv, valued);
    long gain = 32, levels = 2;
    int r;
    while ((r = tc_args_next(&args)) == 1) {
        if (!strcmp(args.name, "--help")) {
            printf("usage: litgl-compare-frames [--gain N] [--levels L]\n"
                   "Compare image pairs read from stdin (MESA<TAB>LITGL<TAB>DIFF|-), one answer a\n"
                   "line: 'ok max mean pixels beyond_one beyond_L max_x max_y' or 'error msg'.\n"
                   "  --gain N     difference image scale (default 32)\n"
                   "  --levels L   count pixels more than L levels apart (default 2)\n");
            return 0;
        } else if (!strcmp(args.name, "--gain")) {
            if (!tc_parse_long(args.value, 1, 255, &gain))
                return tc_usage_error(args.prog, "bad gain '%s' (1 to 255)", args.value);
        } else if (!strcmp(args.name, "--levels")) {
            if (!tc_parse_long(args.value, 0, 255, &levels))
                return tc_usage_error(args.prog, "bad level count '%s' (0 to 255)", args.value);
        } else {
            return tc_usage_error(args.prog, "unknown option '%s'", args.arg);
        }
    }
    if (r == TC_EXIT_USAGE)
        return r;
    char line[3 * 4096 + 8];
    char *field[3];
    while (fgets(line, sizeof line, stdin)) {
        if (split_line(line, field))
            compare_pair(field[0], field[1], field[2], (float)gain, (int)levels);
        else
            answer_error("expected MESA<TAB>LITGL<TAB>DIFF");
    }
    return ferror(stdin) ? 1 : 0;
}
