/* LITGL_ISA caps the instruction set lgl_light_batch uses (src/light/
 * kernel.c).  Run with LITGL_ISA set by meson and the same cap as the
 * argument ("none": LITGL_ISA is a name that caps nothing): the selected
 * set must be the widest one the CPU supports that is no wider than the
 * cap.  Found missing by the mutation pass (tests/mutation): with the
 * name comparison broken, LITGL_ISA was ignored and every test passed. */
#include <stdio.h>
#include <string.h>

#include "light.h"

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_isa_env sse2|avx2|avx512|none\n");
        return 2;
    }
    static const struct {
        const char *name;
        enum lgl_isa isa;
    } caps[] = {{"sse2", LGL_ISA_SSE2}, {"avx2", LGL_ISA_AVX2}, {"avx512", LGL_ISA_AVX512}, {"none", LGL_ISA_AVX512}};
    enum lgl_isa cap = LGL_ISA_BEST;
    for (size_t i = 0; i < sizeof caps / sizeof caps[0]; i++)
        if (strcmp(argv[1], caps[i].name) == 0)
            cap = caps[i].isa;
    if (cap == LGL_ISA_BEST) {
        fprintf(stderr, "test_isa_env: unknown cap %s\n", argv[1]);
        return 2;
    }
    enum lgl_isa want = LGL_ISA_SSE2;
    for (int isa = LGL_ISA_SSE2; isa <= (int)cap; isa++)
        if (lgl_isa_supported((enum lgl_isa)isa))
            want = (enum lgl_isa)isa;
    enum lgl_isa got = lgl_isa_selected();
    printf("cap %s: selected %s, want %s\n", argv[1], lgl_isa_name(got), lgl_isa_name(want));
    if (got != want) {
        printf("FAIL\n");
        return 1;
    }
    printf("PASS\n");
    return 0;
}
