/* litgl-conform: the conformance runner's renderer (issue 5).  Each
 * command prints one JSON object a line on stdout and "@progress" lines on
 * stderr; conformance/run orchestrates them and writes the report.
 *
 *   litgl-conform [--fresh-contexts] COMMAND ...   (a new context per render)
 *
 *   sweep      --seed N --count K [--verbose] [--no-double]
 *   extremes   [--mesa-only] [--every K]
 *   departures [--only ID]
 *   scene      --kind teapots|bunny|sphere [--tess N] --out DIR [--size WxH]
 *   compare    A.png B.png DIFF.png [--gain G] [A B DIFF [--gain G]]...  (OpenImageIO statistics)
 *
 * Mesa's driver is whatever OSMesa picks: conformance/run starts a second
 * process with GALLIUM_DRIVER=softpipe DRAW_USE_LLVM=0 for softpipe.
 */
#include <stdio.h>
#include <string.h>

#include "conf.h"

int main(int argc, char **argv)
{
    static const struct {
        const char *name;
        int (*run)(int, char **);
    } cmds[] = {
        {"sweep", cf_cmd_sweep},
        {"extremes", cf_cmd_extremes},
        {"departures", cf_cmd_departures},
        {"scene", cf_cmd_scene},
        {"compare", cf_cmd_compare},
        {"minimize", cf_cmd_minimize},
    };
    if (argc >= 2 && !strcmp(argv[1], "--fresh-contexts")) {
        cf_fresh_contexts = true;
        argc--;
        argv++;
    }
    if (argc >= 2)
        for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
            if (!strcmp(argv[1], cmds[i].name)) {
                int rc = cmds[i].run(argc - 2, argv + 2);
                cf_render_release();
                return rc;
            }
    fprintf(stderr, "usage: litgl-conform sweep|extremes|departures|scene|compare ...\n");
    return 2;
}
