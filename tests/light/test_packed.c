/* lgl_vertex_batch's packed input (positions of 3 or 4 floats, normals of
 * 3 or 4, read straight into the kernel's blocks) against the structure of
 * arrays it stands for: on the seeded sweep (sweep_env.h), every
 * instruction set this machine runs, every precision, specialised and
 * general, and counts around the vector widths and the 128-vertex block,
 * the lit colours must be the same bit for bit.  Each packed array is
 * allocated to its exact size, so a read past its last structure (the
 * 16-byte loads of stride 3) is an error under AddressSanitizer.  A
 * packed w is read only at stride 4; at stride 3 it is 1. */
#include "test_util.h"

#include "sweep_env.h"

static const size_t counts[] = {1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 36, 127, 128, 129, 261};
#define COUNTS (sizeof counts / sizeof counts[0])
#define MAXN 261

/* out: front, front secondary, back, back secondary, 4 floats a vertex */
static void light(const lgl_plan *plan, const lgl_vertex_batch *b, enum lgl_isa isa, bool general, float *out,
                  size_t n)
{
    for (size_t i = 0; i < 16 * n; i++)
        out[i] = -7.0f;
    lgl_lit_batch o = {
        .front = out,
        .front_secondary = plan->produces_secondary ? out + 4 * n : NULL,
        .back = plan->produces_back ? out + 8 * n : NULL,
        .back_secondary = plan->produces_back && plan->produces_secondary ? out + 12 * n : NULL,
    };
    lgl_light_batch_isa(plan, b, &o, isa, general);
}

int main(void)
{
    uint64_t seed = test_seed(0x9ac4ed);
    const char *st = getenv("LITGL_SWEEP_STATES");
    int states = st && *st ? atoi(st) : 40;
    static double p[4 * MAXN], nrm[3 * MAXN], col[4 * MAXN];
    static float soa[11][MAXN], want[16 * MAXN], got[16 * MAXN];
    static const enum lgl_precision precisions[] = {LGL_PRECISION_DOUBLE, LGL_PRECISION_FLOAT, LGL_PRECISION_FAST};
    long compared = 0;
    for (int s = 0; s < states; s++) {
        lgl_env e;
        random_env(&e);
        size_t n = counts[s % COUNTS];
        for (size_t i = 0; i < n; i++)
            random_vertex(&e, p + 4 * i, nrm + 3 * i, col + 4 * i);
        for (int pos_stride = 3; pos_stride <= 4; pos_stride++) {
            int nrm_stride = 7 - pos_stride; /* both pairings over the two */
            float *pk = malloc(n * (size_t)pos_stride * sizeof *pk), *nk = malloc(n * (size_t)nrm_stride * sizeof *nk);
            if (!pk || !nk) {
                printf("out of memory\n");
                return 2;
            }
            for (size_t i = 0; i < n; i++) {
                for (int k = 0; k < 4; k++) {
                    /* the structure of arrays holds the w the packed input means */
                    float v = k < 3 || pos_stride == 4 ? input_float(p[4 * i + k]) : 1.0f;
                    soa[k][i] = v;
                    if (k < pos_stride)
                        pk[i * (size_t)pos_stride + (size_t)k] = v;
                }
                for (int k = 0; k < 3; k++) {
                    soa[4 + k][i] = input_float(nrm[3 * i + k]);
                    nk[i * (size_t)nrm_stride + (size_t)k] = soa[4 + k][i];
                }
                if (nrm_stride == 4)
                    nk[i * 4 + 3] = NAN; /* never read */
                for (int k = 0; k < 4; k++)
                    soa[7 + k][i] = input_float(col[4 * i + k]);
            }
            lgl_vertex_batch a = {.count = n, .x = soa[0], .y = soa[1], .z = soa[2], .w = soa[3],
                                  .nx = soa[4], .ny = soa[5], .nz = soa[6],
                                  .r = soa[7], .g = soa[8], .b = soa[9], .a = soa[10]};
            lgl_vertex_batch b = {.count = n, .r = soa[7], .g = soa[8], .b = soa[9], .a = soa[10],
                                  .xyz = pk, .nxyz = nk, .xyz_stride = pos_stride, .nxyz_stride = nrm_stride};
            for (size_t q = 0; q < sizeof precisions / sizeof precisions[0]; q++) {
                static lgl_plan plan;
                lgl_plan_compile(&plan, &e, precisions[q]);
                for (int isa = LGL_ISA_SSE2; isa < LGL_ISA_COUNT; isa++) {
                    if (!lgl_isa_supported((enum lgl_isa)isa))
                        continue;
                    for (int general = 0; general < 2; general++) {
                        light(&plan, &a, (enum lgl_isa)isa, general, want, n);
                        light(&plan, &b, (enum lgl_isa)isa, general, got, n);
                        compared++;
                        bool same = memcmp(want, got, 16 * n * sizeof *got) == 0;
                        check_true(same, "packed input lit as its structure of arrays");
                        if (!same) {
                            char what[160];
                            snprintf(what, sizeof what, "state %d, %zu vertices, strides %d/%d, %s, %s, %s", s, n,
                                     pos_stride, nrm_stride, lgl_isa_name((enum lgl_isa)isa),
                                     q == 0 ? "double" : q == 1 ? "float" : "fast", general ? "general" : "fast path");
                            printf("  at %s\n", what);
                        }
                    }
                }
            }
            free(pk);
            free(nk);
        }
    }
    printf("%ld packed batches compared with their structure of arrays, seed %llu\n", compared,
           (unsigned long long)seed);
    check_true(compared > 0, "something compared");
    return test_finish("test_packed");
}
